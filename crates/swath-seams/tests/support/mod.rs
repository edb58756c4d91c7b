//! Shared by the seam tests: a voxelled multi-sweep scan of the twin's steel node, and the
//! node's true junction curves (swath-twin's `seam_truth`, derived from the scene's dimensions
//! independently of the code under test).

#![allow(dead_code)]

pub mod score;

use swath_cloud::{map_profiles, MapOptions, PointCloud};
use swath_geom::Point3;
use swath_twin::motion::steel_node_sweeps;
use swath_twin::profiler::ProfilerModel;
use swath_twin::scene::builtin_scene;
use swath_twin::sweep::{simulate_sweep, SweepConfig};

/// The six sweeps of the steel-node plan with `samples` per profile and profiles `spacing_mm`
/// apart, true poses, sensor positions kept, each voxelled at `voxel_mm`, merged.
pub fn node_scan(samples: usize, spacing_mm: f64, voxel_mm: f64) -> PointCloud {
    let scene = builtin_scene("steel-node").expect("scene");
    let truth = scene.raycaster().expect("raycaster");
    let paths = steel_node_sweeps(Point3::from(scene.center())).expect("plan");
    let model = ProfilerModel { samples, ..ProfilerModel::lj_x8400() };
    let mut merged = PointCloud::default();
    for (k, path) in paths.iter().enumerate() {
        let config = SweepConfig { profile_spacing_mm: spacing_mm, seed: 11 + k as u64, ..SweepConfig::default() };
        let rec = simulate_sweep(&truth, &scene, &model, path, &config).expect("sweep");
        let poses: Vec<_> = rec.true_base_from_sensor.iter().map(|p| Some(*p)).collect();
        let options = MapOptions { with_sensor_position: true, scan_id: Some(k as u16) };
        let cloud = map_profiles(&rec.profiles, &poses, &options).expect("mapped").cloud;
        merged.append(&swath_filter::voxel_downsample(&cloud, voxel_mm).expect("voxel"));
    }
    merged
}

/// The node's true junctions (swath-twin's `seam_truth`, the one ground truth the demo and the
/// device's DetectEdge test use too).
pub use swath_twin::seam_truth::steel_node_junctions as true_junctions;
