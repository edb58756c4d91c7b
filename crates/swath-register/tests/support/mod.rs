//! Two reduced steel-node sweeps from the twin, mapped with their true poses, so both are in
//! the base frame exactly: the true `target_from_source` between them is the identity.

#![allow(dead_code)]

use std::sync::OnceLock;

use nalgebra::{Isometry3, Point3, Vector3};
use swath_cloud::PointCloud;
use swath_twin::motion::{steel_node_sweeps, Path};
use swath_twin::profiler::ProfilerModel;
use swath_twin::scene::builtin_scene;
use swath_twin::sweep::{simulate_sweep, SweepConfig};

/// Sweeps `indices` of the steel-node job, every `spacing_mm` along the path with `samples`
/// per profile (the twin's σ = 0.02 mm range noise), voxelled `voxel_mm`; sensor positions kept.
pub fn steel_node_sweeps_voxelled(indices: &[usize], spacing_mm: f64, samples: usize, voxel_mm: f64) -> Vec<PointCloud> {
    let scene = builtin_scene("steel-node").unwrap();
    let raycaster = scene.raycaster().unwrap();
    let paths = steel_node_sweeps(Point3::from(scene.center())).unwrap();
    indices
        .iter()
        .map(|&n| {
            let profiler = ProfilerModel { samples, ..ProfilerModel::lj_x8400().with_seed(n as u64 + 1) };
            let config = SweepConfig { profile_spacing_mm: spacing_mm, seed: n as u64, ..SweepConfig::default() };
            let rec = simulate_sweep(&raycaster, &scene, &profiler, &paths[n] as &dyn Path, &config).unwrap();
            let mut positions = Vec::new();
            let mut sensors = Vec::new();
            for (profile, pose) in rec.profiles.iter().zip(&rec.true_base_from_sensor) {
                let sensor = pose.translation.vector.map(|v| v as f32);
                for i in (0..profile.len()).filter(|&i| profile.is_valid(i)) {
                    let p = pose * Point3::new(f64::from(profile.x_mm[i]), 0.0, f64::from(profile.z_mm[i]));
                    positions.push([p.x as f32, p.y as f32, p.z as f32]);
                    sensors.push([sensor.x, sensor.y, sensor.z]);
                }
            }
            let mut cloud = PointCloud::from_positions(positions);
            cloud.sensor_position = Some(sensors);
            swath_filter::voxel_downsample(&cloud, voxel_mm).unwrap()
        })
        .collect()
}

/// Centroid of the finite points, mm.
pub fn centroid(cloud: &PointCloud) -> Vector3<f64> {
    let finite: Vec<_> = cloud.positions.iter().filter(|p| p.iter().all(|v| v.is_finite())).collect();
    finite.iter().fold(Vector3::zeros(), |s, p| s + Vector3::from(p.map(f64::from))) / finite.len() as f64
}

/// `cloud` with every point moved by `motion`.
pub fn moved(cloud: &PointCloud, motion: &Isometry3<f64>) -> PointCloud {
    let mut out = cloud.clone();
    for p in &mut out.positions {
        let q = motion * Point3::from(p.map(f64::from));
        *p = [q.x as f32, q.y as f32, q.z as f32];
    }
    if let Some(s) = out.sensor_position.as_mut() {
        for p in s {
            let q = motion * Point3::from(p.map(f64::from));
            *p = [q.x as f32, q.y as f32, q.z as f32];
        }
    }
    out
}

/// A motion of `mm` / `deg` about `center`: translation along a fixed oblique direction and a
/// rotation about a fixed oblique axis through `center`.
pub fn offset_about(center: &Vector3<f64>, mm: f64, deg: f64) -> Isometry3<f64> {
    let axis = Vector3::new(0.3, -0.5, 0.81).normalize();
    let direction = Vector3::new(0.6, 0.7, -0.4).normalize();
    let rotation = nalgebra::UnitQuaternion::from_scaled_axis(axis * deg.to_radians());
    let about = Isometry3::translation(center.x, center.y, center.z);
    Isometry3::translation(direction.x * mm, direction.y * mm, direction.z * mm)
        * about
        * Isometry3::from_parts(Default::default(), rotation)
        * about.inverse()
}

/// Position error of `estimated` against the identity, at `center` (mm), and its angle (degrees).
pub fn error_at(estimated: &Isometry3<f64>, center: &Vector3<f64>) -> (f64, f64) {
    let p = estimated * Point3::from(*center);
    ((p.coords - center).norm(), estimated.rotation.angle().to_degrees())
}

/// Sweeps 0 (target) and 1 (source) of the steel-node job: 0.3 mm profile spacing, 700
/// samples per profile, voxelled 0.5 mm; simulated once per test binary.
pub fn steel_node_pair() -> &'static (PointCloud, PointCloud) {
    static PAIR: OnceLock<(PointCloud, PointCloud)> = OnceLock::new();
    PAIR.get_or_init(|| {
        let mut clouds = steel_node_sweeps_voxelled(&[0, 1], 0.3, 700, 0.5);
        let source = clouds.pop().unwrap();
        (clouds.pop().unwrap(), source)
    })
}
