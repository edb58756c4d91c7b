//! Point-to-plane ICP of two overlapping synthetic sweeps of a wavy surface at the demo's
//! voxelled density (≈ 100 k points each, 0.5 mm apart), the source started 1.0 mm / 0.5° off
//! as issue 8 times it: target normals (hybrid 1.5 mm / 30) and the iterations, or the
//! iterations alone onto a prepared target.
//! `cargo bench -p swath-register --bench icp -- --sample-size 10`.
#![allow(missing_docs)] // criterion_group! generates an undocumented public function

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use swath_cloud::PointCloud;
use swath_register::{icp, icp_prepared, IcpOptions, PreparedTarget};

/// A sweep of `cols` × `rows` samples 0.5 mm apart over a wavy surface, starting at `x0` mm,
/// with the sensor 200 mm above.
fn sweep(x0: f32, cols: usize, rows: usize) -> PointCloud {
    let at = |i: usize| {
        let (x, y) = (x0 + (i % cols) as f32 * 0.5, (i / cols) as f32 * 0.5);
        [x, y, (x * 0.05).sin() * 3.0 + (y * 0.07).cos() * 2.0 + ((i * 7919) % 101) as f32 * 2e-4]
    };
    let positions: Vec<[f32; 3]> = (0..cols * rows).map(at).collect();
    let mut cloud = PointCloud::from_positions(positions.clone());
    cloud.sensor_position = Some(positions.iter().map(|p| [p[0], p[1], 200.0]).collect());
    cloud
}

fn bench_icp(c: &mut Criterion) {
    let target = sweep(0.0, 300, 305);
    let source = sweep(60.0, 300, 350);
    // 0.5° about an oblique axis through the overlap, then 1.0 mm: the start, 1.0 mm / 0.5° off.
    let centre = Vector3::new(105.0, 76.0, 0.0);
    let rotation = UnitQuaternion::from_scaled_axis(Vector3::new(1.0, -2.0, 3.0).normalize() * 0.5f64.to_radians());
    let turn = Translation3::from(centre) * rotation * Translation3::from(-centre);
    let start = Isometry3::from(Translation3::from(Vector3::new(2.0, 1.0, -2.0) / 3.0)) * turn;
    let options = IcpOptions::default();
    let prepared = PreparedTarget::new(&target, true, options.normals).expect("target");
    let mut g = c.benchmark_group("icp_100k");
    g.sample_size(10);
    g.throughput(Throughput::Elements(source.len() as u64));
    g.bench_function("point_to_plane_with_normals", |b| b.iter(|| black_box(icp(&source, &target, &start, &options).expect("icp"))));
    g.bench_function("point_to_plane_prepared", |b| b.iter(|| black_box(icp_prepared(&source, &prepared, &start, &options).expect("icp"))));
    g.finish();
}

criterion_group!(benches, bench_icp);
criterion_main!(benches);
