//! One Gauss–Newton step of rigid registration: the normal equations of point-to-plane and
//! point-to-point residuals, linearised about the current pose, and the increment they give.
//!
//! The increment is a left perturbation `x = [ω, v]` (rad, mm) of the source's current pose in
//! the target frame: a moved source point `p` goes to `p + ω × p + v`. For a point-to-plane pair
//! (target point `q`, target normal `n`) the residual is `r = nᵀ(p − q)` with Jacobian
//! `[p × n, n]`; for a point-to-point pair `r = p − q` with Jacobian `[−[p]×, I]`. The caller
//! chooses the weights (a robust kernel's). Sums are f64 and merge across rayon threads.

use nalgebra::{Isometry3, Matrix3, Matrix6, Rotation3, Translation3, UnitQuaternion, Vector3, Vector6};

/// Σ w JᵀJ, Σ w Jᵀr and Σ w r² over the correspondences of one iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalEquations {
    /// Σ w JᵀJ (order ω x, y, z [rad], v x, y, z [mm]).
    pub hessian: Matrix6<f64>,
    /// Σ w Jᵀr.
    pub gradient: Vector6<f64>,
    /// Σ w r², mm².
    pub weighted_squares: f64,
    /// Σ r² without weights, mm² (for an honest RMS).
    pub squares: f64,
    /// Correspondences added.
    pub count: usize,
}

impl Default for NormalEquations {
    fn default() -> Self {
        Self::zero()
    }
}

impl NormalEquations {
    /// Empty sums.
    pub fn zero() -> Self {
        Self { hessian: Matrix6::zeros(), gradient: Vector6::zeros(), weighted_squares: 0.0, squares: 0.0, count: 0 }
    }

    /// Adds a point-to-plane pair: `source` already moved by the current pose (target frame,
    /// mm), `target` point and unit `normal` there, weight `weight` ≥ 0.
    pub fn add_point_to_plane(&mut self, source: &Vector3<f64>, target: &Vector3<f64>, normal: &Vector3<f64>, weight: f64) {
        let residual = normal.dot(&(source - target));
        let rotational = source.cross(normal);
        let jacobian = Vector6::new(rotational.x, rotational.y, rotational.z, normal.x, normal.y, normal.z);
        self.hessian += weight * jacobian * jacobian.transpose();
        self.gradient += weight * residual * jacobian;
        self.weighted_squares += weight * residual * residual;
        self.squares += residual * residual;
        self.count += 1;
    }

    /// Adds a point-to-point pair: `source` already moved by the current pose (target frame,
    /// mm), its `target` point, weight `weight` ≥ 0 (the same for all three components).
    pub fn add_point_to_point(&mut self, source: &Vector3<f64>, target: &Vector3<f64>, weight: f64) {
        let residual = source - target;
        let skew = -source.cross_matrix();
        let mut jacobian = nalgebra::Matrix3x6::zeros();
        jacobian.fixed_view_mut::<3, 3>(0, 0).copy_from(&skew);
        jacobian.fixed_view_mut::<3, 3>(0, 3).copy_from(&Matrix3::identity());
        self.hessian += weight * jacobian.transpose() * jacobian;
        self.gradient += weight * jacobian.transpose() * residual;
        self.weighted_squares += weight * residual.norm_squared();
        self.squares += residual.norm_squared();
        self.count += 1;
    }

    /// The sums of two disjoint sets of correspondences (for `rayon`'s `reduce`).
    pub fn merge(mut self, other: Self) -> Self {
        self.hessian += other.hessian;
        self.gradient += other.gradient;
        self.weighted_squares += other.weighted_squares;
        self.squares += other.squares;
        self.count += other.count;
        self
    }

    /// The Gauss–Newton increment `x = −H⁻¹g` as a rigid motion to apply on the left of the
    /// current pose (`new = increment · current`); `None` when `H` is not positive definite
    /// (degenerate geometry: too few pairs, or a direction no pair constrains).
    pub fn increment(&self) -> Option<Isometry3<f64>> {
        let step = self.hessian.cholesky()?.solve(&(-self.gradient));
        Some(isometry_from_twist(&step))
    }
}

