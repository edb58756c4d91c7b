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

mod common;

use common::{initial_guess, marker_passes, nominal_mount, simulate_plan, tcp_frame, true_mount, CuboidCapture};
use swath_calib::mount::mount_difference;
use swath_calib::{calibrate_tcp_from_marker, calibrate_time_and_mount, coverage, MarkerOptions, MarkerPass, TimeMountOptions};
use swath_geom::Vector3;
use swath_twin::plans::{calibration_plan, MarkerTouches};
use swath_twin::profiler::ProfilerModel;
use swath_twin::robot::RobotStreamModel;

/// Passes over the marker for `trial`: jogs phased by 1.37 · trial, views jittered by up to 10°
/// (towards) and 20° (yaw), sweeps seeded from 1000 · trial.
fn passes(robot: RobotStreamModel, sensor: &ProfilerModel, trial: u64) -> Vec<MarkerPass> {
    let touches = MarkerTouches { phase: 1.37 * trial as f64, view_jitter_deg: (10.0, 20.0), seed_base: 1000 * trial };
    marker_passes(robot, sensor, &touches)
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
        // 300 samples per profile, profiles 1 mm apart, sweep seeds 100 · seed + i + 1.
        let capture = CuboidCapture { samples: 300, spacing_mm: 1.0, sweep_seed_offset: 1, ..CuboidCapture::new(20_000_000, trial + 1) };
        let sweeps = simulate_plan(&calibration_plan(), &capture);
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
