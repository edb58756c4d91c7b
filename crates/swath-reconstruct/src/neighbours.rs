//! Vertex neighbours of a triangle mesh in compressed rows (one list per vertex, no
//! duplicates): what Laplacian-type smoothing averages over.
//!
//! Built in linear time: every triangle gives each of its corners its two other corners
//! (counted, then scattered into per-vertex runs), each run is sorted and deduplicated in
//! parallel, and the runs are packed.

use rayon::prelude::*;
use swath_mesh::TriMesh;

/// `neighbours[offsets[v]..offsets[v + 1]]` are the distinct vertices sharing an edge with `v`.
pub(crate) struct Neighbours {
    pub offsets: Vec<usize>,
    pub neighbours: Vec<u32>,
}

impl Neighbours {
    /// The neighbour lists of `mesh` (indices must be valid; a triangle's repeated corner adds
    /// nothing).
    pub fn of(mesh: &TriMesh) -> Self {
        let n = mesh.vertices.len();
        let mut start = vec![0usize; n + 1];
        for t in &mesh.triangles {
            for &v in t {
                start[v as usize + 1] += 2;
            }
        }
        for v in 0..n {
            start[v + 1] += start[v];
        }
        let mut fill = start.clone();
        let mut all = vec![u32::MAX; start[n]];
        for t in &mesh.triangles {
            for k in 0..3 {
                let v = t[k] as usize;
                all[fill[v]] = t[(k + 1) % 3];
                all[fill[v] + 1] = t[(k + 2) % 3];
                fill[v] += 2;
            }
        }
        // Sort and deduplicate each run in place; its distinct count comes back.
        let mut runs = Vec::with_capacity(n);
        let mut rest = all.as_mut_slice();
        for v in 0..n {
            let (run, tail) = rest.split_at_mut(start[v + 1] - start[v]);
            runs.push(run);
            rest = tail;
        }
        let counts: Vec<usize> = runs
            .into_par_iter()
            .enumerate()
            .map(|(v, run)| {
                run.sort_unstable();
                let mut k = 0;
                for i in 0..run.len() {
                    if run[i] != v as u32 && (k == 0 || run[i] != run[k - 1]) {
                        run[k] = run[i];
                        k += 1;
                    }
                }
                k
            })
            .collect();
        let mut offsets = vec![0usize; n + 1];
        for v in 0..n {
            offsets[v + 1] = offsets[v] + counts[v];
        }
        let mut neighbours = Vec::with_capacity(offsets[n]);
        for v in 0..n {
            neighbours.extend_from_slice(&all[start[v]..start[v] + counts[v]]);
        }
        Self { offsets, neighbours }
    }

    /// The neighbours of vertex `v`.
    pub fn of_vertex(&self, v: usize) -> &[u32] {
        &self.neighbours[self.offsets[v]..self.offsets[v + 1]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_triangles_share_an_edge() {
        let m = TriMesh { vertices: vec![[0.0; 3]; 5], triangles: vec![[0, 1, 2], [2, 1, 3], [4, 4, 0]], vertex_normals: None };
        let nb = Neighbours::of(&m);
        assert_eq!(nb.of_vertex(0), &[1, 2, 4]);
        assert_eq!(nb.of_vertex(1), &[0, 2, 3]);
        assert_eq!(nb.of_vertex(3), &[1, 2]);
        assert_eq!(nb.of_vertex(4), &[0]);
    }
}
