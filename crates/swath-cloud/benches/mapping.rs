//! Profile → world mapping throughput for 3200-sample profiles (target ≥ 100 M points/s).
#![allow(missing_docs)] // criterion_group! generates an undocumented public function
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use nalgebra::{Translation3, UnitQuaternion};
use swath_cloud::{map_profiles, MapOptions, Profile};
use swath_geom::Iso3;

fn bench_mapping(c: &mut Criterion) {
    let (rows, cols) = (1500usize, 3200usize);
    let profiles: Vec<Profile> = (0..rows)
        .map(|r| {
            let x: Vec<f32> = (0..cols).map(|i| -105.0 + 210.0 * i as f32 / cols as f32).collect();
            let z: Vec<f32> = (0..cols).map(|i| 380.0 + ((i + r) % 17) as f32 * 0.1).collect();
            Profile::new(r as i64 * 62_500, r as u64, x, z).expect("equal lengths")
        })
        .collect();
    let poses: Vec<_> = (0..rows)
        .map(|r| Some(Iso3::from_parts(Translation3::new(r as f64 * 0.1, 500.0, 800.0), UnitQuaternion::from_euler_angles(3.1, 0.1, 0.2))))
        .collect();
    let mut group = c.benchmark_group("profile_to_world");
    group.throughput(Throughput::Elements((rows * cols) as u64));
    group.sample_size(20);
    group.bench_function("positions_1500x3200", |b| b.iter(|| map_profiles(&profiles, &poses, &MapOptions::default()).expect("mapping")));
    group.bench_function("with_sensor_position_1500x3200", |b| {
        b.iter(|| map_profiles(&profiles, &poses, &MapOptions { with_sensor_position: true, scan_id: None }).expect("mapping"))
    });
    group.finish();
}

criterion_group!(benches, bench_mapping);
criterion_main!(benches);
