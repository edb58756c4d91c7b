//! Short passes of the six steel-node sweeps in the built-in scene: every noise-free point lies
//! on the scene's surface, measured with the ray caster's independent closest-point query.

use swath_geom::Point3;
use swath_twin::motion::{steel_node_sweeps, LinearPath, Path};
use swath_twin::profiler::ProfilerModel;
use swath_twin::scene::builtin_scene;
use swath_twin::sweep::{simulate_sweep, SweepConfig};

#[test]
fn noise_free_steel_node_points_lie_on_the_surface() {
    let scene = builtin_scene("steel-node").unwrap();
    let raycaster = scene.raycaster().unwrap();
    let profiler = ProfilerModel { range_noise_mm: 0.0, ..ProfilerModel::lj_x8400() };
    let sweeps = steel_node_sweeps(Point3::from(scene.center())).unwrap();
    for (n, sweep) in sweeps.iter().enumerate() {
        // Three profiles around the middle of the pass, 0.1 mm apart.
        let pass = LinearPath::new(sweep.pose_at(74.9), sweep.pose_at(75.1)).unwrap();
        let rec = simulate_sweep(&raycaster, &scene, &profiler, &pass, &SweepConfig::default()).unwrap();
        assert_eq!(rec.profiles.len(), 3);
        for (profile, pose) in rec.profiles.iter().zip(&rec.true_base_from_sensor) {
            assert!(profile.valid_count() > 1000, "sweep {n}: only {} valid samples", profile.valid_count());
            for i in (0..profile.len()).filter(|&i| profile.is_valid(i)) {
                assert!((320.0..=440.0).contains(&profile.z_mm[i]));
                let p = pose * Point3::new(profile.x_mm[i] as f64, 0.0, profile.z_mm[i] as f64);
                let closest = raycaster.closest_point(p.into()).unwrap();
                // f32 storage of ~400 mm sensor coordinates: ≤ 3e-5 mm per coordinate.
                assert!(closest.distance_mm < 1e-3, "sweep {n} sample {i}: {} mm off the surface", closest.distance_mm);
            }
        }
    }
}

/// The demo-scale capture: six full passes, 6 × 1501 profiles × 3200 samples = 28.8 M rays plus
/// their camera segments. Slow in debug; run with
/// `cargo test -p swath-twin --release --test sweep_steel_node -- --ignored --nocapture`.
#[test]
#[ignore = "demo-scale capture, release build only (14 s on 2 loaded cores; CI: release --ignored)"]
fn full_steel_node_capture() {
    let scene = builtin_scene("steel-node").unwrap();
    let raycaster = scene.raycaster().unwrap();
    let profiler = ProfilerModel::lj_x8400();
    let sweeps = steel_node_sweeps(Point3::from(scene.center())).unwrap();
    let started = std::time::Instant::now();
    let mut samples = 0;
    let mut valid = 0;
    for (n, sweep) in sweeps.iter().enumerate() {
        let config = SweepConfig { seed: n as u64, ..SweepConfig::default() };
        let rec = simulate_sweep(&raycaster, &scene, &profiler, sweep, &config).unwrap();
        assert_eq!(rec.profiles.len(), 1501); // 150 mm at 0.1 mm, both ends
        samples += rec.profiles.iter().map(|p| p.len()).sum::<usize>();
        valid += rec.profiles.iter().map(|p| p.valid_count()).sum::<usize>();
    }
    let seconds = started.elapsed().as_secs_f64();
    println!("steel-node: {samples} samples ({valid} valid) in {seconds:.1} s = {:.0} profiles/s", 6.0 * 1501.0 / seconds);
    assert_eq!(samples, 6 * 1501 * 3200);
    assert!(valid > samples / 4);
}
