//! Signed distances against solids whose inside and distance are known analytically: a cube
//! (points everywhere around it, many near its edges and corners), an L-shaped solid with a
//! concave edge, and a sphere; and the same cube as an unwelded triangle soup (an STL's layout).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_mesh::{SignedMesh, TriMesh};
use swath_twin::primitives::{box_mesh, rectilinear_solid, sphere};

/// Exact signed distance to the box [lo, hi]³ (positive outside).
fn box_distance(p: [f64; 3], lo: f64, hi: f64) -> f64 {
    let outside: f64 = p.iter().map(|&c| (lo - c).max(c - hi).max(0.0).powi(2)).sum::<f64>().sqrt();
    if outside > 0.0 {
        return outside;
    }
    -p.iter().map(|&c| (c - lo).min(hi - c)).fold(f64::INFINITY, f64::min)
}

/// A 20 mm cube [−10, 10]³ (faces gridded 5 mm, so edges and corners are shared by many triangles).
fn cube() -> TriMesh {
    box_mesh([20.0; 3], 5.0).expect("cube")
}

fn soup(mesh: &TriMesh) -> TriMesh {
    let mut out = TriMesh::default();
    for t in &mesh.triangles {
        let base = out.vertices.len() as u32;
        out.vertices.extend(t.map(|i| mesh.vertices[i as usize]));
        out.triangles.push([base, base + 1, base + 2]);
    }
    out
}

fn check_cube(mesh: &TriMesh) {
    let signed = SignedMesh::new(mesh).expect("mesh");
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for i in 0..20_000 {
        // Half the points anywhere around the cube, half within 0.5 mm of an edge or corner.
        let p: [f64; 3] = if i % 2 == 0 {
            [0; 3].map(|_| rng.random_range(-14.0..14.0))
        } else {
            let mut p = [0; 3].map(|_| rng.random_range(-10.0..10.0));
            let snap = rng.random_range(2..=3);
            for c in p.iter_mut().take(snap) {
                *c = if rng.random_bool(0.5) { 10.0 } else { -10.0 } + rng.random_range(-0.5..0.5);
            }
            p
        };
        let truth = box_distance(p, -10.0, 10.0);
        if truth.abs() < 1e-6 {
            continue;
        }
        let got = signed.closest(p).expect("finite").distance_mm;
        assert!((got - truth).abs() < 1e-5, "{p:?}: {got} vs {truth}");
    }
}

#[test]
fn cube_points_inside_outside_and_near_edges_and_corners() {
    check_cube(&cube());
}

#[test]
fn an_unwelded_soup_is_signed_the_same() {
    check_cube(&soup(&cube()));
}

/// Points level with a face but beside the cube: the closest point is on an edge, where the
/// nearest triangle's own normal is perpendicular to p − q (no sign); the edge's pseudo-normal
/// gives +.
#[test]
fn edge_points_level_with_a_face_are_outside() {
    let signed = SignedMesh::new(&cube()).expect("mesh");
    for d in [1e-3, 0.1, 2.0] {
        let c = signed.closest([10.0 + d, 1.0, 10.0]).expect("finite");
        assert!((c.distance_mm - d).abs() < 1e-6, "{d}: {c:?}");
        let c = signed.closest([10.0 + d, 10.0 + d, 10.0 + d]).expect("finite");
        assert!((c.distance_mm - d * 3f64.sqrt()).abs() < 1e-6, "{d}: {c:?}");
    }
    assert!(signed.closest([f64::NAN, 0.0, 0.0]).is_none());
}

/// An L-shaped solid (the cell [1,2]×[1,2] of a 2×2 grid of 10 mm cells missing, 10 mm thick):
/// points near its concave edge are signed by whether they are in the material.
#[test]
fn concave_edge_of_an_l_shape() {
    let breaks = [0.0, 10.0, 20.0];
    let mesh = rectilinear_solid([&breaks, &breaks, &[0.0, 10.0]], |[i, j, _]| !(i == 1 && j == 1)).expect("L");
    let signed = SignedMesh::new(&mesh).expect("mesh");
    let inside = |p: [f64; 3]| {
        let in_box = p.iter().take(2).all(|&c| (0.0..20.0).contains(&c)) && (0.0..10.0).contains(&p[2]);
        in_box && !(p[0] > 10.0 && p[1] > 10.0)
    };
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut checked = 0;
    for _ in 0..20_000 {
        // Around the concave edge x = y = 10 and its two end corners.
        let p = [10.0 + rng.random_range(-1.0..1.0), 10.0 + rng.random_range(-1.0..1.0), rng.random_range(-1.0..11.0)];
        let c = signed.closest(p).expect("finite");
        if c.distance_mm.abs() < 1e-6 {
            continue;
        }
        assert_eq!(c.distance_mm < 0.0, inside(p), "{p:?}: {c:?}");
        checked += 1;
    }
    assert!(checked > 19_000);
}

#[test]
fn sphere_points_at_known_radii() {
    let (radius, chordal) = (40.0, 0.005);
    let signed = SignedMesh::new(&sphere(radius, chordal).expect("sphere")).expect("mesh");
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let points: Vec<([f32; 3], f64)> = (0..5000)
        .map(|_| {
            let dir = [0; 3].map(|_| rng.random_range(-1.0f64..1.0));
            let n = dir.iter().map(|c| c * c).sum::<f64>().sqrt().max(1e-3);
            let r = radius + rng.random_range(-5.0..5.0);
            (dir.map(|c| (c / n * r) as f32), r - radius)
        })
        .collect();
    let positions: Vec<[f32; 3]> = points.iter().map(|(p, _)| *p).collect();
    let got = signed.signed_distances(&positions);
    for ((p, truth), d) in points.iter().zip(&got) {
        // The mesh lies inside the true sphere by at most the chordal error (plus f32 rounding).
        let d = f64::from(*d);
        assert!(d - truth >= -1e-4 && d - truth <= chordal + 1e-4, "{p:?}: {d} vs {truth}");
    }
}
