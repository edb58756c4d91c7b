//! Twin-proven scene consistency (the 3D-modelling system): the six mount constants found
//! from four scans of the built-in `cuboid` scene taken from different directions, clock
//! offset known (sensor-clock stamps, no latency), robot noise 0.02 mm / 0.001° per pose
//! sample at 250 Hz, scanner noise 0.04 mm, the initial mount a few mm and about a degree off. Ground truth is the twin's own
//! `flange_from_sensor` and `latency_nanos`, never an output of the calibration.

#![allow(clippy::unwrap_used)] // a test (and its simulation helpers) reports failure by panicking

mod common;

use common::{initial_guess, simulate_plan, true_mount, CuboidCapture};
use swath_calib::mount::mount_difference;
use swath_calib::{calibrate_scene_consistency, ConsistencyOptions, SweepData};
use swath_geom::Vector3;
use swath_twin::plans::{calibration_plan, Pass};

/// Four passes, one of each opposite pair of the calibration plan and its two single corners:
/// four view corners, three yaws and two tilt magnitudes: every box wall is seen by two passes
/// whose views lean towards it by different amounts, so a shift along the sensor Z (a range
/// offset) shows as well.
fn plan() -> Vec<Pass> {
    let six = calibration_plan();
    [0, 2, 4, 5].iter().map(|&k| six[k]).collect()
}

/// The four passes with a known clock (`latency_nanos`), noise seeded by `seed`.
fn simulate(latency_nanos: i64, seed: u64) -> Vec<SweepData> {
    simulate_plan(&plan(), &CuboidCapture::new(latency_nanos, seed))
}

#[test]
fn four_scans_agree_to_the_noise_after_calibration_and_the_mount_is_found() {
    let sweeps = simulate(0, 11);
    let cal = calibrate_scene_consistency(&sweeps, &initial_guess(), 0, &ConsistencyOptions::default()).unwrap();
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
    let err = calibrate_scene_consistency(&sweeps[..1], &initial_guess(), 0, &ConsistencyOptions::default());
    assert!(err.is_err());
    let bad = ConsistencyOptions { min_gate_mm: -1.0, ..ConsistencyOptions::default() };
    assert!(calibrate_scene_consistency(&sweeps, &initial_guess(), 0, &bad).is_err());
}
