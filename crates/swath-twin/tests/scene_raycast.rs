//! Rays cast into the built-in scenes hit at the distances their documented geometry implies
//! (ground truth: ray–plane, ray–sphere and ray–cylinder maths on the true dimensions).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_geom::Iso3;
use swath_mesh::TriMesh;
use swath_twin::scene::{builtin_scene, Scene};
use swath_twin::Raycaster;

const DOWN: [f64; 3] = [0.0, 0.0, -1.0];

fn caster(name: &str) -> (Scene, Raycaster) {
    let scene = builtin_scene(name).unwrap_or_else(|e| panic!("{name}: {e}"));
    let caster = scene.raycaster().unwrap_or_else(|e| panic!("{name}: {e}"));
    (scene, caster)
}

fn distance(caster: &Raycaster, origin: [f64; 3], dir: [f64; 3]) -> f64 {
    caster.cast(origin, dir, 1e5).map_or(f64::NAN, |h| h.distance_mm)
}

/// f32 vertex storage near x = 800 mm rounds by ≤ 3.1e-5 mm.
const F32_MM: f64 = 1e-4;

#[test]
fn flat_plate_top_is_hit_at_its_height_everywhere() {
    let (_, c) = caster("flat-plate");
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..2000 {
        let (x, y) = (rng.random_range(651.0..949.0), rng.random_range(-149.0..149.0));
        let hit = c.cast([x, y, 100.0], DOWN, 500.0).expect("plate below");
        assert!((hit.distance_mm - 95.0).abs() < F32_MM, "{} mm", hit.distance_mm);
        assert!((hit.normal[2] - 1.0).abs() < 1e-9);
    }
    assert!(c.cast([951.0, 0.0, 100.0], DOWN, 500.0).is_none(), "beside the 300 mm plate");
}

#[test]
fn sphere_is_hit_within_its_chordal_error() {
    let (_, c) = caster("sphere");
    let centre = [800.0, 0.0, 100.0];
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for _ in 0..2000 {
        // Origins on a 300 mm sphere around the centre, upper half (the post is below).
        let (theta, phi): (f64, f64) = (rng.random_range(0.2..1.2), rng.random_range(0.0..std::f64::consts::TAU));
        let u = [theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos()];
        let origin = [0, 1, 2].map(|k| centre[k] + 300.0 * u[k]);
        // Aim off-centre; with w = centre − origin, s = w·dir and impact parameter
        // p² = |w|² − s², the ray meets the sphere at t = s − √(R² − p²).
        let b: f64 = rng.random_range(0.0..30.0);
        let side = unit(cross(u, [0.0, 0.0, 1.0]));
        let target = [0, 1, 2].map(|k| centre[k] + b * side[k]);
        let dir = unit([0, 1, 2].map(|k| target[k] - origin[k]));
        let w = [0, 1, 2].map(|k| centre[k] - origin[k]);
        let s = w[0] * dir[0] + w[1] * dir[1] + w[2] * dir[2];
        let p2 = norm(w).powi(2) - s * s;
        let expected = s - (40.0f64 * 40.0 - p2).sqrt();
        let got = distance(&c, origin, dir);
        // The inscribed mesh lies inside the sphere by ≤ 0.005 mm along the normal; along an
        // oblique ray that stretches by 1/cos(incidence) = R/√(R² − p²) ≤ 1.52 here.
        let slack = 0.005 * 40.0 / (40.0f64 * 40.0 - p2).sqrt() + F32_MM;
        assert!(got >= expected - F32_MM && got <= expected + slack, "t = {got}, analytic {expected} (b = {b} mm)");
    }
}

#[test]
fn circular_ceramic_plate_is_hit_on_its_radius() {
    let (_, c) = caster("ceramic-plates");
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for _ in 0..500 {
        // Horizontal rays from +y towards the axis (x = 650, y = 0) at mid height.
        let a: f64 = rng.random_range(0.3..2.8);
        let origin = [650.0 + 400.0 * a.cos(), 400.0 * a.sin(), 47.2];
        let got = distance(&c, origin, [-a.cos(), -a.sin(), 0.0]);
        // A 256-gon inscribed in R = 50: the wall lies between R·cos(π/256) and R.
        let (near, far) = (400.0 - 50.0, 400.0 - 50.0 * (std::f64::consts::PI / 256.0).cos());
        assert!(got >= near - F32_MM && got <= far + F32_MM, "t = {got}, expected in [{near}, {far}]");
    }
    // Straight down onto each plate top and onto the belt.
    assert!((distance(&c, [650.0, 0.0, 200.0], DOWN) - (200.0 - 94.4)).abs() < F32_MM);
    assert!((distance(&c, [800.0, 0.0, 200.0], DOWN) - (200.0 - 19.0)).abs() < F32_MM);
    assert!((distance(&c, [950.0, 60.0, 200.0], DOWN) - (200.0 - 17.0)).abs() < F32_MM);
    assert!((distance(&c, [950.0, 70.0, 200.0], DOWN) - 200.0).abs() < F32_MM, "beyond the 66.85 mm half side: belt");
}

