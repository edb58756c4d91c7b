//! The bounding volume hierarchy behind every mesh query: our own, exact in f64 (mm, mesh frame).
//!
//! [`Raycaster`] copies the mesh's f32 vertices into f64 (exactly) and builds its own bounding
//! volume hierarchy (binned surface-area heuristic on the longest centroid axis, ≤ 4 triangle
//! references per leaf, f64 corners stored contiguously in leaf order: 72 bytes per reference).
//! Long or diagonal triangles (tube walls, beam faces: their boxes overlap everything) are first
//! cut into several references with tight boxes by early split clipping (Ernst & Greiner 2007);
//! each reference still tests the whole original triangle. Traversal nodes hold both children's
//! boxes in f32, rounded outwards (one 64-byte line per visit), and every thread reuses one
//! traversal stack. BVH boxes are padded by a relative 1e-9 (then widened to f32) so culling
//! never breaks the watertight ray test ([`crate::raycast`]). All ray–box, ray–triangle and
//! distance maths is f64, so hit distances carry ~1e-12 relative error (well below 1e-6 mm at
//! cell scale). The queries live in [`crate::raycast`] (rays, segments) and [`crate::closest`]
//! (closest points, distances).
//!
//! Why our own: parry3d's `TriMesh` ray–triangle test is f32 and misses 0.2–0.6 % of rays on
//! shared edges, leaving holes in a simulated scan (see `shared/docs/dependencies.md`), and its
//! f32 queries are ~6e-5 mm coarse at 800 mm from the origin.
//!
//! Frames: every coordinate is in the frame of the mesh (for a twin scene, the robot base
//! frame), in millimetres.

use crate::error::{Error, Result};
use crate::primitives::{f32_down, f32_up, half_area, union, Aabb};
use crate::split_clip::split_references;
use crate::TriMesh;
use std::cell::RefCell;

/// Most triangles kept in one BVH leaf.
const LEAF_TRIANGLES: usize = 4;
/// Room reserved in a traversal stack: the tree is at most MEDIAN_DEPTH + 33 levels deep and a
/// depth-first walk holds at most one entry per level plus one (the stack grows if ever needed).
const STACK_DEPTH: usize = 128;

/// One traversal stack entry: an inner node index (count 0) or a leaf's first slot and slot
/// count, with its key (entry t of a ray, or lower bound d² of a closest-point query).
pub(crate) type Entry = (u32, u32, f64);

thread_local! {
    /// Each thread's traversal stack, reused by every query (no zeroing, no allocation per query).
    pub(crate) static STACK: RefCell<Vec<Entry>> = RefCell::new(Vec::with_capacity(STACK_DEPTH));
}

/// One node of the binary tree while it is built: an f64 box (mm, padded outwards) and either
/// two children or a leaf range.
#[derive(Debug, Clone, Copy)]
struct BuildNode {
    lo: [f64; 3],
    hi: [f64; 3],
    /// Leaf: first index into `order`; inner node: index of the left child (right = left + 1).
    first: u32,
    /// Number of triangles for a leaf, 0 for an inner node.
    count: u32,
}

/// One inner node of the traversal tree (64 bytes, one cache line): the boxes of both children
/// in f32 (mm, rounded outwards from the padded f64 boxes, so never smaller) and where each
/// child is. Visiting a node reads one line instead of three.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Node {
    /// `lo[axis][child]`, mm.
    pub(crate) lo: [[f32; 2]; 3],
    /// `hi[axis][child]`, mm.
    pub(crate) hi: [[f32; 2]; 3],
    /// Child c: index of an inner node when `count[c]` is 0, else its first leaf slot.
    pub(crate) child: [u32; 2],
    /// Child c: number of leaf slots, 0 for an inner node.
    pub(crate) count: [u32; 2],
}

/// Ray caster and closest-point oracle over one triangle mesh (mm), BVH-accelerated, f64 throughout.
#[derive(Debug, Clone)]
pub struct Raycaster {
    pub(crate) nodes: Vec<Node>,
    /// Number of mesh triangles (a triangle may own several leaf slots).
    pub(crate) triangles: usize,
    /// Mesh triangle index of every leaf slot.
    pub(crate) order: Vec<u32>,
    /// f64 corners of every leaf slot (72 bytes per triangle, contiguous per leaf).
    pub(crate) corners: Vec<[[f64; 3]; 3]>,
}

