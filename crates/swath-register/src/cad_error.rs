//! Errors of scan-to-CAD fitting: what was wrong with the input, or why the fit was refused.

/// Why a scan could not be fitted to a reference mesh, or its fit was refused as untrustworthy.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CadError {
    /// The scan has no finite point.
    #[error("the scan has no finite point ({points} points in all)")]
    EmptyScan {
        /// Points in the scan, finite or not.
        points: usize,
    },
    /// The reference mesh cannot be queried (no triangles, a bad index, a non-finite vertex).
    #[error("reference mesh: {0}")]
    Mesh(#[from] swath_mesh::Error),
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
    /// The initial pose is not a finite rigid transform.
    #[error("the initial cad_from_scan is not finite")]
    BadInitialPose,
    /// Too few scan points lie near the reference at the start.
    #[error(
        "the start is too far off: only {share_percent:.1} % of the scan lies within {gate_mm} mm of the reference \
         (median distance {median_mm:.2} mm); give a closer --init"
    )]
    TooFarOff {
        /// Share of the (subsampled) scan within the gate at the start, %.
        share_percent: f64,
        /// The correspondence gate, mm.
        gate_mm: f64,
        /// Median unsigned distance of the scan to the reference at the start, mm.
        median_mm: f64,
    },
    /// After fitting, too little of the scan lies on the reference.
    #[error(
        "too little overlap: {share_percent:.1} % of the scan lies within {gate_mm:.3} mm of the reference after the fit \
         (at least {needed_percent:.0} % needed)"
    )]
    TooLittleOverlap {
        /// Inlier share after the fit, %.
        share_percent: f64,
        /// The final correspondence gate, mm.
        gate_mm: f64,
        /// The required share, %.
        needed_percent: f64,
    },
    /// The correspondences leave a direction unconstrained (e.g. the scan saw one plane only).
    #[error("the fit is degenerate after {iterations} iterations: {correspondences} correspondences leave a direction unconstrained")]
    Degenerate {
        /// Iterations run.
        iterations: usize,
        /// Correspondences of the failing iteration.
        correspondences: usize,
    },
}

/// Result with the scan-to-CAD [`CadError`].
pub type CadResult<T> = std::result::Result<T, CadError>;
