//! Directions of the pose that the correspondences leave free.

use nalgebra::{Matrix6, SymmetricEigen};

/// Eigenvalues of the scaled Gauss–Newton Hessian below this share of the largest count as free.
/// A plane's in-plane translations sit near (normal noise)² ≈ 1e-4 of it, a well-shaped
/// overlap above 1e-2.
pub const FREE_SHARE: f64 = 1e-3;

/// The free directions of `hessian` (order ω, v about the point the Jacobians were taken at),
/// with rotations scaled by `length_mm` (the source's RMS radius) so that both halves are in
/// mm; each named by its larger half as "rotation about (x, y, z)" or "translation along (x, y, z)".
pub fn free_directions(hessian: &Matrix6<f64>, length_mm: f64) -> Vec<String> {
    let l = length_mm.max(1e-9);
    let mut scaled = *hessian;
    for i in 0..6 {
        for j in 0..6 {
            let si = if i < 3 { 1.0 / l } else { 1.0 };
            let sj = if j < 3 { 1.0 / l } else { 1.0 };
            scaled[(i, j)] *= si * sj;
        }
    }
    let eigen = SymmetricEigen::new(scaled);
    let largest = eigen.eigenvalues.iter().cloned().fold(0.0_f64, f64::max);
    if !(largest > 0.0) {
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
