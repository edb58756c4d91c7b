//! Twin-proven: the clock offset δ and the mount recovered jointly from six sweeps of the
//! built-in `cuboid` scene (a 200 × 150 × 100 mm box) at 100–150 mm/s, with a 20 ms robot
//! latency, a 250 Hz pose stream with noise 0.02 mm / 0.001° per sample, and scanner noise
//! 0.04 mm (400 samples per profile, profiles 0.8 mm apart). Ground truth is the twin's own
//! `flange_from_sensor` and `latency_nanos`, never an output of the calibration.

#![allow(clippy::unwrap_used)] // a test (and its simulation helpers) reports failure by panicking

use std::time::Instant;

use swath_calib::mount::mount_difference;
use swath_calib::{calibrate_time_and_mount, SweepData, TimeMountOptions};
use swath_geom::{Iso3, UnitQuat, Vector3};
use swath_twin::motion::{looking_down, LinearPath};
use swath_twin::profiler::ProfilerModel;
use swath_twin::robot::RobotStreamModel;
use swath_twin::scanner::Surface;
use swath_twin::scene::builtin_scene;
use swath_twin::sweep::{simulate_sweep_on, SweepConfig};

/// One planned pass: view yaw (about base Z), tilt of the view towards a horizontal
/// direction (`towards_deg`, from base X), direction of travel along the sensor Y, speed, length.
struct Pass {
    yaw_deg: f64,
    tilt_deg: f64,
    towards_deg: f64,
    forward: bool,
    speed_mm_s: f64,
    length_mm: f64,
}

fn true_mount() -> Iso3 {
    Iso3::new(Vector3::new(40.0, -25.0, 180.0), Vector3::new(0.03, -0.05, 1.2))
}

fn tool() -> Iso3 {
    Iso3::translation(0.0, 0.0, 250.0)
}

/// The TCP path that moves the SENSOR straight along its own Y through the view of `pass`:
/// the box top centre (800, 0, 100) on the sensor Z axis at 360 mm mid-pass, the view tilted
/// so that the two box walls facing `towards_deg` are seen.
fn tcp_path(pass: &Pass, mount: &Iso3) -> LinearPath {
    let deg = |d: f64| d.to_radians();
    let horizontal = Vector3::new(deg(pass.towards_deg).cos(), deg(pass.towards_deg).sin(), 0.0);
    let tilt_axis = nalgebra::Unit::new_normalize(Vector3::z().cross(&horizontal));
    let view = UnitQuat::from_axis_angle(&tilt_axis, deg(pass.tilt_deg))
        * UnitQuat::from_axis_angle(&Vector3::z_axis(), deg(pass.yaw_deg))
        * looking_down();
    let middle = Vector3::new(800.0, 0.0, 100.0) - view * Vector3::z() * 360.0;
    let half = view * Vector3::y() * (0.5 * pass.length_mm * if pass.forward { 1.0 } else { -1.0 });
    let sensor_at = |p: Vector3| Iso3::from_parts(p.into(), view);
    let tcp = |base_from_sensor: Iso3| base_from_sensor * mount.inverse() * tool();
    LinearPath::new(tcp(sensor_at(middle - half)), tcp(sensor_at(middle + half))).unwrap()
}

/// Six passes: pairs in opposite directions (δ), four view corners, three yaws and two tilt
/// magnitudes (mount): every box wall is seen by two passes whose views lean towards it by
/// different amounts, so a shift along the sensor Z (a range offset) shows as well.
fn plan() -> Vec<Pass> {
    let p = |yaw_deg, tilt_deg, towards_deg, forward, speed_mm_s| Pass {
        yaw_deg,
        tilt_deg,
        towards_deg,
        forward,
        speed_mm_s,
        length_mm: 280.0,
    };
    vec![
        p(0.0, 45.0, 45.0, true, 100.0),
        p(0.0, 45.0, 45.0, false, 150.0),
        p(90.0, 15.0, 135.0, true, 120.0),
        p(90.0, 15.0, 135.0, false, 100.0),
        p(45.0, 15.0, -45.0, true, 140.0),
        p(-45.0, 45.0, -135.0, false, 110.0),
    ]
}

