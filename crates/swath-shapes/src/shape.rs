//! A detected shape: parameters, inliers, RMS residual, a surface frame and the inliers'
//! extent in it.
//!
//! Surface frame (`input_from_surface`, mm): plane — origin at the inliers' centroid projected
//! on the plane, z the normal, x the inliers' major in-plane axis; cylinder — origin at
//! `axis_point`, z `axis_dir`, x toward the inliers' mean radial direction; sphere — origin at
//! the centre, z toward the inliers' centroid (the pole of the seen cap). The extent is the
//! axis-aligned box of the inliers in that frame (`extent_min`, `extent_max`, mm).

use nalgebra::{Matrix3, Rotation3, SymmetricEigen, UnitQuaternion};
use swath_geom::{Iso3, Vector3};

use crate::model::Params;

/// One detected shape.
#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    /// Fitted parameters (conventions of [`crate::model`]).
    pub params: Params,
    /// Indices of the inliers in the input cloud.
    pub inliers: Vec<usize>,
    /// RMS orthogonal distance of the inliers, mm.
    pub rms_mm: f64,
    /// The surface frame in the input frame.
    pub input_from_surface: Iso3,
    /// Inliers' box in the surface frame, mm.
    pub extent_min: [f64; 3],
    /// Inliers' box in the surface frame, mm.
    pub extent_max: [f64; 3],
}

/// A right-handed frame with z along `z` and x as close as possible to `x_hint`.
fn frame(origin: Vector3, z: Vector3, x_hint: Vector3) -> Iso3 {
    let z = z.normalize();
    let x = (x_hint - z * z.dot(&x_hint)).try_normalize(1e-9).unwrap_or_else(|| {
        let helper = if z.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() };
        (helper - z * z.dot(&helper)).normalize()
    });
    let rotation = Rotation3::from_basis_unchecked(&[x, z.cross(&x), z]);
    Iso3::from_parts(origin.into(), UnitQuaternion::from_rotation_matrix(&rotation))
}

impl Shape {
    /// Builds the shape of `params` over `inliers` (their `points`).
    pub fn new(params: Params, inliers: Vec<usize>, points: &[Vector3]) -> Self {
        let n = points.len().max(1) as f64;
        let centroid = points.iter().fold(Vector3::zeros(), |a, p| a + p) / n;
        let rms_mm = (points.iter().map(|p| params.distance(p).powi(2)).sum::<f64>() / n).sqrt();
        let input_from_surface = match params {
            Params::Plane { normal, d } => {
                let origin = centroid - normal * (normal.dot(&centroid) + d);
                let scatter = points.iter().fold(Matrix3::zeros(), |a, p| a + (p - centroid) * (p - centroid).transpose());
                let eigen = SymmetricEigen::new(scatter);
                let major = eigen.eigenvalues.imax();
                frame(origin, normal, eigen.eigenvectors.column(major).into_owned())
            }
            Params::Cylinder { axis_point, axis_dir, .. } => {
                let radial = points.iter().fold(Vector3::zeros(), |a, p| a + params.normal_at(p));
                frame(axis_point, axis_dir, radial)
            }
            Params::Sphere { center, .. } => {
                frame(center, (centroid - center).try_normalize(1e-9).unwrap_or_else(Vector3::z), Vector3::x())
            }
        };
        let inverse = input_from_surface.inverse();
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for p in points {
            let q = inverse * nalgebra::Point3::from(*p);
            for a in 0..3 {
                lo[a] = lo[a].min(q[a]);
                hi[a] = hi[a].max(q[a]);
            }
        }
        Self { params, inliers, rms_mm, input_from_surface, extent_min: lo, extent_max: hi }
    }
}
