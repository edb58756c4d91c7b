//! Throughput of robot-mode acquisition (pose sync + mapping), points per second.
//! 1500 profiles × 3200 samples, poses at 250 Hz, profiles at 1 kHz.
#![allow(missing_docs)] // criterion_group! generates an undocumented public function

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use swath_acquire::{build_cloud, AcquireConfig};
use swath_cloud::Profile;
use swath_geom::Iso3;

const ROWS: usize = 1500;
const COLS: usize = 3200;

fn inputs() -> (Vec<Profile>, Vec<(i64, Iso3)>) {
    let x: Vec<f32> = (0..COLS).map(|c| -40.0 + c as f32 * 0.025).collect();
    let z: Vec<f32> = (0..COLS).map(|c| if c % 50 == 0 { f32::NAN } else { 200.0 + (c as f32 * 0.01).sin() }).collect();
    let profiles = (0..ROWS)
        .map(|r| Profile {
            stamp_nanos: r as i64 * 1_000_000 + 500,
            seq: r as u64,
            x_mm: x.clone(),
            z_mm: z.clone(),
            intensity: None,
            width: None,
        })
        .collect();
    let poses = (0..=ROWS / 4 + 1)
        .map(|k| {
            (
                k as i64 * 4_000_000,
                Iso3::new(
                    nalgebra::Vector3::new(800.0 + k as f64 * 0.4, 0.0, 500.0),
                    nalgebra::Vector3::new(std::f64::consts::PI, 0.0, 0.001 * k as f64),
                ),
            )
        })
        .collect();
    (profiles, poses)
}

fn bench_acquire(c: &mut Criterion) {
    let (profiles, poses) = inputs();
    let config = AcquireConfig { flange_from_sensor: Iso3::translation(0.0, 0.0, 100.0), ..AcquireConfig::default() };
    let mut group = c.benchmark_group("acquire");
    group.throughput(Throughput::Elements((ROWS * COLS) as u64));
    group.bench_function("build_cloud_1500x3200", |b| {
        b.iter(|| {
            let (cloud, report) = build_cloud(&profiles, &poses, &config).expect("valid inputs");
            assert_eq!(report.posed, ROWS);
            cloud.len()
        })
    });
    group.finish();
}

criterion_group!(benches, bench_acquire);
criterion_main!(benches);
