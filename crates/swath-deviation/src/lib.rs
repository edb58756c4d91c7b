//! # swath-deviation — how far a scan is from its reference
//!
//! The signed distance of every point (or mesh vertex) to a reference mesh, positive outside
//! along the reference's outward normal ([`swath_mesh::SignedMesh`]: angle-weighted
//! pseudo-normals, so points near edges and corners are signed right); its statistics
//! ([`DeviationStats`]); a colour per point on a tolerance scale ([`ColourScale`]: green within
//! tolerance → yellow → red beyond) that a coloured PLY carries as `red green blue`; and a short
//! markdown report ([`report_markdown`]). Points and reference share one frame (mm): fit the
//! scan first (swath-register's `fit_to_cad`) or take it as given.

pub mod colour;
pub mod error;
pub mod report;
pub mod stats;

pub use colour::{colour_cloud, ColourScale};
pub use error::{Error, Result};
pub use report::report_markdown;
pub use stats::{deviation_stats, DeviationStats};

use swath_mesh::SignedMesh;

/// Signed distances of `points` (mm) to `reference` and their statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct Deviation {
    /// Signed distance of every point, mm (NaN for a non-finite point), in input order.
    pub distances: Vec<f32>,
    /// Their statistics at the tolerance given.
    pub stats: DeviationStats,
}

/// The signed deviation of `points` (reference frame, mm) from `reference`, with statistics at
/// `tolerance_mm` (> 0). Errors on a tolerance ≤ 0 or not finite, and when no point is finite.
pub fn deviation(points: &[[f32; 3]], reference: &SignedMesh, tolerance_mm: f64) -> Result<Deviation> {
    check_tolerance(tolerance_mm)?;
    let distances = reference.signed_distances(points);
    let stats = deviation_stats(&distances, tolerance_mm)?;
    Ok(Deviation { distances, stats })
}

/// Errors unless `tolerance_mm` is finite and > 0.
pub fn check_tolerance(tolerance_mm: f64) -> Result<()> {
    if tolerance_mm.is_finite() && tolerance_mm > 0.0 {
        Ok(())
    } else {
        Err(Error::BadTolerance { tolerance_mm })
    }
}
