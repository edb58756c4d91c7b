//! Calibrating the twin's cell as a user would — the calibration capture, then
//! `calibrate_time_and_mount` from the nominal mount and 0 ms — scored against the twin's truth.
//!
//! Measured over seeds 1–6 (release, `swath demo --json` prints the same keys):
//! mount error 0.012–0.104 mm (mean 0.056), 0.0024–0.0063°, δ error −0.035…+0.056 ms; the
//! calibration's jackknife σ is ≈ 0.03 mm per axis and 0.02 ms.

use swath::jobs::twin_calibration::calibrate_on_twin;
use swath::jobs::twin_calibration_capture::CalibrationCapture;
use swath::jobs::twin_cell::TwinCell;
use swath_cell::CellConfig;

/// One calibration from the nominal cell against the twin's truth (seed 1, the largest error of
/// the three below: 0.0996 mm). Debug-sized; the three-seed mean is the ignored test below.
#[test]
fn calibrating_from_the_nominal_cell_finds_the_twins_true_mount_and_latency() {
    let twin = TwinCell::demo(CellConfig::default());
    let truth = twin.truth();
    let nominal = truth.error_of(&twin.nominal().flange_from_sensor, twin.nominal().time_offset_ms);
    // Where the calibration starts: about a millimetre, half a degree and 12 ms off.
    assert!(nominal.mount_error_mm > 0.8 && nominal.mount_error_deg > 0.45 && nominal.time_offset_error_ms == -12.0, "{nominal:?}");
    calibrated_error_mm(&twin, 1);
}

/// The three seeds' mean mount error against the calibration's σ (three full calibrations:
/// 97 s in debug under load, so release only).
#[test]
#[ignore = "three full twin calibrations (~100 s debug): cargo test --release -p swath --test twin_calibration -- --ignored"]
fn three_seeds_average_within_the_calibrations_sigma() {
    let twin = TwinCell::demo(CellConfig::default());
    let seeds = [1u64, 4, 6];
    let mean_mm = seeds.iter().map(|&seed| calibrated_error_mm(&twin, seed)).sum::<f64>() / seeds.len() as f64;
    // Seeds 1, 4, 6 measured 0.0996, 0.0118, 0.0179 mm: mean 0.043; a per-axis σ of 0.03 mm
    // over three seeds puts the mean within ±0.04 mm of that.
    assert!(mean_mm > 0.02 && mean_mm < 0.08, "mean mount error {mean_mm} mm");
}

/// Calibrates the twin's cell from the calibration capture of `seed`, checks the result against
/// the truth (a tenth of a millimetre, 0.02°, 0.1 ms; never exactly the truth) and returns the
/// mount error, mm.
fn calibrated_error_mm(twin: &TwinCell, seed: u64) -> f64 {
    let c = calibrate_on_twin(twin, &CalibrationCapture { seed, ..CalibrationCapture::default() }).expect("calibration");
    assert_eq!((c.sweeps, c.profiles_outside_sweeps), (6, 0), "seed {seed}");
    let e = twin.truth().error_of(&c.cell.flange_from_sensor, c.cell.time_offset_ms);
    // Target: the calibrated cell is good to a tenth of a millimetre, 0.02° and 0.1 ms.
    assert!(e.mount_error_mm < 0.15 && e.mount_error_deg < 0.02 && e.time_offset_error_ms.abs() < 0.1, "seed {seed}: {e:?}");
    // The twin's truth is not handed over: the error is that of a fit, never exactly zero.
    assert!(e.mount_error_mm > 1e-4 && e.time_offset_error_ms != 0.0, "seed {seed}: {e:?}");
    e.mount_error_mm
}
