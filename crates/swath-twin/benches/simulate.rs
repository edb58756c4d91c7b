//! Profiles per second of the simulated LJ-X8400 (3200 samples, ray + camera-occlusion ray
//! per sample) against the built-in steel-node scene, from poses of the steel-node scan plan.
//!
//! Run: `cargo bench -p swath-twin -- --sample-size 10`.
#![allow(missing_docs)] // criterion_group! generates an undocumented public function

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use swath_geom::{Iso3, Point3};
use swath_mesh::Raycaster;
use swath_twin::motion::{steel_node_sweeps, Path};
use swath_twin::profiler::ProfilerModel;
use swath_twin::scanner::{SimulatedSensor, Surface};
use swath_twin::scene::builtin_scene;
use swath_twin::sweep::{simulate_sweep_on, SweepConfig};

fn profiler_on_steel_node(c: &mut Criterion) {
    let Ok(scene) = builtin_scene("steel-node") else {
        eprintln!("steel-node scene unavailable; skipping");
        return;
    };
    let Ok(raycaster) = scene.raycaster() else {
        return;
    };
    let Ok(surface) = Surface::from_scene(&raycaster, &scene) else {
        return;
    };
    let Ok(sweeps) = steel_node_sweeps(Point3::from(scene.center())) else {
        return;
    };
    let model = ProfilerModel::lj_x8400();
    let middle = sweeps[2].pose_at(75.0);

    let mut group = c.benchmark_group("lj_x8400_steel_node");
    group.throughput(Throughput::Elements(1));
    group.bench_function("one_profile", |b| b.iter(|| model.measure(&surface, &middle, 0, 0)));

    // 64 profiles = 6.4 mm of a sweep at 0.1 mm spacing: profiles in parallel, as a sweep runs.
    let Ok(short_pass) = swath_twin::motion::LinearPath::new(sweeps[2].pose_at(72.0), sweeps[2].pose_at(78.3)) else {
        return;
    };
    let config = SweepConfig { speed_mm_s: 100.0, ..Default::default() };
    group.throughput(Throughput::Elements(64));
    group.bench_function("sweep_64_profiles", |b| b.iter(|| simulate_sweep_on(&surface, &model, &short_pass, &config)));
    group.finish();
    raycaster_share(c, &raycaster, &model, &middle);
}

/// The ray caster's share: the 3200 laser rays of one profile, and the 3200 camera segments,
/// single-threaded, from the same pose (profile time ≈ (both) / threads + sensor overhead).
fn raycaster_share(c: &mut Criterion, raycaster: &Raycaster, model: &ProfilerModel, world_from_sensor: &Iso3) {
    let origin: [f64; 3] = world_from_sensor.translation.vector.into();
    let camera: [f64; 3] = (world_from_sensor * Point3::from(model.camera_in_sensor)).coords.into();
    let dirs: Vec<[f64; 3]> = (0..model.samples).map(|i| (world_from_sensor.rotation * model.ray_direction(i)).into()).collect();
    let hits: Vec<[f64; 3]> = dirs.iter().filter_map(|d| raycaster.cast(origin, *d, 500.0)).map(|h| h.point).collect();
    let mut group = c.benchmark_group("raycaster_single_thread");
    group.throughput(Throughput::Elements(dirs.len() as u64));
    group.bench_function("laser_rays_3200", |b| b.iter(|| dirs.iter().filter_map(|d| raycaster.cast(origin, *d, 500.0)).count()));
    group.throughput(Throughput::Elements(hits.len() as u64));
    group.bench_function("camera_segments", |b| b.iter(|| hits.iter().filter(|p| raycaster.segment_blocked(**p, camera, 1e-3)).count()));
    group.finish();
}

criterion_group!(benches, profiler_on_steel_node);
criterion_main!(benches);
