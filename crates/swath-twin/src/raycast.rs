//! Watertight f64 ray casting and closest-point queries over one triangle mesh (mm).
//!
//! [`Raycaster`] copies the mesh's f32 vertices into f64 (exactly) and builds its own bounding
//! volume hierarchy (binned surface-area heuristic on the longest centroid axis, ≤ 4 triangles
//! per leaf, f64 corners stored contiguously in leaf order: 72 bytes per triangle).
//! Triangles are intersected with the watertight test of Woop, Benthin & Wald, "Watertight
//! Ray/Triangle Intersection", JCGT 2(1), 2013: the edge functions of a shared edge are computed
//! from the same operands in both neighbours, so a ray landing exactly on an edge or vertex hits
//! at least one of them — a simulated scanner gets no holes along mesh edges (given that the
//! neighbours share bit-identical edge vertices; T-junctions are real geometric cracks). BVH
//! boxes are padded by a relative 1e-9 so culling never breaks that guarantee. All maths is f64,
//! so hit distances carry ~1e-12 relative error (well below 1e-6 mm at cell scale).
//!
//! parry3d's `TriMesh` is not used: its ray–triangle test is f32 and misses 0.2–0.6 % of rays on
//! shared edges (see `shared/docs/dependencies.md`), and its f32 queries are ~6e-5 mm coarse at
//! 800 mm from the origin.
//!
//! Frames: every coordinate is in the frame of the mesh (for a [`crate::scene::Scene`], the
//! robot base frame), in millimetres.

use crate::error::{Error, Result};
use std::cmp::Ordering;
use swath_mesh::TriMesh;

/// Most triangles kept in one BVH leaf.
const LEAF_TRIANGLES: usize = 4;
/// Depth of the fixed traversal stack: the tree is at most MEDIAN_DEPTH + 33 levels deep and a
/// depth-first walk holds at most one entry per level plus one.
const STACK_DEPTH: usize = 128;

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

/// One BVH node: an axis-aligned box (mm, padded outwards) and either two children or a leaf range.
#[derive(Debug, Clone, Copy)]
struct Node {
    lo: [f64; 3],
    hi: [f64; 3],
    /// Leaf: first index into `order`; inner node: index of the left child (right = left + 1).
    first: u32,
    /// Number of triangles for a leaf, 0 for an inner node.
    count: u32,
}

