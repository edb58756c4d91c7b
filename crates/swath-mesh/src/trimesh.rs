//! [`TriMesh`]: the one indexed triangle mesh type (f32 vertices, mm) and its index check.

use swath_geom::Iso3;

/// An indexed triangle mesh, positions in mm.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TriMesh {
    /// Vertex positions, mm.
    pub vertices: Vec<[f32; 3]>,
    /// Triangles as indices into `vertices`, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
    /// Optional per-vertex unit normals.
    pub vertex_normals: Option<Vec<[f32; 3]>>,
}

/// A triangle index that points past the vertex list.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("triangle {triangle} refers to vertex {vertex}, but the mesh has {vertices} vertices")]
pub struct BadTriangle {
    /// Index of the triangle.
    pub triangle: usize,
    /// The offending vertex index.
    pub vertex: u32,
    /// Number of vertices.
    pub vertices: usize,
}

impl TriMesh {
    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// Checks that every triangle index refers to an existing vertex.
    pub fn validate(&self) -> Result<(), BadTriangle> {
        let n = self.vertices.len();
        for (t, tri) in self.triangles.iter().enumerate() {
            if let Some(&v) = tri.iter().find(|&&v| v as usize >= n) {
                return Err(BadTriangle { triangle: t, vertex: v, vertices: n });
            }
        }
        Ok(())
    }

    /// Unit normal of triangle `t` (right-hand rule); zero for a degenerate triangle.
    pub fn face_normal(&self, t: usize) -> [f32; 3] {
        let [a, b, c] = self.triangles[t].map(|i| self.vertices[i as usize]);
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        if len > 0.0 {
            n.map(|x| x / len)
        } else {
            [0.0; 3]
        }
    }

    /// Appends `other`, renumbering its triangles.
    pub fn append(&mut self, other: &TriMesh) {
        let base = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.triangles.extend(other.triangles.iter().map(|t| t.map(|i| i + base)));
        self.vertex_normals = None;
    }

    /// The mesh with every vertex mapped through `to_from_mesh` (mm).
    pub fn transformed(&self, to_from_mesh: &Iso3) -> TriMesh {
        let vertices = self
            .vertices
            .iter()
            .map(|v| {
                let p = to_from_mesh * nalgebra_point(v);
                [p.x as f32, p.y as f32, p.z as f32]
            })
            .collect();
        TriMesh { vertices, triangles: self.triangles.clone(), vertex_normals: None }
    }

    /// The mesh without the vertices no triangle uses (order kept, triangles renumbered), and
    /// for each kept vertex its index in `self`. Formats such as STL cannot hold loose points.
    pub fn without_unused_vertices(&self) -> (TriMesh, Vec<u32>) {
        let mut used = vec![false; self.vertices.len()];
        for t in &self.triangles {
            for &v in t {
                if let Some(u) = used.get_mut(v as usize) {
                    *u = true;
                }
            }
        }
        let kept: Vec<u32> = (0..self.vertices.len() as u32).filter(|&v| used[v as usize]).collect();
        let mut new_index = vec![u32::MAX; self.vertices.len()];
        for (new, &old) in kept.iter().enumerate() {
            new_index[old as usize] = new as u32;
        }
        let triangles = self.triangles.iter().map(|t| t.map(|v| new_index.get(v as usize).copied().unwrap_or(u32::MAX))).collect();
        let vertices = kept.iter().map(|&v| self.vertices[v as usize]).collect();
        let vertex_normals = self.vertex_normals.as_ref().map(|n| kept.iter().map(|&v| n[v as usize]).collect());
        (TriMesh { vertices, triangles, vertex_normals }, kept)
    }

    /// Axis-aligned bounds (min, max) of the vertices, or `None` for an empty mesh.
    pub fn bounds(&self) -> Option<([f32; 3], [f32; 3])> {
        let first = *self.vertices.first()?;
        Some(self.vertices.iter().fold((first, first), |(mut lo, mut hi), v| {
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
            (lo, hi)
        }))
    }
}

fn nalgebra_point(v: &[f32; 3]) -> swath_geom::Point3 {
    swath_geom::Point3::new(v[0] as f64, v[1] as f64, v[2] as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_index_is_reported() {
        let m = TriMesh { vertices: vec![[0.0; 3]; 3], triangles: vec![[0, 1, 2], [0, 1, 5]], vertex_normals: None };
        assert_eq!(m.validate(), Err(BadTriangle { triangle: 1, vertex: 5, vertices: 3 }));
    }

    #[test]
    fn unused_vertices_are_dropped_and_triangles_renumbered() {
        let m = TriMesh { vertices: (0..5).map(|i| [i as f32, 0.0, 0.0]).collect(), triangles: vec![[1, 3, 4]], vertex_normals: None };
        let (compact, kept) = m.without_unused_vertices();
        assert_eq!(kept, vec![1, 3, 4]);
        assert_eq!(compact.triangles, vec![[0, 1, 2]]);
        assert_eq!(compact.vertices[1], [3.0, 0.0, 0.0]);
    }

    #[test]
    fn counter_clockwise_triangle_normal_points_up() {
        let m =
            TriMesh { vertices: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], triangles: vec![[0, 1, 2]], vertex_normals: None };
        assert_eq!(m.face_normal(0), [0.0, 0.0, 1.0]);
    }
}
