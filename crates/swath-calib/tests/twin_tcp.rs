//! Twin-proven TCP from a reflective marker: a 4 mm-radius disc of reflectance 0.95 on a dark
//! plate (0.05), touched from six orientations by short passes along the sensor Y, each jogged
//! imperfectly (the marker up to ~1 mm off the TCP). Truth: the twin's mount, TCP =
//! `flange_from_sensor · (0, 0, 380)`; the solver only gets a nominal mount rotation ~1° off.

#![allow(clippy::unwrap_used)] // a test (and its simulation helpers) reports failure by panicking

use swath_calib::mount::retract_mount;
use swath_calib::{calibrate_tcp_from_marker, locate_marker_in_base, FlangeTrajectory, MarkerOptions, MarkerPass};
use swath_geom::{Iso3, Point3, UnitQuat, Vector3};
use swath_twin::motion::{looking_down, LinearPath};
use swath_twin::primitives::{box_mesh, cylinder};
use swath_twin::profiler::ProfilerModel;
use swath_twin::robot::RobotStreamModel;
use swath_twin::scanner::Surface;
use swath_twin::scene::{Scene, SceneBuilder};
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
fn passes(robot: RobotStreamModel, sensor: &ProfilerModel) -> Vec<MarkerPass> {
    let scene = marker_scene();
    let raycaster = scene.raycaster().unwrap();
    let surface = Surface::new(&raycaster, scene.triangle_reflectance()).unwrap();
    let views = [(0.0, 0.0, 0.0), (25.0, 0.0, 30.0), (25.0, 90.0, 80.0), (25.0, 180.0, 150.0), (25.0, 270.0, -60.0), (35.0, 45.0, -120.0)];
    views
        .iter()
        .enumerate()
        .map(|(i, &(tilt, towards, yaw))| {
            let k = i as f64;
            let jog = Vector3::new(0.6 * (1.7 * k).sin(), 0.8 * (2.3 * k).cos(), 380.0 + 1.2 * (0.9 * k).sin());
            let rotation = view(tilt, towards, yaw);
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
                seed: 40 + i as u64,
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

fn sensor(noise_mm: f64) -> ProfilerModel {
    ProfilerModel { samples: 800, range_noise_mm: noise_mm, ..ProfilerModel::lj_x8400() }
}

fn tcp_error_mm(tcp_in_flange_mm: [f64; 3]) -> f64 {
    (Vector3::from(tcp_in_flange_mm) - tcp_frame().translation.vector).norm()
}

#[test]
fn noise_free_touches_give_the_tcp_within_a_tenth_of_a_mm() {
    let passes = passes(RobotStreamModel { rate_hz: 250.0, ..RobotStreamModel::default() }, &sensor(0.0));
    let cal = calibrate_tcp_from_marker(&passes, &nominal_mount(), None, &MarkerOptions::default()).unwrap();
    let error = tcp_error_mm(cal.tcp_in_flange_mm);
    let marker_error = (Vector3::from(cal.marker_in_base_mm) - Vector3::from(MARKER)).norm();
    eprintln!("noise-free TCP error {error:.4} mm, marker error {marker_error:.4} mm, rms {:.4} mm, notes {:?}", cal.rms_mm, cal.notes);
    assert!(error <= 0.1, "TCP error {error} mm");
    assert!(marker_error <= 0.1, "marker error {marker_error} mm");
    assert!(cal.crossings.iter().all(|c| c.profiles >= 20), "every pass must cross the 8 mm disc");
}

#[test]
fn noisy_touches_give_the_tcp_within_three_tenths_and_within_three_sigma() {
    let robot = RobotStreamModel { rate_hz: 250.0, pose_noise_mm: 0.02, pose_noise_deg: 0.001, ..RobotStreamModel::default() };
    let passes = passes(robot, &sensor(0.04));
    let cal = calibrate_tcp_from_marker(&passes, &nominal_mount(), None, &MarkerOptions::default()).unwrap();
    let error = Vector3::from(cal.tcp_in_flange_mm) - tcp_frame().translation.vector;
    eprintln!("noisy TCP error {:.4} mm {error:?}, σ {:?} mm, rms {:.4} mm", error.norm(), cal.sigma_mm, cal.rms_mm);
    assert!(error.norm() <= 0.3, "TCP error {} mm", error.norm());
    for k in 0..3 {
        assert!(error[k].abs() <= 3.0 * cal.sigma_mm[k] + 0.01, "axis {k}: error {} mm, σ {} mm", error[k], cal.sigma_mm[k]);
    }
}

#[test]
fn the_marker_located_by_a_scan_fixes_the_point_and_agrees_with_the_touches() {
    let passes = passes(RobotStreamModel { rate_hz: 250.0, ..RobotStreamModel::default() }, &sensor(0.0));
    // A scan with the (calibrated, here true) mount: every pass mapped into base.
    let profiles: Vec<swath_cloud::Profile> = passes.iter().flat_map(|p| p.profiles.iter().cloned()).collect();
    let poses: Vec<Iso3> = passes.iter().flat_map(|p| p.base_from_flange.iter().map(|b| b * true_mount())).collect();
    // The most tilted pass (35°) alone locates the marker.
    let start = passes[..5].iter().map(|p| p.profiles.len()).sum::<usize>();
    let located = locate_marker_in_base(&profiles[start..], &poses[start..], &MarkerOptions::default()).unwrap();
    let located_error = (located.coords - Vector3::from(MARKER)).norm();
    let cal = calibrate_tcp_from_marker(&passes, &nominal_mount(), Some(located), &MarkerOptions::default()).unwrap();
    let error = tcp_error_mm(cal.tcp_in_flange_mm);
    eprintln!("located marker error {located_error:.4} mm; TCP error with the marker known {error:.4} mm");
    assert!(located_error <= 0.05, "located marker {located:?}");
    assert!(error <= 0.1, "TCP error {error} mm");
    assert!(!cal.marker_estimated);
    // A pass that never sees the marker is an error, not a silent zero.
    let blind = MarkerPass { profiles: passes[0].profiles[..5].to_vec(), base_from_flange: passes[0].base_from_flange[..5].to_vec() };
    assert!(calibrate_tcp_from_marker(
        &[blind],
        &nominal_mount(),
        Some(Point3::from(MARKER)),
        &MarkerOptions { threshold_counts: Some(4000), ..MarkerOptions::default() }
    )
    .is_err());
}
