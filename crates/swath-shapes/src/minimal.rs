//! Hypotheses from minimal samples: a plane through 3 points, a sphere through 4, a cylinder
//! from 2 points with their normals (axis along `n₁ × n₂`, through the crossing of the two
//! normal lines projected along it). `None` for degenerate samples.

use swath_geom::Vector3;
use swath_solve::sphere::algebraic_sphere_center;

use crate::model::{Model, Params};

/// The shape of `model` through the sample `points` (with `normals` for the cylinder); `None`
/// when the sample is degenerate or the radius exceeds `max_radius` (mm).
pub fn hypothesis(model: Model, points: &[Vector3], normals: &[Vector3], max_radius: f64) -> Option<Params> {
    let params = match model {
        Model::Plane => {
            let n = (points[1] - points[0]).cross(&(points[2] - points[0]));
            let normal = n.try_normalize(1e-9)?;
            Params::Plane { normal, d: -normal.dot(&points[0]) }
        }
        Model::Sphere => {
            let center = algebraic_sphere_center(&points[..4])?;
            let radius = points[..4].iter().map(|p| (p - center).norm()).sum::<f64>() / 4.0;
            Params::Sphere { center, radius }
        }
        Model::Cylinder => cylinder_from_pair(points, normals)?,
    };
    let radius_ok = match params {
        Params::Plane { .. } => true,
        Params::Cylinder { radius, .. } | Params::Sphere { radius, .. } => radius > 1e-6 && radius <= max_radius,
    };
    (radius_ok && params.is_finite()).then_some(params)
}

/// The cylinder of two oriented points: see the module doc.
fn cylinder_from_pair(points: &[Vector3], normals: &[Vector3]) -> Option<Params> {
    let (p1, p2, n1, n2) = (points[0], points[1], normals[0], normals[1]);
    let cross = n1.cross(&n2);
    if cross.norm() < 0.02 {
        return None; // near-parallel normals: a plane, or a point pair across the axis
    }
    let axis_dir = cross.normalize();
    let flat = |v: Vector3| v - axis_dir * axis_dir.dot(&v);
    let (q1, q2, m1, m2) = (flat(p1), flat(p2), flat(n1), flat(n2));
    // q1 + t m1 = q2 + s m2 in the plane ⟂ axis: least squares on the 2 unknowns.
    let (a, b, c) = (m1.dot(&m1), m1.dot(&m2), m2.dot(&m2));
    let w = q1 - q2;
    let (dd, e) = (m1.dot(&w), m2.dot(&w));
    let det = a * c - b * b;
    if det.abs() < 1e-12 {
        return None;
    }
    let t = (b * e - c * dd) / det;
    let s = (a * e - b * dd) / det;
    let axis_point = 0.5 * ((q1 + m1 * t) + (q2 + m2 * s));
    let radius = 0.5 * ((q1 - axis_point).norm() + (q2 - axis_point).norm());
    Some(Params::Cylinder { axis_point, axis_dir, radius })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_oriented_points_on_a_cylinder_give_it() {
        let (c, r) = (Vector3::new(5.0, -3.0, 0.0), 20.0);
        let at = |a: f64, z: f64| (c + Vector3::new(a.cos(), a.sin(), 0.0) * r + Vector3::z() * z, Vector3::new(a.cos(), a.sin(), 0.0));
        let ((p1, n1), (p2, n2)) = (at(0.3, 4.0), at(1.4, -7.0));
        let Some(Params::Cylinder { axis_point, axis_dir, radius }) = hypothesis(Model::Cylinder, &[p1, p2], &[n1, n2], 1e3) else {
            panic!("no cylinder")
        };
        assert!((radius - r).abs() < 1e-9 && axis_dir.cross(&Vector3::z()).norm() < 1e-12);
        assert!((axis_point - c).xy().norm() < 1e-9);
    }

    #[test]
    fn collinear_points_give_no_plane() {
        let p = [Vector3::zeros(), Vector3::x(), Vector3::x() * 2.0];
        assert!(hypothesis(Model::Plane, &p, &[], 1e3).is_none());
    }
}
