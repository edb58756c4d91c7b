//! An oriented box against a triangle, exactly (f64, mm): the separating-axis test (the box's
//! 3 face normals, the triangle's normal and the 9 edge–edge crosses — the complete set for a
//! box and a triangle, so "no separating axis" means they meet and the smallest overlap over
//! those axes is the penetration depth), and, when they are apart, their distance from the
//! features that can be closest (box corners to the triangle, triangle corners to the box,
//! box edges to triangle edges).

use swath_geom::Iso3;

/// A box: `base_from_box` places its centre and axes; half edge lengths along its x, y, z (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Obb {
    /// The box frame (centre, axes) in the frame of the triangles, mm.
    pub frame_from_box: Iso3,
    /// Half edge lengths along the box's x, y, z, mm.
    pub half_mm: [f64; 3],
}

/// How a box and a triangle stand to each other.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Signed distance, mm: > 0 the gap between them, ≤ 0 they meet and −this is the depth
    /// (the smallest push along any separating-axis candidate that parts them).
    pub distance_mm: f64,
    /// Where, on the triangle (the frame of the triangles, mm): its point closest to the box
    /// (apart) or to the box centre (meeting).
    pub point: [f64; 3],
}

impl Obb {
    /// The box of half edge lengths `half_mm` at `frame_from_box`.
    pub fn new(frame_from_box: Iso3, half_mm: [f64; 3]) -> Self {
        Self { frame_from_box, half_mm }
    }

    /// The axis-aligned bounds of the box grown by `pad_mm` on every side (frame of the box's
    /// parent, mm).
    pub fn bounds(&self, pad_mm: f64) -> ([f64; 3], [f64; 3]) {
        let r = self.frame_from_box.rotation.to_rotation_matrix();
        let c = self.frame_from_box.translation.vector;
        let extent: [f64; 3] = std::array::from_fn(|k| (0..3).map(|j| r[(k, j)].abs() * self.half_mm[j]).sum::<f64>() + pad_mm);
        (std::array::from_fn(|k| c[k] - extent[k]), std::array::from_fn(|k| c[k] + extent[k]))
    }

    /// Whether `point` (parent frame, mm) lies inside the box or on its faces.
    pub fn contains(&self, point: [f64; 3]) -> bool {
        let p = self.local_of(point);
        (0..3).all(|k| p[k].abs() <= self.half_mm[k])
    }

    /// The box against triangle `tri` (parent frame, mm): the signed distance and where.
    pub fn contact(&self, tri: &[[f64; 3]; 3]) -> Contact {
        let local = tri.map(|v| self.local_of(v));
        let (distance_mm, at) = match penetration(&local, &self.half_mm) {
            Some(depth) => (-depth, closest_on_triangle([0.0; 3], &local)),
            None => separation(&local, &self.half_mm),
        };
        Contact { distance_mm, point: self.parent_of(at) }
    }

    /// How deep this box and `other` (same parent frame) overlap, mm: the smallest push along
    /// the 15 separating-axis candidates of two boxes that parts them; `None` when apart.
    pub fn overlap_depth(&self, other: &Obb) -> Option<f64> {
        let (ra, rb) = (self.frame_from_box.rotation.to_rotation_matrix(), other.frame_from_box.rotation.to_rotation_matrix());
        let ua: [[f64; 3]; 3] = std::array::from_fn(|j| std::array::from_fn(|k| ra[(k, j)]));
        let ub: [[f64; 3]; 3] = std::array::from_fn(|j| std::array::from_fn(|k| rb[(k, j)]));
        let d = other.frame_from_box.translation.vector - self.frame_from_box.translation.vector;
        let d = [d.x, d.y, d.z];
        let mut axes: Vec<[f64; 3]> = ua.iter().chain(ub.iter()).copied().collect();
        axes.extend(ua.iter().flat_map(|a| ub.iter().map(move |b| cross(*a, *b))));
        let mut depth = f64::INFINITY;
        for axis in axes {
            let length = norm(axis);
            if length <= 1e-9 {
                continue; // parallel edges: the face axes cover it
            }
            let a = axis.map(|c| c / length);
            let radius = |u: &[[f64; 3]; 3], h: &[f64; 3]| (0..3).map(|j| h[j] * dot(u[j], a).abs()).sum::<f64>();
            let overlap = radius(&ua, &self.half_mm) + radius(&ub, &other.half_mm) - dot(d, a).abs();
            if overlap < 0.0 {
                return None;
            }
            depth = depth.min(overlap);
        }
        Some(depth)
    }

