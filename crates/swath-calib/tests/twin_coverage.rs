//! Coverage of the reported σ over 40 seeded twin trials: the true error of every estimated
//! parameter must lie within 3 reported σ in at least 95 % of the (trial, parameter) cases.
//!
//! * TCP from a reflective marker, combined σ = max(least-squares Jacobian σ, leave-one-pass-out
//!   jackknife σ) per axis (the Jacobian σ alone covered exactly 95.0 %, worst 6.3 σ: per-view
//!   centroid biases are not in it): 40 trials, each with its own jogs, view jitter and noise
//!   seeds. Fast enough for the test profile.
//! * Clock offset + mount (σ = delete-a-block jackknife, the resampling σ): 40 trials take a
//!   few minutes, so that test is `#[ignore]`d; run it with
//!   `cargo test -p swath-calib --test twin_coverage -- --ignored --nocapture`
//!   (add `--release` for speed).

#![allow(clippy::unwrap_used)] // a test (and its simulation helpers) reports failure by panicking

use swath_calib::mount::{mount_difference, retract_mount};
use swath_calib::{
    calibrate_tcp_from_marker, calibrate_time_and_mount, coverage, FlangeTrajectory, MarkerOptions, MarkerPass, SweepData, TimeMountOptions,
};
use swath_geom::{Iso3, UnitQuat, Vector3};
use swath_twin::motion::{looking_down, LinearPath};
use swath_twin::primitives::{box_mesh, cylinder};
use swath_twin::profiler::ProfilerModel;
use swath_twin::robot::RobotStreamModel;
use swath_twin::scanner::Surface;
use swath_twin::scene::{builtin_scene, Scene, SceneBuilder};
use swath_twin::sweep::{simulate_sweep_on, SweepConfig};

/// Marker top centre, base frame, mm.
const MARKER: [f64; 3] = [800.0, 0.0, 5.05];

fn marker_scene() -> Scene {
    let mut b = SceneBuilder::new("tcp-marker");
    let dark = b.material("black plate", 0.05).unwrap();
    let bright = b.material("reflective marker", 0.95).unwrap();
    b.part("plate", &box_mesh([200.0, 200.0, 5.0], 20.0).unwrap(), Iso3::translation(800.0, 0.0, 2.5), dark, &[]).unwrap();
    b.part("marker", &cylinder(4.0, 0.05, 96).unwrap(), Iso3::translation(800.0, 0.0, 5.0), bright, &[("radius_mm", 4.0)]).unwrap();
    b.finish(MARKER)
}

fn true_mount() -> Iso3 {
    Iso3::new(Vector3::new(40.0, -25.0, 180.0), Vector3::new(0.03, -0.05, 1.2))
}

/// The TCP frame: the sensor frame moved to the line middle at 380 mm.
fn tcp_frame() -> Iso3 {
    true_mount() * Iso3::translation(0.0, 0.0, 380.0)
}

fn view(tilt_deg: f64, towards_deg: f64, yaw_deg: f64) -> UnitQuat {
    let horizontal = Vector3::new(towards_deg.to_radians().cos(), towards_deg.to_radians().sin(), 0.0);
    let axis = nalgebra::Unit::new_normalize(Vector3::z().cross(&horizontal));
    UnitQuat::from_axis_angle(&axis, tilt_deg.to_radians())
        * UnitQuat::from_axis_angle(&Vector3::z_axis(), yaw_deg.to_radians())
        * looking_down()
}

/// Passes over the marker: (tilt, towards, yaw) in degrees, each jogged by a few tenths of a mm.
fn passes(robot: RobotStreamModel, sensor: &ProfilerModel, trial: u64) -> Vec<MarkerPass> {
    let scene = marker_scene();
    let raycaster = scene.raycaster().unwrap();
    let surface = Surface::new(&raycaster, scene.triangle_reflectance()).unwrap();
    let views = [(0.0, 0.0, 0.0), (25.0, 0.0, 30.0), (25.0, 90.0, 80.0), (25.0, 180.0, 150.0), (25.0, 270.0, -60.0), (35.0, 45.0, -120.0)];
    views
        .iter()
        .enumerate()
        .map(|(i, &(tilt, towards, yaw))| {
            let k = i as f64 + 1.37 * trial as f64;
            let jog = Vector3::new(0.6 * (1.7 * k).sin(), 0.8 * (2.3 * k).cos(), 380.0 + 1.2 * (0.9 * k).sin());
            let rotation = view(tilt, towards + 10.0 * (0.7 * k).sin(), yaw + 20.0 * (1.1 * k).cos());
            let touch = Iso3::from_parts((Vector3::from(MARKER) - rotation * jog).into(), rotation);
            let sensor_at = |y: f64| touch * Iso3::translation(0.0, y, 0.0);
            let tcp = |s: Iso3| s * true_mount().inverse() * tcp_frame();
            let path = LinearPath::new(tcp(sensor_at(-7.0)), tcp(sensor_at(7.0))).unwrap();
            let config = SweepConfig {
                speed_mm_s: 10.0,
                profile_spacing_mm: 0.1,
                flange_from_sensor: true_mount(),
                flange_from_tcp: tcp_frame(),
                robot,
                start_time_nanos: 1_000_000_000 * (i as i64 + 1),
                seed: 1000 * trial + i as u64,
                ..SweepConfig::default()
            };
            let rec = simulate_sweep_on(&surface, sensor, &path, &config).unwrap();
            let stream: Vec<(i64, Iso3)> = rec.poses.iter().map(|p| (p.stamp_nanos, p.base_from_tcp)).collect();
            let trajectory = FlangeTrajectory::new(&stream, &tcp_frame()).unwrap();
            let base_from_flange = rec.profiles.iter().map(|p| trajectory.base_from_flange_at(p.stamp_nanos, 0.0)).collect();
            MarkerPass { profiles: rec.profiles, base_from_flange }
        })
        .collect()
}

