//! The BVH search finds what an exhaustive search over every triangle finds, using independent
//! per-triangle maths written here (Möller–Trumbore for rays, plane projection + edge segments
//! for closest points), on the steel node's mixed long/short triangles.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_twin::scene::builtin_scene;

type V = [f64; 3];

fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V, b: V) -> V {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// Möller–Trumbore (1997) in f64: ray parameter of the hit, if any.
fn moller_trumbore(o: V, d: V, [a, b, c]: [V; 3]) -> Option<f64> {
    let (e1, e2) = (sub(b, a), sub(c, a));
    let p = cross(d, e2);
    let det = dot(e1, p);
    if det.abs() < 1e-12 {
        return None;
    }
    let s = sub(o, a);
    let u = dot(s, p) / det;
    let q = cross(s, e1);
    let v = dot(d, q) / det;
    let t = dot(e2, q) / det;
    (u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 0.0).then_some(t)
}

/// Distance from p to segment ab.
fn segment_distance(p: V, a: V, b: V) -> f64 {
    let ab = sub(b, a);
    let t = (dot(sub(p, a), ab) / dot(ab, ab)).clamp(0.0, 1.0);
    let q = [a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]];
    dot(sub(p, q), sub(p, q)).sqrt()
}

/// Point–triangle distance: the plane distance if the projection falls inside, else the
/// nearest edge.
fn triangle_distance(p: V, [a, b, c]: [V; 3]) -> f64 {
    let n = cross(sub(b, a), sub(c, a));
    let nn = dot(n, n);
    if nn > 0.0 {
        let h = dot(sub(p, a), n) / nn;
        let q = [p[0] - h * n[0], p[1] - h * n[1], p[2] - h * n[2]];
        let inside = [(a, b), (b, c), (c, a)].iter().all(|&(x, y)| dot(cross(sub(y, x), sub(q, x)), n) >= 0.0);
        if inside {
            return h.abs() * nn.sqrt();
        }
    }
    segment_distance(p, a, b).min(segment_distance(p, b, c)).min(segment_distance(p, c, a))
}

#[test]
fn bvh_queries_equal_exhaustive_search_on_the_steel_node() {
    let scene = builtin_scene("steel-node").expect("built-in");
    let caster = scene.raycaster().expect("valid");
    let tris: Vec<[V; 3]> = scene.mesh.triangles.iter().map(|t| t.map(|i| scene.mesh.vertices[i as usize].map(f64::from))).collect();
    let mut rng = ChaCha8Rng::seed_from_u64(2024);
    let mut hits = 0;
    for _ in 0..1500 {
        let o = [rng.random_range(600.0..1000.0), rng.random_range(-300.0..300.0), rng.random_range(-50.0..450.0)];
        let target = [rng.random_range(700.0..900.0), rng.random_range(-200.0..200.0), rng.random_range(0.0..340.0)];
        let d = sub(target, o);
        let len = dot(d, d).sqrt();
        let d = d.map(|x| x / len);
        let brute = tris.iter().filter_map(|&t| moller_trumbore(o, d, t)).fold(f64::INFINITY, f64::min);
        match caster.cast(o, d, 1e4) {
            Some(hit) => {
                hits += 1;
                assert!((hit.distance_mm - brute).abs() < 1e-7, "BVH {} vs exhaustive {brute} mm", hit.distance_mm);
            }
            None => assert!(brute.is_infinite(), "BVH missed a hit at {brute} mm"),
        }
        let p = [rng.random_range(650.0..950.0), rng.random_range(-250.0..250.0), rng.random_range(-50.0..400.0)];
        let brute_d = tris.iter().map(|&t| triangle_distance(p, t)).fold(f64::INFINITY, f64::min);
        let got = caster.closest_point(p).expect("finite point").distance_mm;
        assert!((got - brute_d).abs() < 1e-7, "closest {got} vs exhaustive {brute_d} mm");
    }
    assert!(hits > 500, "most random rays aimed into the node hit it ({hits})");
}
