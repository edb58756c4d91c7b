//! Twin-proven TCP from a reflective marker: a 4 mm-radius disc of reflectance 0.95 on a dark
//! plate (0.05), touched from six orientations by short passes along the sensor Y, each jogged
//! imperfectly (the marker up to ~1 mm off the TCP). Truth: the twin's mount, TCP =
//! `flange_from_sensor · (0, 0, 380)`; the solver only gets a nominal mount rotation ~1° off.

#![allow(clippy::unwrap_used)] // a test (and its simulation helpers) reports failure by panicking

mod common;

use common::{marker_passes, nominal_mount, tcp_frame, true_mount};
use swath_calib::{calibrate_tcp_from_marker, locate_marker_in_base, MarkerOptions, MarkerPass, MarkerWeighting};
use swath_geom::{Iso3, Point3, Vector3};
use swath_twin::plans::MarkerTouches;
use swath_twin::profiler::ProfilerModel;
use swath_twin::robot::RobotStreamModel;
use swath_twin::scenes::tcp_marker::MARKER_TOP_MM as MARKER;

/// Passes over the built-in `tcp-marker`, jogged by the view index alone, views as planned,
/// sweeps seeded from 40 (the library's default touches).
fn passes(robot: RobotStreamModel, sensor: &ProfilerModel) -> Vec<MarkerPass> {
    marker_passes(robot, sensor, &MarkerTouches::default())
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
    // Pinned (noise-free, deterministic): measured 0.0261 mm TCP and 0.0218 mm marker error,
    // the bias of the mask centroid on the sampled disc.
    assert!((error - 0.0261).abs() < 0.002 && (marker_error - 0.0218).abs() < 0.002, "{error} / {marker_error} mm");
    assert!(cal.crossings.iter().all(|c| c.profiles >= 20), "every pass must cross the 8 mm disc");
}

/// Noisy touches with sweep seeds from `seed_base` and profiler noise seed `seed`: the TCP
/// error vector and the calibration.
fn noisy_tcp(seed: u64) -> (Vector3, swath_calib::TcpCalibration) {
    let robot = RobotStreamModel { rate_hz: 250.0, pose_noise_mm: 0.02, pose_noise_deg: 0.001, ..RobotStreamModel::default() };
    let touches = MarkerTouches { seed_base: 40 + 100 * seed, ..MarkerTouches::default() };
    let passes = marker_passes(robot, &sensor(0.04).with_seed(seed), &touches);
    let cal = calibrate_tcp_from_marker(&passes, &nominal_mount(), None, &MarkerOptions::default()).unwrap();
    (Vector3::from(cal.tcp_in_flange_mm) - tcp_frame().translation.vector, cal)
}

#[test]
fn noisy_touches_give_the_tcp_within_three_tenths_and_within_three_sigma() {
    // Five noise seeds. Measured |error| per seed: see NOISY_TCP_ERROR_MM.
    let mut norms = Vec::new();
    for seed in 0..5 {
        let (error, cal) = noisy_tcp(seed);
        eprintln!("seed {seed}: noisy TCP error {:.4} mm {error:?}, σ {:?} mm, rms {:.4} mm", error.norm(), cal.sigma_mm, cal.rms_mm);
        // The target: 0.3 mm; and the reported σ covers each axis.
        assert!(error.norm() <= 0.3, "TCP error {} mm", error.norm());
        for k in 0..3 {
            assert!(error[k].abs() <= 3.0 * cal.sigma_mm[k], "axis {k}: error {} mm, σ {} mm", error[k], cal.sigma_mm[k]);
        }
        assert!(cal.verdict.plausible, "{:?}", cal.verdict);
        norms.push(error.norm());
    }
    let mean = norms.iter().sum::<f64>() / norms.len() as f64;
    let sd = (norms.iter().map(|n| (n - mean).powi(2)).sum::<f64>() / (norms.len() - 1) as f64).sqrt();
    eprintln!("noisy TCP error over 5 seeds: mean {mean:.4} mm, sd {sd:.4} mm");
    // Pinned: the mean of five seeds within 3 standard errors of the measured mean.
    let (measured_mean, measured_sd) = NOISY_TCP_ERROR_MM;
    let tolerance = 3.0 * measured_sd / (norms.len() as f64).sqrt();
    assert!((mean - measured_mean).abs() <= tolerance, "mean TCP error {mean:.4} mm, measured {measured_mean} ± {tolerance:.4}");
}

/// Mean and seed-to-seed standard deviation of |TCP error| over seeds 0–4, mm (measured:
/// 0.0256, 0.0434, 0.0146, 0.0478, 0.0127 mm).
const NOISY_TCP_ERROR_MM: (f64, f64) = (0.0288, 0.0162);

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

#[test]
fn intensity_weighted_centroids_are_biased_towards_the_brighter_side_and_the_mask_is_not() {
    // Noise-free touches: what remains is the centroid's bias. CALIBRATION.md quotes both.
    let passes = passes(RobotStreamModel { rate_hz: 250.0, ..RobotStreamModel::default() }, &sensor(0.0));
    let error_with = |weighting| {
        let options = MarkerOptions { weighting, ..MarkerOptions::default() };
        tcp_error_mm(calibrate_tcp_from_marker(&passes, &nominal_mount(), None, &options).unwrap().tcp_in_flange_mm)
    };
    let (mask, intensity) = (error_with(MarkerWeighting::Mask), error_with(MarkerWeighting::Intensity));
    eprintln!("noise-free TCP error: mask {mask:.4} mm, intensity-weighted {intensity:.4} mm");
    // Pinned near the measured values (deterministic, noise-free).
    assert!((intensity - INTENSITY_WEIGHTED_ERROR_MM).abs() < 0.005, "intensity-weighted {intensity} mm");
    assert!(intensity > 2.0 * mask, "mask {mask} mm, intensity {intensity} mm");
}

/// Noise-free TCP error with intensity-weighted centroids, mm (measured 0.0816; the mask: 0.0261).
const INTENSITY_WEIGHTED_ERROR_MM: f64 = 0.0816;
