//! Watertight f64 ray casting and closest-point queries over one triangle mesh (mm).
//!
//! [`Raycaster`] copies the mesh's f32 vertices into f64 (exactly) and builds its own bounding
//! volume hierarchy (binned surface-area heuristic on the longest centroid axis, ≤ 4 triangle
//! references per leaf, f64 corners stored contiguously in leaf order: 72 bytes per reference).
//! Long or diagonal triangles (tube walls, beam faces: their boxes overlap everything) are first
//! cut into several references with tight boxes by early split clipping (Ernst & Greiner,
//! "Early Split Clipping for Bounding Volume Hierarchies", 2007); each reference still tests
//! the whole original triangle. Traversal nodes hold both children's boxes in f32, rounded
//! outwards (one 64-byte line per visit), and every thread reuses one traversal stack.
//! Triangles are intersected with the watertight test of Woop, Benthin & Wald, "Watertight
//! Ray/Triangle Intersection", JCGT 2(1), 2013: the edge functions of a shared edge are computed
//! from the same operands in both neighbours, so a ray landing exactly on an edge or vertex hits
//! at least one of them — a simulated scanner gets no holes along mesh edges (given that the
//! neighbours share bit-identical edge vertices; T-junctions are real geometric cracks). BVH
//! boxes are padded by a relative 1e-9 (then widened to f32) so culling never breaks that
//! guarantee. All ray–box, ray–triangle and distance maths is f64,
//! so hit distances carry ~1e-12 relative error (well below 1e-6 mm at cell scale).
//!
//! parry3d's `TriMesh` is not used: its ray–triangle test is f32 and misses 0.2–0.6 % of rays on
//! shared edges (see `shared/docs/dependencies.md`), and its f32 queries are ~6e-5 mm coarse at
//! 800 mm from the origin.
//!
//! Frames: every coordinate is in the frame of the mesh (for a [`crate::scene::Scene`], the
//! robot base frame), in millimetres.

use crate::error::{Error, Result};
use std::cell::RefCell;
use std::cmp::Ordering;
use swath_mesh::TriMesh;

/// Most triangles kept in one BVH leaf.
const LEAF_TRIANGLES: usize = 4;
/// Room reserved in a traversal stack: the tree is at most MEDIAN_DEPTH + 33 levels deep and a
/// depth-first walk holds at most one entry per level plus one (the stack grows if ever needed).
const STACK_DEPTH: usize = 128;

/// One traversal stack entry: an inner node index (count 0) or a leaf's first slot and slot
/// count, with its key (entry t of a ray, or lower bound d² of a closest-point query).
type Entry = (u32, u32, f64);

thread_local! {
    /// Each thread's traversal stack, reused by every query (no zeroing, no allocation per query).
    static STACK: RefCell<Vec<Entry>> = RefCell::new(Vec::with_capacity(STACK_DEPTH));
}

/// The first intersection of a ray with the mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Distance from the ray origin to the hit point along the (unit) ray, mm.
    pub distance_mm: f64,
    /// Hit point, mesh frame, mm.
    pub point: [f64; 3],
    /// Unit geometric face normal, turned to face against the ray (dot(normal, dir) ≤ 0).
    pub normal: [f64; 3],
    /// Index of the hit triangle in the mesh's `triangles`.
    pub triangle: u32,
}

/// The point of the mesh surface closest to a query point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Closest {
    /// Unsigned distance from the query point to the surface, mm.
    pub distance_mm: f64,
    /// The closest surface point, mesh frame, mm.
    pub point: [f64; 3],
    /// Index of the triangle that holds it.
    pub triangle: u32,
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
struct Node {
    /// `lo[axis][child]`, mm.
    lo: [[f32; 2]; 3],
    /// `hi[axis][child]`, mm.
    hi: [[f32; 2]; 3],
    /// Child c: index of an inner node when `count[c]` is 0, else its first leaf slot.
    child: [u32; 2],
    /// Child c: number of leaf slots, 0 for an inner node.
    count: [u32; 2],
}

/// Ray caster and closest-point oracle over one triangle mesh (mm), BVH-accelerated, f64 throughout.
#[derive(Debug, Clone)]
pub struct Raycaster {
    nodes: Vec<Node>,
    /// Number of mesh triangles (a triangle may own several leaf slots).
    triangles: usize,
    /// Mesh triangle index of every leaf slot.
    order: Vec<u32>,
    /// f64 corners of every leaf slot (72 bytes per triangle, contiguous per leaf).
    corners: Vec<[[f64; 3]; 3]>,
}

