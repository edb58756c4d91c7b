//! Calibrating the twin's cell as a user calibrates a real one: a calibration capture, cut into
//! sweeps, → mount and clock offset by swath-calib's time + mount calibration, starting from the
//! session's (nominal) mount and its zero offset — the path of `swath simulate --plan
//! calibration` → `swath calibrate time`.

use std::time::Instant;

use swath_acquire::session::Session;
use swath_calib::{calibrate_time_and_mount, TimeMountCalibration, TimeMountOptions};
use swath_cell::CellConfig;

use crate::error::{Error, Result};
use crate::jobs::session_sweeps::sweeps_of_session;
use crate::jobs::twin_calibration_capture::CalibrationCapture;
use crate::jobs::twin_cell::TwinCell;

/// A calibration of the twin's cell and what it took.
#[derive(Debug, Clone)]
pub struct TwinCalibration {
    /// The nominal cell with the calibrated mount and time offset.
    pub cell: CellConfig,
    /// The calibration itself (mount, δ, σ, consistency before and after).
    pub result: TimeMountCalibration,
    /// Sweeps the capture was cut into.
    pub sweeps: usize,
    /// Profiles of the capture outside every sweep (not used).
    pub profiles_outside_sweeps: usize,
    /// Wall-clock seconds: capture (simulation) and calibration.
    pub seconds: (f64, f64),
}

/// Records `capture` on `twin` and calibrates the mount and clock offset from it.
pub fn calibrate_on_twin(twin: &TwinCell, capture: &CalibrationCapture) -> Result<TwinCalibration> {
    let t = Instant::now();
    let session = twin.record_calibration(capture)?;
    let capture_seconds = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let (cell, result, sweeps, orphans) = calibrate_session(&session)?;
    Ok(TwinCalibration { cell, result, sweeps, profiles_outside_sweeps: orphans, seconds: (capture_seconds, t.elapsed().as_secs_f64()) })
}

/// Calibrates mount and clock offset from a session, starting from the mount and time offset
/// of the cell it records: the calibrated cell, the calibration, its sweeps and the profiles
/// outside every sweep.
pub fn calibrate_session(session: &Session) -> Result<(CellConfig, TimeMountCalibration, usize, usize)> {
    let recorded = CellConfig::from_toml_str(&session.cell_toml, "the calibration session")
        .map_err(|e| Error::BadJob(format!("the calibration session's cell: {e}")))?;
    let (sweeps, orphans) = sweeps_of_session(session, &recorded.flange_from_tcp);
    if sweeps.len() < 2 {
        return Err(Error::BadJob(format!(
            "the calibration session holds {} sweep(s); the calibration compares two or more",
            sweeps.len()
        )));
    }
    let options = TimeMountOptions { initial_time_offset_nanos: ms_to_nanos(recorded.time_offset_ms), ..TimeMountOptions::default() };
    let result = calibrate_time_and_mount(&sweeps, &recorded.flange_from_sensor, &options)?;
    let cell =
        CellConfig { flange_from_sensor: result.flange_from_sensor, time_offset_ms: result.time_offset_nanos as f64 * 1e-6, ..recorded };
    Ok((cell, result, sweeps.len(), orphans))
}

/// A cell file's time offset (ms, the file's unit) in the library's nanoseconds.
fn ms_to_nanos(ms: f64) -> i64 {
    (ms * 1e6).round() as i64
}
