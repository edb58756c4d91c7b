//! Coverage of the reported σ over 40 seeded twin trials, checked from both sides: the true
//! error of every estimated parameter must lie within 3 reported σ in at least 95 % of the
//! (trial, parameter) cases (σ not optimistic), AND the median |error| / σ must stay within a
//! band around its measured value (σ not inflated: a σ ten times too large gives a tenth of the
//! median and fails). The σ checked is the one the library reports (`sigma_mm`,
//! `ParameterSigma::sigma`: max(Jacobian, jackknife)), the same the CLI prints and writes.
//!
//! * TCP from a reflective marker: 40 trials, each with its own jogs, view jitter and noise
//!   seeds. Fast enough for the test profile. It also prints the Jacobian σ alone (CALIBRATION.md).
//! * Clock offset + mount: 40 trials take a few minutes, so that test is `#[ignore]`d; CI runs
//!   it with `cargo test --release -p swath-calib --test twin_coverage -- --ignored --nocapture`.
//!   It also prints the seed-to-seed spread of δ and of the mount error.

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
    let (mut pairs, mut jacobian_pairs) = (Vec::new(), Vec::new());
    for trial in 0..40 {
        let sensor = ProfilerModel { samples: 400, range_noise_mm: 0.04, ..ProfilerModel::lj_x8400() }.with_seed(trial);
        let robot = RobotStreamModel { ..robot };
        let cal = calibrate_tcp_from_marker(&passes(robot, &sensor, trial), &nominal_mount(), None, &MarkerOptions::default()).unwrap();
        let error = Vector3::from(cal.tcp_in_flange_mm) - tcp_frame().translation.vector;
        pairs.extend((0..3).map(|k| (error[k], cal.sigma_mm[k])));
        jacobian_pairs.extend((0..3).map(|k| (error[k], cal.jacobian_sigma_mm[k])));
    }
    let c = coverage(&pairs, 3.0).unwrap();
    eprintln!("TCP coverage of the reported σ: {c:?}");
    eprintln!("TCP coverage of the Jacobian σ alone: {:?}", coverage(&jacobian_pairs, 3.0).unwrap());
    assert_two_sided(&pairs, TCP_MEDIAN_BAND);
}

/// Median |error| / σ of the TCP trials: measured 0.580 over 120 (1σ coverage 69.2 %); the
/// band is about ±3 of its standard errors (≈ 0.07) and excludes a tenfold σ (0.058).
const TCP_MEDIAN_BAND: (f64, f64) = (0.38, 0.85);

/// Median |error| / σ of the time + mount trials: measured 0.713 over 280 (1σ coverage
/// 65.4 %); band about ±3 standard errors (≈ 0.05).
const TIME_MOUNT_MEDIAN_BAND: (f64, f64) = (0.5, 0.95);

/// 1σ coverage band for both (Gaussian: 68.3 %).
const ONE_SIGMA_BAND: (f64, f64) = (0.55, 0.80);

/// ≥ 95 % within 3 σ, the median |error| / σ inside `band` and the 1σ coverage inside
/// [`ONE_SIGMA_BAND`]; the same pairs with σ ten times larger must fail (the check fails for an
/// inflated σ, not only for an optimistic one).
fn assert_two_sided(pairs: &[(f64, f64)], band: (f64, f64)) {
    let within = |c: &swath_calib::Coverage| {
        c.median_ratio >= band.0 && c.median_ratio <= band.1 && (ONE_SIGMA_BAND.0..=ONE_SIGMA_BAND.1).contains(&c.within_one_sigma)
    };
    let c = coverage(pairs, 3.0).unwrap();
    assert!(c.fraction >= 0.95, "σ optimistic: {c:?}");
    assert!(
        within(&c),
        "median |error|/σ {:.3} outside {band:?} or 1σ coverage {:.3} outside {ONE_SIGMA_BAND:?}",
        c.median_ratio,
        c.within_one_sigma
    );
    let inflated: Vec<(f64, f64)> = pairs.iter().map(|(e, s)| (*e, 10.0 * s)).collect();
    let ci = coverage(&inflated, 3.0).unwrap();
    assert!(!within(&ci), "a tenfold σ would pass: {ci:?}");
}

#[test]
#[ignore = "40 joint time + mount calibrations take minutes in the test profile; run with --ignored"]
fn time_and_mount_jackknife_sigma_covers_the_true_error_in_95_percent_of_40_trials() {
    let mut pairs = Vec::new();
    let (mut deltas, mut translation_errors) = (Vec::new(), Vec::new());
    let started = std::time::Instant::now();
    for trial in 0..40u64 {
        // 300 samples per profile, profiles 1 mm apart, sweep seeds 100 · seed + i + 1.
        let capture = CuboidCapture { samples: 300, spacing_mm: 1.0, sweep_seed_offset: 1, ..CuboidCapture::new(20_000_000, trial + 1) };
        let sweeps = simulate_plan(&calibration_plan(), &capture);
        let cal = calibrate_time_and_mount(&sweeps, &initial_guess(), &TimeMountOptions::default()).unwrap();
        let d = mount_difference(&cal.flange_from_sensor, &true_mount());
        let errors =
            [d[0], d[1], d[2], d[3].to_degrees(), d[4].to_degrees(), d[5].to_degrees(), (cal.time_offset_nanos - 20_000_000) as f64];
        let trial_pairs: Vec<(f64, f64)> = errors.iter().zip(&cal.sigma).map(|(e, s)| (*e, s.sigma)).collect();
        deltas.push(cal.time_offset_nanos as f64 * 1e-6);
        translation_errors.push(d[0].abs().max(d[1].abs()).max(d[2].abs()));
        eprintln!("trial {trial}: |e|/σ {:?}", trial_pairs.iter().map(|(e, s)| (e.abs() / s * 100.0).round() / 100.0).collect::<Vec<_>>());
        pairs.extend(trial_pairs);
    }
    let c = coverage(&pairs, 3.0).unwrap();
    eprintln!("time + mount coverage over 40 trials ({:?}): {c:?}", started.elapsed());
    let (mean, sd) = mean_sd(&deltas);
    let worst = translation_errors.iter().copied().fold(0.0, f64::max);
    let (t_mean, t_sd) = mean_sd(&translation_errors);
    eprintln!("seed spread: δ {mean:.4} ± {sd:.4} ms; largest |mount translation error| per trial {t_mean:.4} ± {t_sd:.4} mm, worst {worst:.4} mm");
    // The per-seed bound of twin_time_offset.rs holds for every seed here (measured worst 0.059 mm).
    assert!(worst <= 0.065, "worst mount translation error {worst} mm");
    assert_two_sided(&pairs, TIME_MOUNT_MEDIAN_BAND);
}

/// Mean and sample standard deviation.
fn mean_sd(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    (mean, (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt())
}