    /// The point of the box (faces and inside) nearest to `point` (parent frame, mm).
    pub fn nearest_point(&self, point: [f64; 3]) -> [f64; 3] {
        self.parent_of(clamp(self.local_of(point), &self.half_mm))
    }

    fn local_of(&self, p: [f64; 3]) -> [f64; 3] {
        let v = self.frame_from_box.inverse_transform_point(&nalgebra::Point3::from(p));
        [v.x, v.y, v.z]
    }

    fn parent_of(&self, p: [f64; 3]) -> [f64; 3] {
        let v = self.frame_from_box.transform_point(&nalgebra::Point3::from(p));
        [v.x, v.y, v.z]
    }
}

/// The penetration depth of a triangle (box frame) into the box `[-h, h]`, or `None` when a
/// separating axis exists.
fn penetration(t: &[[f64; 3]; 3], h: &[f64; 3]) -> Option<f64> {
    let edges = [sub(t[1], t[0]), sub(t[2], t[1]), sub(t[0], t[2])];
    let mut axes: Vec<[f64; 3]> = vec![[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], cross(edges[0], edges[1])];
    for e in &edges {
        for k in 0..3 {
            let mut unit = [0.0; 3];
            unit[k] = 1.0;
            axes.push(cross(unit, *e));
        }
    }
    let scale = edges.iter().map(|e| norm(*e)).fold(1.0, f64::max);
    let mut depth = f64::INFINITY;
    for axis in axes {
        let length = norm(axis);
        if length <= 1e-12 * scale * scale {
            continue; // parallel edges or a degenerate triangle: no axis here
        }
        let a = axis.map(|c| c / length);
        let p = t.map(|v| dot(v, a));
        let (lo, hi) = (p[0].min(p[1]).min(p[2]), p[0].max(p[1]).max(p[2]));
        let r = (0..3).map(|k| h[k] * a[k].abs()).sum::<f64>();
        if lo > r || hi < -r {
            return None;
        }
        depth = depth.min((hi + r).min(r - lo));
    }
    Some(depth.max(0.0))
}

/// Distance between a triangle (box frame) and the box `[-h, h]` that it does not meet, and the
/// triangle's point at that distance (of the points at that distance — a face parallel to the
/// box has many — the one nearest the box centre when that one is among them).
fn separation(t: &[[f64; 3]; 3], h: &[f64; 3]) -> (f64, [f64; 3]) {
    let mut best = (f64::INFINITY, t[0]);
    let mut keep = |d2: f64, on_triangle: [f64; 3]| {
        if d2 < best.0 {
            best = (d2, on_triangle);
        }
    };
    for v in t {
        keep(norm2(sub(*v, clamp(*v, h))), *v);
    }
    let corners = box_corners(h);
    for c in &corners {
        let q = closest_on_triangle(*c, t);
        keep(norm2(sub(*c, q)), q);
    }
    for (a, b) in box_edges(&corners) {
        for k in 0..3 {
            let (p, q) = closest_between_segments(a, b, t[k], t[(k + 1) % 3]);
            keep(norm2(sub(p, q)), q);
        }
    }
    let foot = closest_on_triangle([0.0; 3], t);
    let d = norm(sub(foot, clamp(foot, h)));
    if d <= best.0.sqrt() + 1e-9 * (1.0 + d) {
        return (d, foot);
    }
    (best.0.sqrt(), best.1)
}

fn clamp(p: [f64; 3], h: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|k| p[k].clamp(-h[k], h[k]))
}

fn box_corners(h: &[f64; 3]) -> [[f64; 3]; 8] {
    std::array::from_fn(|i| std::array::from_fn(|k| if i >> k & 1 == 1 { h[k] } else { -h[k] }))
}

/// The 12 edges of a box from its corners (corner i has bit k set when at +h along k).
fn box_edges(c: &[[f64; 3]; 8]) -> Vec<([f64; 3], [f64; 3])> {
    (0..8).flat_map(|i| (0..3).filter(move |k| i >> k & 1 == 0).map(move |k| (c[i], c[i | 1 << k]))).collect()
}

/// The point of triangle `t` closest to `p` (swath-mesh's, Ericson §5.1.5).
fn closest_on_triangle(p: [f64; 3], t: &[[f64; 3]; 3]) -> [f64; 3] {
    swath_mesh::closest_on_triangle(p, t[0], t[1], t[2])
}

