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

/// [`constrained_step`] always drops eigen-directions of the scaled Hessian below this share of
/// the largest (numerically free).
pub const CONSTRAIN_SHARE: f64 = 1e-6;

/// A direction counts as constrained only when its eigenvalue of the scaled Hessian exceeds
/// this many times what the normals' noise alone puts there ([`normal_noise_floor`]).
pub const NOISE_FLOOR_FACTOR: f64 = 4.0;

/// The eigenvalue (scaled Hessian, see [`free_directions`]) that point-to-plane pairs on a plane
/// collect along each in-plane direction from the noise of the target normals alone:
/// `count · τ²`, with the tilt variance of a PCA normal fitted to `k` points spread over a disc
/// of radius `radius_mm`, `τ² = σ² / (k r² / 4)`, and the normal noise of one cloud
/// `σ² = rms² / 2` (`rms_mm`: the pairs' point-to-plane RMS, both clouds' noise). A plane has no
/// information in those directions; a noisy normal tilts each pair's residual and pins them
/// wherever the step started. Directions below a few times this floor are not measured.
pub fn normal_noise_floor(count: usize, rms_mm: f64, neighbours: usize, radius_mm: f64) -> f64 {
    let k = neighbours.max(3) as f64;
    let tilt2 = 0.5 * rms_mm * rms_mm / (k * radius_mm * radius_mm / 4.0);
    if tilt2.is_finite() {
        count as f64 * tilt2
    } else {
        0.0
    }
}

/// What ICP does with directions of the pose that the correspondences constrain weakly
/// (eigenvalues of the scaled Hessian below [`FREE_SHARE`] of the largest).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WeakDirections {
    /// Refuse the registration as [`crate::Error::Degenerate`], naming the directions (what a
    /// single pair registration should say).
    #[default]
    Refuse,
    /// Solve each step in the constrained subspace only (a truncated pseudo-inverse that drops
    /// the directions below [`CONSTRAIN_SHARE`] of the largest and, for point-to-plane ICP with
    /// a hybrid normal neighbourhood, below [`NOISE_FLOOR_FACTOR`] × [`normal_noise_floor`]),
    /// judge convergence there, and return the registration: with point-to-plane information its
    /// matrix holds the solved directions alone ([`constrained_information`]), and a pose graph
    /// fixes the others from the other edges (multiway).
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

/// Eigen-decomposition of the scaled Hessian (see [`free_directions`]) split into the directions
/// kept (eigenvalue at least `floor` and at least [`CONSTRAIN_SHARE`] of the largest) and the
/// rest; `None` when the Hessian is not finite or has no positive eigenvalue.
fn kept_directions(hessian: &Matrix6<f64>, length_mm: f64, floor: f64) -> Option<(SymmetricEigen<f64, nalgebra::U6>, [bool; 6], f64)> {
    if !hessian.iter().all(|v| v.is_finite()) {
        return None;
    }
    let eigen = SymmetricEigen::new(scaled(hessian, length_mm));
    let largest = eigen.eigenvalues.iter().cloned().fold(0.0_f64, f64::max);
    if largest <= 0.0 {
        return None;
    }
    let limit = (CONSTRAIN_SHARE * largest).max(floor);
    let kept = std::array::from_fn(|k| eigen.eigenvalues[k] >= limit);
    Some((eigen, kept, limit))
}

/// Share of the limit a dropped direction keeps in [`constrained_information`].
pub const TOKEN_SHARE: f64 = 1e-2;

/// The Gauss–Newton step `x = −H⁺g` (order ω rad, v mm) of the normal equations `hessian`,
/// `gradient`, with the pseudo-inverse truncated to the directions whose eigenvalue of the
/// scaled Hessian (rotations scaled by `length_mm`, see [`free_directions`]) is at least
/// [`CONSTRAIN_SHARE`] of the largest and at least `floor` (e.g. a multiple of
/// [`normal_noise_floor`]; 0 for none): the step has no component along a weak direction.
/// `None` when the Hessian has no positive eigenvalue or is not finite.
pub fn constrained_step(hessian: &Matrix6<f64>, gradient: &Vector6<f64>, length_mm: f64, floor: f64) -> Option<Vector6<f64>> {
    if !gradient.iter().all(|v| v.is_finite()) {
        return None;
    }
    let (eigen, kept, _) = kept_directions(hessian, length_mm, floor)?;
    let s = scale(length_mm);
    // Scaled unknowns y = S⁻¹x: (S H S) y = −S g.
    let g = gradient.component_mul(&s);
    let mut y = Vector6::zeros();
    for k in (0..6).filter(|&k| kept[k]) {
        let v = eigen.eigenvectors.column(k);
        y -= v * (v.dot(&g) / eigen.eigenvalues[k]);
    }
    Some(y.component_mul(&s))
}

