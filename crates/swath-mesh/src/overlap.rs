//! Box queries over the BVH (mesh frame, mm): every triangle whose leaf box overlaps an
//! axis-aligned query box — the broad phase of a collision check (the caller runs its exact
//! test on the triangles handed to it).

use crate::bvh::{Node, Raycaster};

impl Raycaster {
    /// Calls `visit(triangle, corners)` for every triangle (mesh index, f64 corners in mm) whose
    /// BVH leaf box overlaps the box `lo..hi` (mesh frame, mm), until `visit` returns `false`.
    /// A triangle cut into several references by split clipping may be visited more than once;
    /// the visits are a superset of the triangles that meet the box (never fewer). Returns
    /// `false` when `visit` stopped the walk. A box with a NaN corner visits nothing.
    pub fn for_each_in_box(&self, lo: [f64; 3], hi: [f64; 3], mut visit: impl FnMut(u32, &[[f64; 3]; 3]) -> bool) -> bool {
        if lo.iter().chain(hi.iter()).any(|c| c.is_nan()) {
            return true;
        }
        let mut stack: Vec<(u32, u32)> = vec![(0, 0)];
        while let Some((index, count)) = stack.pop() {
            if count > 0 {
                for slot in index as usize..(index + count) as usize {
                    if !visit(self.order[slot], &self.corners[slot]) {
                        return false;
                    }
                }
                continue;
            }
            let node = &self.nodes[index as usize];
            for c in 0..2 {
                if child_overlaps(node, c, &lo, &hi) {
                    stack.push((node.child[c], node.count[c]));
                }
            }
        }
        true
    }
}

/// Whether child `c` of `node` (its f32 box, rounded outwards) overlaps `lo..hi`.
fn child_overlaps(node: &Node, c: usize, lo: &[f64; 3], hi: &[f64; 3]) -> bool {
    (0..3).all(|k| f64::from(node.lo[k][c]) <= hi[k] && f64::from(node.hi[k][c]) >= lo[k])
}

#[cfg(test)]
mod tests {
    use crate::{Raycaster, TriMesh};

    /// A 10 × 10 grid of unit squares (200 triangles) in z = 0, x, y in 0..10 mm.
    fn grid() -> TriMesh {
        let mut mesh = TriMesh::default();
        for j in 0..=10 {
            for i in 0..=10 {
                mesh.vertices.push([i as f32, j as f32, 0.0]);
            }
        }
        for j in 0..10u32 {
            for i in 0..10u32 {
                let v = j * 11 + i;
                mesh.triangles.push([v, v + 1, v + 12]);
                mesh.triangles.push([v, v + 12, v + 11]);
            }
        }
        mesh
    }

    #[test]
    fn a_box_visits_every_triangle_it_meets_and_a_far_box_none() {
        let mesh = grid();
        let caster = Raycaster::new(&mesh).expect("caster");
        let mut seen = std::collections::BTreeSet::new();
        caster.for_each_in_box([2.5, 2.5, -1.0], [4.5, 3.5, 1.0], |t, _| {
            seen.insert(t);
            true
        });
        // The squares with i in 2..=4 and j in 2..=3 meet the box: 6 squares, 12 triangles.
        for j in 2..=3u32 {
            for i in 2..=4u32 {
                assert!(seen.contains(&(2 * (j * 10 + i))) && seen.contains(&(2 * (j * 10 + i) + 1)), "square {i},{j}");
            }
        }
        assert!(seen.len() < 60, "the walk is culled: {} triangles visited", seen.len());
        let mut far = 0;
        caster.for_each_in_box([2.0, 2.0, 5.0], [3.0, 3.0, 6.0], |_, _| {
            far += 1;
            true
        });
        assert_eq!(far, 0);
        let mut first = 0;
        assert!(!caster.for_each_in_box([0.0; 3], [10.0; 3], |_, _| {
            first += 1;
            false
        }));
        assert_eq!(first, 1);
    }
}