/// The closest points of segments p1–q1 and p2–q2 (Ericson §5.1.9).
fn closest_between_segments(p1: [f64; 3], q1: [f64; 3], p2: [f64; 3], q2: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let (d1, d2, r) = (sub(q1, p1), sub(q2, p2), sub(p1, p2));
    let (a, e, f) = (dot(d1, d1), dot(d2, d2), dot(d2, r));
    let tiny = 1e-18;
    let (s, t) = if a <= tiny && e <= tiny {
        (0.0, 0.0)
    } else if a <= tiny {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = dot(d1, r);
        if e <= tiny {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = dot(d1, d2);
            let denom = a * e - b * b;
            let mut s = if denom > tiny { ((b * f - c * e) / denom).clamp(0.0, 1.0) } else { 0.0 };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = (-c / a).clamp(0.0, 1.0);
            } else if t > 1.0 {
                t = 1.0;
                s = ((b - c) / a).clamp(0.0, 1.0);
            }
            (s, t)
        }
    };
    (along(p1, d1, s), along(p2, d2, t))
}

fn along(o: [f64; 3], d: [f64; 3], s: f64) -> [f64; 3] {
    [0, 1, 2].map(|k| o[k] + d[k] * s)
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

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{UnitQuaternion, Vector3};

    fn unit_box_at(x: f64, y: f64, z: f64) -> Obb {
        Obb::new(Iso3::translation(x, y, z), [1.0, 2.0, 3.0])
    }

    /// A large triangle in the plane z = 0 around the origin.
    const FLOOR: [[f64; 3]; 3] = [[-100.0, -100.0, 0.0], [100.0, -100.0, 0.0], [0.0, 100.0, 0.0]];

    #[test]
    fn a_box_above_a_plane_is_its_face_gap_away_and_dipping_in_its_depth_deep() {
        // Box bottom face at z = 5 − 3 = 2 mm above the floor.
        let apart = unit_box_at(0.0, 0.0, 5.0).contact(&FLOOR);
        assert!((apart.distance_mm - 2.0).abs() < 1e-12, "{apart:?}");
        assert!(apart.point[2].abs() < 1e-12);
        // Bottom face 0.75 mm below the floor.
        let dipping = unit_box_at(0.0, 0.0, 2.25).contact(&FLOOR);
        assert!((dipping.distance_mm + 0.75).abs() < 1e-12, "{dipping:?}");
        assert!(dipping.point[2].abs() < 1e-12 && dipping.point[0].abs() < 1e-9);
    }

    #[test]
    fn a_tilted_box_is_its_corner_height_away() {
        // Rotated 45° about x: the lowest point is an edge at depth h_y·sin45 + h_z·cos45.
        let r = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_4);
        let lowest = (2.0 + 3.0) * std::f64::consts::FRAC_1_SQRT_2;
        let b = Obb::new(Iso3::from_parts(nalgebra::Translation3::new(0.0, 0.0, lowest + 0.5), r), [1.0, 2.0, 3.0]);
        assert!((b.contact(&FLOOR).distance_mm - 0.5).abs() < 1e-12);
        let b = Obb::new(Iso3::from_parts(nalgebra::Translation3::new(0.0, 0.0, lowest - 0.5), r), [1.0, 2.0, 3.0]);
        assert!((b.contact(&FLOOR).distance_mm + 0.5).abs() < 1e-12);
    }

    #[test]
    fn edge_to_edge_distance_is_the_gap_between_the_lines() {
        // A thin triangle whose edge runs along y at x = 3, z = 5: the box edge at x = 1, z = 3
        // is √(2² + 2²) away (neither corner nor face is closer).
        let sliver = [[3.0, -50.0, 5.0], [3.0, 50.0, 5.0], [40.0, 0.0, 40.0]];
        let d = unit_box_at(0.0, 0.0, 0.0).contact(&sliver).distance_mm;
        assert!((d - 8f64.sqrt()).abs() < 1e-12, "{d}");
    }

    #[test]
    fn a_small_triangle_inside_the_box_meets_it() {
        let inside = [[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]];
        assert!(unit_box_at(0.0, 0.0, 0.0).contact(&inside).distance_mm < 0.0);
        assert!(unit_box_at(0.0, 0.0, 0.0).contains([0.9, -1.9, 2.9]));
        assert!(!unit_box_at(0.0, 0.0, 0.0).contains([1.1, 0.0, 0.0]));
    }

    #[test]
    fn bounds_of_a_turned_box_hold_its_corners() {
        let r = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.3);
        let b = Obb::new(Iso3::from_parts(nalgebra::Translation3::new(1.0, 2.0, 3.0), r), [1.0, 2.0, 3.0]);
        let (lo, hi) = b.bounds(0.0);
        let want_x = 0.3f64.cos() * 1.0 + 0.3f64.sin() * 2.0;
        assert!((hi[0] - 1.0 - want_x).abs() < 1e-12 && (lo[2] - 0.0).abs() < 1e-12);
    }
}