/// A ray prepared for the watertight test (Woop et al. 2013, section 3).
struct PreparedRay {
    origin: [f64; 3],
    dir: [f64; 3],
    inv_dir: [f64; 3],
    kx: usize,
    ky: usize,
    kz: usize,
    shear: [f64; 3],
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

    /// First hit along `origin + t·dir`, 0 < t ≤ `max_mm` (mesh frame, mm). `dir` should be unit;
    /// it is normalised here so `distance_mm` is always in mm. `None` for a miss or a zero /
    /// non-finite direction.
    pub fn cast(&self, origin: [f64; 3], dir: [f64; 3], max_mm: f64) -> Option<Hit> {
        let ray = PreparedRay::new(origin, dir)?;
        let (t, slot) = self.first_hit(&ray, 0.0, max_mm, false)?;
        Some(self.hit_record(&ray, t, slot))
    }

    /// True when the open segment from `from` to `to` (mm) crosses the mesh, ignoring hits within
    /// `eps_mm` of either end (so a segment from a surface point towards a camera or laser does
    /// not see its own surface).
    pub fn segment_blocked(&self, from: [f64; 3], to: [f64; 3], eps_mm: f64) -> bool {
        let delta = sub(to, from);
        let length = norm(delta);
        if length.partial_cmp(&(2.0 * eps_mm)) != Some(Ordering::Greater) {
            return false;
        }
        let Some(ray) = PreparedRay::new(from, delta) else {
            return false;
        };
        self.first_hit(&ray, eps_mm, length - eps_mm, true).is_some()
    }

    /// The closest point of the surface to `point` (mm), or `None` for a non-finite point.
    pub fn closest_point(&self, point: [f64; 3]) -> Option<Closest> {
        if point.iter().any(|c| !c.is_finite()) {
            return None;
        }
        self.closest_from(point, None).map(|(closest, _)| closest)
    }

    /// Unsigned distances (mm) from a run of query points (mesh frame, mm) to the surface,
    /// written to `out` (NaN for a point with a non-finite coordinate; `out` shorter than
    /// `points` fills only its length). Faster than one [`Self::closest_point`] per point when
    /// consecutive points are close together (scan order): each search starts from the
    /// previous point's closest triangle as an upper bound. The result of a point does not
    /// depend on that start except in the last bits of exact ties.
    pub fn closest_distances(&self, points: &[[f32; 3]], out: &mut [f32]) {
        let mut previous = None;
        for (p, d) in points.iter().zip(out.iter_mut()) {
            let point = p.map(f64::from);
            if point.iter().any(|c| !c.is_finite()) {
                *d = f32::NAN;
                continue;
            }
            match self.closest_from(point, previous) {
                Some((closest, slot)) => {
                    *d = closest.distance_mm as f32;
                    previous = Some(slot);
                }
                None => *d = f32::NAN,
            }
        }
    }

    /// Closest point to a finite `point` and its leaf slot; the search starts with the
    /// distance to leaf slot `start` (if any) as its bound.
    fn closest_from(&self, point: [f64; 3], start: Option<usize>) -> Option<(Closest, usize)> {
        let mut best_d2 = f64::INFINITY;
        let mut best = None;
        if let Some(slot) = start {
            let [a, b, c] = self.corners[slot];
            let q = closest_on_triangle(point, a, b, c);
            best_d2 = norm2(sub(q, point));
            best = Some((q, slot));
        }
        STACK.with_borrow_mut(|stack| {
            stack.clear();
            stack.push((0, 0, 0.0));
            while let Some((index, count, lower_d2)) = stack.pop() {
                if lower_d2 > best_d2 {
                    continue;
                }
                if count > 0 {
                    for slot in index as usize..(index + count) as usize {
                        let [a, b, c] = self.corners[slot];
                        let q = closest_on_triangle(point, a, b, c);
                        let d2 = norm2(sub(q, point));
                        if d2 < best_d2 {
                            best_d2 = d2;
                            best = Some((q, slot));
                        }
                    }
                    continue;
                }
                let node = &self.nodes[index as usize];
                let d2 = box_distance2(node, point);
                let near = usize::from(d2[1] < d2[0]);
                for c in [1 - near, near] {
                    if d2[c] <= best_d2 {
                        stack.push((node.child[c], node.count[c], d2[c]));
                    }
                }
            }
        });
        best.map(|(q, slot)| {
            let closest = Closest { distance_mm: best_d2.sqrt(), point: q, triangle: self.order[slot] };
            (closest, slot)
        })
    }

