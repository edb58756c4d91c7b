//! The result of registering one cloud onto another.

use nalgebra::{Isometry3, Matrix6};

/// A source cloud registered onto a target cloud.
#[derive(Debug, Clone, PartialEq)]
pub struct Registration {
    /// Maps source coordinates (mm) into the target's frame.
    pub target_from_source: Isometry3<f64>,
    /// Root mean square of the inlier residuals after the last iteration, mm (point-to-plane
    /// distance for point-to-plane ICP and GICP, point-to-point distance for point-to-point ICP),
    /// measured in one more matching pass at the final pose.
    pub rms_mm: f64,
    /// Share of the source's finite points that found an inlier correspondence, 0 … 1.
    pub inlier_share: f64,
    /// Number of inlier correspondences of the last iteration.
    pub correspondences: usize,
    /// Information matrix of the pose (inverse covariance, in the order rotation x, y, z [rad],
    /// translation x, y, z [mm], about the target frame's origin), as a pose graph weighs it.
    pub information: Matrix6<f64>,
    /// Iterations run.
    pub iterations: usize,
}
