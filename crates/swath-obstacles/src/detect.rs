//! The double-hull pipeline: RANSAC planes → block frame → enclosing planes' points removed →
//! stiffeners found and removed → voxel connected components → boxes → boxes with fewer than
//! `min_points` points dropped as noise → pieces whose tops are hidden joined to what hides
//! them, seen from the mean sensor position when the cloud has sensor positions
//! ([`crate::shadow`]) → aligned fragments joined ([`crate::merge`]);
//! obstacles listed by point count, largest first.
//!
//! Floor, ceiling and walls are removed within 1.5 × `plane_threshold_mm` of their planes
//! (where they are dense, close to the sensor, their noise tail beyond the inlier band would
//! chain into components), which cuts the
//! foot of whatever stands on them: a box whose bottom lies within that band plus one voxel of
//! the floor is extended down to the floor (z = 0), one whose top lies that close under the
//! ceiling up to the ceiling.

use swath_cloud::PointCloud;
use swath_geom::{Iso3, Vector3};
use swath_shapes::{detect_shapes, Model, ShapeOptions};

use crate::block::{block_frame, Block};
use crate::boxes::{obstacle_box, Obstacle};
use crate::components::voxel_components;
use crate::error::{Error, Result};
use crate::merge::merge_groups;
use crate::shadow::shadow_groups;
use crate::stiffeners::{find_stiffeners, Side, Stiffener, StiffenerSearch};

/// Options of [`detect_obstacles`].
#[derive(Debug, Clone, PartialEq)]
pub struct ObstacleOptions {
    /// Hint: spacing of the longitudinal stiffeners, mm.
    pub stiffener_spacing_mm: f64,
    /// Hint: height of a stiffener, mm.
    pub stiffener_height_mm: f64,
    /// Inlier band of the floor, ceiling and wall planes, mm (≈ 3 σ of the range noise).
    pub plane_threshold_mm: f64,
    /// Voxel edge of the connected components, mm.
    pub voxel_mm: f64,
    /// Fewest points of a reported obstacle (K).
    pub min_points: usize,
    /// Largest gap between aligned fragments of one obstacle (an occluder's shadow), mm.
    pub merge_gap_mm: f64,
    /// Seed of the plane RANSAC.
    pub seed: u64,
}

impl Default for ObstacleOptions {
    fn default() -> Self {
        Self {
            stiffener_spacing_mm: 600.0,
            stiffener_height_mm: 150.0,
            plane_threshold_mm: 30.0,
            voxel_mm: 50.0,
            min_points: 50,
            merge_gap_mm: 250.0,
            seed: 1,
        }
    }
}

/// What [`detect_obstacles`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct ObstacleReport {
    /// `block_from_input`, mm.
    pub block_from_input: Iso3,
    /// Ceiling height in the block frame, mm.
    pub ceiling_z_mm: Option<f64>,
    /// Stiffeners found and excluded.
    pub stiffeners: Vec<Stiffener>,
    /// Obstacles, block frame, largest first.
    pub obstacles: Vec<Obstacle>,
    /// Components dropped for having fewer than `min_points` points.
    pub dropped: usize,
    /// Finite points of the input.
    pub finite_points: usize,
}

fn check(name: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::BadParameter { name, value, rule: "must be finite and > 0" })
    }
}

/// The mean of the cloud's finite sensor positions in the block frame, if it has any.
fn mean_sensor(cloud: &PointCloud, block_from_input: &Iso3) -> Option<Vector3> {
    let (sum, n) = cloud
        .sensor_position
        .as_ref()?
        .iter()
        .filter(|p| p.iter().all(|v| v.is_finite()))
        .fold((Vector3::zeros(), 0usize), |(s, n), p| (s + Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64), n + 1));
    (n > 0).then(|| (block_from_input * nalgebra::Point3::from(sum / n as f64)).coords)
}