/// Ray caster and closest-point oracle over one triangle mesh (mm), BVH-accelerated, f64 throughout.
#[derive(Debug, Clone)]
pub struct Raycaster {
    nodes: Vec<Node>,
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
            return Err(Error::EmptyMesh {
                name: "raycast mesh".into(),
                vertices: mesh.vertices.len(),
            });
        }
        mesh.validate()?;
        if let Some((i, v)) = mesh
            .vertices
            .iter()
            .enumerate()
            .find(|(_, v)| v.iter().any(|c| !c.is_finite()))
        {
            return Err(Error::NonFiniteVertex {
                vertex: i,
                coordinate: *v,
            });
        }
        let vertices: Vec<[f64; 3]> = mesh.vertices.iter().map(|v| v.map(f64::from)).collect();
        let triangles = &mesh.triangles;
        let (nodes, order) = build_bvh(&vertices, triangles);
        let corners = order
            .iter()
            .map(|&t| triangles[t as usize].map(|i| vertices[i as usize]))
            .collect();
        Ok(Self {
            nodes,
            order,
            corners,
        })
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.order.len()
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
        self.first_hit(&ray, eps_mm, length - eps_mm, true)
            .is_some()
    }

    /// The closest point of the surface to `point` (mm), or `None` for a non-finite point.
    pub fn closest_point(&self, point: [f64; 3]) -> Option<Closest> {
        if point.iter().any(|c| !c.is_finite()) {
            return None;
        }
        let mut best_d2 = f64::INFINITY;
        let mut best = None;
        // Two zero-filled arrays (a plain memset) rather than an array of tuples.
        let mut stack = [0u32; STACK_DEPTH];
        let mut stack_d2 = [0.0f64; STACK_DEPTH];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let (index, lower_d2) = (stack[top], stack_d2[top]);
            if lower_d2 > best_d2 {
                continue;
            }
            let node = self.nodes[index as usize];
            if node.count > 0 {
                for slot in node.first as usize..(node.first + node.count) as usize {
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
            let (l, r) = (node.first, node.first + 1);
            let dl = box_distance2(&self.nodes[l as usize], point);
            let dr = box_distance2(&self.nodes[r as usize], point);
            let (near, far) = if dl <= dr {
                ((l, dl), (r, dr))
            } else {
                ((r, dr), (l, dl))
            };
            for entry in [far, near] {
                if entry.1 <= best_d2 && top < STACK_DEPTH {
                    (stack[top], stack_d2[top]) = entry;
                    top += 1;
                }
            }
        }
        best.map(|(q, slot)| Closest {
            distance_mm: best_d2.sqrt(),
            point: q,
            triangle: self.order[slot],
        })
    }

    /// Nearest (or, with `any`, the first found) hit with `t_min < t ≤ t_max`: (t, leaf slot).
    fn first_hit(
        &self,
        ray: &PreparedRay,
        t_min: f64,
        t_max: f64,
        any: bool,
    ) -> Option<(f64, u32)> {
        if t_max.partial_cmp(&t_min) != Some(Ordering::Greater) {
            return None;
        }
        let mut best_t = t_max;
        let mut best = None;
        let mut stack = [0u32; STACK_DEPTH];
        let mut stack_t = [0.0f64; STACK_DEPTH];
        stack_t[0] = t_min;
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let (index, t_enter) = (stack[top], stack_t[top]);
            if t_enter > best_t {
                continue; // a nearer hit was found after this node was queued
            }
            let node = self.nodes[index as usize];
            if node.count > 0 {
                for slot in node.first as usize..(node.first + node.count) as usize {
                    if let Some(t) = ray.intersect(self.corners[slot], t_min, best_t) {
                        best_t = t;
                        best = Some((t, slot as u32));
                        if any {
                            return best;
                        }
                    }
                }
                continue;
            }
            let (l, r) = (node.first, node.first + 1);
            let tl = ray.enter_box(&self.nodes[l as usize], t_min, best_t);
            let tr = ray.enter_box(&self.nodes[r as usize], t_min, best_t);
            let (near, far) = if tl <= tr {
                ((l, tl), (r, tr))
            } else {
                ((r, tr), (l, tl))
            };
            for (child, t_enter) in [far, near] {
                if t_enter.is_finite() && top < STACK_DEPTH {
                    (stack[top], stack_t[top]) = (child, t_enter);
                    top += 1;
                }
            }
        }
        best
    }

    fn hit_record(&self, ray: &PreparedRay, t: f64, slot: u32) -> Hit {
        let [a, b, c] = self.corners[slot as usize];
        let mut normal = normalized(cross(sub(b, a), sub(c, a))).unwrap_or([0.0; 3]);
        if dot(normal, ray.dir) > 0.0 {
            normal = normal.map(|x| -x);
        }
        let point = [0, 1, 2].map(|k| ray.origin[k] + t * ray.dir[k]);
        Hit {
            distance_mm: t,
            point,
            normal,
            triangle: self.order[slot as usize],
        }
    }
}

impl PreparedRay {
    /// Normalises `dir` and precomputes the shear of Woop et al.; `None` for a zero/non-finite ray.
    fn new(origin: [f64; 3], dir: [f64; 3]) -> Option<Self> {
        if origin.iter().any(|c| !c.is_finite()) {
            return None;
        }
        let dir = normalized(dir)?;
        let kz = (0..3).fold(0, |best, k| {
            if dir[k].abs() > dir[best].abs() {
                k
            } else {
                best
            }
        });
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
    fn intersect(&self, [a, b, c]: [[f64; 3]; 3], t_min: f64, t_max: f64) -> Option<f64> {
        let [sx, sy, sz] = self.shear;
        let (a, b, c) = (
            sub(a, self.origin),
            sub(b, self.origin),
            sub(c, self.origin),
        );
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

    /// Entry parameter of the ray into a node's box within [t_min, t_max], or +∞ for a miss.
    fn enter_box(&self, node: &Node, t_min: f64, t_max: f64) -> f64 {
        let (mut enter, mut exit) = (t_min, t_max);
        for k in 0..3 {
            let t1 = (node.lo[k] - self.origin[k]) * self.inv_dir[k];
            let t2 = (node.hi[k] - self.origin[k]) * self.inv_dir[k];
            let (near, far) = if t1 < t2 { (t1, t2) } else { (t2, t1) };
            enter = if near > enter { near } else { enter };
            exit = if far < exit { far } else { exit };
        }
        if enter <= exit {
            enter
        } else {
            f64::INFINITY
        }
    }
}

/// Builds the BVH: nodes (root first) and the triangle order the leaves index into.
/// Splits by the binned surface-area heuristic (Wald 2007) on the longest centroid axis; below
/// `MEDIAN_DEPTH` levels it falls back to median splits so the depth stays bounded.
fn build_bvh(vertices: &[[f64; 3]], triangles: &[[u32; 3]]) -> (Vec<Node>, Vec<u32>) {
    let boxes: Vec<Aabb> = triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| vertices[i as usize]);
            (
                [0, 1, 2].map(|k| a[k].min(b[k]).min(c[k])),
                [0, 1, 2].map(|k| a[k].max(b[k]).max(c[k])),
            )
        })
        .collect();
    let centroids: Vec<[f64; 3]> = boxes
        .iter()
        .map(|(lo, hi)| [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k])))
        .collect();
    let mut order: Vec<u32> = (0..triangles.len() as u32).collect();
    let empty = Node {
        lo: [0.0; 3],
        hi: [0.0; 3],
        first: 0,
        count: 0,
    };
    let mut nodes = vec![empty];
    let mut work = vec![(0usize, 0usize, order.len(), 0usize)];
    while let Some((index, start, end, depth)) = work.pop() {
        let (lo, hi) = range_bounds(&boxes, &order[start..end]);
        nodes[index] = padded_node(lo, hi, start, end - start);
        if end - start <= LEAF_TRIANGLES {
            continue;
        }
        let Some(mid) = split(&boxes, &centroids, &mut order[start..end], depth) else {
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
    let axis = (0..3).fold(0, |best, k| {
        if chi[k] - clo[k] > chi[best] - clo[best] {
            k
        } else {
            best
        }
    });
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
    ids.select_nth_unstable_by(mid, |&x, &y| {
        centroids[x as usize][axis].total_cmp(&centroids[y as usize][axis])
    });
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
    (
        [0, 1, 2].map(|k| a.0[k].min(b.0[k])),
        [0, 1, 2].map(|k| a.1[k].max(b.1[k])),
    )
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
    ids.iter().fold(
        ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]),
        |(lo, hi), &i| {
            let (blo, bhi) = boxes[i as usize];
            (
                [0, 1, 2].map(|k| lo[k].min(blo[k])),
                [0, 1, 2].map(|k| hi[k].max(bhi[k])),
            )
        },
    )
}

