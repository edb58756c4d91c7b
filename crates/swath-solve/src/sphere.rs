//! The centre of a sphere of known radius through 3D points (mm): a linear start
//! `‖p‖² = 2c·p + k`, then plain least squares on `‖p − c‖ − R`.

use swath_geom::Vector3;

use crate::lm::{minimize, LeastSquares, LmOptions, Loss};

/// Centre-only residuals `‖p − c‖ − R` (radius fixed).
struct CenterLsq<'a> {
    points: &'a [Vector3],
    radius: f64,
}

impl LeastSquares for CenterLsq<'_> {
    type State = Vector3;

    fn parameter_count(&self) -> usize {
        3
    }

    fn residual_count(&self) -> usize {
        self.points.len()
    }

    fn evaluate(&self, c: &Vector3, residuals: &mut [f64], jacobian: Option<&mut [f64]>) {
        let mut jac = jacobian;
        for (k, p) in self.points.iter().enumerate() {
            let d = p - c;
            let dist = d.norm().max(1e-300);
            residuals[k] = dist - self.radius;
            if let Some(j) = jac.as_deref_mut() {
                j[3 * k..3 * k + 3].copy_from_slice((-d / dist).as_slice());
            }
        }
    }

    fn retract(&self, c: &Vector3, d: &[f64]) -> Vector3 {
        c + Vector3::new(d[0], d[1], d[2])
    }
}

/// Plain least-squares centre of a sphere of fixed `radius` through `points` from `start`, and
/// the signed residuals ‖p − c‖ − R of every point (mm).
pub fn fit_sphere_center(points: &[Vector3], radius: f64, start: Vector3) -> (Vector3, Vec<f64>) {
    let problem = CenterLsq { points, radius };
    let center = minimize(&problem, start, Loss::Squared, &LmOptions::default()).state;
    let residuals = points.iter().map(|p| (p - center).norm() - radius).collect();
    (center, residuals)
}

/// Linear (algebraic) sphere fit `‖p‖² = 2 c·p + k`: a start for [`fit_sphere_center`];
/// `None` when the points do not determine a sphere.
pub fn algebraic_sphere_center(points: &[Vector3]) -> Option<Vector3> {
    let origin = centroid(points);
    let mut h = nalgebra::Matrix4::<f64>::zeros();
    let mut g = nalgebra::Vector4::<f64>::zeros();
    for p in points {
        let d = p - origin;
        let row = nalgebra::Vector4::new(2.0 * d.x, 2.0 * d.y, 2.0 * d.z, 1.0);
        h += row * row.transpose();
        g += row * d.norm_squared();
    }
    let u = h.try_inverse()? * g;
    let c = Vector3::new(u[0], u[1], u[2]) + origin;
    c.iter().all(|v| v.is_finite()).then_some(c)
}

/// Mean of the points (origin when empty).
pub fn centroid(points: &[Vector3]) -> Vector3 {
    points.iter().fold(Vector3::zeros(), |a, p| a + p) / (points.len().max(1) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_on_a_known_sphere_give_its_centre() {
        let c = Vector3::new(10.0, -20.0, 300.0);
        let points: Vec<Vector3> = (0..40)
            .map(|k| {
                let (a, b) = (k as f64 * 0.37, k as f64 * 0.11 - 1.0);
                c + 40.0 * Vector3::new(a.cos() * b.cos(), a.sin() * b.cos(), b.sin())
            })
            .collect();
        let start = algebraic_sphere_center(&points).unwrap();
        assert!((start - c).norm() < 1e-9);
        let (center, residuals) = fit_sphere_center(&points, 40.0, start + Vector3::new(1.0, 0.0, 0.0));
        assert!((center - c).norm() < 1e-9 && residuals.iter().all(|r| r.abs() < 1e-9));
    }
}
