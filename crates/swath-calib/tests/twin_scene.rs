//! Twin-proven scene consistency (the 3D-modelling system): the six mount constants found
//! from four scans of the built-in `cuboid` scene taken from different directions, clock
//! offset known (sensor-clock stamps, no latency), robot noise 0.02 mm / 0.001° per pose
//! sample at 250 Hz, scanner noise 0.04 mm, the initial mount a few mm and about a degree off. Ground truth is the twin's own
//! `flange_from_sensor` and `latency_nanos`, never an output of the calibration.

#![allow(clippy::unwrap_used)] // a test (and its simulation helpers) reports failure by panicking

use swath_calib::mount::mount_difference;
use swath_calib::{calibrate_scene_consistency, ConsistencyOptions, SweepData};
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

/// Four passes: four view corners, three yaws and two tilt magnitudes: every box wall is seen
/// by two passes whose views lean towards it by different amounts, so a shift along the sensor
/// Z (a range offset) shows as well.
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
        p(90.0, 15.0, 135.0, true, 120.0),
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

#[test]
fn four_scans_agree_to_the_noise_after_calibration_and_the_mount_is_found() {
    let sweeps = simulate(0, 11);
    let cal = calibrate_scene_consistency(&sweeps, &initial_guess(), 0.0, &ConsistencyOptions::default()).unwrap();
    let d = mount_difference(&cal.flange_from_sensor, &true_mount());
    let dt_mm = Vector3::new(d[0], d[1], d[2]).norm();
    let dr_deg = Vector3::new(d[3], d[4], d[5]).norm().to_degrees();
    eprintln!(
        "scene consistency: before Δabs {:.4} / Δrms {:.4} mm, after Δabs {:.4} / Δrms {:.4} mm; mount error {d:?} ({dt_mm:.4} mm, {dr_deg:.5}°), iterations {}",
        cal.before.mean_abs_mm, cal.before.rms_mm, cal.after.mean_abs_mm, cal.after.rms_mm, cal.iterations
    );
    assert!(cal.converged);
    assert!(cal.before.rms_mm > 1.0, "the initial error must be visible: {:?}", cal.before);
    assert!(cal.after.rms_mm <= 0.07, "Δrms after {} mm", cal.after.rms_mm);
    assert!(cal.after.mean_abs_mm < cal.after.rms_mm);
    // Independent truth: the twin's mount. The initial error was 2.7 mm / 1.1°.
    assert!(dt_mm <= 0.05, "mount translation error {dt_mm} mm");
    assert!(dr_deg <= 0.01, "mount rotation error {dr_deg}°");
    assert_eq!(cal.sigma.len(), 6);
}

#[test]
fn a_single_scan_cannot_be_made_consistent_with_itself() {
    let sweeps = simulate(0, 11);
    let err = calibrate_scene_consistency(&sweeps[..1], &initial_guess(), 0.0, &ConsistencyOptions::default());
    assert!(err.is_err());
    let bad = ConsistencyOptions { min_gate_mm: -1.0, ..ConsistencyOptions::default() };
    assert!(calibrate_scene_consistency(&sweeps, &initial_guess(), 0.0, &bad).is_err());
}
