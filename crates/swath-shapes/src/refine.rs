//! Least-squares refinement of a hypothesis on its inliers: the total-least-squares plane
//! (swath-solve), and for sphere and cylinder Levenberg–Marquardt (swath-solve) on the
//! orthogonal distances `‖p − c‖ − R` / `dist(p, axis) − R`.
//!
//! Steps: sphere (δc, δR); cylinder (two shifts of the axis across itself, two small rotations
//! of its direction, δR), with the Jacobian by central differences of the retraction.

use swath_geom::Vector3;
use swath_solve::{minimize, LeastSquares, LmOptions, Loss};

use crate::model::Params;

/// Orthogonal-distance residuals of a sphere or cylinder over `points`.
struct Surface<'a> {
    points: &'a [Vector3],
    count: usize,
}

/// Two unit vectors perpendicular to `d` and to each other.
fn perpendiculars(d: &Vector3) -> (Vector3, Vector3) {
    let helper = if d.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() };
    let u = d.cross(&helper).normalize();
    (u, d.cross(&u))
}

impl LeastSquares for Surface<'_> {
    type State = Params;

    fn parameter_count(&self) -> usize {
        self.count
    }

    fn residual_count(&self) -> usize {
        self.points.len()
    }

    fn evaluate(&self, state: &Params, residuals: &mut [f64], jacobian: Option<&mut [f64]>) {
        for (r, p) in residuals.iter_mut().zip(self.points) {
            *r = state.distance(p);
        }
        if let Some(j) = jacobian {
            let h = 1e-6;
            let mut delta = vec![0.0; self.count];
            for k in 0..self.count {
                delta[k] = h;
                let plus = self.retract(state, &delta);
                delta[k] = -h;
                let minus = self.retract(state, &delta);
                delta[k] = 0.0;
                for (i, p) in self.points.iter().enumerate() {
                    j[i * self.count + k] = (plus.distance(p) - minus.distance(p)) / (2.0 * h);
                }
            }
        }
    }

    fn retract(&self, state: &Params, d: &[f64]) -> Params {
        match *state {
            Params::Sphere { center, radius } => Params::Sphere { center: center + Vector3::new(d[0], d[1], d[2]), radius: radius + d[3] },
            Params::Cylinder { axis_point, axis_dir, radius } => {
                let (u, v) = perpendiculars(&axis_dir);
                let dir = (axis_dir + u * d[2] + v * d[3]).normalize();
                Params::Cylinder { axis_point: axis_point + u * d[0] + v * d[1], axis_dir: dir, radius: radius + d[4] }
            }
            plane => plane,
        }
    }
}

/// `start` refined on `points` (its inliers); `None` when the fit degenerates.
pub fn refine(start: Params, points: &[Vector3]) -> Option<Params> {
    let refined = match start {
        Params::Plane { normal, .. } => {
            let (n, offset, _) = swath_solve::plane::fit_plane(points)?;
            let sign = if n.dot(&normal) < 0.0 { -1.0 } else { 1.0 };
            Params::Plane { normal: n * sign, d: -offset * sign }
        }
        Params::Sphere { .. } | Params::Cylinder { .. } => {
            let count = if matches!(start, Params::Sphere { .. }) { 4 } else { 5 };
            if points.len() < count + 1 {
                return None;
            }
            let problem = Surface { points, count };
            let options = LmOptions { max_iterations: 30, step_tolerance: 1e-9, ..LmOptions::default() };
            minimize(&problem, start, Loss::Squared, &options).state
        }
    };
    refined.is_finite().then_some(refined)
}