fn centroid_bounds(centroids: &[[f64; 3]], ids: &[u32]) -> ([f64; 3], [f64; 3]) {
    ids.iter().fold(
        ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]),
        |(lo, hi), &i| {
            let c = centroids[i as usize];
            (
                [0, 1, 2].map(|k| lo[k].min(c[k])),
                [0, 1, 2].map(|k| hi[k].max(c[k])),
            )
        },
    )
}

/// A leaf node over `order[first..first + count]`, its box grown by a relative 1e-9 so rays
/// grazing a face are never culled by rounding in the slab test.
fn padded_node(lo: [f64; 3], hi: [f64; 3], first: usize, count: usize) -> Node {
    let scale = lo
        .iter()
        .chain(hi.iter())
        .fold(1.0f64, |m, c| m.max(c.abs()));
    let pad = 1e-9 * scale;
    Node {
        lo: lo.map(|c| c - pad),
        hi: hi.map(|c| c + pad),
        first: first as u32,
        count: count as u32,
    }
}

/// Squared distance from a point to a node's box (0 inside), mm².
fn box_distance2(node: &Node, p: [f64; 3]) -> f64 {
    (0..3)
        .map(|k| (node.lo[k] - p[k]).max(p[k] - node.hi[k]).max(0.0).powi(2))
        .sum()
}

/// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, §5.1.5).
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
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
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

    fn unit_square() -> TriMesh {
        TriMesh {
            vertices: vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
            ],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            vertex_normals: None,
        }
    }

    #[test]
    fn empty_mesh_is_an_error() {
        assert!(matches!(
            Raycaster::new(&TriMesh::default()),
            Err(Error::EmptyMesh { .. })
        ));
    }

    #[test]
    fn ray_on_the_diagonal_edge_hits() {
        let caster = Raycaster::new(&unit_square()).expect("valid mesh");
        let hit = caster
            .cast([0.5, 0.5, 3.0], [0.0, 0.0, -1.0], 10.0)
            .expect("diagonal edge is hit");
        assert_eq!(hit.distance_mm, 3.0);
        assert_eq!(hit.normal, [0.0, 0.0, 1.0]);
    }

    #[test]
    fn closest_point_regions() {
        let (a, b, c) = ([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
        assert_eq!(closest_on_triangle([-1.0, -1.0, 5.0], a, b, c), a);
        assert_eq!(
            closest_on_triangle([1.0, -3.0, 0.0], a, b, c),
            [1.0, 0.0, 0.0]
        );
        assert_eq!(
            closest_on_triangle([2.0, 2.0, 0.0], a, b, c),
            [1.0, 1.0, 0.0]
        );
        assert_eq!(
            closest_on_triangle([0.5, 0.5, -4.0], a, b, c),
            [0.5, 0.5, 0.0]
        );
    }
}
