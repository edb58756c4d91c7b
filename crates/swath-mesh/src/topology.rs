//! Edge topology of a [`TriMesh`]: boundary, non-manifold and inconsistently oriented edges.
//!
//! Every undirected edge is counted by how many triangles use it and in which direction. An
//! edge used once is a boundary edge; twice in opposite directions an interior edge of a
//! consistently oriented surface; twice in the same direction an orientation flip; more than
//! twice a non-manifold edge. A closed (watertight), edge-manifold, oriented mesh has only
//! interior edges.

use rayon::prelude::*;

use crate::TriMesh;

/// Edge counts of a mesh (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Topology {
    /// Distinct undirected edges.
    pub edges: usize,
    /// Edges used by exactly one triangle.
    pub boundary_edges: usize,
    /// Edges used by more than two triangles.
    pub non_manifold_edges: usize,
    /// Edges used by two triangles in the same direction (their normals disagree).
    pub misoriented_edges: usize,
    /// Triangles that repeat a vertex index (not counted in the edges).
    pub degenerate_triangles: usize,
}

impl Topology {
    /// True when no edge is used by more than two triangles.
    pub fn is_edge_manifold(&self) -> bool {
        self.non_manifold_edges == 0
    }

    /// True when every edge shared by two triangles is used in opposite directions.
    pub fn is_consistently_oriented(&self) -> bool {
        self.misoriented_edges == 0
    }

    /// True when the mesh is edge-manifold and has no boundary edge (watertight).
    pub fn is_closed(&self) -> bool {
        self.boundary_edges == 0 && self.is_edge_manifold()
    }
}

/// Counts the edges of `mesh` by use (see [`Topology`]); indices are not checked against the
/// vertex list (see [`TriMesh::validate`]).
pub fn topology(mesh: &TriMesh) -> Topology {
    let degenerate_triangles = mesh.triangles.par_iter().filter(|t| t[0] == t[1] || t[1] == t[2] || t[2] == t[0]).count();
    // (low, high, forward): forward when the triangle walks low → high.
    let mut half: Vec<(u32, u32, bool)> = mesh
        .triangles
        .par_iter()
        .filter(|t| t[0] != t[1] && t[1] != t[2] && t[2] != t[0])
        .flat_map_iter(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])].map(|(a, b)| (a.min(b), a.max(b), a < b)))
        .collect();
    half.par_sort_unstable();
    let mut topo = Topology { degenerate_triangles, ..Topology::default() };
    for group in half.chunk_by(|a, b| a.0 == b.0 && a.1 == b.1) {
        topo.edges += 1;
        match group.len() {
            1 => topo.boundary_edges += 1,
            2 if group[0].2 == group[1].2 => topo.misoriented_edges += 1,
            2 => {}
            _ => topo.non_manifold_edges += 1,
        }
    }
    topo
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mesh(triangles: Vec<[u32; 3]>) -> TriMesh {
        TriMesh { vertices: vec![[0.0; 3]; 5], triangles, vertex_normals: None }
    }

    #[test]
    fn tetrahedron_is_closed_and_oriented() {
        // Outward-facing faces of the tetrahedron 0-1-2-3: every edge twice, opposite ways.
        let t = topology(&mesh(vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [2, 0, 3]]));
        assert_eq!(t, Topology { edges: 6, ..Topology::default() });
        assert!(t.is_closed() && t.is_consistently_oriented());
    }

    #[test]
    fn flipped_face_fan_and_degenerate_are_counted() {
        // Two triangles over edge 0-1 the same way: one misoriented edge, four boundary edges.
        let t = topology(&mesh(vec![[0, 1, 2], [0, 1, 3]]));
        assert_eq!((t.edges, t.boundary_edges, t.misoriented_edges), (5, 4, 1));
        assert!(!t.is_consistently_oriented() && t.is_edge_manifold());
        // Three triangles on edge 0-1: non-manifold.
        let t = topology(&mesh(vec![[0, 1, 2], [1, 0, 3], [0, 1, 4], [2, 2, 3]]));
        assert_eq!((t.non_manifold_edges, t.degenerate_triangles), (1, 1));
        assert!(!t.is_edge_manifold());
    }
}
