//! What [`crate::detect_seams`] returns: seam paths (concave junctions), optionally convex edges,
//! and counts of each stage. Positions in mm, in the input cloud's frame.

use serde::Serialize;

/// Which way two surfaces meet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EdgeKind {
    /// An inside corner (the surfaces face each other): a weld seam.
    Concave,
    /// An outer corner or rim: an edge, not a seam.
    Convex,
}

/// One resampled point of a seam path.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SeamPoint {
    /// Position on the intersection of the two fitted surfaces (smoothed), mm.
    pub position: [f64; 3],
    /// Unit tangent along the path.
    pub tangent: [f64; 3],
    /// Unit normals of the two joined surfaces, toward the sensor (for the torch); the more
    /// upward (+z) first.
    pub normals: [[f64; 3]; 2],
    /// Not where the cloud shows the junction: either bridged (a straight stretch across a gap
    /// of at most `max_bridge_mm` where the fit failed, from the fitted points on either side)
    /// or completed beyond a path's end from the two fitted surfaces where one of them was not
    /// seen ([`crate::extrapolate`]). Never left unflagged.
    pub extrapolated: bool,
}

/// One ordered, smoothed, resampled path along a junction of two surfaces.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Seam {
    /// Concave (a seam) or convex (an edge).
    pub kind: EdgeKind,
    /// The path's points, `step_mm` apart along it.
    pub points: Vec<SeamPoint>,
    /// The path closes on itself (the last point joins the first).
    pub closed: bool,
    /// Length along the points (with the closing segment when closed), mm.
    pub length_mm: f64,
}

/// Counts and timings of one detection.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct SeamStats {
    /// Finite points the features were computed on (after voxelling).
    pub points: usize,
    /// Edge candidates (surface variation above the threshold).
    pub candidates: usize,
    /// DBSCAN clusters kept.
    pub clusters: usize,
    /// Cluster nodes where two surfaces were fitted (concave and convex).
    pub junctions: usize,
    /// Of them, concave.
    pub concave_junctions: usize,
    /// Seam points added beyond open path ends from the fitted surfaces (flagged extrapolated).
    pub extrapolated: usize,
    /// Wall-clock seconds: voxelling and features.
    pub features_s: f64,
    /// Wall-clock seconds: DBSCAN.
    pub cluster_s: f64,
    /// Wall-clock seconds: surface fits, ordering, smoothing, resampling.
    pub fit_s: f64,
}

/// Seams (concave) and, when asked for, edges (convex), longest first.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Seams {
    /// Concave junctions: weld seams.
    pub seams: Vec<Seam>,
    /// Convex edges (only with `all_edges`).
    pub edges: Vec<Seam>,
    /// What each stage found.
    pub stats: SeamStats,
}
