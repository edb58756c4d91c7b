//! Vertex neighbours of a triangle mesh in compressed rows (one list per vertex, no
//! duplicates): what Laplacian-type smoothing averages over.

use rayon::prelude::*;
use swath_mesh::TriMesh;

/// `neighbours[offsets[v]..offsets[v + 1]]` are the distinct vertices sharing an edge with `v`.
pub(crate) struct Neighbours {
    pub offsets: Vec<usize>,
    pub neighbours: Vec<u32>,
}

impl Neighbours {
    /// The neighbour lists of `mesh` (indices must be valid; degenerate triangles add nothing
    /// beyond their distinct edges).
    pub fn of(mesh: &TriMesh) -> Self {
        let mut pairs: Vec<(u32, u32)> = mesh
            .triangles
            .par_iter()
            .flat_map_iter(|t| [(t[0], t[1]), (t[1], t[0]), (t[1], t[2]), (t[2], t[1]), (t[2], t[0]), (t[0], t[2])])
            .filter(|(a, b)| a != b)
            .collect();
        pairs.par_sort_unstable();
        pairs.dedup();
        let mut offsets = vec![0usize; mesh.vertices.len() + 1];
        for &(a, _) in &pairs {
            offsets[a as usize + 1] += 1;
        }
        for v in 0..mesh.vertices.len() {
            offsets[v + 1] += offsets[v];
        }
        Self { offsets, neighbours: pairs.into_iter().map(|(_, b)| b).collect() }
    }

    /// The neighbours of vertex `v`.
    pub fn of_vertex(&self, v: usize) -> &[u32] {
        &self.neighbours[self.offsets[v]..self.offsets[v + 1]]
    }
}
