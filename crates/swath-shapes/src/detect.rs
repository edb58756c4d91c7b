//! Several shapes of one model in a cloud: search (RANSAC + refinement), take the best
//! shape's inliers away, search again; the shapes listed by inlier count, largest first.
//!
//! Cylinders need normals: the cloud's own, else PCA normals over the `normal_neighbours`
//! nearest points (swath-filter). Planes and spheres use the cloud's normals when it has them
//! (an inlier's normal must agree with the surface's) and none otherwise. NaN points are never
//! inliers.

use swath_cloud::PointCloud;
use swath_filter::{estimate_normals, Neighbourhood, NormalOptions, Orientation};
use swath_geom::Vector3;

use crate::error::{Error, Result};
use crate::model::{Model, Params};
use crate::ransac::{rng_for, search, SearchParams};
use crate::shape::Shape;

/// Options of [`detect_shapes`].
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeOptions {
    /// Model to look for.
    pub model: Model,
    /// Largest |distance| of an inlier from the surface, mm (> 0).
    pub threshold_mm: f64,
    /// Largest angle between a point's normal and the surface normal of an inlier, rad.
    pub max_normal_angle_rad: f64,
    /// Most shapes to report (≥ 1).
    pub max_shapes: usize,
    /// Fewest inliers of a reported shape (≥ the model's sample size).
    pub min_inliers: usize,
    /// Largest radius of a cylinder or sphere, mm.
    pub max_radius_mm: f64,
    /// Probability of drawing at least one all-inlier sample, in (0, 1).
    pub confidence: f64,
    /// Most hypotheses per shape.
    pub max_hypotheses: usize,
    /// Seed of the sampling (same seed, same shapes).
    pub seed: u64,
    /// Orientation target for the plane normal and cylinder axis when the cloud has no sensor
    /// positions: a point (mm); `None` is "far above" (+z).
    pub viewpoint: Option<[f64; 3]>,
    /// Neighbours of each point for the PCA normals a cylinder search estimates.
    pub normal_neighbours: usize,
}

impl Default for ShapeOptions {
    fn default() -> Self {
        Self {
            model: Model::Plane,
            threshold_mm: 1.0,
            max_normal_angle_rad: 25f64.to_radians(),
            max_shapes: 1,
            min_inliers: 100,
            max_radius_mm: 10_000.0,
            confidence: 0.999,
            max_hypotheses: 20_000,
            seed: 1,
            viewpoint: None,
            normal_neighbours: 20,
        }
    }
}

impl ShapeOptions {
    /// Checks every field's range.
    pub fn validate(&self) -> Result<()> {
        let bad = |name: &'static str, value: String, rule: &'static str| Err(Error::BadParameter { name, value, rule });
        if !(self.threshold_mm.is_finite() && self.threshold_mm > 0.0) {
            return bad("threshold (mm)", self.threshold_mm.to_string(), "must be finite and > 0");
        }
        if !(self.max_normal_angle_rad > 0.0 && self.max_normal_angle_rad <= std::f64::consts::FRAC_PI_2) {
            return bad("max normal angle (rad)", self.max_normal_angle_rad.to_string(), "must lie in (0, π/2]");
        }
        if self.max_shapes == 0 {
            return bad("max shapes", "0".into(), "must be ≥ 1");
        }
        if self.min_inliers < self.model.sample_size().max(3) {
            return bad("min inliers", self.min_inliers.to_string(), "must be ≥ 4");
        }
        if !(self.max_radius_mm.is_finite() && self.max_radius_mm > 0.0) {
            return bad("max radius (mm)", self.max_radius_mm.to_string(), "must be finite and > 0");
        }
        if !(self.confidence > 0.0 && self.confidence < 1.0) {
            return bad("confidence", self.confidence.to_string(), "must lie in (0, 1)");
        }
        if self.max_hypotheses == 0 {
            return bad("max hypotheses", "0".into(), "must be ≥ 1");
        }
        if self.viewpoint.is_some_and(|v| !v.iter().all(|x| x.is_finite())) {
            return bad("viewpoint", format!("{:?}", self.viewpoint), "must be finite");
        }
        if self.normal_neighbours < 3 {
            return bad("normal neighbours", self.normal_neighbours.to_string(), "must be ≥ 3");
        }
        Ok(())
    }
}

