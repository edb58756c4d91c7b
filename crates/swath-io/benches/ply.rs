//! Binary PLY read and write of a 4.8 M-point cloud (xyz + normals, f32: 24 bytes a point,
//! 115 MB), in memory and through a file. The file is left at
//! `$TMPDIR/swath_bench_4p8m.ply` so Open3D can be timed on the same bytes:
//! `/work/o3d-venv/bin/python ../shared/bench/o3d_baseline.py voxel $TMPDIR/swath_bench_4p8m.ply`.
#![allow(missing_docs)] // criterion_group! generates an undocumented public function

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use swath_cloud::PointCloud;
use swath_io::ply::{self, PlyEncoding};

const POINTS: usize = 4_800_000;

/// A sweep-like cloud: 2 000 samples per profile, 0.05 mm pitch, wavy heights (mm).
fn synthetic(n: usize) -> PointCloud {
    let mut cloud = PointCloud::from_positions(
        (0..n).map(|i| [(i % 2000) as f32 * 0.05, (i / 2000) as f32 * 0.1, ((i * 7919) % 1000) as f32 * 0.001]).collect(),
    );
    cloud.normals = Some((0..n).map(|i| [0.0, ((i % 3) as f32 - 1.0) * 0.6, 0.8]).collect());
    cloud
}

fn bench_ply(c: &mut Criterion) {
    let cloud = synthetic(POINTS);
    let bytes = ply::ply_bytes(&cloud, None, PlyEncoding::BinaryLittleEndian).expect("encoding the bench cloud");
    let path = std::env::temp_dir().join("swath_bench_4p8m.ply");
    std::fs::write(&path, &bytes).expect("writing the bench file");
    let out = std::env::temp_dir().join("swath_bench_4p8m_out.ply");
    let mut g = c.benchmark_group("ply_binary_4p8m_xyz_normals");
    g.sample_size(10);
    g.throughput(Throughput::Bytes(bytes.len() as u64));
    g.bench_function("write_memory", |b| {
        b.iter(|| black_box(ply::ply_bytes(&cloud, None, PlyEncoding::BinaryLittleEndian).expect("encode")))
    });
    g.bench_function("read_memory", |b| b.iter(|| black_box(ply::read_ply(&bytes, "bench.ply").expect("decode"))));
    g.bench_function("write_file", |b| {
        b.iter(|| swath_io::write_cloud_file(&out, &cloud, &swath_io::WriteOptions::default()).expect("write"))
    });
    g.bench_function("read_file", |b| b.iter(|| black_box(swath_io::read_any_file(&path).expect("read"))));
    g.finish();
    let _ = std::fs::remove_file(&out);
}

criterion_group!(benches, bench_ply);
criterion_main!(benches);
