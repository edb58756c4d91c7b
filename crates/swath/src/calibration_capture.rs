//! Calibration captures on the twin, and sessions cut back into sweeps for the calibrations.
//!
//! [`record_calibration_session`] drives the profiler over the built-in `cuboid` (a
//! 200 × 150 × 100 mm box on the ground) in the six straight passes of
//! [`swath_twin::plans::calibration_plan`]: pairs in opposite directions at 100–150 mm/s (so a
//! clock offset shows as a disagreement between them), four view corners, three yaws and two
//! tilt magnitudes (15° and 45°, so every mount direction — including a shift along the sensor
//! Z — is observable). The twin moves the sensor with the TRUE mount of the cell; the session
//! records the cell with a deliberately wrong "drawing" mount and no time offset, which is
//! what a calibration starts from.
//!
//! [`sweeps_of_session`] cuts a session back into its sweeps at gaps in the pose stream.

use swath_acquire::session::{Session, SessionMeta, Truth};
use swath_calib::SweepData;
use swath_cell::CellConfig;
use swath_geom::pose::Convention;
use swath_geom::{Iso3, Vector3};
use swath_twin::plans::{calibration_plan, calibration_tcp_path};
use swath_twin::profiler::ProfilerModel;
use swath_twin::robot::RobotStreamModel;
use swath_twin::scanner::Surface;
use swath_twin::scene::builtin_scene;
use swath_twin::sweep::{simulate_sweep_on, SweepConfig};

use crate::error::{Error, Result};
use crate::replay::append_recording;

/// Settings of a calibration capture.
#[derive(Debug, Clone)]
pub struct CalibrationCapture {
    /// True transport latency of the pose stream, ns (the δ a calibration should find).
    pub latency_nanos: i64,
    /// Samples per profile.
    pub samples: usize,
    /// Profile spacing, mm.
    pub spacing_mm: f64,
    /// Length of every pass, mm.
    pub length_mm: f64,
    /// Robot repeatability per pose sample, mm and degrees.
    pub robot_noise: (f64, f64),
    /// Range noise of the profiler, mm.
    pub sensor_noise_mm: f64,
    /// The error of the "drawing" mount the session records: tx, ty, tz (mm), rx, ry, rz (deg).
    pub mount_error: [f64; 6],
    /// Seed of all noise.
    pub seed: u64,
}

impl Default for CalibrationCapture {
    /// 20 ms latency, 400 samples every 0.8 mm over 280 mm, robot 0.02 mm / 0.001°, sensor
    /// 0.04 mm, a drawing mount off by (1.5, −1, 2) mm and (0.6, −0.8, 0.5)°.
    fn default() -> Self {
        Self {
            latency_nanos: 20_000_000,
            samples: 400,
            spacing_mm: 0.8,
            length_mm: 280.0,
            robot_noise: (0.02, 0.001),
            sensor_noise_mm: 0.04,
            mount_error: [1.5, -1.0, 2.0, 0.6, -0.8, 0.5],
            seed: 7,
        }
    }
}

/// The drawing mount: the true one moved by `error` (mm, degrees) in the flange frame.
pub fn perturbed_mount(true_flange_from_sensor: &Iso3, error: &[f64; 6]) -> Iso3 {
    let delta = Iso3::new(Vector3::new(error[0], error[1], error[2]), Vector3::new(error[3], error[4], error[5]).map(f64::to_radians));
    delta * true_flange_from_sensor
}

/// Simulates the six passes with the cell's TRUE mount and TCP and records them as one
/// session whose cell carries the drawing mount and no time offset.
pub fn record_calibration_session(cell: &CellConfig, capture: &CalibrationCapture) -> Result<Session> {
    let scene = builtin_scene("cuboid")?;
    let raycaster = scene.raycaster()?;
    let surface = Surface::new(&raycaster, scene.triangle_reflectance())?;
    let sensor = ProfilerModel { samples: capture.samples, range_noise_mm: capture.sensor_noise_mm, ..ProfilerModel::lj_x8400() }
        .with_seed(capture.seed);
    let robot = RobotStreamModel {
        rate_hz: cell.pose_rate_hz,
        latency_nanos: capture.latency_nanos,
        pose_noise_mm: capture.robot_noise.0,
        pose_noise_deg: capture.robot_noise.1,
        ..RobotStreamModel::default()
    };
    let recorded_cell = CellConfig {
        flange_from_sensor: perturbed_mount(&cell.flange_from_sensor, &capture.mount_error),
        time_offset_ms: 0.0,
        ..cell.clone()
    };
    let mut session =
        Session { cell_toml: recorded_cell.to_toml_string().map_err(|e| Error::BadJob(e.to_string()))?, ..Session::default() };
    let mut truth = Truth { scene: scene.name.clone(), ..Truth::default() };
    for (i, pass) in calibration_plan().iter().enumerate() {
        let config = SweepConfig {
            speed_mm_s: pass.speed_mm_s,
            profile_spacing_mm: capture.spacing_mm,
            flange_from_sensor: cell.flange_from_sensor,
            flange_from_tcp: cell.flange_from_tcp,
            robot,
            start_time_nanos: 10_000_000_000 * (i as i64 + 1),
            seed: capture.seed * 100 + i as u64,
            ..SweepConfig::default()
        };
        let path = calibration_tcp_path(pass, capture.length_mm, &cell.flange_from_sensor, &cell.flange_from_tcp)?;
        append_recording(&mut session, &mut truth, simulate_sweep_on(&surface, &sensor, &path, &config)?);
    }
    session.truth = Some(truth);
    session.meta = SessionMeta {
        name: "calibration capture (cuboid, six passes)".into(),
        created: String::new(),
        robot_convention: Some(Convention::Kuka),
        notes: format!(
            "simulated by swath: true latency {} ms; the recorded cell has a drawing mount and no time offset",
            capture.latency_nanos as f64 * 1e-6
        ),
    };
    Ok(session)
}

/// Longest pause inside one sweep's pose stream; a longer one starts a new sweep, ns.
pub const SWEEP_BREAK_NANOS: i64 = 1_000_000_000;

/// Cuts a session into sweeps at pauses of the pose stream longer than [`SWEEP_BREAK_NANOS`];
/// each profile goes with the sweep whose pose stamps span its stamp. Profiles outside every
/// sweep are counted in the second value, not silently lost.
pub fn sweeps_of_session(session: &Session, flange_from_tcp: &Iso3) -> (Vec<SweepData>, usize) {
    let mut sweeps: Vec<SweepData> = Vec::new();
    for &(stamp, pose) in &session.poses {
        let new_sweep = sweeps.last().and_then(|s| s.base_from_tcp.last()).is_none_or(|&(last, _)| stamp - last > SWEEP_BREAK_NANOS);
        if new_sweep {
            sweeps.push(SweepData { profiles: Vec::new(), base_from_tcp: Vec::new(), flange_from_tcp: *flange_from_tcp });
        }
        if let Some(s) = sweeps.last_mut() {
            s.base_from_tcp.push((stamp, pose));
        }
    }
    let mut orphans = 0;
    for profile in &session.profiles {
        let home = sweeps.iter_mut().find(|s| matches!((s.base_from_tcp.first(), s.base_from_tcp.last()), (Some(a), Some(b)) if a.0 <= profile.stamp_nanos && profile.stamp_nanos <= b.0));
        match home {
            Some(s) => s.profiles.push(profile.clone()),
            None => orphans += 1,
        }
    }
    (sweeps, orphans)
}