/// Obstacles in the enclosed space scanned as `cloud` (see the module doc).
pub fn detect_obstacles(cloud: &PointCloud, options: &ObstacleOptions) -> Result<ObstacleReport> {
    check("stiffener spacing (mm)", options.stiffener_spacing_mm)?;
    check("stiffener height (mm)", options.stiffener_height_mm)?;
    check("plane threshold (mm)", options.plane_threshold_mm)?;
    check("voxel (mm)", options.voxel_mm)?;
    if !(options.merge_gap_mm.is_finite() && options.merge_gap_mm >= 0.0) {
        return Err(Error::BadParameter { name: "merge gap (mm)", value: options.merge_gap_mm, rule: "must be finite and ≥ 0" });
    }
    if options.min_points == 0 {
        return Err(Error::BadParameter { name: "min points", value: 0.0, rule: "must be ≥ 1" });
    }
    let points: Vec<Vector3> = cloud.positions.iter().map(|p| Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64)).collect();
    let finite = points.iter().filter(|p| p.iter().all(|x| x.is_finite())).count();
    let plane_options = ShapeOptions {
        model: Model::Plane,
        threshold_mm: options.plane_threshold_mm,
        max_shapes: 8,
        min_inliers: (finite / 50).max(200),
        seed: options.seed,
        ..ShapeOptions::default()
    };
    let planes = detect_shapes(cloud, &plane_options)?;
    let Block { block_from_input, ceiling_z_mm, far_wall_y_mm, enclosing } = block_frame(&planes, &points)?;
    let block: Vec<Vector3> = points.iter().map(|p| (block_from_input * nalgebra::Point3::from(*p)).coords).collect();
    let mut free: Vec<bool> = block.iter().map(|p| p.iter().all(|x| x.is_finite())).collect();
    for &k in &enclosing {
        planes[k].inliers.iter().for_each(|&i| free[i] = false);
    }
    let t = options.plane_threshold_mm;
    let ceiling = ceiling_z_mm.unwrap_or(f64::INFINITY);
    let far_wall = far_wall_y_mm.unwrap_or(f64::INFINITY);
    for (i, p) in block.iter().enumerate() {
        if p.z < 1.5 * t || p.z > ceiling - 1.5 * t || p.y < 1.5 * t || p.y > far_wall - 1.5 * t {
            free[i] = false;
        }
    }
    let floor_x: Vec<f64> = planes[enclosing[0]].inliers.iter().map(|&i| block[i].x).collect();
    let x_range = (floor_x.iter().copied().fold(f64::INFINITY, f64::min), floor_x.iter().copied().fold(f64::NEG_INFINITY, f64::max));
    let (spacing, height) = (options.stiffener_spacing_mm, options.stiffener_height_mm);
    let search = StiffenerSearch { ceiling_z: ceiling, x_range, spacing, height, band: t };
    let mut stiffeners = find_stiffeners(&block, &mut free, Side::Floor, &search);
    if ceiling_z_mm.is_some() {
        stiffeners.extend(find_stiffeners(&block, &mut free, Side::Ceiling, &search));
    }
    let groups = voxel_components(&block, &free, options.voxel_mm);
    let kept: Vec<&Vec<usize>> = groups.iter().filter(|g| g.len() >= options.min_points).collect();
    let dropped = groups.len() - kept.len();
    let boxes: Vec<Obstacle> = kept.iter().map(|g| obstacle_box(&block, g)).collect();
    let kept: Vec<Vec<usize>> = match mean_sensor(cloud, &block_from_input) {
        Some(sensor) => shadow_groups(&block, &kept, &boxes, sensor, options.voxel_mm, options.merge_gap_mm)
            .into_iter()
            .map(|members| members.iter().flat_map(|&k| kept[k].iter().copied()).collect())
            .collect(),
        None => kept.into_iter().cloned().collect(),
    };
    let pieces: Vec<Obstacle> = kept.iter().map(|g| obstacle_box(&block, g)).collect();
    let snap = t + options.voxel_mm;
    let mut obstacles: Vec<Obstacle> = merge_groups(&pieces, options.merge_gap_mm)
        .into_iter()
        .map(|members| {
            let all: Vec<usize> = members.iter().flat_map(|&k| kept[k].iter().copied()).collect();
            let mut o = obstacle_box(&block, &all);
            if o.min[2] < snap {
                o.min[2] = 0.0;
            }
            if o.max[2] > ceiling - snap {
                o.max[2] = ceiling;
            }
            o.oriented.center[2] = 0.5 * (o.min[2] + o.max[2]);
            o.oriented.half_extents[2] = 0.5 * (o.max[2] - o.min[2]);
            o
        })
        .collect();
    obstacles.sort_by_key(|o| std::cmp::Reverse(o.points));
    Ok(ObstacleReport { block_from_input, ceiling_z_mm, stiffeners, obstacles, dropped, finite_points: finite })
}
