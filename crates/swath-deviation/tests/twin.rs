//! Deviation on the twin: a steel-node sweep taken with the true poses against the true scene
//! has the profiler's noise as its RMS and no bias; a plate scanned with a 0.5 mm bump on it
//! shows the bump's height, outside (+), against the plain plate; a reference raised 0.3 mm
//! shows the scan 0.3 mm inside (−).

use swath_cloud::{map_profiles, MapOptions, PointCloud};
use swath_deviation::{colour_cloud, deviation, ColourScale};
use swath_geom::{Iso3, Point3, Vector3};
use swath_mesh::{SignedMesh, TriMesh};
use swath_twin::motion::{looking_down, steel_node_sweeps, LinearPath};
use swath_twin::primitives::box_mesh;
use swath_twin::profiler::ProfilerModel;
use swath_twin::scene::{builtin_scene, Scene, SceneBuilder};
use swath_twin::sweep::{simulate_sweep, SweepConfig};

fn scan(scene: &Scene, path: &LinearPath, samples: usize, spacing_mm: f64) -> PointCloud {
    let truth = scene.raycaster().expect("raycaster");
    let model = ProfilerModel { samples, ..ProfilerModel::lj_x8400() };
    let config = SweepConfig { profile_spacing_mm: spacing_mm, ..SweepConfig::default() };
    let rec = simulate_sweep(&truth, scene, &model, path, &config).expect("sweep");
    let poses: Vec<_> = rec.true_base_from_sensor.iter().map(|p| Some(*p)).collect();
    map_profiles(&rec.profiles, &poses, &MapOptions::default()).expect("mapped").cloud
}

#[test]
fn steel_node_sweep_against_the_true_scene_is_the_profiler_noise() {
    let scene = builtin_scene("steel-node").expect("scene");
    let paths = steel_node_sweeps(Point3::from(scene.center())).expect("plan");
    let cloud = scan(&scene, &paths[0], 800, 0.5);
    let reference = SignedMesh::new(&scene.mesh).expect("reference");
    let d = deviation(&cloud.positions, &reference, 0.05).expect("deviation");
    let s = d.stats;
    println!("{s:?}");
    // The profiler's σ is 0.02 mm along the ray; along the surface normal it is smaller.
    assert!((0.012..0.018).contains(&s.rms_mm), "rms {}", s.rms_mm);
    assert!(s.mean_mm.abs() < 0.001, "bias {}", s.mean_mm);
    assert!((1.8..2.2).contains(&(s.p95_abs_mm / s.rms_mm)), "p95 {} vs rms {}", s.p95_abs_mm, s.rms_mm);
    assert!(s.within_tolerance_share > 0.99, "{}", s.within_tolerance_share);
    let coloured = colour_cloud(&cloud, &d.distances, &ColourScale::new(0.05)).expect("colours");
    assert_eq!(coloured.len(), cloud.len());
}

/// The flat plate (300 × 300 × 5 mm, top face z = 5 at x = 800, y = 0) with a 20 × 20 × 0.5 mm
/// bump standing on its centre, and the plate alone.
fn plate_with_bump() -> (Scene, TriMesh) {
    let plate = builtin_scene("flat-plate").expect("plate");
    let mut with_bump = SceneBuilder::new("plate-with-bump");
    let steel = with_bump.material("steel", 0.35).expect("material");
    with_bump.part("plate", &plate.mesh, Iso3::identity(), steel, &[]).expect("plate part");
    let bump = box_mesh([20.0, 20.0, 0.5], 5.0).expect("bump");
    with_bump.part("bump", &bump, Iso3::translation(800.0, 0.0, 5.25), steel, &[("height_mm", 0.5)]).expect("bump part");
    (with_bump.finish([800.0, 0.0, 5.0]), plate.mesh)
}

fn pass_over_plate() -> LinearPath {
    let at = |y: f64| Iso3::from_parts(Vector3::new(800.0, y, 385.0).into(), looking_down());
    LinearPath::new(at(-25.0), at(25.0)).expect("pass")
}

#[test]
fn a_bump_shows_its_height_outside_and_a_raised_reference_shows_inside() {
    let (scene, plate) = plate_with_bump();
    let cloud = scan(&scene, &pass_over_plate(), 800, 0.5);
    let d = deviation(&cloud.positions, &SignedMesh::new(&plate).expect("plate"), 0.1).expect("deviation");
    let s = d.stats;
    println!("bump: {s:?}");
    // The bump's top is 0.5 mm above the plate: max |d| = 0.5 ± noise, outside (+).
    assert!((s.max_abs_mm - 0.5).abs() < 0.1, "max {}", s.max_abs_mm);
    assert!((s.max_signed_mm - s.max_abs_mm).abs() < 1e-9, "the bump must be outside: {s:?}");
    // Bump top: 20 × 20 of the ≈ 50 × 210 mm seen, so a few % of the points are beyond tolerance.
    assert!((0.02..0.08).contains(&(1.0 - s.within_tolerance_share)), "{}", s.within_tolerance_share);
    let on_bump = d.distances.iter().filter(|&&x| (x - 0.5).abs() < 0.1).count();
    assert!(on_bump > 1000, "{on_bump}");

    // The plate alone scanned against the plate raised 0.3 mm: every point 0.3 mm inside.
    let plain = scan(&builtin_scene("flat-plate").expect("plate"), &pass_over_plate(), 800, 0.5);
    let raised = plate.transformed(&Iso3::translation(0.0, 0.0, 0.3));
    let d = deviation(&plain.positions, &SignedMesh::new(&raised).expect("raised"), 0.1).expect("deviation");
    println!("raised reference: {:?}", d.stats);
    assert!((d.stats.mean_mm + 0.3).abs() < 0.002, "{:?}", d.stats);
    assert!(d.stats.max_signed_mm < -0.2, "{:?}", d.stats);
}

#[test]
fn bad_input_is_refused() {
    let (_, plate) = plate_with_bump();
    let reference = SignedMesh::new(&plate).expect("plate");
    assert!(deviation(&[[800.0, 0.0, 6.0]], &reference, 0.0).is_err());
    assert!(deviation(&[[800.0, 0.0, 6.0]], &reference, f64::NAN).is_err());
    assert!(deviation(&[[f32::NAN; 3]], &reference, 0.1).is_err());
    assert!(deviation(&[], &reference, 0.1).is_err());
}
