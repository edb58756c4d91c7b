//! Ray caster throughput, single-threaded, against the built-in `steel-node` and `sphere` scenes:
//! profiler-like fans of 3200 laser rays (rays/s), camera-occlusion segments from the lit points
//! (segments/s), and closest-point queries from lit points moved off the surface (queries/s),
//! one at a time and as a scan-ordered run ([`Raycaster::closest_distances`]).
//!
//! `steel_node_plan` replays 16 poses (every 10 mm) of each of the six passes of the steel-node
//! scan plan (the demo's workload); `steel_node` and `sphere` use one pose in the middle of a pass.
//!
//! Run: `cargo bench -p swath-mesh --bench raycast -- --sample-size 10`.
#![allow(missing_docs)] // criterion_group! generates an undocumented public function

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_geom::{Iso3, Point3};
use swath_mesh::Raycaster;
use swath_twin::motion::{spherical_sweeps, steel_node_sweeps, Path};
use swath_twin::profiler::ProfilerModel;
use swath_twin::scene::builtin_scene;

/// Farthest a laser ray is followed, mm (beyond the LJ-X8400's 440 mm range).
const MAX_RAY_MM: f64 = 500.0;

/// The rays of one profile: origin, camera position and the unit directions of its samples.
struct Fan {
    origin: [f64; 3],
    camera: [f64; 3],
    dirs: Vec<[f64; 3]>,
    /// The points its rays hit (mesh frame, mm).
    hits: Vec<[f64; 3]>,
    /// The hit points moved by ±0.05 mm uniform noise per axis (like measured points), f32.
    noisy: Vec<[f32; 3]>,
}

/// The fan of the LJ-X8400 at `world_from_sensor`, its hits and noisy points.
fn fan(raycaster: &Raycaster, world_from_sensor: &Iso3, rng: &mut ChaCha8Rng) -> Fan {
    let model = ProfilerModel::lj_x8400();
    let origin: [f64; 3] = world_from_sensor.translation.vector.into();
    let camera: [f64; 3] = (world_from_sensor * Point3::from(model.camera_in_sensor)).coords.into();
    let dirs: Vec<[f64; 3]> = (0..model.samples).map(|i| (world_from_sensor.rotation * model.ray_direction(i)).into()).collect();
    let hits: Vec<[f64; 3]> = dirs.iter().filter_map(|d| raycaster.cast(origin, *d, MAX_RAY_MM)).map(|h| h.point).collect();
    let noisy = hits.iter().map(|p| p.map(|c| (c + rng.random_range(-0.05..0.05)) as f32)).collect();
    Fan { origin, camera, dirs, hits, noisy }
}

/// Benchmarks the four query kinds over `fans`.
fn bench_fans(c: &mut Criterion, label: &str, raycaster: &Raycaster, fans: &[Fan]) {
    let rays: usize = fans.iter().map(|f| f.dirs.len()).sum();
    let hits: usize = fans.iter().map(|f| f.hits.len()).sum();
    let mut group = c.benchmark_group(label);
    group.throughput(Throughput::Elements(rays as u64));
    group.bench_function("fan_rays", |b| {
        b.iter(|| fans.iter().map(|f| f.dirs.iter().filter_map(|d| raycaster.cast(f.origin, *d, MAX_RAY_MM)).count()).sum::<usize>())
    });
    group.throughput(Throughput::Elements(hits as u64));
    group.bench_function("camera_segments", |b| {
        b.iter(|| fans.iter().map(|f| f.hits.iter().filter(|p| raycaster.segment_blocked(**p, f.camera, 1e-3)).count()).sum::<usize>())
    });
    group.bench_function("closest_points", |b| {
        b.iter(|| fans.iter().map(|f| f.noisy.iter().filter_map(|p| raycaster.closest_point(p.map(f64::from))).count()).sum::<usize>())
    });
    let mut out = vec![0.0f32; fans.iter().map(|f| f.noisy.len()).max().unwrap_or(0)];
    group.bench_function("closest_distances_run", |b| {
        b.iter(|| {
            for f in fans {
                raycaster.closest_distances(&f.noisy, &mut out);
            }
            out[0]
        })
    });
    group.finish();
}

/// One fan from the middle of the pass viewing `scene_name`'s centre from (φ, θ) (degrees).
fn middle_fan(scene_name: &str, phi_deg: f64, theta_deg: f64) -> Option<(Raycaster, Fan)> {
    let scene = builtin_scene(scene_name).ok()?;
    let raycaster = scene.raycaster().ok()?;
    let sweeps = spherical_sweeps(Point3::from(scene.center()), 380.0, &[phi_deg], &[theta_deg], 150.0).ok()?;
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    let fan = fan(&raycaster, &sweeps.first()?.pose_at(75.0), &mut rng);
    Some((raycaster, fan))
}

/// 16 fans (every 10 mm) of each pass of the steel-node scan plan.
fn steel_node_plan() -> Option<(Raycaster, Vec<Fan>)> {
    let scene = builtin_scene("steel-node").ok()?;
    let raycaster = scene.raycaster().ok()?;
    let sweeps = steel_node_sweeps(Point3::from(scene.center())).ok()?;
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    let fans =
        sweeps.iter().flat_map(|s| (0..16).map(move |k| s.pose_at(10.0 * f64::from(k)))).map(|p| fan(&raycaster, &p, &mut rng)).collect();
    Some((raycaster, fans))
}

fn bench_build(c: &mut Criterion) {
    let mut group = c.benchmark_group("build");
    for (label, name) in [("steel_node_bvh", "steel-node"), ("sphere_bvh", "sphere")] {
        if let Ok(scene) = builtin_scene(name) {
            group.bench_function(label, |b| b.iter(|| Raycaster::new(&scene.mesh)));
        }
    }
    group.finish();
}

fn raycast(c: &mut Criterion) {
    match steel_node_plan() {
        Some((raycaster, fans)) => bench_fans(c, "steel_node_plan", &raycaster, &fans),
        None => eprintln!("steel-node scene unavailable; skipping"),
    }
    for (label, scene, phi, theta) in [("steel_node", "steel-node", -40.0, 20.0), ("sphere", "sphere", 0.0, 20.0)] {
        match middle_fan(scene, phi, theta) {
            Some((raycaster, fan)) => bench_fans(c, label, &raycaster, std::slice::from_ref(&fan)),
            None => eprintln!("{scene} scene unavailable; skipping"),
        }
    }
    bench_build(c);
}

criterion_group!(benches, raycast);
criterion_main!(benches);
