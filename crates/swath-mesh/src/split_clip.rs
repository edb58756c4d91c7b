//! Early split clipping (Ernst & Greiner, "Early Split Clipping for Bounding Volume
//! Hierarchies", 2007): long or diagonal triangles become several BVH references with tight
//! boxes (mesh frame, mm).

use crate::primitives::{half_area, norm, polygon_bounds, sub, Aabb};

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
pub(crate) fn split_references(vertices: &[[f64; 3]], triangles: &[[u32; 3]]) -> (Vec<u32>, Vec<Aabb>) {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_meshes::leaning_strip;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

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
}