#[test]
fn nde_plate_slot_is_seen_only_from_below() {
    let (_, c) = caster("nde-plate");
    assert!((distance(&c, [800.0, 0.0, 100.0], DOWN) - 90.0).abs() < F32_MM, "top face z = 10");
    let up = [0.0, 0.0, 1.0];
    assert!((distance(&c, [850.0, 5.0, -50.0], up) - 52.0).abs() < F32_MM, "slot ceiling z = 2");
    assert!((distance(&c, [850.0, 15.0, -50.0], up) - 50.0).abs() < F32_MM, "back face beside the slot");
    assert!((distance(&c, [950.0, 0.0, -50.0], up) - 50.0).abs() < F32_MM, "beyond the slot's end x = 900");
}

#[test]
fn steel_node_flanges_web_and_hollow_post_are_where_the_section_says() {
    let (_, c) = caster("steel-node");
    assert!((distance(&c, [800.0, 0.0, 500.0], DOWN) - 310.0).abs() < F32_MM, "top flange z = 190");
    assert!((distance(&c, [800.0, -100.0, 500.0], DOWN) - 310.0).abs() < F32_MM, "down the open SHS onto the flange");
    assert!((distance(&c, [818.5, -100.0, 500.0], DOWN) - 160.0).abs() < F32_MM, "SHS wall top z = 340");
    assert!((distance(&c, [600.0, 0.0, 100.0], [1.0, 0.0, 0.0]) - (200.0 - 3.25)).abs() < F32_MM, "web face x = 796.75");
    assert!((distance(&c, [600.0, 0.0, 5.0], [1.0, 0.0, 0.0]) - 100.0).abs() < F32_MM, "bottom flange tip x = 700");
    assert!((distance(&c, [890.0, 0.0, 100.0], [-1.0, 0.0, 0.0]) - (90.0 - 3.25)).abs() < F32_MM, "web from the other side");
    // Under the top flange, just inside its tip: flange underside at z = 180.
    assert!((distance(&c, [890.0, 0.0, 100.0], [0.0, 0.0, 1.0]) - 80.0).abs() < F32_MM, "flange underside");
}

#[test]
fn user_mesh_scene_is_placed_by_its_pose() {
    // A unit right triangle in its part frame, lifted to z = 30 and shifted to x = 500.
    let mesh =
        TriMesh { vertices: vec![[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [0.0, 10.0, 0.0]], triangles: vec![[0, 1, 2]], vertex_normals: None };
    let scene = Scene::from_mesh("user", mesh, Iso3::translation(500.0, 0.0, 30.0));
    let c = scene.raycaster().expect("one triangle");
    assert!((distance(&c, [502.0, 2.0, 100.0], DOWN) - 70.0).abs() < 1e-9);
    assert!(c.cast([2.0, 2.0, 100.0], DOWN, 1e3).is_none(), "no longer at the part origin");
    assert_eq!(scene.center(), [505.0, 5.0, 30.0]);
    assert!(Scene::from_mesh("empty", TriMesh::default(), Iso3::identity()).raycaster().is_err());
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = norm(a);
    a.map(|x| x / n)
}

/// The BVH at the million-triangle scale (split budget, depth bound): builds and hits. Release
/// only (2.5 s there): `cargo test --release -p swath-twin --test scene_raycast -- --ignored --nocapture`.
#[test]
#[ignore = "1.3 M-triangle BVH build, release build only (CI: release --ignored)"]
fn throughput_bvh_build_of_a_1_3_million_triangle_sphere() {
    let mesh = swath_twin::primitives::sphere(40.0, 0.0002).expect("valid");
    let start = std::time::Instant::now();
    let c = Raycaster::new(&mesh).expect("valid");
    println!("BVH build of {} triangles: {:.3} s", c.triangle_count(), start.elapsed().as_secs_f64());
    let hit = c.cast([0.0, 0.0, 100.0], DOWN, 1e3).expect("sphere below");
    assert!((hit.distance_mm - 60.0).abs() < 1e-3);
}

/// No holes at scale: a dense grid of vertical rays (0.4 mm pitch) over the 80 × 80 mm window
/// round each scene's centre hits everywhere, also on the 82 k-triangle sphere's many shared
/// edges. (Ray throughput is measured by `cargo bench -p swath-mesh --bench raycast`.)
#[test]
fn dense_vertical_ray_grids_over_every_scene_centre_all_hit() {
    use rayon::prelude::*;
    const SIDE: u32 = 200;
    for name in ["flat-plate", "sphere", "steel-node"] {
        let (_, c) = caster(name);
        let misses: Vec<[f64; 2]> = (0..SIDE * SIDE)
            .into_par_iter()
            .map(|i| [760.0 + 80.0 * f64::from(i % SIDE) / f64::from(SIDE), -40.0 + 80.0 * f64::from(i / SIDE) / f64::from(SIDE)])
            .filter(|&[x, y]| c.cast([x, y, 400.0], DOWN, 1000.0).is_none())
            .collect();
        assert!(misses.is_empty(), "{name}: {} of {} rays missed, e.g. at {:?}", misses.len(), SIDE * SIDE, misses.first());
    }
}
