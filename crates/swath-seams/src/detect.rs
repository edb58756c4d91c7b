//! The pipeline of [`detect_seams`]: voxel → per-point covariance eigenvalues and surface
//! variation (k nearest, normals toward the sensor) → edge candidates → DBSCAN → per cluster,
//! nodes every `step_mm` with the band's direction → the two surfaces fitted at each node
//! ([`crate::junction`]) → concave and convex junctions → ordered paths ([`crate::path`]) →
//! open seam paths completed from the fitted surfaces ([`crate::extrapolate`]).

use std::time::Instant;

use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use rayon::prelude::*;
use swath_cloud::PointCloud;
use swath_filter::{estimate_normals, voxel_downsample, CellGrid, Neighbourhood, NormalOptions, Orientation};

use crate::dbscan::dbscan;
use crate::error::{Error, Result};
use crate::extrapolate::extend_open_ends;
use crate::junction::{fit_junction, Junction, Surfaces};
use crate::options::SeamOptions;
use crate::path::paths;
use crate::seam::{EdgeKind, Seam, SeamStats, Seams};

/// Height above the cloud of the default viewpoint (normals point up when there are no sensor
/// positions), mm.
const FAR_ABOVE_MM: f64 = 1.0e6;

/// Weld seams (concave junctions of two surfaces) of `cloud` (mm), as ordered paths with
/// tangents and the normals of both surfaces; with `options.all_edges` also the convex edges.
/// Normals point toward each point's sensor position, else toward `options.viewpoint` (default:
/// far above the cloud, +z). NaN points are ignored. Errors: bad options, fewer finite points
/// than the neighbourhood (`k`), columns of unequal length.
pub fn detect_seams(cloud: &PointCloud, options: &SeamOptions) -> Result<Seams> {
    options.validate()?;
    let started = Instant::now();
    let finite = cloud.valid_count();
    if finite < options.k {
        return Err(Error::TooFewPoints { finite, total: cloud.len(), needed: options.k });
    }
    let cloud = if options.downsample { voxel_downsample(cloud, options.voxel_mm)? } else { cloud.compacted() };
    if cloud.len() < options.k {
        return Err(Error::TooFewPoints { finite: cloud.len(), total: cloud.len(), needed: options.k });
    }
    let viewpoint = options.viewpoint.unwrap_or_else(|| {
        let b = cloud.bounds().map_or([[0.0; 3]; 2], |b| [b.min, b.max].map(|c| c.map(f64::from)));
        [0.5 * (b[0][0] + b[1][0]), 0.5 * (b[0][1] + b[1][1]), b[1][2] + FAR_ABOVE_MM]
    });
    let features = estimate_normals(
        &cloud,
        &NormalOptions { neighbourhood: Neighbourhood::Nearest { k: options.k }, orientation: Orientation::SensorOr(viewpoint) },
    )?;
    let threshold = options.variation_threshold;
    let has_normal = |i: usize| features.normals[i].iter().all(|v| v.is_finite());
    let candidates: Vec<usize> = (0..cloud.len()).filter(|&i| features.surface_variation[i] > threshold).collect();
    let surface: Vec<usize> = (0..cloud.len()).filter(|&i| has_normal(i) && features.surface_variation[i] < 0.5 * threshold).collect();
    let features_s = started.elapsed().as_secs_f64();

    let candidate_points: Vec<[f32; 3]> = candidates.iter().map(|&i| cloud.positions[i]).collect();
    let clusters: Vec<Vec<usize>> = dbscan(&candidate_points, (options.eps_factor * options.voxel_mm) as f32, options.min_neighbours)
        .into_iter()
        .filter(|c| c.len() >= options.min_cluster_points)
        .collect();
    let cluster_s = started.elapsed().as_secs_f64() - features_s;

    let surface_positions: Vec<[f32; 3]> = surface.iter().map(|&i| cloud.positions[i]).collect();
    let surface_normals: Vec<[f32; 3]> = surface.iter().map(|&i| features.normals[i]).collect();
    let surfaces = Surfaces {
        positions: &surface_positions,
        normals: &surface_normals,
        grid: CellGrid::new(&surface_positions, options.patch_radius_mm as f32),
        all: CellGrid::new(&cloud.positions, options.max_gap_to_line_mm as f32),
    };
    let junctions: Vec<Junction> = clusters
        .par_iter()
        .flat_map_iter(|members| {
            let points: Vec<[f32; 3]> = members.iter().map(|&m| candidate_points[m]).collect();
            nodes(&points, options)
                .into_iter()
                .filter_map(|(node, tangent)| fit_junction(&surfaces, node, tangent, options))
                .collect::<Vec<_>>()
        })
        .collect();
    let concave_junctions = junctions.iter().filter(|j| j.concave).count();
    let stats = SeamStats {
        points: cloud.len(),
        candidates: candidates.len(),
        clusters: clusters.len(),
        junctions: junctions.len(),
        concave_junctions,
        extrapolated: 0,
        features_s,
        cluster_s,
        fit_s: 0.0,
    };
    // Paths are chained over all clusters: a stretch without candidates (a surface barely seen)
    // splits a cluster, not the seam, when the fits on either side are within max_bridge_mm.
    let of_kind = |concave: bool| -> Vec<Junction> { junctions.iter().filter(|j| j.concave == concave).copied().collect() };
    let mut result = Seams { seams: paths(&of_kind(true), EdgeKind::Concave, options), ..Seams::default() };
    let extrapolated = extend_open_ends(&mut result.seams, &surfaces, options);
    if options.all_edges {
        result.edges = paths(&of_kind(false), EdgeKind::Convex, options);
    }
    let longest_first = |a: &Seam, b: &Seam| b.length_mm.total_cmp(&a.length_mm);
    result.seams.sort_by(longest_first);
    result.edges.sort_by(longest_first);
    result.stats = SeamStats { extrapolated, fit_s: started.elapsed().as_secs_f64() - features_s - cluster_s, ..stats };
    Ok(result)
}

