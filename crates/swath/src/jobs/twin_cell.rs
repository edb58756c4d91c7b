//! The simulated cell as installed: a true sensor mount and pose-stream latency that differ
//! from the nominal (CAD) cell, kept inside the twin.
//!
//! A job on the twin knows what a user of a real cell knows: the nominal cell
//! ([`TwinCell::nominal`]) and what it measures. It simulates captures through the twin, which
//! uses the truth without showing it, and scores its own result against the truth only at the
//! end, through [`TwinCell::truth`] — never to decide anything.

use swath_acquire::session::Session;
use swath_cell::CellConfig;
use swath_geom::Iso3;

use crate::error::Result;
use crate::jobs::twin_calibration_capture::{perturbed_mount, record_calibration_passes, CalibrationCapture};

/// How far the demo cell's true mount is from its nominal one, in the flange frame: tx, ty, tz
/// (mm), rx, ry, rz (deg) — |t| = 1.12 mm, |r| = 0.50°, what a real install leaves.
pub const DEMO_INSTALL_ERROR: [f64; 6] = [0.8, -0.6, 0.5, 0.3, -0.35, 0.2];

/// Transport latency of the demo robot's pose stream, ns: the true time offset of the demo cell.
pub const DEMO_LATENCY_NANOS: i64 = 12_000_000;

/// The twin's cell: the nominal cell a job is given, and the truth only the simulator uses.
#[derive(Debug, Clone)]
pub struct TwinCell {
    nominal: CellConfig,
    true_flange_from_sensor: Iso3,
    latency_nanos: i64,
}

/// The twin's truth, for scoring a calibration after the fact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwinTruth {
    /// The true mount, mm.
    pub flange_from_sensor: Iso3,
    /// The true clock offset (the pose stream's latency), ns.
    pub time_offset_nanos: i64,
}

/// How far a calibration is from the twin's truth.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CalibrationError {
    /// Distance between the found and the true mount origins, mm.
    pub mount_error_mm: f64,
    /// Angle between the found and the true mount rotations, degrees.
    pub mount_error_deg: f64,
    /// Found minus true clock offset, ms.
    pub time_offset_error_ms: f64,
}

impl TwinCell {
    /// A cell installed `install_error` (tx, ty, tz mm; rx, ry, rz deg, flange frame) off the
    /// nominal mount of `nominal`, whose robot streams its poses `latency_nanos` late. The
    /// nominal cell's own time offset is what the user believes, not the truth.
    pub fn installed(nominal: CellConfig, install_error: &[f64; 6], latency_nanos: i64) -> Self {
        let true_flange_from_sensor = perturbed_mount(&nominal.flange_from_sensor, install_error);
        Self { nominal, true_flange_from_sensor, latency_nanos }
    }

    /// The demo's cell: `nominal` installed [`DEMO_INSTALL_ERROR`] off, [`DEMO_LATENCY_NANOS`] late.
    pub fn demo(nominal: CellConfig) -> Self {
        Self::installed(nominal, &DEMO_INSTALL_ERROR, DEMO_LATENCY_NANOS)
    }

    /// The cell as drawn: what a job may know before it calibrates.
    pub fn nominal(&self) -> &CellConfig {
        &self.nominal
    }

    /// The truth, for scoring only.
    pub fn truth(&self) -> TwinTruth {
        TwinTruth { flange_from_sensor: self.true_flange_from_sensor, time_offset_nanos: self.latency_nanos }
    }

    /// The mount the simulator moves the sensor with (crate-private: jobs do not see it).
    pub(crate) fn true_flange_from_sensor(&self) -> Iso3 {
        self.true_flange_from_sensor
    }

    /// The pose stream's latency the simulator applies, ns (crate-private).
    pub(crate) fn latency_nanos(&self) -> i64 {
        self.latency_nanos
    }

    /// Records a calibration capture (see [`record_calibration_passes`]): the twin moves the
    /// true sensor along paths planned with the nominal mount, and the session records the
    /// nominal cell with no time offset — where a calibration starts. `capture.latency_nanos`
    /// and `capture.mount_error` are the twin's business and are not used.
    pub fn record_calibration(&self, capture: &CalibrationCapture) -> Result<Session> {
        let true_cell = CellConfig { flange_from_sensor: self.true_flange_from_sensor, ..self.nominal.clone() };
        let nominal_mount = self.nominal.flange_from_sensor;
        record_calibration_passes(&true_cell, self.latency_nanos, &nominal_mount, nominal_mount, capture)
    }
}

impl TwinTruth {
    /// How far `flange_from_sensor` (mm) and `time_offset_ms` (ms) are from the truth.
    pub fn error_of(&self, flange_from_sensor: &Iso3, time_offset_ms: f64) -> CalibrationError {
        let t = flange_from_sensor.translation.vector - self.flange_from_sensor.translation.vector;
        CalibrationError {
            mount_error_mm: t.norm(),
            mount_error_deg: flange_from_sensor.rotation.angle_to(&self.flange_from_sensor.rotation).to_degrees(),
            time_offset_error_ms: time_offset_ms - self.time_offset_nanos as f64 * 1e-6,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_demo_cell_is_installed_about_a_millimetre_and_half_a_degree_off_nominal() {
        let twin = TwinCell::demo(CellConfig::default());
        let truth = twin.truth();
        // The nominal mount scored against the truth is the install error itself.
        let e = truth.error_of(&twin.nominal().flange_from_sensor, 0.0);
        let t = (0.64f64 + 0.36 + 0.25).sqrt();
        let r = (0.09f64 + 0.1225 + 0.04).sqrt();
        assert!((e.mount_error_deg - r).abs() < 1e-9, "{e:?}");
        // The translation error is |t| plus the lever of the rotation about the flange origin
        // on the nominal 100 mm stand-off: within |t| ± 100 mm · r.
        let lever = 100.0 * r.to_radians();
        assert!(e.mount_error_mm > t - lever && e.mount_error_mm < t + lever, "{e:?}");
        assert_eq!(e.time_offset_error_ms, -12.0);
        let exact = truth.error_of(&truth.flange_from_sensor, 12.0);
        assert!(exact.mount_error_mm < 1e-12 && exact.mount_error_deg < 1e-9 && exact.time_offset_error_ms.abs() < 1e-12, "{exact:?}");
    }
}
