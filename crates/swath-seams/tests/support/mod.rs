//! Shared by the seam tests: a voxelled multi-sweep scan of the twin's steel node, and its
//! score against the node's true junction curves (swath-twin's `seam_truth`, derived from the
//! scene's dimensions, independently of the code under test; `swath demo` scores with it too).

#![allow(dead_code)]

use swath_cloud::{map_profiles, MapOptions, PointCloud};
use swath_geom::Point3;
use swath_seams::Seams;
use swath_twin::motion::steel_node_sweeps;
use swath_twin::profiler::ProfilerModel;
use swath_twin::scene::builtin_scene;
use swath_twin::scenes::steel_node::weld_junctions;
use swath_twin::seam_truth::{score_seams, ReportedPath, SeamScore};
use swath_twin::sweep::{simulate_sweep, SweepConfig};

/// The six sweeps of the steel-node plan with `samples` per profile and profiles `spacing_mm`
/// apart, true poses, sensor positions kept, each voxelled at `voxel_mm`, merged.
pub fn node_scan(samples: usize, spacing_mm: f64, voxel_mm: f64) -> PointCloud {
    node_scan_of(samples, spacing_mm, voxel_mm, &[0, 1, 2, 3, 4, 5])
}

/// As [`node_scan`], with only the sweeps `which` of the plan (indices 0–5).
pub fn node_scan_of(samples: usize, spacing_mm: f64, voxel_mm: f64, which: &[usize]) -> PointCloud {
    let mut merged = PointCloud::default();
    for cloud in node_sweeps(samples, spacing_mm, voxel_mm, which) {
        merged.append(&cloud);
    }
    merged
}

/// The sweeps `which` of the plan, each voxelled, not merged.
pub fn node_sweeps(samples: usize, spacing_mm: f64, voxel_mm: f64, which: &[usize]) -> Vec<PointCloud> {
    let scene = builtin_scene("steel-node").expect("scene");
    let truth = scene.raycaster().expect("raycaster");
    let plan = steel_node_sweeps(Point3::from(scene.center())).expect("plan");
    let paths: Vec<_> = which.iter().map(|&k| plan[k].clone()).collect();
    let model = ProfilerModel { samples, ..ProfilerModel::lj_x8400() };
    let mut out = Vec::new();
    for (&k, path) in which.iter().zip(&paths) {
        let config = SweepConfig { profile_spacing_mm: spacing_mm, seed: 11 + k as u64, ..SweepConfig::default() };
        let rec = simulate_sweep(&truth, &scene, &model, path, &config).expect("sweep");
        let poses: Vec<_> = rec.true_base_from_sensor.iter().map(|p| Some(*p)).collect();
        let options = MapOptions { with_sensor_position: true, scan_id: Some(k as u16) };
        let cloud = map_profiles(&rec.profiles, &poses, &options).expect("mapped").cloud;
        out.push(swath_filter::voxel_downsample(&cloud, voxel_mm).expect("voxel"));
    }
    out
}

/// The seams of `seams` (concave paths) scored against the node's true junctions, in `cloud`.
pub fn score(cloud: &PointCloud, seams: &Seams) -> SeamScore {
    let points: Vec<Vec<[f64; 3]>> = seams.seams.iter().map(|s| s.points.iter().map(|p| p.position).collect()).collect();
    let paths: Vec<ReportedPath> = seams.seams.iter().zip(&points).map(|(s, p)| ReportedPath { points: p, closed: s.closed }).collect();
    score_seams(&cloud.positions, &paths, &weld_junctions())
}
