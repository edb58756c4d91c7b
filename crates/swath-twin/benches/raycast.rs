//! Ray caster throughput, single-threaded: profiler-like fans of 3200 laser rays (rays/s),
//! camera-occlusion segments from the lit points (segments/s) and closest-point queries from
//! noisy measured points (queries/s), against the built-in `steel-node` and `sphere` scenes.
//!
//! Run: `cargo bench -p swath-twin --bench raycast -- --sample-size 10`.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_geom::{Iso3, Point3};
use swath_twin::motion::{spherical_sweeps, Path};
use swath_twin::profiler::ProfilerModel;
use swath_twin::raycast::Raycaster;
use swath_twin::scene::builtin_scene;

/// One scene's workload: the fan from one sweep pose, its lit points and the camera position.
struct Workload {
    raycaster: Raycaster,
    origin: [f64; 3],
    camera: [f64; 3],
    dirs: Vec<[f64; 3]>,
    hits: Vec<[f64; 3]>,
    /// Lit points moved by ±0.05 mm uniform noise per axis (like measured points).
    noisy: Vec<[f64; 3]>,
}

fn workload(scene_name: &str, phi_deg: f64, theta_deg: f64) -> Option<Workload> {
    let scene = builtin_scene(scene_name).ok()?;
    let raycaster = scene.raycaster().ok()?;
    let sweeps = spherical_sweeps(
        Point3::from(scene.center()),
        380.0,
        &[phi_deg],
        &[theta_deg],
        150.0,
    )
    .ok()?;
    let world_from_sensor: Iso3 = sweeps[0].pose_at(75.0);
    let model = ProfilerModel::lj_x8400();
    let origin: [f64; 3] = world_from_sensor.translation.vector.into();
    let camera: [f64; 3] = (world_from_sensor * Point3::from(model.camera_in_sensor))
        .coords
        .into();
    let dirs: Vec<[f64; 3]> = (0..model.samples)
        .map(|i| (world_from_sensor.rotation * model.ray_direction(i)).into())
        .collect();
    let hits: Vec<[f64; 3]> = dirs
        .iter()
        .filter_map(|d| raycaster.cast(origin, *d, 500.0))
        .map(|h| h.point)
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    let noisy = hits
        .iter()
        .map(|p| p.map(|c| c + rng.random_range(-0.05..0.05)))
        .collect();
    Some(Workload {
        raycaster,
        origin,
        camera,
        dirs,
        hits,
        noisy,
    })
}

fn bench_scene(c: &mut Criterion, label: &str, w: &Workload) {
    let mut group = c.benchmark_group(label);
    group.throughput(Throughput::Elements(w.dirs.len() as u64));
    group.bench_function("fan_rays", |b| {
        b.iter(|| {
            w.dirs
                .iter()
                .filter_map(|d| w.raycaster.cast(w.origin, *d, 500.0))
                .count()
        })
    });
    group.throughput(Throughput::Elements(w.hits.len() as u64));
    group.bench_function("camera_segments", |b| {
        b.iter(|| {
            w.hits
                .iter()
                .filter(|p| w.raycaster.segment_blocked(**p, w.camera, 1e-3))
                .count()
        })
    });
    group.throughput(Throughput::Elements(w.noisy.len() as u64));
    group.bench_function("closest_points", |b| {
        b.iter(|| {
            w.noisy
                .iter()
                .filter_map(|p| w.raycaster.closest_point(*p))
                .count()
        })
    });
    group.finish();
}

fn bench_build(c: &mut Criterion) {
    let Ok(scene) = builtin_scene("steel-node") else {
        return;
    };
    let mut group = c.benchmark_group("build");
    group.sample_size(10);
    group.bench_function("steel_node_bvh", |b| b.iter(|| Raycaster::new(&scene.mesh)));
    group.finish();
}

fn raycast(c: &mut Criterion) {
    for (label, scene, phi, theta) in [
        ("steel_node", "steel-node", -40.0, 20.0),
        ("sphere", "sphere", 0.0, 20.0),
    ] {
        match workload(scene, phi, theta) {
            Some(w) => bench_scene(c, label, &w),
            None => eprintln!("{scene} scene unavailable; skipping"),
        }
    }
    bench_build(c);
}

criterion_group!(benches, raycast);
criterion_main!(benches);