impl Raycaster {
    /// Builds the caster. Errors on a mesh without triangles, an out-of-range vertex index, or a
    /// non-finite vertex. Degenerate (zero-area) triangles are accepted and never hit.
    pub fn new(mesh: &TriMesh) -> Result<Self> {
        if mesh.triangles.is_empty() {
            return Err(Error::EmptyMesh { name: "raycast mesh".into(), vertices: mesh.vertices.len() });
        }
        mesh.validate()?;
        if let Some((i, v)) = mesh.vertices.iter().enumerate().find(|(_, v)| v.iter().any(|c| !c.is_finite())) {
            return Err(Error::NonFiniteVertex { vertex: i, coordinate: *v });
        }
        let vertices: Vec<[f64; 3]> = mesh.vertices.iter().map(|v| v.map(f64::from)).collect();
        let triangles = &mesh.triangles;
        let (triangle_of, boxes) = split_references(&vertices, triangles);
        let (tree, order) = build_bvh(&boxes);
        let nodes = flatten(&tree);
        let order: Vec<u32> = order.iter().map(|&r| triangle_of[r as usize]).collect();
        let corners = order.iter().map(|&t| triangles[t as usize].map(|i| vertices[i as usize])).collect();
        Ok(Self { nodes, triangles: triangles.len(), order, corners })
    }

    /// Size of the hierarchy: (triangle references in the leaves after split clipping, nodes).
    pub fn slots(&self) -> (usize, usize) {
        (self.order.len(), self.nodes.len())
    }

    /// Number of triangles of the mesh.
    pub fn triangle_count(&self) -> usize {
        self.triangles
    }
}

/// Builds the BVH over reference boxes: nodes (root first) and the reference order the leaves
/// index into. Splits by the binned surface-area heuristic (Wald 2007) on the longest centroid
/// axis; below `MEDIAN_DEPTH` levels it falls back to median splits so the depth stays bounded.
fn build_bvh(boxes: &[Aabb]) -> (Vec<BuildNode>, Vec<u32>) {
    let centroids: Vec<[f64; 3]> = boxes.iter().map(|(lo, hi)| [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]))).collect();
    let mut order: Vec<u32> = (0..boxes.len() as u32).collect();
    let empty = BuildNode { lo: [0.0; 3], hi: [0.0; 3], first: 0, count: 0 };
    let mut nodes = vec![empty];
    let mut work = vec![(0usize, 0usize, order.len(), 0usize)];
    while let Some((index, start, end, depth)) = work.pop() {
        let (lo, hi) = range_bounds(boxes, &order[start..end]);
        nodes[index] = padded_node(lo, hi, start, end - start);
        if end - start <= LEAF_TRIANGLES {
            continue;
        }
        let Some(mid) = split(boxes, &centroids, &mut order[start..end], depth) else {
            continue; // all centroids coincide: keep one (large) leaf
        };
        let left = nodes.len();
        nodes.extend([empty, empty]);
        nodes[index].first = left as u32;
        nodes[index].count = 0;
        work.push((left, start, start + mid, depth + 1));
        work.push((left + 1, start + mid, end, depth + 1));
    }
    (nodes, order)
}

/// From this depth on the builder uses median splits (so the tree depth ≤ MEDIAN_DEPTH + 33).
const MEDIAN_DEPTH: usize = 60;
/// Bins of the surface-area heuristic.
const SAH_BINS: usize = 16;

/// Reorders `ids` into two non-empty halves and returns the size of the first, or `None` when
/// the centroids cannot be separated.
fn split(boxes: &[Aabb], centroids: &[[f64; 3]], ids: &mut [u32], depth: usize) -> Option<usize> {
    let (clo, chi) = centroid_bounds(centroids, ids);
    let axis = (0..3).fold(0, |best, k| if chi[k] - clo[k] > chi[best] - clo[best] { k } else { best });
    let extent = chi[axis] - clo[axis];
    if extent <= 0.0 {
        return None;
    }
    let bin_of = |id: u32| {
        let c = centroids[id as usize][axis];
        (((c - clo[axis]) / extent * SAH_BINS as f64) as usize).min(SAH_BINS - 1)
    };
    if depth < MEDIAN_DEPTH {
        if let Some(plane) = best_sah_plane(boxes, ids, bin_of) {
            let mid = partition_in_place(ids, |id| bin_of(id) < plane);
            if mid > 0 && mid < ids.len() {
                return Some(mid);
            }
        }
    }
    let mid = ids.len() / 2;
    ids.select_nth_unstable_by(mid, |&x, &y| centroids[x as usize][axis].total_cmp(&centroids[y as usize][axis]));
    Some(mid)
}

