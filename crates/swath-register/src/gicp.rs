//! Generalized ICP (Segal, Hähnel & Thrun 2009, plane-to-plane), as small_gicp does it.
//!
//! Every point gets a plane-regularised covariance: its neighbourhood's eigenvalues replaced by
//! `(ε, 1, 1)` along (normal, tangent, tangent), i.e. `C = I − (1 − ε) n nᵀ` — it depends on
//! the PCA normal only, so the normals swath-filter estimates give it exactly. A pair (source
//! `p` moved to `s = T p`, target `q`) costs the Mahalanobis `eᵀ M e` with `e = s − q` and
//! `M = (C_q + R C_p Rᵀ)⁻¹`; its Jacobian (left increment `[ω, v]`) is `[−[s]×, I]`.
//!
//! For kernels and reports a pair's residual in mm is `√(2ε · eᵀMe)`: for a point on the
//! target's plane that is its point-to-plane distance (both covariances add ε along the normal).

use nalgebra::{Matrix3, Matrix3x6, Vector3};

use crate::step::NormalEquations;

/// The covariance eigenvalue along the normal, relative to the tangent ones (small_gicp's 1e-3).
pub const PLANE_EPSILON: f64 = 1e-3;

/// The plane-regularised covariance `I − (1 − ε) n nᵀ` of a point with unit normal `n`.
pub fn plane_covariance(normal: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::identity() - (1.0 - PLANE_EPSILON) * normal * normal.transpose()
}

/// `M = (C_target + R C_source Rᵀ)⁻¹` for unit normals already in the target frame
/// (`rotated_source_normal = R n_p`); `None` if singular (never for unit normals).
pub fn mahalanobis(target_normal: &Vector3<f64>, rotated_source_normal: &Vector3<f64>) -> Option<Matrix3<f64>> {
    (plane_covariance(target_normal) + plane_covariance(rotated_source_normal)).try_inverse()
}

/// A pair's residual in mm, `√(2ε · eᵀMe)` (see the module doc).
pub fn equivalent_residual(error: &Vector3<f64>, m: &Matrix3<f64>) -> f64 {
    (2.0 * PLANE_EPSILON * error.dot(&(m * error))).max(0.0).sqrt()
}

impl NormalEquations {
    /// Adds a GICP pair: `source` moved by the current pose and its `target` (same frame, mm),
    /// their combined information `m` ([`mahalanobis`]), weight `weight` ≥ 0. The squares summed
    /// are those of [`equivalent_residual`].
    pub fn add_gicp(&mut self, source: &Vector3<f64>, target: &Vector3<f64>, m: &Matrix3<f64>, weight: f64) {
        let error = source - target;
        let mut jacobian = Matrix3x6::zeros();
        jacobian.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-source.cross_matrix()));
        jacobian.fixed_view_mut::<3, 3>(0, 3).copy_from(&Matrix3::identity());
        let mj = m * jacobian;
        self.hessian += weight * jacobian.transpose() * mj;
        self.gradient += weight * mj.transpose() * error;
        let squared = 2.0 * PLANE_EPSILON * error.dot(&(m * error));
        self.weighted_squares += weight * squared;
        self.squares += squared;
        self.count += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::step::isometry_from_twist;
    use nalgebra::{Isometry3, Point3, Vector6};

    /// On a box corner with exact normals, GICP steps undo a small motion.
    #[test]
    fn gicp_steps_undo_a_small_motion() {
        let pairs = crate::step::tests::corner();
        let moved = isometry_from_twist(&Vector6::new(0.004, -0.003, 0.002, 0.3, -0.2, 0.25));
        let mut pose = Isometry3::identity();
        for _ in 0..8 {
            let mut sums = NormalEquations::zero();
            for (point, normal) in &pairs {
                let both = pose * moved;
                let source = both * Point3::from(*point);
                let m = mahalanobis(normal, &(both.rotation * normal)).unwrap();
                sums.add_gicp(&source.coords, point, &m, 1.0);
            }
            pose = sums.increment().unwrap() * pose;
        }
        let error = pose * moved;
        assert!(error.translation.vector.norm() < 1e-9, "{error}");
        assert!(error.rotation.angle() < 1e-11, "{error}");
    }

    #[test]
    fn equivalent_residual_is_the_plane_distance_on_a_plane() {
        let n = Vector3::z();
        let m = mahalanobis(&n, &n).unwrap();
        let r = equivalent_residual(&Vector3::new(0.0, 0.0, 0.05), &m);
        assert!((r - 0.05).abs() < 1e-12, "{r}");
    }
}
