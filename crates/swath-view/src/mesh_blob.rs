//! A mesh as one little-endian binary blob for the page:
//!
//! | bytes | content |
//! | --- | --- |
//! | 16 | header: `u32` vertices `n`, `u32` triangles `t`, `u32` flags (1 = normals, 2 = colours), `u32` 0 |
//! | 12 `n` | positions, `f32` x y z, mm |
//! | 12 `n` | normals, `f32`, when flag 1 |
//! | 12 `t` | triangles, `u32` vertex indices |
//! | 3 `n`, padded to 4 | colours, `u8` r g b, when flag 2 |

use swath_mesh::TriMesh;

/// Flag: the blob carries vertex normals.
pub const HAS_NORMALS: u32 = 1;
/// Flag: the blob carries vertex colours.
pub const HAS_COLOURS: u32 = 2;

/// Encodes `mesh` (and one colour per vertex when given).
///
/// # Errors
/// A triangle refers past the vertex list, or the normal / colour count is not the vertex count.
pub fn encode(mesh: &TriMesh, colours: Option<&[[u8; 3]]>) -> Result<Vec<u8>, String> {
    let n = mesh.vertices.len();
    if let Some(bad) = mesh.triangles.iter().flatten().find(|&&v| v as usize >= n) {
        return Err(format!("a triangle refers to vertex {bad}, but the mesh has {n} vertices"));
    }
    let normals = mesh.vertex_normals.as_ref().filter(|v| v.len() == n);
    if colours.is_some_and(|c| c.len() != n) {
        return Err(format!("{} colours for {n} vertices", colours.map_or(0, <[_]>::len)));
    }
    let flags = if normals.is_some() { HAS_NORMALS } else { 0 } | if colours.is_some() { HAS_COLOURS } else { 0 };
    let mut out = Vec::with_capacity(16 + 24 * n + 12 * mesh.triangles.len() + 4 * n);
    for word in [n as u32, mesh.triangles.len() as u32, flags, 0] {
        out.extend_from_slice(&word.to_le_bytes());
    }
    push_f32s(&mut out, &mesh.vertices);
    if let Some(normals) = normals {
        push_f32s(&mut out, normals);
    }
    for v in mesh.triangles.iter().flatten() {
        out.extend_from_slice(&v.to_le_bytes());
    }
    if let Some(colours) = colours {
        out.extend(colours.iter().flatten());
        pad4(&mut out);
    }
    Ok(out)
}

/// Appends `values` as little-endian `f32` triples.
pub fn push_f32s(out: &mut Vec<u8>, values: &[[f32; 3]]) {
    for v in values.iter().flatten() {
        out.extend_from_slice(&v.to_le_bytes());
    }
}

/// Pads `out` with zeros to a multiple of 4 bytes.
pub fn pad4(out: &mut Vec<u8>) {
    out.resize(out.len().div_ceil(4) * 4, 0);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_follows_the_table() {
        let mesh = TriMesh { vertices: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 2.0, 0.0]], triangles: vec![[0, 1, 2]], vertex_normals: None };
        let blob = encode(&mesh, Some(&[[255, 0, 0], [0, 255, 0], [0, 0, 255]])).expect("valid mesh");
        assert_eq!(blob.len(), 16 + 36 + 12 + 12);
        assert_eq!(&blob[8..12], &HAS_COLOURS.to_le_bytes());
        assert_eq!(f32::from_le_bytes(blob[16 + 28..16 + 32].try_into().expect("4 bytes")), 2.0);
        assert_eq!(u32::from_le_bytes(blob[16 + 36 + 8..16 + 36 + 12].try_into().expect("4 bytes")), 2);
        assert_eq!(&blob[64..67], &[255, 0, 0]);
    }

    #[test]
    fn bad_triangle_is_an_error() {
        let mesh = TriMesh { vertices: vec![[0.0; 3]], triangles: vec![[0, 0, 5]], vertex_normals: None };
        assert!(encode(&mesh, None).expect_err("index past the end").contains("vertex 5"));
    }
}
