//! Closest-point queries over the BVH (mesh frame, mm): the nearest surface point to a query
//! point, and unsigned distances for runs of scan-ordered points.

use crate::bvh::{Node, Raycaster, STACK};
use crate::primitives::{closest_on_triangle, norm2, sub};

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

impl Raycaster {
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
    pub(crate) fn closest_from(&self, point: [f64; 3], start: Option<usize>) -> Option<(Closest, usize)> {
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
}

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

#[cfg(test)]
mod tests {
    use crate::primitives::{closest_on_triangle, norm, sub};
    use crate::test_meshes::leaning_strip;
    use crate::Raycaster;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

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
