//! A total-least-squares plane through 3D points (mm): the normal is the smallest principal
//! axis of their scatter.

use nalgebra::{Matrix3, SymmetricEigen};
use swath_geom::Vector3;

/// The plane `n·p = offset` through `points` (unit normal, offset mm) and the signed distance
/// of every point (mm); `None` when the points are (nearly) collinear.
pub fn fit_plane(points: &[Vector3]) -> Option<(Vector3, f64, Vec<f64>)> {
    let n = points.len().max(1) as f64;
    let centroid = points.iter().fold(Vector3::zeros(), |a, p| a + p) / n;
    let scatter = points.iter().fold(Matrix3::zeros(), |a, p| a + (p - centroid) * (p - centroid).transpose());
    let eigen = SymmetricEigen::new(scatter);
    let mut order = [0, 1, 2];
    order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));
    if eigen.eigenvalues[order[1]] <= 1e-12 * eigen.eigenvalues[order[2]].max(f64::MIN_POSITIVE) {
        return None;
    }
    let normal = eigen.eigenvectors.column(order[0]).into_owned().normalize();
    let offset = normal.dot(&centroid);
    Some((normal, offset, points.iter().map(|p| normal.dot(p) - offset).collect()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tilted_grid_gives_its_plane_and_a_line_gives_none() {
        let normal = Vector3::new(0.0, 0.6, 0.8);
        let (u, v) = (Vector3::new(1.0, 0.0, 0.0), Vector3::new(0.0, 0.8, -0.6));
        let points: Vec<Vector3> = (0..25).map(|k| normal * 5.0 + u * (k % 5) as f64 + v * (k / 5) as f64).collect();
        let (n, offset, residuals) = fit_plane(&points).unwrap();
        assert!((n.dot(&normal).abs() - 1.0).abs() < 1e-12 && (offset.abs() - 5.0).abs() < 1e-9);
        assert!(residuals.iter().all(|r| r.abs() < 1e-9));
        let line: Vec<Vector3> = (0..5).map(|k| u * k as f64).collect();
        assert!(fit_plane(&line).is_none());
    }
}