/// The information `hessian` restricted to the directions [`constrained_step`] solves with the
/// same `length_mm` and `floor`: each dropped eigen-direction keeps only a token
/// [`TOKEN_SHARE`] of the limit it fell below instead of the noise it holds, so that a pose
/// graph stays well conditioned and leaves such a direction where the other edges put it, or,
/// when no edge measures it, where it started. Order ω (rad), v (mm), about
/// the point the Hessian was taken at. `None` as for [`constrained_step`].
pub fn constrained_information(hessian: &Matrix6<f64>, length_mm: f64, floor: f64) -> Option<Matrix6<f64>> {
    let (eigen, kept, limit) = kept_directions(hessian, length_mm, floor)?;
    let token = TOKEN_SHARE * limit;
    let mut scaled_info = Matrix6::zeros();
    for (k, &kept) in kept.iter().enumerate() {
        let v = eigen.eigenvectors.column(k);
        let lambda = if kept { eigen.eigenvalues[k] } else { token };
        scaled_info += v * v.transpose() * lambda;
    }
    // Back from the scaled unknowns: H = S⁻¹ (S H S) S⁻¹.
    let s = scale(length_mm);
    Some(Matrix6::from_fn(|i, j| scaled_info[(i, j)] / (s[i] * s[j])))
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
        let x = constrained_step(&h, &g, 10.0, 0.0).expect("one plane constrains three directions");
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
        let x = constrained_step(&h, &g, 1.0, 0.0).expect("solvable");
        assert!((x - full).norm() < 1e-12, "{x} vs {full}");
        assert!(constrained_step(&Matrix6::zeros(), &g, 1.0, 0.0).is_none());
        let info = constrained_information(&h, 1.0, 0.0).expect("solvable");
        assert!((info - h).norm() < 1e-9 * h.norm(), "{info}");
    }

    /// The tilt of a PCA normal fitted to noisy points of a disc, by Monte Carlo, against
    /// [`normal_noise_floor`]'s `τ² = σ² / (k r² / 4)` per in-plane axis.
    #[test]
    fn the_noise_floor_is_the_tilt_variance_of_pca_normals() {
        use rand::{Rng, SeedableRng};
        use rand_distr::{Distribution, Normal};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let (k, radius, sigma) = (30_usize, 1.5, 0.014);
        let noise = Normal::new(0.0, sigma).expect("normal");
        let trials = 4000;
        let mut tilt2 = 0.0;
        for _ in 0..trials {
            let points: Vec<Vector3<f64>> = (0..k)
                .map(|_| loop {
                    let (x, y) = (rng.random_range(-radius..radius), rng.random_range(-radius..radius));
                    if x * x + y * y <= radius * radius {
                        break Vector3::new(x, y, noise.sample(&mut rng));
                    }
                })
                .collect();
            let mean = points.iter().sum::<Vector3<f64>>() / k as f64;
            let cov = points.iter().map(|p| (p - mean) * (p - mean).transpose()).sum::<nalgebra::Matrix3<f64>>();
            let eigen = SymmetricEigen::new(cov);
            let smallest = (0..3).min_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b])).expect("three");
            let n = eigen.eigenvectors.column(smallest);
            tilt2 += n.x * n.x; // one in-plane axis
        }
        let measured = tilt2 / f64::from(trials);
        // rms of a pair = √2 σ (both clouds' noise); the floor of one pair is count · τ².
        let predicted = normal_noise_floor(1, 2f64.sqrt() * sigma, k, radius);
        assert!((measured / predicted - 1.0).abs() < 0.25, "measured {measured:.3e}, predicted {predicted:.3e}");
    }

    /// A plane seen through noisy normals: the in-plane directions collect information from the
    /// noise alone; above the noise floor only the normal direction and the two tilts are
    /// solved and kept, without it the noise pins all six.
    #[test]
    fn noisy_normals_on_a_plane_measure_nothing_in_plane() {
        use rand::SeedableRng;
        use rand_distr::{Distribution, Normal};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let (k, radius, rms) = (30_usize, 1.5, 0.02);
        let tilt = normal_noise_floor(1, rms, k, radius).sqrt();
        let (tilts, residuals) = (Normal::new(0.0, tilt).expect("tilt"), Normal::new(0.0, rms).expect("noise"));
        let (mut h, mut g, mut count) = (Matrix6::zeros(), Vector6::zeros(), 0);
        for i in 0..101 {
            for j in 0..101 {
                let p = Vector3::new(f64::from(i) * 0.5 - 25.0, f64::from(j) * 0.5 - 25.0, 0.0);
                let n = Vector3::new(tilts.sample(&mut rng), tilts.sample(&mut rng), 1.0).normalize();
                let r = p.cross(&n);
                let jac = Vector6::new(r.x, r.y, r.z, n.x, n.y, n.z);
                h += jac * jac.transpose();
                g += jac * (0.1 + residuals.sample(&mut rng));
                count += 1;
            }
        }
        let length = 25.0 / 3f64.sqrt() * 2f64.sqrt();
        let floor = NOISE_FLOOR_FACTOR * normal_noise_floor(count, rms, k, radius);
        let x = constrained_step(&h, &g, length, floor).expect("the plane's three");
        // The three kept directions carry a trace of the tilt noise (≈ τ / √count); the noise
        // itself moves the in-plane directions by ≈ 0.1 / (√count τ) ≈ 0.3 mm.
        assert!(x[2].abs() < 1e-6 && x[3].abs() < 1e-4 && x[4].abs() < 1e-4, "nothing in-plane: {x}");
        assert!((x[5] + 0.1).abs() < 1e-3, "the offset along the normal: {x}");
        let free = constrained_step(&h, &g, length, 0.0).expect("all six");
        assert!(free[3].abs() > 1e-2 || free[4].abs() > 1e-2, "the noise moves the in-plane directions: {free}");
        let info = constrained_information(&h, length, floor).expect("kept");
        // The in-plane translations keep only the token, a small part of what the noise put there.
        for a in [3, 4] {
            assert!(info[(a, a)] <= 1.1 * TOKEN_SHARE * floor && h[(a, a)] > 10.0 * info[(a, a)], "{info}");
        }
        assert!((info[(5, 5)] - h[(5, 5)]).abs() < 1e-6 * h[(5, 5)], "the normal direction keeps its information");
    }
}
