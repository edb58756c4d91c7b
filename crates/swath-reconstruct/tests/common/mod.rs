//! The twin sweep the meshing tests share: the last 35 mm of the steel node's sweep 0 (it sees a
//! depth jump near its end), simulated with the given profiler and sweep settings, mapped with the
//! true poses into the base frame (mm), organised, with sensor positions.

use swath_cloud::{map_profiles, MapOptions, PointCloud};
use swath_geom::Point3;
use swath_mesh::Raycaster;
use swath_twin::motion::{steel_node_sweeps, LinearPath, Path};
use swath_twin::profiler::ProfilerModel;
use swath_twin::scene::{builtin_scene, Scene};
use swath_twin::sweep::{simulate_sweep, SweepConfig};

/// The scene, its true surface and the sweep's organised cloud.
pub fn steel_node_sweep_end(profiler: &ProfilerModel, config: &SweepConfig) -> (Scene, Raycaster, PointCloud) {
    let scene = builtin_scene("steel-node").expect("scene");
    let truth = scene.raycaster().expect("raycaster");
    let sweeps = steel_node_sweeps(Point3::from(scene.center())).expect("sweeps");
    let pass = LinearPath::new(sweeps[0].pose_at(115.0), sweeps[0].pose_at(150.0)).expect("pass");
    let rec = simulate_sweep(&truth, &scene, profiler, &pass, config).expect("sweep");
    let poses: Vec<_> = rec.true_base_from_sensor.iter().map(|p| Some(*p)).collect();
    let options = MapOptions { with_sensor_position: true, scan_id: Some(0) };
    let cloud = map_profiles(&rec.profiles, &poses, &options).expect("mapped").cloud;
    (scene, truth, cloud)
}
