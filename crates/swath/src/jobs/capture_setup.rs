//! What every capture on the twin starts from: its profiler, its robot stream and an empty
//! session that records the cell the calibration will start from.

use swath_acquire::session::{Session, Truth};
use swath_cell::CellConfig;
use swath_geom::Iso3;
use swath_twin::profiler::ProfilerModel;
use swath_twin::robot::RobotStreamModel;

use crate::error::{Error, Result};

/// The capture's profiler: the LJ-X8400 class with `samples` per profile and range noise σ (mm).
pub(crate) fn capture_profiler(samples: usize, range_noise_mm: f64, seed: u64) -> ProfilerModel {
    ProfilerModel { samples, range_noise_mm, ..ProfilerModel::lj_x8400() }.with_seed(seed)
}

/// The capture's robot stream at the cell's rate, with a transport latency (ns) and a
/// repeatability (mm, degrees) per pose sample.
pub(crate) fn capture_robot(cell: &CellConfig, latency_nanos: i64, noise_mm_deg: (f64, f64)) -> RobotStreamModel {
    RobotStreamModel {
        rate_hz: cell.pose_rate_hz,
        latency_nanos,
        pose_noise_mm: noise_mm_deg.0,
        pose_noise_deg: noise_mm_deg.1,
        ..RobotStreamModel::default()
    }
}

/// An empty session recording `cell` with the given (wrong, to be calibrated) mount and no time
/// offset, and its empty ground truth for `scene`.
pub(crate) fn start_session(cell: &CellConfig, recorded_mount: Iso3, scene: &str) -> Result<(Session, Truth)> {
    let recorded_cell = CellConfig { flange_from_sensor: recorded_mount, time_offset_ms: 0.0, ..cell.clone() };
    let cell_toml = recorded_cell.to_toml_string().map_err(|e| Error::BadJob(e.to_string()))?;
    Ok((Session { cell_toml, ..Session::default() }, Truth { scene: scene.to_string(), ..Truth::default() }))
}
