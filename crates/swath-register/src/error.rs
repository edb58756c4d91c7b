//! Errors of registration: clouds without what a method needs, bad parameters, and starts too
//! far off or overlaps too small to give a trustworthy pose.

/// Why a registration could not be computed, or was refused as untrustworthy.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A cloud has no finite point.
    #[error("the {which} cloud has no finite point")]
    EmptyCloud {
        /// Which cloud ("source", "target", "scan 3", …).
        which: String,
    },
    /// A parameter is outside its range.
    #[error("{what} = {value}: {why}")]
    BadParameter {
        /// Which parameter.
        what: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range.
        why: String,
    },
    /// A pose-graph edge is unusable (an index out of range, a self-loop, a non-finite pose or
    /// an information matrix that is not symmetric positive semi-definite).
    #[error("pose-graph edge {edge}: {why}")]
    BadEdge {
        /// Index of the edge in the graph.
        edge: usize,
        /// What is wrong with it.
        why: String,
    },
    /// Some scans are linked to the reference (scan 0) by no edge, so their poses are undefined.
    #[error("the pose graph is not connected: scan(s) {unreached:?} are linked to scan 0 by no edge{note}")]
    Disconnected {
        /// The scans no path of edges reaches from scan 0.
        unreached: Vec<usize>,
        /// What was tried (e.g. the overlap figures), empty when nothing more is known.
        note: String,
    },
    /// A scan of a multiway registration whose own surfaces fix a direction of its pose that its
    /// registered pairs measure by too little: those surfaces matched nothing within the
    /// correspondence distance (its start is off along that direction, or no other scan saw
    /// them), so its pose along it would be a guess.
    #[error(
        "scan {scan} cannot be registered: its own surfaces fix its {direction} (information {own:.3e}), but its pairs measure \
         {measured:.3e} of it, a share of {:.1e} ({required:.0e} required): those surfaces matched nothing within the correspondence distance \
         (its start is off along that direction by more than --max-dist, or no other scan saw them); give a closer start, \
         a larger --max-dist or a scan that overlaps them; its pairs: {pairs}",
        measured / own
    )]
    Unmatched {
        /// The scan refused.
        scan: usize,
        /// The direction, in words ("translation along (1.00, 0.00, 0.00)", in the scan's frame).
        direction: String,
        /// The scan's own point-to-plane information along it (scaled: rotations × the scan's
        /// RMS radius, mm⁻² per point with unit weight).
        own: f64,
        /// What its pairs' information holds along it, same units.
        measured: f64,
        /// The share of `own` required (`multiway_unmatched::MIN_MEASURED_SHARE`).
        required: f64,
        /// Each pair of the scan with its figures.
        pairs: String,
    },
    /// Too small a share of the source found a target point within the correspondence
    /// distance, although those that did fit well: the clouds overlap too little (or not at all).
    #[error(
        "too little overlap: {:.1} % of the source's points matched within {max_correspondence_mm} mm, {:.1} % required \
         ({} after {iterations} iterations); check that the clouds show the same part, give a closer initial pose (--init) or a larger correspondence distance (--max-dist), or lower the required share",
        100.0 * inlier_share, 100.0 * required, rms_text(rms_mm)
    )]
    TooLittleOverlap {
        /// Share of the source's finite points with an inlier correspondence, 0 … 1.
        inlier_share: f64,
        /// The share asked for (`IcpOptions::min_inlier_share`).
        required: f64,
        /// RMS of the inlier residuals, mm.
        rms_mm: f64,
        /// Correspondence distance, mm.
        max_correspondence_mm: f64,
        /// Iterations run.
        iterations: usize,
    },
    /// The residuals of the matched points are spread over the whole correspondence distance
    /// instead of settling near the noise: the initial pose was too far from the truth.
    #[error(
        "the start is too far off (RMS {rms_mm:.3} mm after {iterations} iterations, above {limit_mm:.3} mm; {:.1} % of the points \
         matched within {max_correspondence_mm} mm); give a closer initial pose (--init) or raise the correspondence distance (--max-dist)",
        100.0 * inlier_share
    )]
    StartTooFarOff {
        /// RMS of the inlier residuals, mm.
        rms_mm: f64,
        /// The largest RMS accepted (`IcpOptions::max_rms_share` × the distance), mm.
        limit_mm: f64,
        /// Share of the source's finite points with an inlier correspondence, 0 … 1.
        inlier_share: f64,
        /// Correspondence distance, mm.
        max_correspondence_mm: f64,
        /// Iterations run.
        iterations: usize,
    },
    /// The last step was still larger than the convergence thresholds when the iterations ran out.
    #[error(
        "not converged after {iterations} iterations: the last step moved {last_step_mm:.4} mm / {:.5}° \
         (thresholds {:.4} mm / {:.5}°); RMS {rms_mm:.4} mm, {:.1} % matched; allow more iterations or start closer",
        last_step_rad.to_degrees(), threshold_mm, threshold_rad.to_degrees(), 100.0 * inlier_share
    )]
    NotConverged {
        /// Iterations run.
        iterations: usize,
        /// Translation of the last step at the target's centroid, mm.
        last_step_mm: f64,
        /// Rotation of the last step, rad.
        last_step_rad: f64,
        /// Convergence threshold on translation, mm.
        threshold_mm: f64,
        /// Convergence threshold on rotation, rad.
        threshold_rad: f64,
        /// RMS of the inlier residuals, mm.
        rms_mm: f64,
        /// Share of the source's finite points with an inlier correspondence.
        inlier_share: f64,
    },
    /// The matched points do not constrain every direction of the pose (e.g. they lie on one
    /// plane, or on one cylinder).
    #[error(
        "degenerate geometry: the overlap does not constrain {free}; scan more of the part's shape (edges, other faces) into the overlap"
    )]
    Degenerate {
        /// The free directions, in words ("translation along (0.00, 1.00, 0.00), rotation about …").
        free: String,
        /// Number of free directions.
        count: usize,
    },
    /// Normals or features of a cloud could not be computed.
    #[error(transparent)]
    Filter(#[from] swath_filter::Error),
}

/// Result with the registration [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// "RMS 0.0123 mm", or "no pair matched" when there is no RMS.
fn rms_text(rms_mm: &f64) -> String {
    if rms_mm.is_finite() {
        format!("RMS {rms_mm:.4} mm")
    } else {
        "no pair matched".to_string()
    }
}