/// The rigid motion of a twist `[ω, v]` (rad, mm): rotation by the axis-angle `ω`, then
/// translation by `v` (the first-order model the Jacobians above linearise).
pub fn isometry_from_twist(twist: &Vector6<f64>) -> Isometry3<f64> {
    let omega = Vector3::new(twist[0], twist[1], twist[2]);
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::new(omega));
    Isometry3::from_parts(Translation3::new(twist[3], twist[4], twist[5]), rotation)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Points on the three faces of a box corner and their normals (independent geometry).
    pub(crate) fn corner() -> Vec<(Vector3<f64>, Vector3<f64>)> {
        let mut pairs = Vec::new();
        for i in 0..10 {
            for j in 0..10 {
                let (a, b) = (f64::from(i) * 3.0 + 1.0, f64::from(j) * 3.0 + 1.0);
                pairs.push((Vector3::new(a, b, 0.0), Vector3::z()));
                pairs.push((Vector3::new(0.0, a, b), Vector3::x()));
                pairs.push((Vector3::new(b, 0.0, a), Vector3::y()));
            }
        }
        pairs
    }

    fn truth() -> Isometry3<f64> {
        isometry_from_twist(&Vector6::new(0.004, -0.003, 0.002, 0.3, -0.2, 0.25))
    }

    /// Iterating point-to-plane steps on exact correspondences (the same surface points seen
    /// from a displaced pose) converges to the displacement's inverse.
    #[test]
    fn point_to_plane_steps_undo_a_small_motion() {
        let moved = truth();
        let mut pose = Isometry3::identity();
        for _ in 0..6 {
            let mut sums = NormalEquations::zero();
            for (point, normal) in corner() {
                let source = pose * (moved * nalgebra::Point3::from(point));
                sums.add_point_to_plane(&source.coords, &point, &normal, 1.0);
            }
            pose = sums.increment().expect("well constrained") * pose;
        }
        let error = pose * moved;
        assert!(error.translation.vector.norm() < 1e-9, "{error}");
        assert!(error.rotation.angle() < 1e-11, "{error}");
    }

    #[test]
    fn point_to_point_steps_undo_a_small_motion() {
        let moved = truth();
        let mut pose = Isometry3::identity();
        for _ in 0..6 {
            let mut sums = NormalEquations::zero();
            for (point, _) in corner() {
                let source = pose * (moved * nalgebra::Point3::from(point));
                sums.add_point_to_point(&source.coords, &point, 1.0);
            }
            pose = sums.increment().expect("well constrained") * pose;
        }
        let error = pose * moved;
        assert!(error.translation.vector.norm() < 1e-9, "{error}");
        assert!(error.rotation.angle() < 1e-11, "{error}");
    }

    /// One plane leaves three directions free: the step says so instead of inventing them.
    #[test]
    fn a_single_plane_is_degenerate() {
        let mut sums = NormalEquations::zero();
        for (point, normal) in corner().into_iter().filter(|(_, n)| *n == Vector3::z()) {
            sums.add_point_to_plane(&(point + Vector3::new(0.0, 0.0, 0.1)), &point, &normal, 1.0);
        }
        assert!(sums.increment().is_none());
    }

    #[test]
    fn merged_sums_equal_one_pass() {
        let pairs = corner();
        let mut whole = NormalEquations::zero();
        let (mut first, mut second) = (NormalEquations::zero(), NormalEquations::zero());
        for (k, (point, normal)) in pairs.iter().enumerate() {
            let source = point + Vector3::new(0.1, 0.0, -0.1);
            whole.add_point_to_plane(&source, point, normal, 0.5);
            let half = if k % 2 == 0 { &mut first } else { &mut second };
            half.add_point_to_plane(&source, point, normal, 0.5);
        }
        let merged = first.merge(second);
        assert_eq!(merged.count, whole.count);
        assert!((merged.hessian - whole.hessian).norm() < 1e-9);
        assert!((merged.weighted_squares - 0.5 * merged.squares).abs() < 1e-12);
    }
}
