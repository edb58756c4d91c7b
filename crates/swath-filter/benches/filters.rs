//! Voxel downsampling of a synthetic 2 M-point multi-sweep cloud (every column the demo's
//! clouds have) and sensor-oriented normals of a 161 k-point cloud (the demo's voxelled size),
//! so regressions show: `cargo bench -p swath-filter --bench filters -- --sample-size 10`.
#![allow(missing_docs)] // criterion_group! generates an undocumented public function

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use swath_cloud::PointCloud;
use swath_filter::{estimate_normals, voxel_downsample, Neighbourhood, NormalOptions, Orientation};

/// `sweeps` scanner-like sweeps of `rows` × `cols` samples (`pitch` mm along the line, twice
/// that between profiles) over a wavy surface, the sweeps shifted 5 mm apart so they overlap.
fn sweeps(sweeps: usize, cols: usize, rows: usize, pitch: f32) -> PointCloud {
    let n = sweeps * rows * cols;
    let at = |i: usize| {
        let (s, r, c) = (i / (rows * cols), (i / cols) % rows, i % cols);
        let (x, y) = (c as f32 * pitch + s as f32 * 5.0, r as f32 * pitch * 2.0);
        [x, y, (x * 0.05).sin() * 3.0 + (y * 0.03).cos() * 2.0 + ((i * 7919) % 101) as f32 * 1e-4]
    };
    let mut cloud = PointCloud::from_positions((0..n).map(at).collect());
    cloud.intensity = Some((0..n).map(|i| (i % 4096) as u16).collect());
    cloud.width = Some((0..n).map(|i| (i % 7) as u16).collect());
    cloud.scan_id = Some((0..n).map(|i| (i / (rows * cols)) as u16).collect());
    cloud.row = Some((0..n).map(|i| ((i / cols) % rows) as u32).collect());
    cloud.col = Some((0..n).map(|i| (i % cols) as u32).collect());
    cloud.sensor_position = Some((0..n).map(|i| [at(i)[0], at(i)[1], 200.0]).collect());
    cloud
}

fn bench_voxel(c: &mut Criterion) {
    let cloud = sweeps(2, 1000, 1000, 0.05);
    let mut g = c.benchmark_group("voxel_2m");
    g.sample_size(10);
    g.throughput(Throughput::Elements(cloud.len() as u64));
    g.bench_function("size_0.5", |b| b.iter(|| black_box(voxel_downsample(&cloud, 0.5).expect("voxel"))));
    g.finish();
}

fn bench_normals(c: &mut Criterion) {
    // 401 × 401 samples, 0.35 × 0.7 mm apart: 161 k points at about the density of the demo's
    // 0.5 mm voxelled surfaces (≈ 29 points within 1.5 mm).
    let cloud = sweeps(1, 401, 401, 0.35);
    let mut g = c.benchmark_group("normals_161k");
    g.sample_size(10);
    g.throughput(Throughput::Elements(cloud.len() as u64));
    for (name, neighbourhood) in
        [("hybrid_r1.5_nn30", Neighbourhood::Hybrid { radius_mm: 1.5, max_nn: 30 }), ("k20", Neighbourhood::Nearest { k: 20 })]
    {
        let options = NormalOptions { neighbourhood, orientation: Orientation::Sensor };
        g.bench_function(name, |b| b.iter(|| black_box(estimate_normals(&cloud, &options).expect("normals"))));
    }
    g.finish();
}

criterion_group!(benches, bench_voxel, bench_normals);
criterion_main!(benches);