/// The bin boundary (1..SAH_BINS) minimising area(left)·n(left) + area(right)·n(right).
fn best_sah_plane(boxes: &[Aabb], ids: &[u32], bin_of: impl Fn(u32) -> usize) -> Option<usize> {
    let none: Aabb = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    let mut bins = [(none, 0usize); SAH_BINS];
    for &id in ids {
        let (bin, n) = &mut bins[bin_of(id)];
        *bin = union(*bin, boxes[id as usize]);
        *n += 1;
    }
    let mut right_cost = [0.0f64; SAH_BINS];
    let (mut acc, mut n) = (none, 0usize);
    for b in (1..SAH_BINS).rev() {
        acc = union(acc, bins[b].0);
        n += bins[b].1;
        right_cost[b] = half_area(acc) * n as f64;
    }
    let (mut acc, mut n) = (none, 0usize);
    let mut best: Option<(usize, f64)> = None;
    for plane in 1..SAH_BINS {
        acc = union(acc, bins[plane - 1].0);
        n += bins[plane - 1].1;
        let cost = half_area(acc) * n as f64 + right_cost[plane];
        if n > 0 && n < ids.len() && best.is_none_or(|(_, c)| cost < c) {
            best = Some((plane, cost));
        }
    }
    best.map(|(plane, _)| plane)
}

/// Moves the ids satisfying `left` to the front; returns how many there are.
fn partition_in_place(ids: &mut [u32], left: impl Fn(u32) -> bool) -> usize {
    let mut mid = 0;
    for i in 0..ids.len() {
        if left(ids[i]) {
            ids.swap(i, mid);
            mid += 1;
        }
    }
    mid
}

fn range_bounds(boxes: &[Aabb], ids: &[u32]) -> Aabb {
    ids.iter().fold(([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]), |(lo, hi), &i| {
        let (blo, bhi) = boxes[i as usize];
        ([0, 1, 2].map(|k| lo[k].min(blo[k])), [0, 1, 2].map(|k| hi[k].max(bhi[k])))
    })
}

fn centroid_bounds(centroids: &[[f64; 3]], ids: &[u32]) -> ([f64; 3], [f64; 3]) {
    ids.iter().fold(([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]), |(lo, hi), &i| {
        let c = centroids[i as usize];
        ([0, 1, 2].map(|k| lo[k].min(c[k])), [0, 1, 2].map(|k| hi[k].max(c[k])))
    })
}

/// A leaf node over `order[first..first + count]`, its box grown by a relative 1e-9 so rays
/// grazing a face are never culled by rounding in the slab test.
fn padded_node(lo: [f64; 3], hi: [f64; 3], first: usize, count: usize) -> BuildNode {
    let scale = lo.iter().chain(hi.iter()).fold(1.0f64, |m, c| m.max(c.abs()));
    let pad = 1e-9 * scale;
    BuildNode { lo: lo.map(|c| c - pad), hi: hi.map(|c| c + pad), first: first as u32, count: count as u32 }
}

/// The traversal tree of a built tree: one [`Node`] per inner node, root first (a lone root
/// leaf becomes a node whose two children are that same leaf).
fn flatten(tree: &[BuildNode]) -> Vec<Node> {
    let mut nodes = Vec::with_capacity(tree.len() / 2 + 1);
    let root = tree[0];
    if root.count > 0 {
        nodes.push(node_of_children(&root, &root, [root.first; 2]));
        return nodes;
    }
    // Inner build node → traversal index, assigned in a depth-first order.
    let mut index_of = vec![u32::MAX; tree.len()];
    let mut work = vec![0usize];
    let mut inner = Vec::new();
    while let Some(b) = work.pop() {
        index_of[b] = inner.len() as u32;
        inner.push(b);
        let left = tree[b].first as usize;
        for c in [left + 1, left] {
            if tree[c].count == 0 {
                work.push(c);
            }
        }
    }
    for &b in &inner {
        let left = tree[b].first as usize;
        let (l, r) = (&tree[left], &tree[left + 1]);
        let at = |n: &BuildNode, i: usize| {
            if n.count > 0 {
                n.first
            } else {
                index_of[i]
            }
        };
        nodes.push(node_of_children(l, r, [at(l, left), at(r, left + 1)]));
    }
    nodes
}

fn node_of_children(l: &BuildNode, r: &BuildNode, child: [u32; 2]) -> Node {
    Node {
        lo: [0, 1, 2].map(|k| [f32_down(l.lo[k]), f32_down(r.lo[k])]),
        hi: [0, 1, 2].map(|k| [f32_up(l.hi[k]), f32_up(r.hi[k])]),
        child,
        count: [l.count, r.count],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empty_mesh_is_an_error() {
        assert!(matches!(Raycaster::new(&TriMesh::default()), Err(Error::EmptyMesh { .. })));
    }
}
