//! Grid meshing of a demo-sized sweep: 1501 profiles × 3200 samples (4.8 M cells) on a wavy
//! surface 380 mm below the sensor, every 10th sample invalid, sensor positions per point.
//! `cargo bench -p swath-reconstruct --bench grid -- --sample-size 10`

#![allow(missing_docs)] // criterion_group! generates an undocumented public function

use criterion::{criterion_group, criterion_main, Criterion};
use swath_cloud::{Grid, PointCloud};
use swath_reconstruct::{mesh_grid, GridMeshOptions};

fn sweep(rows: usize, cols: usize) -> PointCloud {
    let mut positions = Vec::with_capacity(rows * cols);
    let mut sensor = Vec::with_capacity(rows * cols);
    for r in 0..rows {
        let y = r as f32 * 0.1;
        for c in 0..cols {
            let x = c as f32 * 0.06 - 96.0;
            let z = 2.0 * (x * 0.05).sin() + (y * 0.08).cos();
            positions.push(if c % 10 == 9 { [f32::NAN; 3] } else { [x, y, z] });
            sensor.push([0.0, y, 380.0]);
        }
    }
    PointCloud { positions, sensor_position: Some(sensor), grid: Some(Grid { rows, cols }), ..PointCloud::default() }
}

fn bench(c: &mut Criterion) {
    let cloud = sweep(1501, 3200);
    c.bench_function("mesh_grid 1501x3200", |b| b.iter(|| mesh_grid(&cloud, &GridMeshOptions::default()).map(|g| g.mesh.triangles.len())));
}

criterion_group!(benches, bench);
criterion_main!(benches);
