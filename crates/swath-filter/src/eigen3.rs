//! Closed-form eigen-solution of a symmetric 3 × 3 matrix (f64): the eigenvalues from the
//! characteristic cubic (trigonometric form, Smith 1961) and the eigenvector of the smallest
//! from the cross products of the rows of `A − λ0·I`.
//!
//! Why not nalgebra's `SymmetricEigen`: that is an iterative QR solver for any size and yields
//! all three vectors; normals need one vector of one 3 × 3 per point, and this is a fixed
//! handful of flops without iteration. Where the closed form is ill-conditioned — the smallest eigenvalue (nearly)
//! double, so its vector is not determined by the rows — it answers `None` and the caller
//! falls back to nalgebra.

/// Eigenvalues ascending (`λ0 ≤ λ1 ≤ λ2`) and the unit eigenvector of `λ0` of the symmetric
/// matrix `a` (only its upper triangle is read); `None` when `λ0`'s eigenvector is not well
/// determined by the closed form (a near-double smallest eigenvalue, or a non-finite matrix).
pub(crate) fn smallest_eigen(a: &[[f64; 3]; 3]) -> Option<([f64; 3], [f64; 3])> {
    let (a00, a01, a02, a11, a12, a22) = (a[0][0], a[0][1], a[0][2], a[1][1], a[1][2], a[2][2]);
    let off = a01 * a01 + a02 * a02 + a12 * a12;
    let q = (a00 + a11 + a22) / 3.0;
    let (d0, d1, d2) = (a00 - q, a11 - q, a22 - q);
    let p = ((d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * off) / 6.0).sqrt();
    if !(p.is_finite() && p > 0.0) {
        return None; // a multiple of the identity (every vector is one) or not finite
    }
    // det((A − qI) / p) / 2, the cosine of three times the angle of the roots.
    let det = d0 * (d1 * d2 - a12 * a12) - a01 * (a01 * d2 - a12 * a02) + a02 * (a01 * a12 - d1 * a02);
    let r = (det / (2.0 * p * p * p)).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    let largest = q + 2.0 * p * phi.cos();
    let smallest = q + 2.0 * p * (phi + 2.0 * std::f64::consts::FRAC_PI_3).cos();
    let middle = 3.0 * q - largest - smallest;
    let rows = [[a00 - smallest, a01, a02], [a01, a11 - smallest, a12], [a02, a12, a22 - smallest]];
    let candidates = [cross(&rows[0], &rows[1]), cross(&rows[0], &rows[2]), cross(&rows[1], &rows[2])];
    let (best, norm2) = candidates.iter().map(|c| (c, dot(c, c))).fold((&candidates[0], -1.0), |b, c| if c.1 > b.1 { c } else { b });
    // The rows span a plane only when λ0 is simple. A double root of the cubic comes out with
    // an error of about √ε·p (acos near ±1), so demand a gap well above that.
    if !(middle - smallest > 1e-5 * p && norm2 > 0.0 && norm2.is_finite()) {
        return None;
    }
    let len = norm2.sqrt();
    Some(([smallest, middle, largest], best.map(|v| v / len)))
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use nalgebra::{Matrix3, Rotation3, Vector3};

    use super::*;

    /// R · diag(values) · Rᵀ for a rotation about `axis` by `angle`: known eigen-pairs.
    fn built(values: [f64; 3], axis: [f64; 3], angle: f64) -> ([[f64; 3]; 3], Vector3<f64>) {
        let r = Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(Vector3::from(axis)), angle);
        let m = r.matrix() * Matrix3::from_diagonal(&Vector3::from(values)) * r.matrix().transpose();
        let smallest = (0..3).min_by(|&i, &j| values[i].total_cmp(&values[j])).unwrap_or(0);
        (std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)])), r.matrix().column(smallest).into_owned())
    }

    #[test]
    fn known_eigen_pairs_are_recovered() {
        // Plane-like neighbourhoods as the normals see them (λ0 tiny against λ1, λ2, mm²), and
        // a well-spread one; several orientations.
        for values in [[4e-4, 0.5, 0.7], [1e-8, 0.2, 0.2001], [0.3, 0.1, 2.0], [5.0, 5.5, 0.25]] {
            for (axis, angle) in [([1.0, 0.0, 0.0], 0.0), ([0.3, -0.5, 0.8], 1.1), ([1.0, 1.0, 1.0], 2.7), ([0.0, 0.0, 1.0], 3.1)] {
                let (m, truth) = built(values, axis, angle);
                let (got, vector) = smallest_eigen(&m).expect("a simple smallest eigenvalue");
                let mut want = values;
                want.sort_by(f64::total_cmp);
                for k in 0..3 {
                    assert!((got[k] - want[k]).abs() < 1e-12 * want[2], "{values:?} {axis:?}: {got:?} vs {want:?}");
                }
                let cos = Vector3::from(vector).dot(&truth).abs();
                assert!(cos > 1.0 - 1e-12, "{values:?} {axis:?} {angle}: cos {cos}");
            }
        }
    }

    #[test]
    fn a_double_smallest_eigenvalue_or_a_bad_matrix_is_left_to_the_caller() {
        let (m, _) = built([0.1, 0.1, 3.0], [0.2, 0.9, -0.4], 0.7);
        assert!(smallest_eigen(&m).is_none());
        assert!(smallest_eigen(&[[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]]).is_none());
        assert!(smallest_eigen(&[[f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 2.0]]).is_none());
    }
}