fn nominal_mount() -> Iso3 {
    retract_mount(&true_mount(), &[0.0, 0.0, 0.0, 0.6f64.to_radians(), -0.8f64.to_radians(), 0.5f64.to_radians()])
}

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

fn sweep_tool() -> Iso3 {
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
    let tcp = |base_from_sensor: Iso3| base_from_sensor * mount.inverse() * sweep_tool();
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
    let sensor = ProfilerModel { samples: 300, range_noise_mm: 0.04, ..ProfilerModel::lj_x8400() }.with_seed(seed);
    let robot =
        RobotStreamModel { rate_hz: 250.0, latency_nanos, pose_noise_mm: 0.02, pose_noise_deg: 0.001, ..RobotStreamModel::default() };
    plan()
        .iter()
        .enumerate()
        .map(|(i, pass)| {
            let config = SweepConfig {
                speed_mm_s: pass.speed_mm_s,
                profile_spacing_mm: 1.0,
                flange_from_sensor: true_mount(),
                flange_from_tcp: sweep_tool(),
                robot,
                start_time_nanos: 1_000_000_000 * (i as i64 + 1),
                seed: seed * 100 + i as u64 + 1,
                ..SweepConfig::default()
            };
            let rec = simulate_sweep_on(&surface, &sensor, &tcp_path(pass, &true_mount()), &config).unwrap();
            SweepData {
                profiles: rec.profiles,
                base_from_tcp: rec.poses.iter().map(|p| (p.stamp_nanos, p.base_from_tcp)).collect(),
                flange_from_tcp: sweep_tool(),
            }
        })
        .collect()
}

/// The true mount moved by a few mm and about a degree: the "initial guess" of a CAD drawing.
fn initial_guess() -> Iso3 {
    swath_calib::mount::retract_mount(&true_mount(), &[1.5, -1.0, 2.0, 0.6f64.to_radians(), -0.8f64.to_radians(), 0.5f64.to_radians()])
}

#[test]
fn tcp_sigma_covers_the_true_error_in_95_percent_of_40_trials() {
    let robot = RobotStreamModel { rate_hz: 250.0, pose_noise_mm: 0.02, pose_noise_deg: 0.001, ..RobotStreamModel::default() };
    let mut pairs = Vec::new();
    for trial in 0..40 {
        let sensor = ProfilerModel { samples: 400, range_noise_mm: 0.04, ..ProfilerModel::lj_x8400() }.with_seed(trial);
        let robot = RobotStreamModel { ..robot };
        let cal = calibrate_tcp_from_marker(&passes(robot, &sensor, trial), &nominal_mount(), None, &MarkerOptions::default()).unwrap();
        let error = Vector3::from(cal.tcp_in_flange_mm) - tcp_frame().translation.vector;
        // Combined σ: the larger of the Jacobian and the jackknife σ, per axis.
        let jackknife = cal.jackknife_sigma_mm.unwrap();
        pairs.extend((0..3).map(|k| (error[k], cal.sigma_mm[k].max(jackknife[k]))));
    }
    let c = coverage(&pairs, 3.0).unwrap();
    eprintln!("TCP coverage: {c:?}");
    assert!(c.fraction >= 0.95, "{c:?}");
}

#[test]
#[ignore = "40 joint time + mount calibrations take minutes in the test profile; run with --ignored"]
fn time_and_mount_jackknife_sigma_covers_the_true_error_in_95_percent_of_40_trials() {
    let mut pairs = Vec::new();
    let started = std::time::Instant::now();
    for trial in 0..40u64 {
        let sweeps = simulate(20_000_000, trial + 1);
        let cal = calibrate_time_and_mount(&sweeps, &initial_guess(), &TimeMountOptions::default()).unwrap();
        let d = mount_difference(&cal.flange_from_sensor, &true_mount());
        let errors = [d[0], d[1], d[2], d[3].to_degrees(), d[4].to_degrees(), d[5].to_degrees(), cal.time_offset_ms - 20.0];
        let trial_pairs: Vec<(f64, f64)> =
            errors.iter().zip(&cal.sigma).map(|(e, s)| (*e, s.jackknife_sigma.unwrap_or(f64::NAN))).collect();
        eprintln!("trial {trial}: |e|/σ {:?}", trial_pairs.iter().map(|(e, s)| (e.abs() / s * 100.0).round() / 100.0).collect::<Vec<_>>());
        pairs.extend(trial_pairs);
    }
    let c = coverage(&pairs, 3.0).unwrap();
    eprintln!("time + mount coverage over 40 trials ({:?}): {c:?}", started.elapsed());
    assert!(c.fraction >= 0.95, "{c:?}");
}
