//! Crease edges of a [`TriMesh`] and the distance of points to the nearest one.
//!
//! A crease is an edge whose two faces' normals differ by more than an angle, or an edge that is
//! not shared by exactly two faces (a boundary or a non-manifold edge). Vertices are matched by
//! position (to 1e-4 mm), so a mesh whose faces do not share vertex indices (STL) gives the same
//! creases as its welded form. Quality figures of reconstructed surfaces are taken away from the
//! creases of the true scene, where any smooth reconstruction rounds the corner.

use std::collections::HashMap;

use crate::{Raycaster, Result, TriMesh};

/// One face's use of an edge: its two ends and the face's normal.
type EdgeUse = ([f32; 3], [f32; 3], [f32; 3]);

/// The crease edges of `mesh` as segments (mm): edges whose faces differ by more than
/// `angle_deg`, and edges not used by exactly two faces. Degenerate faces are ignored.
pub fn crease_edges(mesh: &TriMesh, angle_deg: f64) -> Vec<[[f32; 3]; 2]> {
    let key = |v: &[f32; 3]| v.map(|x| (f64::from(x) * 1e4).round() as i64);
    let mut edges: HashMap<([i64; 3], [i64; 3]), Vec<EdgeUse>> = HashMap::new();
    for t in 0..mesh.triangles.len() {
        let n = mesh.face_normal(t);
        if n == [0.0; 3] {
            continue;
        }
        let v = mesh.triangles[t].map(|i| mesh.vertices[i as usize]);
        for (a, b) in [(v[0], v[1]), (v[1], v[2]), (v[2], v[0])] {
            let (ka, kb) = (key(&a), key(&b));
            let k = if ka < kb { (ka, kb) } else { (kb, ka) };
            edges.entry(k).or_default().push((a, b, n));
        }
    }
    let cos_limit = angle_deg.to_radians().cos() as f32;
    let mut out: Vec<[[f32; 3]; 2]> = edges
        .values()
        .filter(|uses| {
            uses.len() != 2 || {
                let (n0, n1) = (uses[0].2, uses[1].2);
                n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2] < cos_limit
            }
        })
        .map(|uses| [uses[0].0, uses[0].1])
        .collect();
    out.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    out
}

/// The creases of a mesh, ready for distance queries.
#[derive(Debug)]
pub struct Creases {
    /// The crease segments, mm.
    pub segments: Vec<[[f32; 3]; 2]>,
    /// Each segment as a sliver triangle 1e-3 mm wide, so the exact BVH answers the queries.
    slivers: Option<Raycaster>,
}

/// Width of the sliver triangle standing in for each segment, mm (the distance error bound).
pub const SLIVER_MM: f32 = 1e-3;

impl Creases {
    /// The creases of `mesh` at `angle_deg` (see [`crease_edges`]).
    pub fn new(mesh: &TriMesh, angle_deg: f64) -> Result<Self> {
        Self::from_segments(crease_edges(mesh, angle_deg))
    }

    /// Creases from segments (e.g. the creases of several part meshes put together).
    pub fn from_segments(segments: Vec<[[f32; 3]; 2]>) -> Result<Self> {
        if segments.is_empty() {
            return Ok(Self { segments, slivers: None });
        }
        let mut thin = TriMesh::default();
        for [a, b] in &segments {
            let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            // Any direction across the segment.
            let axis = if u[0].abs() < u[1].abs().max(u[2].abs()) { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
            let c = [u[1] * axis[2] - u[2] * axis[1], u[2] * axis[0] - u[0] * axis[2], u[0] * axis[1] - u[1] * axis[0]];
            let len = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt().max(f32::MIN_POSITIVE);
            let tip = [0, 1, 2].map(|k| a[k] + SLIVER_MM * c[k] / len);
            let base = thin.vertices.len() as u32;
            thin.vertices.extend([*a, *b, tip]);
            thin.triangles.push([base, base + 1, base + 2]);
        }
        Ok(Self { segments, slivers: Some(Raycaster::new(&thin)?) })
    }

    /// Distance of each point to the nearest crease, mm (within [`SLIVER_MM`]; infinite when
    /// there is no crease; NaN for a non-finite point).
    pub fn distances(&self, points: &[[f32; 3]]) -> Vec<f32> {
        match &self.slivers {
            Some(s) => crate::distances_to_surface(s, points),
            None => points.iter().map(|p| if p.iter().all(|x| x.is_finite()) { f32::INFINITY } else { f32::NAN }).collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit cube as 12 triangles without shared vertices (as an STL holds it).
    fn cube_soup() -> TriMesh {
        let c = |i: u32| [(i & 1) as f32, ((i >> 1) & 1) as f32, ((i >> 2) & 1) as f32];
        let faces = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
        let mut m = TriMesh::default();
        for f in faces {
            for t in [[f[0], f[1], f[2]], [f[0], f[2], f[3]]] {
                let base = m.vertices.len() as u32;
                m.vertices.extend(t.map(c));
                m.triangles.push([base, base + 1, base + 2]);
            }
        }
        m
    }

    #[test]
    fn cube_has_its_twelve_edges_as_creases_and_no_diagonals() {
        let creases = crease_edges(&cube_soup(), 20.0);
        assert_eq!(creases.len(), 12);
        for [a, b] in &creases {
            let d: f32 = (0..3).map(|k| (a[k] - b[k]).abs()).sum();
            assert!((d - 1.0).abs() < 1e-6, "an axis edge, not a face diagonal: {a:?} {b:?}");
        }
    }

    #[test]
    fn distances_to_the_nearest_crease() {
        let c = Creases::new(&cube_soup(), 20.0).expect("creases");
        let d = c.distances(&[[0.5, 0.5, 1.0], [0.5, 0.0, 0.0], [0.5, 0.5, 0.5], [f32::NAN, 0.0, 0.0]]);
        assert!((d[0] - 0.5).abs() < 2e-3, "{d:?}");
        assert!(d[1] < 2e-3, "{d:?}");
        assert!((d[2] - 0.5f32.sqrt()).abs() < 2e-3, "{d:?}");
        assert!(d[3].is_nan());
    }

    #[test]
    fn open_square_has_boundary_creases_only() {
        let m = TriMesh {
            vertices: vec![[0.0; 3], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            vertex_normals: None,
        };
        assert_eq!(crease_edges(&m, 20.0).len(), 4);
        assert!(Creases::from_segments(vec![]).expect("empty").distances(&[[0.0; 3]])[0].is_infinite());
    }
}
