//! Directions of the pose that the correspondences leave free.

use nalgebra::{Matrix6, SymmetricEigen, Vector6};

/// Eigenvalues of the scaled Gauss–Newton Hessian below this share of the largest count as free.
/// A plane's in-plane translations sit near (normal noise)² ≈ 1e-4 of it, a well-shaped
/// overlap above 1e-2.
pub const FREE_SHARE: f64 = 1e-3;

/// The free directions of `hessian` (order ω, v about the point the Jacobians were taken at),
/// with rotations scaled by `length_mm` (the source's RMS radius) so that both halves are in
/// mm; each named by its larger half as "rotation about (x, y, z)" or "translation along (x, y, z)".
pub fn free_directions(hessian: &Matrix6<f64>, length_mm: f64) -> Vec<String> {
    let eigen = SymmetricEigen::new(scaled(hessian, length_mm));
    let largest = eigen.eigenvalues.iter().cloned().fold(0.0_f64, f64::max);
    if largest <= 0.0 || largest.is_nan() {
        return vec!["any direction (no correspondence)".to_string()];
    }
    (0..6)
        .filter(|&k| eigen.eigenvalues[k] < FREE_SHARE * largest)
        .map(|k| {
            let v = eigen.eigenvectors.column(k);
            let (rot, tra) = (v.fixed_rows::<3>(0).into_owned(), v.fixed_rows::<3>(3).into_owned());
            let (kind, axis) =
                if rot.norm() > tra.norm() { ("rotation about", rot.normalize()) } else { ("translation along", tra.normalize()) };
            format!("{kind} ({:.2}, {:.2}, {:.2})", axis.x, axis.y, axis.z)
        })
        .collect()
}

/// [`constrained_step`] drops eigen-directions of the scaled Hessian below this share of the
/// largest. Far below [`FREE_SHARE`]: the steel node's overlaps are dominated by one flange
/// plane, and their weak directions (1e-6 … 1e-3) still carry the information that registers
/// them; only directions no pair really constrains are dropped.
pub const CONSTRAIN_SHARE: f64 = 1e-6;

/// What ICP does with directions of the pose that the correspondences constrain weakly
/// (eigenvalues of the scaled Hessian below [`FREE_SHARE`] of the largest).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WeakDirections {
    /// Refuse the registration as [`crate::Error::Degenerate`], naming the directions (what a
    /// single pair registration should say).
    #[default]
    Refuse,
    /// Solve each step in the constrained subspace only (a truncated pseudo-inverse, so that
    /// noise cannot drift the weak directions), judge convergence there, and return the
    /// registration: its information matrix says how weak each direction is, and a pose graph
    /// fixes them from the other edges (multiway).
    Constrain,
}

/// `S H S` with `S = diag(1/l, 1/l, 1/l, 1, 1, 1)`: rotations (rad) scaled by `length_mm` so
/// that both halves of the pose are in mm.
fn scaled(hessian: &Matrix6<f64>, length_mm: f64) -> Matrix6<f64> {
    let s = scale(length_mm);
    Matrix6::from_fn(|i, j| hessian[(i, j)] * s[i] * s[j])
}

fn scale(length_mm: f64) -> Vector6<f64> {
    let inv = 1.0 / length_mm.max(1e-9);
    Vector6::new(inv, inv, inv, 1.0, 1.0, 1.0)
}

/// The Gauss–Newton step `x = −H⁺g` (order ω rad, v mm) of the normal equations `hessian`,
/// `gradient`, with the pseudo-inverse truncated to the directions whose eigenvalue of the
/// scaled Hessian (rotations scaled by `length_mm`, see [`free_directions`]) is at least
/// `FREE_SHARE` of the largest: the step has no component along a weak direction. `None` when
/// the Hessian has no positive eigenvalue or is not finite.
pub fn constrained_step(hessian: &Matrix6<f64>, gradient: &Vector6<f64>, length_mm: f64) -> Option<Vector6<f64>> {
    if !(hessian.iter().all(|v| v.is_finite()) && gradient.iter().all(|v| v.is_finite())) {
        return None;
    }
    let s = scale(length_mm);
    let eigen = SymmetricEigen::new(scaled(hessian, length_mm));
    let largest = eigen.eigenvalues.iter().cloned().fold(0.0_f64, f64::max);
    if largest <= 0.0 {
        return None;
    }
    // Scaled unknowns y = S⁻¹x: (S H S) y = −S g.
    let g = gradient.component_mul(&s);
    let mut y = Vector6::zeros();
    for k in 0..6 {
        let lambda = eigen.eigenvalues[k];
        if lambda >= CONSTRAIN_SHARE * largest {
            let v = eigen.eigenvectors.column(k);
            y -= v * (v.dot(&g) / lambda);
        }
    }
    Some(y.component_mul(&s))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    /// Point-to-plane normal equations of a flat 20 × 20 mm patch (plane z = 0 about its centre,
    /// normal +z) whose source sits `dz` above it: J = [p × n, n], r = dz.
    fn plane(dz: f64) -> (Matrix6<f64>, Vector6<f64>) {
        let (mut h, mut g) = (Matrix6::zeros(), Vector6::zeros());
        let n = Vector3::z();
        for i in 0..21 {
            for j in 0..21 {
                let p = Vector3::new(f64::from(i) - 10.0, f64::from(j) - 10.0, dz);
                let r = p.cross(&n);
                let jac = Vector6::new(r.x, r.y, r.z, n.x, n.y, n.z);
                h += jac * jac.transpose();
                g += jac * dz;
            }
        }
        (h, g)
    }

    /// On a plane the step solves the normal direction exactly (−dz along z, no tilt) and leaves
    /// the in-plane translations and the rotation about the normal at zero; a Cholesky solve
    /// would fail (singular), and the named free directions are exactly those three.
    #[test]
    fn a_plane_solves_only_its_normal() {
        let (h, g) = plane(0.1);
        assert!(h.cholesky().is_none());
        let x = constrained_step(&h, &g, 10.0).expect("one plane constrains three directions");
        let expected = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, -0.1);
        assert!((x - expected).norm() < 1e-12, "{x}");
        assert_eq!(free_directions(&h, 10.0).len(), 3);
    }

    /// A well-constrained system: the truncated step equals the full solve.
    #[test]
    fn a_full_rank_system_gives_the_newton_step() {
        let h = Matrix6::from_fn(|i, j| if i == j { 10.0 + i as f64 } else { 0.5 });
        let g = Vector6::new(1.0, -2.0, 0.5, 0.3, 0.0, -1.0);
        let full = h.cholesky().expect("positive definite").solve(&(-g));
        let x = constrained_step(&h, &g, 1.0).expect("solvable");
        assert!((x - full).norm() < 1e-12, "{x} vs {full}");
        assert!(constrained_step(&Matrix6::zeros(), &g, 1.0).is_none());
    }
}
