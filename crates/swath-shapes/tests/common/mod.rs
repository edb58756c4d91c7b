//! Test helper: a twin scan of a built-in scene, posed with the true sensor poses (as the
//! jobs in crates/swath/src/jobs simulate the profiler along `spherical_sweeps` passes).

#![allow(clippy::expect_used)] // test scaffolding: a failed twin scan is a failed test

use swath_cloud::PointCloud;
use swath_geom::Point3;
use swath_twin::motion::{spherical_sweeps, Path};
use swath_twin::profiler::ProfilerModel;
use swath_twin::scanner::{Simulated, Surface};
use swath_twin::scene::Scene;

/// The cloud of `profiles` profiles along each pass (φ × θ, degrees) of `length_mm` around
/// `center`, every `stride`-th sample, with sensor positions.
pub fn scan(scene: &Scene, center: [f64; 3], phi: &[f64], theta: &[f64], length_mm: f64, profiles: usize, stride: usize) -> PointCloud {
    let raycaster = scene.raycaster().expect("raycaster");
    let surface = Surface::from_scene(&raycaster, scene).expect("surface");
    let passes = spherical_sweeps(Point3::from(center), 380.0, phi, theta, length_mm).expect("passes");
    let mut positions = Vec::new();
    let mut sensors = Vec::new();
    for (k, pass) in passes.iter().enumerate() {
        let mut device = Simulated::new(ProfilerModel::lj_x8400().with_seed(7 + k as u64), &surface);
        for j in 0..profiles {
            let pose = pass.pose_at(pass.length_mm() * j as f64 / (profiles - 1) as f64);
            let profile = device.measure_next(&pose, j as i64).expect("profile");
            let origin = pose.translation.vector;
            for i in (0..profile.len()).step_by(stride) {
                let (x, z) = (profile.x_mm[i] as f64, profile.z_mm[i] as f64);
                if x.is_finite() && z.is_finite() {
                    let p = pose * Point3::new(x, 0.0, z);
                    positions.push([p.x as f32, p.y as f32, p.z as f32]);
                    sensors.push([origin.x as f32, origin.y as f32, origin.z as f32]);
                }
            }
        }
    }
    let mut cloud = PointCloud::from_positions(positions);
    cloud.sensor_position = Some(sensors);
    cloud
}
