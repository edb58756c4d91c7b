//! Small meshes shared by the unit tests (mm).

use crate::TriMesh;

/// A 300 mm long, 2 mm wide strip leaning 45° in x and y (two triangles sharing the long
/// diagonal), like a tube wall of the steel node.
pub(crate) fn leaning_strip() -> TriMesh {
    let v = |x: f64, y: f64, z: f64| [x as f32, y as f32, z as f32];
    TriMesh {
        vertices: vec![v(0.0, 0.0, 0.0), v(2.0, 0.0, 0.0), v(212.0, 212.0, 0.0), v(210.0, 212.0, 0.0)],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        vertex_normals: None,
    }
}

/// The unit square in z = 0 as two triangles sharing the diagonal (0,0)–(1,1).
pub(crate) fn unit_square() -> TriMesh {
    TriMesh {
        vertices: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        vertex_normals: None,
    }
}
