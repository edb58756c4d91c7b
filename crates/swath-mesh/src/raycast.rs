//! Watertight ray casting over the BVH (mesh frame, mm): first hit along a ray, and whether a
//! segment is blocked (occlusion).
//!
//! Triangles are intersected with the watertight test of Woop, Benthin & Wald, "Watertight
//! Ray/Triangle Intersection", JCGT 2(1), 2013: the edge functions of a shared edge are computed
//! from the same operands in both neighbours, so a ray landing exactly on an edge or vertex hits
//! at least one of them — a simulated scanner gets no holes along mesh edges (given that the
//! neighbours share bit-identical edge vertices; T-junctions are real geometric cracks).

use crate::bvh::{Node, Raycaster, STACK};
use crate::primitives::{cross, dot, norm, normalized, sub};
use std::cmp::Ordering;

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

#[cfg(test)]
mod tests {
    use crate::test_meshes::{leaning_strip, unit_square};
    use crate::Raycaster;

    #[test]
    fn ray_on_the_diagonal_edge_hits() {
        let caster = Raycaster::new(&unit_square()).expect("valid mesh");
        let hit = caster.cast([0.5, 0.5, 3.0], [0.0, 0.0, -1.0], 10.0).expect("diagonal edge is hit");
        assert_eq!(hit.distance_mm, 3.0);
        assert_eq!(hit.normal, [0.0, 0.0, 1.0]);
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
}
