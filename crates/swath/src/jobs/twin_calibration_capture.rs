//! The calibration capture on the twin: six passes over the cuboid for a time + mount calibration.
//!
//! [`record_calibration_session`] drives the profiler over the built-in `cuboid` (a
//! 200 × 150 × 100 mm box on the ground) in the six straight passes of
//! [`swath_twin::plans::calibration_plan`]: pairs in opposite directions at 100–150 mm/s (so a
//! clock offset shows as a disagreement between them), four view corners, three yaws and two
//! tilt magnitudes (15° and 45°, so every mount direction — including a shift along the sensor
//! Z — is observable). The twin moves the sensor with the TRUE mount of the cell; the session
//! records the cell with a deliberately wrong "drawing" mount and no time offset, which is
//! what a calibration starts from. [`record_calibration_passes`] separates what the twin
//! does (true mount, latency) from what the planner and the session believe (the nominal mount),
//! for [`crate::jobs::twin_cell::TwinCell`].

use swath_acquire::session::{Session, SessionMeta};
use swath_cell::CellConfig;
use swath_geom::pose::Convention;
use swath_geom::{Iso3, Vector3};
use swath_twin::plans::{calibration_plan, calibration_tcp_path};
use swath_twin::scanner::Surface;
use swath_twin::scene::builtin_scene;
use swath_twin::sweep::{simulate_sweep_on, SweepConfig};

use crate::error::Result;
use crate::jobs::capture_setup::{capture_profiler, capture_robot, start_session};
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

/// Simulates the six passes with the cell's TRUE mount and TCP (planned with that mount too)
/// and records them as one session whose cell carries the drawing mount of `capture` and no
/// time offset.
pub fn record_calibration_session(cell: &CellConfig, capture: &CalibrationCapture) -> Result<Session> {
    let drawing = perturbed_mount(&cell.flange_from_sensor, &capture.mount_error);
    record_calibration_passes(cell, capture.latency_nanos, &cell.flange_from_sensor, drawing, capture)
}

/// Simulates the six passes of `capture` with the mount of `true_cell` and a pose stream
/// `latency_nanos` late, the paths planned for the sensor at `planned_mount` (what the planner
/// believes), and records them as one session whose cell is `true_cell` with `recorded_mount`
/// and no time offset. `capture.latency_nanos` and `capture.mount_error` are not used.
pub fn record_calibration_passes(
    true_cell: &CellConfig,
    latency_nanos: i64,
    planned_mount: &Iso3,
    recorded_mount: Iso3,
    capture: &CalibrationCapture,
) -> Result<Session> {
    let scene = builtin_scene("cuboid")?;
    let raycaster = scene.raycaster()?;
    let surface = Surface::new(&raycaster, scene.triangle_reflectance())?;
    let sensor = capture_profiler(capture.samples, capture.sensor_noise_mm, capture.seed);
    let robot = capture_robot(true_cell, latency_nanos, capture.robot_noise);
    let (mut session, mut truth) = start_session(true_cell, recorded_mount, &scene.name)?;
    for (i, pass) in calibration_plan().iter().enumerate() {
        let config = SweepConfig {
            speed_mm_s: pass.speed_mm_s,
            profile_spacing_mm: capture.spacing_mm,
            flange_from_sensor: true_cell.flange_from_sensor,
            flange_from_tcp: true_cell.flange_from_tcp,
            robot,
            start_time_nanos: 10_000_000_000 * (i as i64 + 1),
            seed: capture.seed * 100 + i as u64,
            ..SweepConfig::default()
        };
        let path = calibration_tcp_path(pass, capture.length_mm, planned_mount, &true_cell.flange_from_tcp)?;
        append_recording(&mut session, &mut truth, simulate_sweep_on(&surface, &sensor, &path, &config)?);
    }
    session.truth = Some(truth);
    session.meta = SessionMeta {
        name: "calibration capture (cuboid, six passes)".into(),
        created: String::new(),
        robot_convention: Some(Convention::Kuka),
        notes: format!(
            "simulated by swath: true latency {} ms; the recorded cell has a drawing mount and no time offset",
            latency_nanos as f64 * 1e-6
        ),
    };
    Ok(session)
}
