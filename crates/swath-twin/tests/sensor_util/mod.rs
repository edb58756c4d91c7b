//! Test helpers shared by the sensor, motion and sweep tests: hand-built box meshes and
//! orientations, independent of the crate's own scene primitives.
#![allow(dead_code)]

use swath_geom::{Iso3, UnitQuat, Vector3};
use swath_mesh::TriMesh;

/// An axis-aligned box `lo..hi` (mm), 12 triangles, counter-clockwise seen from outside.
pub fn aabox(lo: [f64; 3], hi: [f64; 3]) -> TriMesh {
    let corner = |i: usize| [0, 1, 2].map(|k| if (i >> k) & 1 == 1 { hi[k] as f32 } else { lo[k] as f32 });
    let vertices: Vec<[f32; 3]> = (0..8).map(corner).collect();
    // Each face: four corner indices in cyclic order, then fixed up to face outwards.
    let faces = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
    let center = [0, 1, 2].map(|k| ((lo[k] + hi[k]) / 2.0) as f32);
    let mut triangles = Vec::new();
    for f in faces {
        for tri in [[f[0], f[1], f[2]], [f[0], f[2], f[3]]] {
            let [a, b, c] = tri.map(|i| vertices[i as usize]);
            let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
            let n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
            let out = [a[0] - center[0], a[1] - center[1], a[2] - center[2]];
            let outward = n[0] * out[0] + n[1] * out[1] + n[2] * out[2] > 0.0;
            triangles.push(if outward { tri } else { [tri[0], tri[2], tri[1]] });
        }
    }
    TriMesh { vertices, triangles, vertex_normals: None }
}

/// Several boxes as one mesh.
pub fn boxes(list: &[([f64; 3], [f64; 3])]) -> TriMesh {
    let mut mesh = TriMesh::default();
    for (lo, hi) in list {
        mesh.append(&aabox(*lo, *hi));
    }
    mesh
}

/// A sensor at `position` (mm) looking straight down (−Z), laser line along world +X.
pub fn looking_down_at(position: [f64; 3]) -> Iso3 {
    let rotation = UnitQuat::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    Iso3::from_parts(Vector3::from(position).into(), rotation)
}