/// The shapes of `options.model` in `cloud`, largest first (see the module doc). Errors: bad
/// options, fewer finite points than `min_inliers`, normals that cannot be estimated.
pub fn detect_shapes(cloud: &PointCloud, options: &ShapeOptions) -> Result<Vec<Shape>> {
    options.validate()?;
    let points: Vec<Vector3> = cloud.positions.iter().map(|p| Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64)).collect();
    let finite: Vec<usize> = (0..points.len()).filter(|&i| points[i].iter().all(|x| x.is_finite())).collect();
    if finite.len() < options.min_inliers {
        return Err(Error::TooFewPoints { model: options.model.name(), finite: finite.len(), needed: options.min_inliers });
    }
    let far_above = |p: &Vector3| p + Vector3::z() * 1e9;
    let normals: Option<Vec<Vector3>> = match (&cloud.normals, options.model) {
        (Some(n), _) => Some(n.iter().map(|n| Vector3::new(n[0] as f64, n[1] as f64, n[2] as f64)).collect()),
        (None, Model::Cylinder) => {
            let view = options.viewpoint.unwrap_or([0.0, 0.0, 1e9]);
            let neighbourhood = Neighbourhood::Nearest { k: options.normal_neighbours };
            let features = estimate_normals(cloud, &NormalOptions { neighbourhood, orientation: Orientation::SensorOr(view) })?;
            Some(features.normals.iter().map(|n| Vector3::new(n[0] as f64, n[1] as f64, n[2] as f64)).collect())
        }
        (None, _) => None,
    };
    let params = SearchParams {
        model: options.model,
        threshold_mm: options.threshold_mm,
        min_normal_cos: options.max_normal_angle_rad.cos(),
        max_radius_mm: options.max_radius_mm,
        confidence: options.confidence,
        max_hypotheses: options.max_hypotheses,
    };
    let mut remaining = finite;
    let mut shapes = Vec::new();
    for k in 0..options.max_shapes {
        let mut rng = rng_for(options.seed, k);
        let Some((shape, inliers)) = search(&points, normals.as_deref(), &remaining, &params, &mut rng) else { break };
        if inliers.len() < options.min_inliers {
            break;
        }
        let inlier_points: Vec<Vector3> = inliers.iter().map(|&i| points[i]).collect();
        let centroid = inlier_points.iter().fold(Vector3::zeros(), |a, p| a + p) / inlier_points.len() as f64;
        let toward = match (&cloud.sensor_position, options.viewpoint) {
            (Some(s), _) => {
                inliers.iter().map(|&i| Vector3::new(s[i][0] as f64, s[i][1] as f64, s[i][2] as f64)).sum::<Vector3>()
                    / inliers.len() as f64
            }
            (None, Some(v)) => Vector3::from(v),
            (None, None) => far_above(&centroid),
        };
        let oriented = orient(shape, &toward, &centroid, cloud.sensor_position.as_deref(), &inliers);
        let mut in_set = vec![false; points.len()];
        inliers.iter().for_each(|&i| in_set[i] = true);
        remaining.retain(|&i| !in_set[i]);
        shapes.push(Shape::new(oriented, inliers, &inlier_points));
    }
    shapes.sort_by_key(|s| std::cmp::Reverse(s.inliers.len()));
    Ok(shapes)
}

/// Applies the sign conventions: a plane's normal toward the majority of its inliers' sensor
/// positions (else `toward`); a cylinder's axis toward `toward`'s half-space, or along its
/// largest component when it is (nearly) square to that direction.
fn orient(shape: Params, toward: &Vector3, centroid: &Vector3, sensors: Option<&[[f32; 3]]>, inliers: &[usize]) -> Params {
    match (shape, sensors) {
        (Params::Plane { normal, d }, Some(s)) => {
            let ahead =
                inliers.iter().filter(|&&i| normal.dot(&Vector3::new(s[i][0] as f64, s[i][1] as f64, s[i][2] as f64)) + d > 0.0).count();
            if 2 * ahead >= inliers.len() {
                shape
            } else {
                Params::Plane { normal: -normal, d: -d }
            }
        }
        (Params::Cylinder { axis_dir, .. }, _) => {
            let o = shape.oriented(toward, centroid);
            let Params::Cylinder { axis_point, axis_dir: dir, radius } = o else { return o };
            let to = (toward - axis_point).normalize();
            if dir.dot(&to).abs() < 1e-2 {
                let big = axis_dir.iamax();
                let dir = if axis_dir[big] < 0.0 { -axis_dir } else { axis_dir };
                Params::Cylinder { axis_point, axis_dir: dir, radius }
            } else {
                o
            }
        }
        _ => shape.oriented(toward, centroid),
    }
}