/// Nodes of a cluster (its candidates averaged per `step_mm` cell), each with the band's local
/// direction: the principal axis of the candidates within `patch_radius_mm / 2`.
fn nodes(points: &[[f32; 3]], options: &SeamOptions) -> Vec<(Vector3<f64>, Vector3<f64>)> {
    let cell = options.step_mm;
    let mut sums: std::collections::HashMap<[i64; 3], (Vector3<f64>, usize)> = std::collections::HashMap::new();
    for p in points {
        let v = Vector3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2]));
        let key = [0, 1, 2].map(|k| (v[k] / cell).floor() as i64);
        let entry = sums.entry(key).or_insert((Vector3::zeros(), 0));
        entry.0 += v;
        entry.1 += 1;
    }
    let reach = (0.5 * options.patch_radius_mm) as f32;
    let grid = CellGrid::new(points, reach);
    let mut keys: Vec<&[i64; 3]> = sums.keys().collect();
    keys.sort_unstable();
    keys.into_iter()
        .filter_map(|key| {
            let (sum, n) = sums[key];
            let node = sum / n as f64;
            let probe = node.map(|v| v as f32);
            let (mut count, mut mean, mut outer) = (0usize, Vector3::zeros(), Matrix3::zeros());
            grid.within(&[probe.x, probe.y, probe.z], reach * reach, |_, i| {
                let d = Vector3::new(f64::from(points[i][0]), f64::from(points[i][1]), f64::from(points[i][2])) - node;
                count += 1;
                mean += d;
                outer += d * d.transpose();
            });
            if count < 3 {
                return None;
            }
            let mean = mean / count as f64;
            let eigen = SymmetricEigen::new(outer / count as f64 - mean * mean.transpose());
            let largest = eigen.eigenvalues.imax();
            Some((node, eigen.eigenvectors.column(largest).normalize()))
        })
        .collect()
}