fn simulate(latency_nanos: i64, seed: u64) -> Vec<SweepData> {
    let scene = builtin_scene("cuboid").unwrap();
    let raycaster = scene.raycaster().unwrap();
    let surface = Surface::new(&raycaster, scene.triangle_reflectance()).unwrap();
    let sensor = ProfilerModel { samples: 400, range_noise_mm: 0.04, ..ProfilerModel::lj_x8400() }.with_seed(seed);
    let robot =
        RobotStreamModel { rate_hz: 250.0, latency_nanos, pose_noise_mm: 0.02, pose_noise_deg: 0.001, ..RobotStreamModel::default() };
    plan()
        .iter()
        .enumerate()
        .map(|(i, pass)| {
            let config = SweepConfig {
                speed_mm_s: pass.speed_mm_s,
                profile_spacing_mm: 0.8,
                flange_from_sensor: true_mount(),
                flange_from_tcp: tool(),
                robot,
                start_time_nanos: 1_000_000_000 * (i as i64 + 1),
                seed: seed * 100 + i as u64,
                ..SweepConfig::default()
            };
            let rec = simulate_sweep_on(&surface, &sensor, &tcp_path(pass, &true_mount()), &config).unwrap();
            SweepData {
                profiles: rec.profiles,
                base_from_tcp: rec.poses.iter().map(|p| (p.stamp_nanos, p.base_from_tcp)).collect(),
                flange_from_tcp: tool(),
            }
        })
        .collect()
}

/// The true mount moved by a few mm and about a degree: the "initial guess" of a CAD drawing.
fn initial_guess() -> Iso3 {
    swath_calib::mount::retract_mount(&true_mount(), &[1.5, -1.0, 2.0, 0.6f64.to_radians(), -0.8f64.to_radians(), 0.5f64.to_radians()])
}

/// Jackknife σ of parameter `name` (mm, deg or ms).
fn jackknife(cal: &swath_calib::TimeMountCalibration, name: &str) -> f64 {
    cal.sigma.iter().find(|s| s.name == name).and_then(|s| s.jackknife_sigma).unwrap()
}

#[test]
fn twenty_ms_latency_and_the_mount_are_recovered_from_opposite_sweeps() {
    let started = Instant::now();
    let sweeps = simulate(20_000_000, 7);
    let simulated = started.elapsed();
    let cal = calibrate_time_and_mount(&sweeps, &initial_guess(), &TimeMountOptions::default()).unwrap();
    let d = mount_difference(&cal.flange_from_sensor, &true_mount());
    let dr_deg = Vector3::new(d[3], d[4], d[5]).norm().to_degrees();
    eprintln!(
        "simulate {simulated:?}, calibrate {:?}: δ = {:.4} ms (truth 20), mount error (tx, ty, tz mm; rx, ry, rz rad) {d:?}, rotation {dr_deg:.5}°, before {:?}, after {:?}, iterations {}",
        started.elapsed() - simulated,
        cal.time_offset_ms,
        cal.before,
        cal.after,
        cal.iterations
    );
    for s in &cal.sigma {
        eprintln!("sigma {} jacobian {:.5} jackknife {:.5?} {}", s.name, s.jacobian_sigma, s.jackknife_sigma, s.unit);
    }
    assert!(cal.converged);
    // The brief's tolerances: δ within ±0.5 ms, each mount translation within 0.02 mm, the
    // rotation within 0.01°.
    assert!((cal.time_offset_ms - 20.0).abs() <= 0.5, "δ = {} ms", cal.time_offset_ms);
    for (k, name) in ["tx", "ty", "tz"].iter().enumerate() {
        assert!(d[k].abs() <= 0.02, "{name} error {} mm", d[k]);
        // The reported resampling σ covers the true error.
        assert!(d[k].abs() <= 3.0 * jackknife(&cal, name), "{name} error {} mm beyond 3 jackknife σ", d[k]);
    }
    assert!(dr_deg <= 0.01, "mount rotation error {dr_deg}°");
    assert!((cal.time_offset_ms - 20.0).abs() <= 3.0 * jackknife(&cal, "dt") + 0.01, "δ beyond 3σ");
    assert!(cal.after.rms_mm < 0.07 && cal.before.rms_mm > 20.0 * cal.after.rms_mm, "{:?} → {:?}", cal.before, cal.after);
}

#[test]
fn no_sweeps_or_a_broken_stream_is_an_error_not_a_panic() {
    let options = TimeMountOptions::default();
    assert!(calibrate_time_and_mount(&[], &true_mount(), &options).is_err());
    let broken =
        SweepData { profiles: Vec::new(), base_from_tcp: vec![(5, Iso3::identity()), (5, Iso3::identity())], flange_from_tcp: tool() };
    assert!(calibrate_time_and_mount(&[broken.clone(), broken], &true_mount(), &options).is_err());
    let nan_offset = TimeMountOptions { initial_time_offset_ms: f64::NAN, ..TimeMountOptions::default() };
    assert!(calibrate_time_and_mount(&[], &true_mount(), &nan_offset).is_err());
}