    /// Nearest (or, with `any`, the first found) hit with `t_min < t ≤ t_max`: (t, leaf slot).
    fn first_hit(&self, ray: &PreparedRay, t_min: f64, t_max: f64, any: bool) -> Option<(f64, u32)> {
        if t_max.partial_cmp(&t_min) != Some(Ordering::Greater) {
            return None;
        }
        let mut best_t = t_max;
        let mut best = None;
        STACK.with_borrow_mut(|stack| {
            stack.clear();
            stack.push((0, 0, t_min));
            while let Some((index, count, t_enter)) = stack.pop() {
                if t_enter > best_t {
                    continue; // a nearer hit was found after this entry was queued
                }
                if count > 0 {
                    for slot in index as usize..(index + count) as usize {
                        if let Some(t) = ray.intersect(self.corners[slot], t_min, best_t) {
                            best_t = t;
                            best = Some((t, slot as u32));
                            if any {
                                return;
                            }
                        }
                    }
                    continue;
                }
                let node = &self.nodes[index as usize];
                let t = ray.enter_children(node, t_min, best_t);
                let near = usize::from(t[1] < t[0]);
                for c in [1 - near, near] {
                    if t[c].is_finite() {
                        stack.push((node.child[c], node.count[c], t[c]));
                    }
                }
            }
        });
        best
    }

    fn hit_record(&self, ray: &PreparedRay, t: f64, slot: u32) -> Hit {
        let [a, b, c] = self.corners[slot as usize];
        let mut normal = normalized(cross(sub(b, a), sub(c, a))).unwrap_or([0.0; 3]);
        if dot(normal, ray.dir) > 0.0 {
            normal = normal.map(|x| -x);
        }
        let point = [0, 1, 2].map(|k| ray.origin[k] + t * ray.dir[k]);
        Hit { distance_mm: t, point, normal, triangle: self.order[slot as usize] }
    }
}

impl PreparedRay {
    /// Normalises `dir` and precomputes the shear of Woop et al.; `None` for a zero/non-finite ray.
    fn new(origin: [f64; 3], dir: [f64; 3]) -> Option<Self> {
        if origin.iter().any(|c| !c.is_finite()) {
            return None;
        }
        let dir = normalized(dir)?;
        let kz = (0..3).fold(0, |best, k| if dir[k].abs() > dir[best].abs() { k } else { best });
        let (mut kx, mut ky) = ((kz + 1) % 3, (kz + 2) % 3);
        if dir[kz] < 0.0 {
            std::mem::swap(&mut kx, &mut ky);
        }
        let shear = [dir[kx] / dir[kz], dir[ky] / dir[kz], 1.0 / dir[kz]];
        Some(Self {
            origin,
            dir,
            // A zero component gets f64::MAX instead of ∞, so (bound − origin)·inv is never
            // 0·∞ = NaN: a ray lying in a slab plane counts as inside it (conservative).
            inv_dir: dir.map(|d| if d == 0.0 { f64::MAX } else { 1.0 / d }),
            kx,
            ky,
            kz,
            shear,
        })
    }

