//! The surface the parts lie on, fitted by the data itself (a tilted scanner's belt or board).
//!
//! RANSAC + least-squares planes (swath-shapes, normals toward each point's sensor position,
//! else +z), the largest first. The *support* is the nearest to the sensor of the large planes
//! (at least `min_share` of the largest's inliers): a board on a belt wins over the belt, a far
//! floor or wall seen beside the board does too, and an object's small top never does. Its frame: z along the normal (toward the sensor, so z is
//! height above the support), x the input's x projected onto the plane, y = z × x, origin the
//! foot of the input's origin on the plane. When a large parallel plane lies below the support
//! (the belt under a board), the support's height above it is kept too.

use nalgebra::{Point3, Rotation3, Translation3, UnitQuaternion};
use swath_cloud::PointCloud;
use swath_geom::{Iso3, Vector3};
use swath_shapes::{detect_shapes, Params, ShapeOptions};

use crate::error::{Error, Result};

/// Options of [`fit_support`].
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceOptions {
    /// Largest |distance| of a plane inlier, mm.
    pub inlier_mm: f64,
    /// Planes searched for.
    pub max_planes: usize,
    /// Smallest inlier count of a support candidate, as a share of the largest plane's.
    pub min_share: f64,
    /// Largest angle between a candidate's normal and the largest plane's, rad.
    pub max_angle_rad: f64,
}

impl Default for SurfaceOptions {
    fn default() -> Self {
        Self { inlier_mm: 3.0, max_planes: 4, min_share: 0.25, max_angle_rad: 10f64.to_radians() }
    }
}

/// The fitted support plane.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    /// Unit normal in the input frame, toward the sensor.
    pub normal: [f64; 3],
    /// Offset: `normal · p + d = 0`, mm.
    pub d: f64,
    /// The support frame (module doc) in the input frame.
    pub input_from_surface: Iso3,
    /// Inliers of the plane.
    pub inliers: usize,
    /// RMS distance of the inliers from the plane, mm.
    pub rms_mm: f64,
    /// Height of the support above the largest parallel plane below it (the belt), mm.
    pub height_above_below_mm: Option<f64>,
    /// Every plane found, largest first: normal, d (mm), inliers.
    pub candidates: Vec<([f64; 3], f64, usize)>,
}

impl Surface {
    /// `positions` in the support frame (z = height above the support); NaN points stay NaN.
    pub fn to_surface(&self, positions: &[[f32; 3]]) -> Vec<[f32; 3]> {
        let surface_from_input = self.input_from_surface.inverse();
        positions
            .iter()
            .map(|p| {
                let q = surface_from_input * Point3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2]));
                [q.x as f32, q.y as f32, q.z as f32]
            })
            .collect()
    }
}

/// Fits the support plane of `cloud` (module doc). Errors: too few points, no plane.
pub fn fit_support(cloud: &PointCloud, options: &SurfaceOptions) -> Result<Surface> {
    let finite = cloud.valid_count();
    let shape_options = ShapeOptions {
        threshold_mm: options.inlier_mm,
        max_shapes: options.max_planes,
        min_inliers: (finite / 50).max(100),
        ..ShapeOptions::default()
    };
    let shapes = detect_shapes(cloud, &shape_options).map_err(|e| Error::BadCloud(format!("fitting the support plane: {e}")))?;
    let planes: Vec<(Vector3, f64, usize, f64)> = shapes
        .iter()
        .filter_map(|s| match s.params {
            Params::Plane { normal, d } => Some((normal, d, s.inliers.len(), s.rms_mm)),
            _ => None,
        })
        .collect();
    let Some(&(_, _, largest, _)) = planes.first() else {
        return Err(Error::BadCloud("no plane found to measure heights from".into()));
    };
    let large: Vec<&(Vector3, f64, usize, f64)> =
        planes.iter().filter(|(_, _, count, _)| *count as f64 >= options.min_share * largest as f64).collect();
    // Nearest the sensor: the smallest signed height of the input's origin above the plane, d.
    let Some(support) = large.iter().min_by(|a, b| a.1.total_cmp(&b.1)) else {
        return Err(Error::BadCloud("no support plane".into()));
    };
    let (normal, d, inliers, rms_mm) = **support;
    let below = large.iter().filter(|p| p.1 > d && p.0.dot(&normal) >= options.max_angle_rad.cos()).max_by_key(|p| p.2).map(|p| p.1 - d);
    let candidates = planes.iter().map(|p| ([p.0.x, p.0.y, p.0.z], p.1, p.2)).collect();
    Ok(Surface {
        normal: [normal.x, normal.y, normal.z],
        d,
        input_from_surface: frame(&normal, d),
        inliers,
        rms_mm,
        height_above_below_mm: below,
        candidates,
    })
}

/// The support frame of plane `normal · p + d = 0` (module doc).
fn frame(normal: &Vector3, d: f64) -> Iso3 {
    let z = normal.normalize();
    let mut x = Vector3::x() - z * z.x;
    if x.norm() < 1e-6 {
        x = Vector3::y() - z * z.y;
    }
    let x = x.normalize();
    let y = z.cross(&x);
    let rotation = Rotation3::from_basis_unchecked(&[x, y, z]);
    let origin = -z * d; // foot of the input's origin: p = −d n
    Iso3::from_parts(Translation3::from(origin), UnitQuaternion::from_rotation_matrix(&rotation))
}
