//! The geometric primitives the BVH works on: f64 vectors, axis-aligned boxes, outward f32
//! rounding of box corners, and the closest point of a triangle. All mm, in the mesh frame.

/// An axis-aligned box (min, max), mm.
pub(crate) type Aabb = ([f64; 3], [f64; 3]);

/// The smallest box holding both boxes, mm.
pub(crate) fn union(a: Aabb, b: Aabb) -> Aabb {
    ([0, 1, 2].map(|k| a.0[k].min(b.0[k])), [0, 1, 2].map(|k| a.1[k].max(b.1[k])))
}

/// Half the surface area of a box (0 for an empty one), mm².
pub(crate) fn half_area((lo, hi): Aabb) -> f64 {
    let d = [0, 1, 2].map(|k| (hi[k] - lo[k]).max(0.0));
    d[0] * d[1] + d[1] * d[2] + d[2] * d[0]
}

/// Bounding box of a polygon's corners, mm.
pub(crate) fn polygon_bounds(polygon: &[[f64; 3]]) -> Aabb {
    polygon.iter().fold(([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]), |(lo, hi), p| {
        ([0, 1, 2].map(|k| lo[k].min(p[k])), [0, 1, 2].map(|k| hi[k].max(p[k])))
    })
}

/// The largest f32 ≤ x.
pub(crate) fn f32_down(x: f64) -> f32 {
    let f = x as f32;
    if f64::from(f) > x {
        f.next_down()
    } else {
        f
    }
}

/// The smallest f32 ≥ x.
pub(crate) fn f32_up(x: f64) -> f32 {
    let f = x as f32;
    if f64::from(f) < x {
        f.next_up()
    } else {
        f
    }
}

/// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, §5.1.5), in the
/// frame and units of the inputs (f64, mm throughout Swath); a degenerate triangle gives a point
/// of it still.
#[inline(always)]
pub fn closest_on_triangle(p: [f64; 3], a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [f64; 3] {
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

pub(crate) fn along(origin: [f64; 3], dir: [f64; 3], t: f64) -> [f64; 3] {
    [0, 1, 2].map(|k| origin[k] + dir[k] * t)
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

pub(crate) fn norm2(a: [f64; 3]) -> f64 {
    dot(a, a)
}

pub(crate) fn norm(a: [f64; 3]) -> f64 {
    norm2(a).sqrt()
}

/// `a / |a|`, or `None` for a zero or non-finite vector.
pub(crate) fn normalized(a: [f64; 3]) -> Option<[f64; 3]> {
    let n = norm(a);
    (n > 0.0 && n.is_finite()).then(|| a.map(|x| x / n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_point_regions() {
        let (a, b, c) = ([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
        assert_eq!(closest_on_triangle([-1.0, -1.0, 5.0], a, b, c), a);
        assert_eq!(closest_on_triangle([1.0, -3.0, 0.0], a, b, c), [1.0, 0.0, 0.0]);
        assert_eq!(closest_on_triangle([2.0, 2.0, 0.0], a, b, c), [1.0, 1.0, 0.0]);
        assert_eq!(closest_on_triangle([0.5, 0.5, -4.0], a, b, c), [0.5, 0.5, 0.0]);
    }

    #[test]
    fn f32_rounding_is_outwards() {
        for x in [0.1, -0.1, 800.000_000_1, -123.456_789_012, 1e-30, 0.0] {
            assert!(f64::from(f32_down(x)) <= x, "{x}");
            assert!(f64::from(f32_up(x)) >= x, "{x}");
            assert!((f64::from(f32_up(x)) - f64::from(f32_down(x))).abs() <= 1e-4 * x.abs());
        }
    }
}
