//! Twin-proven: the clock offset δ and the mount recovered jointly from six sweeps of the
//! built-in `cuboid` scene (a 200 × 150 × 100 mm box) at 100–150 mm/s, with a 20 ms robot
//! latency, a 250 Hz pose stream with noise 0.02 mm / 0.001° per sample, and scanner noise
//! 0.04 mm (400 samples per profile, profiles 0.8 mm apart). Ground truth is the twin's own
//! `flange_from_sensor` and `latency_nanos`, never an output of the calibration.

#![allow(clippy::unwrap_used)] // a test (and its simulation helpers) reports failure by panicking

use std::time::Instant;

mod common;

use common::{initial_guess, simulate_plan, tool, true_mount, CuboidCapture};
use swath_calib::mount::mount_difference;
use swath_calib::{calibrate_time_and_mount, SweepData, TimeMountOptions};
use swath_geom::{Iso3, Vector3};
use swath_twin::plans::calibration_plan;

/// The calibrated δ in ms (the library speaks ns).
fn delta_ms(cal: &swath_calib::TimeMountCalibration) -> f64 {
    cal.time_offset_nanos as f64 * 1e-6
}

/// The reported σ of parameter `name` (mm, deg or ns): the one the CLI prints and writes.
fn reported(cal: &swath_calib::TimeMountCalibration, name: &str) -> f64 {
    cal.sigma.iter().find(|s| s.name == name).map(|s| s.sigma).unwrap()
}

/// Seeds of the runs: seed 7 is the one the figures were first measured on.
const SEEDS: [u64; 3] = [7, 8, 9];

/// δ measured over seeds 1–40 (`twin_coverage`, 300 samples, 1 mm spacing): 19.9991 ms with a
/// seed-to-seed σ of 0.0146 ms (seed 7 here: 20.0205 ms). The pin is the mean ± 4σ.
const DELTA_MS: f64 = 19.999;
/// Seed-to-seed σ of δ, ms (measured, see [`DELTA_MS`]).
const DELTA_SPREAD_MS: f64 = 0.0146;
/// Largest |mount translation error| of any axis: 0.023 ± 0.011 mm per seed, worst 0.059 mm
/// over seeds 1–40 (`twin_coverage`); seed 7 here 0.015 mm. The bound holds for every seed.
const MOUNT_TRANSLATION_BOUND_MM: f64 = 0.065;

/// The first seed in debug (each seed is a full simulation and calibration, ≈ 20 s debug under
/// load); the others in release, below.
#[test]
fn twenty_ms_latency_and_the_mount_are_recovered_from_opposite_sweeps() {
    recovers_latency_and_mount(&SEEDS[..1]);
}

#[test]
#[ignore = "two more full simulations and calibrations (~40 s debug): cargo test --release -p swath-calib --test twin_time_offset -- --ignored"]
fn twenty_ms_latency_and_the_mount_are_recovered_for_every_seed() {
    recovers_latency_and_mount(&SEEDS[1..]);
}

/// Simulates the calibration plan with a 20 ms latency for each of `seeds`, calibrates time and
/// mount jointly, and checks δ, the mount and the reported σ against the truth.
fn recovers_latency_and_mount(seeds: &[u64]) {
    for &seed in seeds {
        let started = Instant::now();
        let sweeps = simulate_plan(&calibration_plan(), &CuboidCapture::new(20_000_000, seed));
        let simulated = started.elapsed();
        let cal = calibrate_time_and_mount(&sweeps, &initial_guess(), &TimeMountOptions::default()).unwrap();
        let d = mount_difference(&cal.flange_from_sensor, &true_mount());
        let dr_deg = Vector3::new(d[3], d[4], d[5]).norm().to_degrees();
        eprintln!(
            "seed {seed}: simulate {simulated:?}, calibrate {:?}: δ = {:.4} ms (truth 20), mount error (tx, ty, tz mm; rx, ry, rz rad) {d:?}, rotation {dr_deg:.5}°, before {:?}, after {:?}, iterations {}",
            started.elapsed() - simulated,
            delta_ms(&cal),
            cal.before,
            cal.after,
            cal.iterations
        );
        for s in &cal.sigma {
            eprintln!(
                "sigma {} jacobian {:.5} jackknife {:.5?} reported {:.5} {}",
                s.name, s.jacobian_sigma, s.jackknife_sigma, s.sigma, s.unit
            );
        }
        assert!(cal.converged);
        assert!(cal.verdict.plausible, "{:?}", cal.verdict);
        // The brief's target: δ within ±0.5 ms; and the pin near the measured value.
        assert!((delta_ms(&cal) - 20.0).abs() <= 0.5, "δ = {} ms", delta_ms(&cal));
        assert!((delta_ms(&cal) - DELTA_MS).abs() <= 4.0 * DELTA_SPREAD_MS, "δ = {} ms, measured {DELTA_MS}", delta_ms(&cal));
        for (k, name) in ["tx", "ty", "tz"].iter().enumerate() {
            assert!(d[k].abs() <= MOUNT_TRANSLATION_BOUND_MM, "seed {seed}: {name} error {} mm", d[k]);
            // The reported σ covers the true error.
            assert!(d[k].abs() <= 3.0 * reported(&cal, name), "{name} error {} mm beyond 3 σ", d[k]);
        }
        assert!(dr_deg <= 0.01, "mount rotation error {dr_deg}°");
        assert!((delta_ms(&cal) - 20.0).abs() <= 3.0 * reported(&cal, "dt") * 1e-6 + 0.01, "δ beyond 3σ");
        assert!(cal.after.rms_mm < 0.07 && cal.before.rms_mm > 20.0 * cal.after.rms_mm, "{:?} → {:?}", cal.before, cal.after);
    }
}

#[test]
fn no_sweeps_or_a_broken_stream_is_an_error_not_a_panic() {
    let options = TimeMountOptions::default();
    assert!(calibrate_time_and_mount(&[], &true_mount(), &options).is_err());
    let broken =
        SweepData { profiles: Vec::new(), base_from_tcp: vec![(5, Iso3::identity()), (5, Iso3::identity())], flange_from_tcp: tool() };
    assert!(calibrate_time_and_mount(&[broken.clone(), broken], &true_mount(), &options).is_err());
    let bad_options = TimeMountOptions {
        consistency: swath_calib::ConsistencyOptions { min_gate_mm: f64::NAN, ..Default::default() },
        ..TimeMountOptions::default()
    };
    assert!(calibrate_time_and_mount(&[], &true_mount(), &bad_options).is_err());
}
