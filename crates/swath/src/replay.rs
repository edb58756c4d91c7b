//! Sessions: record a simulated capture to a [`Session`] and build clouds back from one.
//!
//! A session holds the cell configuration it was captured with (TOML), so replaying it needs
//! nothing else; a calibration file or an explicit time offset override what the cell says.
//! To hand a session's profiles out one by one, use [`swath_acquire::RecordedScanner`].

use swath_acquire::session::{Session, SessionMeta, Truth};
use swath_acquire::{build_cloud, AcquireConfig, AcquireReport};
use swath_cell::{Calibration, CellConfig};
use swath_cloud::PointCloud;
use swath_geom::pose::Convention;

use swath_twin::sweep::SweepRecording;

use crate::error::{Error, Result};
use crate::jobs::steel_node_scan::{simulate, stamped_poses, PreparedScene, ScanJob};

/// Simulates the sweeps `indices` of `job` into one session: profiles renumbered 0, 1, 2, … in
/// capture order, the robot streams concatenated (sweeps are seconds apart), the cell as the
/// job uses it (sensor as TCP, time offset as calibrated), and the ground truth.
pub fn record_session(job: &ScanJob, prepared: &PreparedScene, indices: &[usize], cell: &CellConfig) -> Result<Session> {
    let mut session = Session { cell_toml: session_cell(job, cell).to_toml_string().map_err(cell_error)?, ..Session::default() };
    let mut truth = Truth { scene: job.scene.name.clone(), ..Truth::default() };
    for &index in indices {
        append_recording(&mut session, &mut truth, simulate(job, prepared, index)?);
    }
    session.truth = Some(truth);
    session.meta = SessionMeta {
        name: format!("{} sweeps {:?}", job.scene.name, indices),
        created: String::new(),
        robot_convention: Some(Convention::Kuka),
        notes: format!(
            "simulated by swath: {} at {} mm/s, pose stream {} Hz",
            job.profiler.name, job.sweep.speed_mm_s, job.sweep.robot.rate_hz
        ),
    };
    Ok(session)
}

/// Appends one simulated sweep to a session: its pose stream (with the robot's KUKA values),
/// its profiles renumbered to follow the session's, and its ground truth.
pub fn append_recording(session: &mut Session, truth: &mut Truth, recording: SweepRecording) {
    let offset = session.profiles.len() as u64;
    session.poses.extend(stamped_poses(&recording));
    session.pose_values.extend(recording.poses.iter().map(|p| p.kuka_xyzabc.to_vec()));
    session.profiles.extend(recording.profiles.into_iter().map(|mut p| {
        p.seq += offset;
        p
    }));
    truth.base_from_sensor.extend(recording.true_base_from_sensor);
    truth.exposure_nanos.extend(recording.true_exposure_nanos);
}

/// The cell a job's session records: the given cell with the sensor as TCP and the job's
/// calibrated time offset.
fn session_cell(job: &ScanJob, cell: &CellConfig) -> CellConfig {
    CellConfig {
        flange_from_sensor: job.acquire.flange_from_sensor,
        flange_from_tcp: job.acquire.flange_from_tcp,
        time_offset_ms: job.acquire.time_offset_nanos as f64 * 1e-6,
        ..cell.clone()
    }
}

fn cell_error(e: swath_cell::Error) -> Error {
    Error::BadJob(format!("cell configuration: {e}"))
}

/// What overrides the session's own cell when building.
#[derive(Debug, Clone, Default)]
pub struct BuildOverrides {
    /// Apply this calibration (mount and time offset).
    pub calibration: Option<Calibration>,
    /// Use this time offset, ms (after the calibration, so it wins).
    pub time_offset_ms: Option<f64>,
    /// Longest gap between two poses to interpolate across, ms (default: the pose buffer's).
    pub max_gap_ms: Option<f64>,
}

/// The acquisition settings a session's cell (plus overrides) implies.
pub fn acquire_config(session: &Session, overrides: &BuildOverrides) -> Result<AcquireConfig> {
    let mut cell = if session.cell_toml.trim().is_empty() {
        CellConfig::default()
    } else {
        CellConfig::from_toml_str(&session.cell_toml, "session cell").map_err(cell_error)?
    };
    if let Some(calibration) = &overrides.calibration {
        cell = cell.with_calibration(calibration);
    }
    if let Some(ms) = overrides.time_offset_ms {
        cell.time_offset_ms = ms;
    }
    let mut pose_buffer = swath_geom::PoseBufferConfig::default();
    if let Some(ms) = overrides.max_gap_ms {
        pose_buffer.max_gap_nanos = (ms * 1e6).round() as i64;
    }
    Ok(AcquireConfig { pose_buffer, with_sensor_position: true, ..AcquireConfig::from_cell(&cell) })
}

/// Builds the organised cloud of a session (world frame, mm).
pub fn build_session_cloud(session: &Session, overrides: &BuildOverrides) -> Result<(PointCloud, AcquireReport, AcquireConfig)> {
    let config = acquire_config(session, overrides)?;
    let (cloud, report) = build_cloud(&session.profiles, &session.poses, &config)?;
    Ok((cloud, report, config))
}
