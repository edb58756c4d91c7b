//! Ground-truth distances: points placed analytically off the true surfaces of built-in
//! scenes come back at their placement offsets; NaN points stay NaN; the statistics agree
//! with direct formulas.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_twin::distance::{distances_to_mesh, distances_to_scene, distances_to_surface, stats};
use swath_twin::scene::builtin_scene;

/// f32 point storage near x = 800 mm rounds by ≤ 3.1e-5 mm per coordinate.
const F32_MM: f64 = 1e-4;

#[test]
fn points_above_the_flat_plate_are_at_their_height() {
    let scene = builtin_scene("flat-plate").expect("built-in");
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut points = Vec::new();
    let mut expected = Vec::new();
    for _ in 0..3000 {
        let (x, y, h) = (rng.random_range(660.0..940.0), rng.random_range(-140.0..140.0), rng.random_range(0.0..8.0));
        let p = [x as f32, y as f32, (5.0 + h) as f32];
        expected.push(f64::from(p[2]) - 5.0); // height above the top face z = 5
        points.push(p);
    }
    // Beyond the corner (950, 150, 5): Euclidean distance to that corner edge point.
    points.push([953.0, 154.0, 5.0]);
    expected.push(5.0);
    points.push([f32::NAN, 0.0, 0.0]);
    let d = distances_to_scene(&scene, &points).expect("valid scene");
    assert_eq!(d.len(), points.len());
    for (got, want) in d.iter().zip(&expected) {
        assert!((f64::from(*got) - want).abs() < F32_MM, "{got} vs {want} mm");
    }
    assert!(d[d.len() - 1].is_nan(), "NaN point gives NaN");
}

#[test]
fn points_around_the_sphere_are_at_their_radial_offset() {
    let scene = builtin_scene("sphere").expect("built-in");
    let caster = scene.raycaster().expect("valid");
    let centre = [800.0, 0.0, 100.0];
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let mut points = Vec::new();
    let mut offsets = Vec::new();
    for _ in 0..3000 {
        // Upper half (away from the post), offsets inside and outside, |offset| ≤ 5 mm.
        let (theta, phi): (f64, f64) = (rng.random_range(0.0..1.3), rng.random_range(0.0..std::f64::consts::TAU));
        let u = [theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos()];
        let offset: f64 = rng.random_range(-5.0..5.0);
        let p = [0, 1, 2].map(|k| (centre[k] + (40.0 + offset) * u[k]) as f32);
        let r = (0..3).map(|k| (f64::from(p[k]) - centre[k]).powi(2)).sum::<f64>().sqrt();
        offsets.push((r - 40.0).abs());
        points.push(p);
    }
    let d = distances_to_surface(&caster, &points);
    for (got, want) in d.iter().zip(&offsets) {
        // The inscribed icosphere lies within 0.005 mm inside the true sphere.
        assert!((f64::from(*got) - want).abs() <= 0.005 + F32_MM, "{got} vs {want} mm");
    }
}

#[test]
fn distances_to_a_bare_mesh_and_errors_on_an_empty_one() {
    let plate = builtin_scene("nde-plate").expect("built-in");
    // Inside the milled slot (z ∈ [0, 2], |y| < 10, |x − 800| < 100), 1 mm below its ceiling.
    let d = distances_to_mesh(&plate.mesh, &[[850.0, 0.0, 1.0], [850.0, 8.0, 1.5]]).expect("valid");
    assert!((d[0] - 1.0).abs() < 1e-4, "1 mm to the slot ceiling (the slot rim is √101 mm away), got {d:?}");
    assert!((d[1] - 0.5).abs() < 1e-4, "0.5 mm to the slot ceiling, got {d:?}");
    assert!(distances_to_mesh(&swath_mesh::TriMesh::default(), &[[0.0; 3]]).is_err());
}

#[test]
fn statistics_of_known_distances() {
    // 0.01, 0.02, …, 2.00 mm plus NaNs: mean 1.005, RMS √(Σi²/200)·0.01, p99 = 1.98, max 2.
    let mut d: Vec<f32> = (1..=200).map(|i| i as f32 * 0.01).collect();
    d.extend([f32::NAN; 7]);
    let s = stats(&d);
    assert_eq!(s.count, 200);
    assert!((s.mean_mm - 1.005).abs() < 1e-6);
    let rms = (200.0f64 * 201.0 * 401.0 / 6.0 / 200.0).sqrt() * 0.01;
    assert!((s.rms_mm - rms).abs() < 1e-6);
    assert!((s.p99_mm - 1.98).abs() < 1e-6, "nearest rank ⌈0.99·200⌉ = 198 → 1.98 mm, got {}", s.p99_mm);
    assert!((s.max_mm - 2.0).abs() < 1e-6);
}

/// Throughput check for the report: `cargo test --release -p swath-twin --test scene_distance -- --ignored --nocapture`.
#[test]
#[ignore = "1 M points, release build only (CI: release --ignored)"]
fn throughput_one_million_points_on_the_steel_node() {
    let scene = builtin_scene("steel-node").expect("built-in");
    let caster = scene.raycaster().expect("valid");
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let points: Vec<[f32; 3]> =
        (0..1_000_000).map(|_| [rng.random_range(700.0..900.0), rng.random_range(-200.0..200.0), rng.random_range(0.0..200.0)]).collect();
    let start = std::time::Instant::now();
    let d = distances_to_surface(&caster, &points);
    let elapsed = start.elapsed();
    let s = stats(&d);
    println!(
        "1 M points in {:.3} s ({:.2} M points/s), {} triangles, mean {:.3} mm",
        elapsed.as_secs_f64(),
        1.0 / elapsed.as_secs_f64(),
        caster.triangle_count(),
        s.mean_mm
    );
    assert_eq!(s.count, 1_000_000);
}
