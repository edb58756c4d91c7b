//! Shared helpers of the format tests: seeded test clouds and bit-exact comparison.
#![allow(dead_code)]

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_cloud::{Grid, PointCloud, Scalar};
use swath_mesh::TriMesh;

/// A random f32 with a wide spread of magnitudes and mantissas (mm).
pub fn any_f32(rng: &mut ChaCha8Rng) -> f32 {
    let mag: f32 = 10f32.powi(rng.random_range(-4..5));
    rng.random_range(-1.0f32..1.0) * mag
}

/// An organised `rows × cols` cloud with every column present, some invalid (NaN) points,
/// and two custom scalars; seeded.
pub fn full_cloud(rows: usize, cols: usize, seed: u64) -> PointCloud {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = rows * cols;
    let triple = |rng: &mut ChaCha8Rng| [any_f32(rng), any_f32(rng), any_f32(rng)];
    let mut positions: Vec<[f32; 3]> = (0..n).map(|_| triple(&mut rng)).collect();
    for i in (0..n).step_by(7) {
        positions[i] = [f32::NAN; 3];
    }
    PointCloud {
        positions,
        normals: Some((0..n).map(|_| triple(&mut rng)).collect()),
        intensity: Some((0..n).map(|_| rng.random()).collect()),
        width: Some((0..n).map(|_| rng.random()).collect()),
        scan_id: Some((0..n).map(|_| rng.random()).collect()),
        row: Some((0..n).map(|i| (i / cols) as u32).collect()),
        col: Some((0..n).map(|_| rng.random()).collect()),
        sensor_position: Some((0..n).map(|_| triple(&mut rng)).collect()),
        scalars: vec![
            Scalar { name: "distance_mm".into(), values: (0..n).map(|_| any_f32(&mut rng)).collect() },
            Scalar { name: "quality".into(), values: (0..n).map(|_| rng.random()).collect() },
        ],
        grid: Some(Grid { rows, cols }),
    }
}

/// A small closed mesh: a tetrahedron with outward counter-clockwise faces (mm).
pub fn tetrahedron() -> TriMesh {
    TriMesh {
        vertices: vec![[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [0.0, 10.0, 0.0], [0.0, 0.0, 10.0]],
        triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        vertex_normals: None,
    }
}

fn bits3(v: &[[f32; 3]]) -> Vec<[u32; 3]> {
    v.iter().map(|p| p.map(f32::to_bits)).collect()
}

/// Asserts two clouds are equal column by column, f32 values bit for bit (NaN included).
pub fn assert_same_cloud(a: &PointCloud, b: &PointCloud) {
    assert_eq!(a.len(), b.len(), "point count");
    assert_eq!(bits3(&a.positions), bits3(&b.positions), "positions");
    assert_eq!(a.normals.as_deref().map(bits3), b.normals.as_deref().map(bits3), "normals");
    assert_eq!(a.sensor_position.as_deref().map(bits3), b.sensor_position.as_deref().map(bits3), "sensor positions");
    assert_eq!(a.intensity, b.intensity, "intensity");
    assert_eq!(a.width, b.width, "width");
    assert_eq!(a.scan_id, b.scan_id, "scan_id");
    assert_eq!(a.row, b.row, "row");
    assert_eq!(a.col, b.col, "col");
    assert_eq!(a.scalars.len(), b.scalars.len(), "scalar count");
    for (x, y) in a.scalars.iter().zip(&b.scalars) {
        assert_eq!(x.name, y.name);
        let bits = |v: &[f32]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&x.values), bits(&y.values), "scalar {}", x.name);
    }
    assert_eq!(a.grid, b.grid, "grid");
}

/// The location of a malformed-input error, panicking (test failure) on any other result.
pub fn location<T: std::fmt::Debug>(r: swath_io::Result<T>) -> swath_io::Location {
    match r {
        Err(swath_io::Error::Malformed { at, .. }) => at,
        other => panic!("expected a Malformed error, got {other:?}"),
    }
}

/// The corner coordinates of every triangle, in order (vertex numbering aside).
pub fn corners(mesh: &TriMesh) -> Vec<[[f32; 3]; 3]> {
    mesh.triangles.iter().map(|t| t.map(|i| mesh.vertices[i as usize])).collect()
}