    /// Watertight ray–triangle test; the hit parameter t in (t_min, t_max], or `None`.
    #[inline(always)]
    fn intersect(&self, [a, b, c]: [[f64; 3]; 3], t_min: f64, t_max: f64) -> Option<f64> {
        let [sx, sy, sz] = self.shear;
        let (a, b, c) = (sub(a, self.origin), sub(b, self.origin), sub(c, self.origin));
        let (kx, ky, kz) = (self.kx, self.ky, self.kz);
        let (ax, ay) = (a[kx] - sx * a[kz], a[ky] - sy * a[kz]);
        let (bx, by) = (b[kx] - sx * b[kz], b[ky] - sy * b[kz]);
        let (cx, cy) = (c[kx] - sx * c[kz], c[ky] - sy * c[kz]);
        let u = cx * by - cy * bx;
        let v = ax * cy - ay * cx;
        let w = bx * ay - by * ax;
        if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
            return None;
        }
        let det = u + v + w;
        if det == 0.0 {
            return None;
        }
        let t_scaled = u * sz * a[kz] + v * sz * b[kz] + w * sz * c[kz];
        let t = t_scaled / det;
        (t > t_min && t <= t_max).then_some(t)
    }

    /// Entry parameters of the ray into both child boxes of a node within [t_min, t_max]
    /// (+∞ for a miss). The f32 corners widen exactly to f64, so the test is as tight as f64.
    #[inline(always)]
    fn enter_children(&self, node: &Node, t_min: f64, t_max: f64) -> [f64; 2] {
        let (mut enter, mut exit) = ([t_min; 2], [t_max; 2]);
        for k in 0..3 {
            let (o, inv) = (self.origin[k], self.inv_dir[k]);
            for c in 0..2 {
                let t1 = (f64::from(node.lo[k][c]) - o) * inv;
                let t2 = (f64::from(node.hi[k][c]) - o) * inv;
                let (near, far) = if t1 < t2 { (t1, t2) } else { (t2, t1) };
                enter[c] = if near > enter[c] { near } else { enter[c] };
                exit[c] = if far < exit[c] { far } else { exit[c] };
            }
        }
        [0, 1].map(|c| if enter[c] <= exit[c] { enter[c] } else { f64::INFINITY })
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

/// Deepest recursive halving of one triangle's box (at most 2^8 references per triangle).
const MAX_SPLIT_DEPTH: u32 = 8;
/// Pieces whose box is shorter than the mesh's box diagonal over this are not halved further.
const MIN_SPLIT_FRACTION: f64 = 16.0;
/// A halving is kept when the two halves' boxes have at most this fraction of the parent box's
/// surface area (long or diagonal triangles gain; compact or flat ones are left whole).
const SPLIT_GAIN: f64 = 0.7;

/// Early split clipping (Ernst & Greiner 2007): every triangle becomes one or more references,
/// each with the bounding box of the part of the triangle inside one cell of a recursive
/// halving of its box. A long or diagonal triangle (tube walls, beam faces) thus no longer
/// inflates every BVH node it lands in. The leaves still test the whole original triangle, and
/// every point of a triangle lies in one of its reference boxes, so the watertight guarantee
/// and exact distances are untouched. Returns the triangle of every reference and its box (mm).
fn split_references(vertices: &[[f64; 3]], triangles: &[[u32; 3]]) -> (Vec<u32>, Vec<Aabb>) {
    // At most twice the references of the unsplit mesh (or 2^18 more for small meshes).
    let mut extra_budget = triangles.len().max(1 << 18);
    let mut triangle_of = Vec::with_capacity(triangles.len());
    let mut boxes = Vec::with_capacity(triangles.len());
    let (lo, hi) = polygon_bounds(vertices);
    let min_extent = norm(sub(hi, lo)) / MIN_SPLIT_FRACTION;
    let mut work: Vec<(Vec<[f64; 3]>, u32)> = Vec::new();
    for (index, t) in triangles.iter().enumerate() {
        work.push((t.map(|i| vertices[i as usize]).to_vec(), 0));
        while let Some((polygon, depth)) = work.pop() {
            let bounds = polygon_bounds(&polygon);
            let halves = (depth < MAX_SPLIT_DEPTH && extra_budget > 0).then(|| halve(&polygon, bounds, min_extent)).flatten();
            match halves {
                Some((left, right)) => {
                    extra_budget -= 1;
                    work.push((right, depth + 1));
                    work.push((left, depth + 1));
                }
                None => {
                    triangle_of.push(index as u32);
                    boxes.push(bounds);
                }
            }
        }
    }
    (triangle_of, boxes)
}

/// A convex planar polygon's corners, mm.
type Polygon = Vec<[f64; 3]>;

/// Cuts a convex polygon (mm) at the middle of its box's longest axis when that axis is at
/// least `min_extent` mm long and the cut pays (see [`SPLIT_GAIN`]); `None` keeps it whole.
fn halve(polygon: &[[f64; 3]], bounds: Aabb, min_extent: f64) -> Option<(Polygon, Polygon)> {
    let (lo, hi) = bounds;
    let axis = (0..3).fold(0, |best, k| if hi[k] - lo[k] > hi[best] - lo[best] { k } else { best });
    if hi[axis] - lo[axis] < min_extent {
        return None;
    }
    let plane = 0.5 * (lo[axis] + hi[axis]);
    if !(plane > lo[axis] && plane < hi[axis]) {
        return None;
    }
    let left = clip(polygon, axis, plane, 1.0);
    let right = clip(polygon, axis, plane, -1.0);
    if left.is_empty() || right.is_empty() {
        return None;
    }
    let children = half_area(polygon_bounds(&left)) + half_area(polygon_bounds(&right));
    (children < SPLIT_GAIN * half_area(bounds)).then_some((left, right))
}

/// Sutherland–Hodgman: the part of a convex polygon with `side·(p[axis] − plane) ≤ 0` (mm);
/// `side = 1` keeps the low side, `−1` the high side. Points on the plane belong to both.
fn clip(polygon: &[[f64; 3]], axis: usize, plane: f64, side: f64) -> Vec<[f64; 3]> {
    let mut out = Vec::with_capacity(polygon.len() + 1);
    for (i, &a) in polygon.iter().enumerate() {
        let b = polygon[(i + 1) % polygon.len()];
        let (da, db) = (side * (a[axis] - plane), side * (b[axis] - plane));
        if da <= 0.0 {
            out.push(a);
        }
        if (da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0) {
            let f = da / (da - db);
            let mut p = [0, 1, 2].map(|k| a[k] + f * (b[k] - a[k]));
            p[axis] = plane;
            out.push(p);
        }
    }
    out
}

/// Bounding box of a polygon's corners, mm.
fn polygon_bounds(polygon: &[[f64; 3]]) -> Aabb {
    polygon.iter().fold(([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]), |(lo, hi), p| {
        ([0, 1, 2].map(|k| lo[k].min(p[k])), [0, 1, 2].map(|k| hi[k].max(p[k])))
    })
}

/// An axis-aligned box (min, max), mm.
type Aabb = ([f64; 3], [f64; 3]);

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

fn union(a: Aabb, b: Aabb) -> Aabb {
    ([0, 1, 2].map(|k| a.0[k].min(b.0[k])), [0, 1, 2].map(|k| a.1[k].max(b.1[k])))
}

/// Half the surface area of a box (0 for an empty one), mm².
fn half_area((lo, hi): Aabb) -> f64 {
    let d = [0, 1, 2].map(|k| (hi[k] - lo[k]).max(0.0));
    d[0] * d[1] + d[1] * d[2] + d[2] * d[0]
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

/// Squared distances from a point to both child boxes of a node (0 inside), mm².
#[inline(always)]
fn box_distance2(node: &Node, p: [f64; 3]) -> [f64; 2] {
    let mut d2 = [0.0; 2];
    for (k, &pk) in p.iter().enumerate() {
        for (c, d2) in d2.iter_mut().enumerate() {
            let below = f64::from(node.lo[k][c]) - pk;
            let above = pk - f64::from(node.hi[k][c]);
            let gap = below.max(above).max(0.0);
            *d2 += gap * gap;
        }
    }
    d2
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

/// The largest f32 ≤ x.
fn f32_down(x: f64) -> f32 {
    let f = x as f32;
    if f64::from(f) > x {
        f.next_down()
    } else {
        f
    }
}

/// The smallest f32 ≥ x.
fn f32_up(x: f64) -> f32 {
    let f = x as f32;
    if f64::from(f) < x {
        f.next_up()
    } else {
        f
    }
}

/// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, §5.1.5).
#[inline(always)]
fn closest_on_triangle(p: [f64; 3], a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [f64; 3] {
    let (ab, ac, ap) = (sub(b, a), sub(c, a), sub(p, a));
    let (d1, d2) = (dot(ab, ap), dot(ac, ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = sub(p, b);
    let (d3, d4) = (dot(ab, bp), dot(ac, bp));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return along(a, ab, d1 / (d1 - d3));
    }
    let cp = sub(p, c);
    let (d5, d6) = (dot(ab, cp), dot(ac, cp));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return along(a, ac, d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return along(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = va + vb + vc;
    if denom == 0.0 {
        return a; // degenerate triangle whose regions all failed: any corner is a valid bound
    }
    let (v, w) = (vb / denom, vc / denom);
    [0, 1, 2].map(|k| a[k] + ab[k] * v + ac[k] * w)
}

fn along(origin: [f64; 3], dir: [f64; 3], t: f64) -> [f64; 3] {
    [0, 1, 2].map(|k| origin[k] + dir[k] * t)
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn norm2(a: [f64; 3]) -> f64 {
    dot(a, a)
}

fn norm(a: [f64; 3]) -> f64 {
    norm2(a).sqrt()
}

/// `a / |a|`, or `None` for a zero or non-finite vector.
fn normalized(a: [f64; 3]) -> Option<[f64; 3]> {
    let n = norm(a);
    (n > 0.0 && n.is_finite()).then(|| a.map(|x| x / n))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn unit_square() -> TriMesh {
        TriMesh {
            vertices: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            vertex_normals: None,
        }
    }

    #[test]
    fn empty_mesh_is_an_error() {
        assert!(matches!(Raycaster::new(&TriMesh::default()), Err(Error::EmptyMesh { .. })));
    }

    #[test]
    fn ray_on_the_diagonal_edge_hits() {
        let caster = Raycaster::new(&unit_square()).expect("valid mesh");
        let hit = caster.cast([0.5, 0.5, 3.0], [0.0, 0.0, -1.0], 10.0).expect("diagonal edge is hit");
        assert_eq!(hit.distance_mm, 3.0);
        assert_eq!(hit.normal, [0.0, 0.0, 1.0]);
    }

    #[test]
    fn closest_point_regions() {
        let (a, b, c) = ([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
        assert_eq!(closest_on_triangle([-1.0, -1.0, 5.0], a, b, c), a);
        assert_eq!(closest_on_triangle([1.0, -3.0, 0.0], a, b, c), [1.0, 0.0, 0.0]);
        assert_eq!(closest_on_triangle([2.0, 2.0, 0.0], a, b, c), [1.0, 1.0, 0.0]);
        assert_eq!(closest_on_triangle([0.5, 0.5, -4.0], a, b, c), [0.5, 0.5, 0.0]);
    }

    /// Twice the area of a planar polygon lying in z = const (shoelace formula), mm².
    fn shoelace2(polygon: &[[f64; 3]]) -> f64 {
        (0..polygon.len())
            .map(|i| {
                let (a, b) = (polygon[i], polygon[(i + 1) % polygon.len()]);
                a[0] * b[1] - b[0] * a[1]
            })
            .sum::<f64>()
            .abs()
    }

    #[test]
    fn clipping_at_a_plane_splits_the_area() {
        let triangle = [[0.0, 0.0, 0.0], [4.0, 0.0, 0.0], [0.0, 4.0, 0.0]];
        let low = clip(&triangle, 0, 2.0, 1.0);
        let high = clip(&triangle, 0, 2.0, -1.0);
        // Area 8 = a trapezoid of 6 left of x = 2 plus the corner triangle (2,0)(4,0)(2,2) of 2.
        assert!((shoelace2(&low) - 12.0).abs() < 1e-12);
        assert!((shoelace2(&high) - 4.0).abs() < 1e-12);
        assert!(low.iter().all(|p| p[0] <= 2.0));
        assert!(high.iter().all(|p| p[0] >= 2.0));
    }

    #[test]
    fn f32_rounding_is_outwards() {
        for x in [0.1, -0.1, 800.000_000_1, -123.456_789_012, 1e-30, 0.0] {
            assert!(f64::from(f32_down(x)) <= x, "{x}");
            assert!(f64::from(f32_up(x)) >= x, "{x}");
            assert!((f64::from(f32_up(x)) - f64::from(f32_down(x))).abs() <= 1e-4 * x.abs());
        }
    }

    /// A 300 mm long, 2 mm wide strip leaning 45° in x and y (two triangles sharing the long
    /// diagonal), like a tube wall of the steel node.
    fn leaning_strip() -> TriMesh {
        let v = |x: f64, y: f64, z: f64| [x as f32, y as f32, z as f32];
        TriMesh {
            vertices: vec![v(0.0, 0.0, 0.0), v(2.0, 0.0, 0.0), v(212.0, 212.0, 0.0), v(210.0, 212.0, 0.0)],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            vertex_normals: None,
        }
    }

    #[test]
    fn a_long_diagonal_triangle_is_split_and_its_pieces_cover_it() {
        let mesh = leaning_strip();
        let vertices: Vec<[f64; 3]> = mesh.vertices.iter().map(|v| v.map(f64::from)).collect();
        let (triangle_of, boxes) = split_references(&vertices, &mesh.triangles);
        assert!(triangle_of.len() > 2 * 4, "only {} references", triangle_of.len());
        let whole = polygon_bounds(&vertices);
        let pieces: f64 = boxes.iter().map(|&b| half_area(b)).sum();
        assert!(pieces < 0.5 * 2.0 * half_area(whole));
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for _ in 0..2000 {
            let t = rng.random_range(0..2usize);
            let [a, b, c] = mesh.triangles[t].map(|i| vertices[i as usize]);
            let (mut u, mut v) = (rng.random::<f64>(), rng.random::<f64>());
            if u + v > 1.0 {
                (u, v) = (1.0 - u, 1.0 - v);
            }
            let p = [0, 1, 2].map(|k| a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]));
            let inside = |(lo, hi): &Aabb| (0..3).all(|k| p[k] >= lo[k] - 1e-9 && p[k] <= hi[k] + 1e-9);
            assert!(
                triangle_of.iter().zip(&boxes).any(|(&o, b)| o as usize == t && inside(b)),
                "point {p:?} of triangle {t} is in none of its pieces"
            );
        }
    }

    #[test]
    fn rays_along_the_shared_diagonal_of_a_split_strip_all_hit() {
        let caster = Raycaster::new(&leaning_strip()).expect("valid mesh");
        // Points on the shared edge (0,0)–(212,212), exactly representable: x = y = k/8.
        for k in 0..=1696 {
            let x = f64::from(k) / 8.0;
            let hit =
                caster.cast([x, x, 50.0], [0.0, 0.0, -1.0], 100.0).unwrap_or_else(|| panic!("ray at x = y = {x} missed the shared edge"));
            assert_eq!(hit.distance_mm, 50.0);
        }
        // At height y the strip spans x ∈ [w, w + 2] with w = y·210/212: points inside it hit,
        // points 0.5 mm beyond either long edge miss.
        for k in 1..212 {
            let y = f64::from(k);
            let w = y * 210.0 / 212.0;
            for (x, inside) in [(w + 0.3, true), (w + 1.7, true), (w - 0.5, false), (w + 2.5, false)] {
                let hit = caster.cast([x, y, 5.0], [0.0, 0.0, -1.0], 10.0);
                assert_eq!(hit.is_some(), inside, "ray at ({x}, {y})");
            }
        }
    }

    #[test]
    fn run_distances_equal_an_exhaustive_search() {
        let mesh = leaning_strip();
        let caster = Raycaster::new(&mesh).expect("valid mesh");
        let triangles: Vec<[[f64; 3]; 3]> = mesh.triangles.iter().map(|t| t.map(|i| mesh.vertices[i as usize].map(f64::from))).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        // A walk of nearby points (as a scan produces them), a far jump, and a NaN.
        let mut points: Vec<[f32; 3]> = Vec::new();
        let mut p = [0.0f64, 0.0, 1.0];
        for _ in 0..3000 {
            p = p.map(|c| c + rng.random_range(-1.0..2.0));
            points.push(p.map(|c| c as f32));
        }
        points.push([-500.0, 900.0, 40.0]);
        points.push([f32::NAN, 0.0, 0.0]);
        let mut out = vec![0.0f32; points.len()];
        caster.closest_distances(&points, &mut out);
        assert!(out[points.len() - 1].is_nan());
        for (p, d) in points.iter().zip(&out).take(points.len() - 1) {
            let q = p.map(f64::from);
            let exhaustive = triangles.iter().map(|&[a, b, c]| norm(sub(closest_on_triangle(q, a, b, c), q))).fold(f64::INFINITY, f64::min);
            assert!((f64::from(*d) - exhaustive).abs() <= 1e-6 * exhaustive.max(1.0), "{p:?}: {d} vs {exhaustive}");
        }
    }
}
