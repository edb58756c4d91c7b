//! Twin scenarios shared by the calibration tests (`twin_*.rs`): the true cell, the
//! calibration plan over the built-in `cuboid` simulated into sweeps, and the touches of the
//! reflective marker of the built-in `tcp-marker` (plan: `swath_twin::plans`). Base frame, mm; the plans speak degrees. Ground truth of every test is
//! [`true_mount`] (and [`tcp_frame`]), never an output of a calibration.

// Each test binary compiles this module and uses only part of it.
#![allow(dead_code)]

use swath_calib::mount::retract_mount;
use swath_calib::{FlangeTrajectory, MarkerPass, SweepData};
use swath_geom::{Iso3, Vector3};
use swath_twin::plans::MarkerTouches;
use swath_twin::plans::{calibration_tcp_path, marker_touch_tcp_path, Pass, MARKER_TOUCH_VIEWS};
use swath_twin::profiler::ProfilerModel;
use swath_twin::robot::RobotStreamModel;
use swath_twin::scanner::Surface;
use swath_twin::scene::{builtin_scene, Scene};
use swath_twin::scenes::tcp_marker::MARKER_TOP_MM;
use swath_twin::sweep::{simulate_sweep_on, SweepConfig};

/// The twin's true `flange_from_sensor`: (40, −25, 180) mm, rotation vector (0.03, −0.05, 1.2) rad.
pub fn true_mount() -> Iso3 {
    Iso3::new(Vector3::new(40.0, -25.0, 180.0), Vector3::new(0.03, -0.05, 1.2))
}

/// The TCP of the cuboid sweeps, `flange_from_tcp`: 250 mm along the flange Z.
pub fn tool() -> Iso3 {
    Iso3::translation(0.0, 0.0, 250.0)
}

/// The true mount moved by a few mm and about a degree: the "initial guess" of a CAD drawing.
pub fn initial_guess() -> Iso3 {
    retract_mount(&true_mount(), &[1.5, -1.0, 2.0, 0.6f64.to_radians(), -0.8f64.to_radians(), 0.5f64.to_radians()])
}

/// The true mount rotated by about a degree, translation kept: the nominal mount of the marker tests.
pub fn nominal_mount() -> Iso3 {
    retract_mount(&true_mount(), &[0.0, 0.0, 0.0, 0.6f64.to_radians(), -0.8f64.to_radians(), 0.5f64.to_radians()])
}

/// How the passes over the cuboid are simulated: robot latency and noise seeds, profiler
/// samples and profile spacing. Robot 250 Hz with 0.02 mm / 0.001° per pose sample, profiler
/// range noise 0.04 mm, every pass 280 mm long.
pub struct CuboidCapture {
    /// True transport latency of the pose stream, ns.
    pub latency_nanos: i64,
    /// Seed of the profiler noise; pass `i` seeds its sweep with `100 · seed + i + sweep_seed_offset`.
    pub seed: u64,
    /// Added to every sweep seed.
    pub sweep_seed_offset: u64,
    /// Samples per profile.
    pub samples: usize,
    /// Profile spacing, mm.
    pub spacing_mm: f64,
}

impl CuboidCapture {
    /// 400 samples per profile, profiles 0.8 mm apart, sweep seeds `100 · seed + i`.
    pub fn new(latency_nanos: i64, seed: u64) -> Self {
        Self { latency_nanos, seed, sweep_seed_offset: 0, samples: 400, spacing_mm: 0.8 }
    }
}

/// Simulates `passes` over the built-in `cuboid` with the true mount and [`tool`], pass `i`
/// starting at `(i + 1)` s, into the sweeps a calibration takes.
pub fn simulate_plan(passes: &[Pass], capture: &CuboidCapture) -> Vec<SweepData> {
    let scene = builtin_scene("cuboid").unwrap();
    let raycaster = scene.raycaster().unwrap();
    let surface = Surface::new(&raycaster, scene.triangle_reflectance()).unwrap();
    let sensor = ProfilerModel { samples: capture.samples, range_noise_mm: 0.04, ..ProfilerModel::lj_x8400() }.with_seed(capture.seed);
    let robot = RobotStreamModel {
        rate_hz: 250.0,
        latency_nanos: capture.latency_nanos,
        pose_noise_mm: 0.02,
        pose_noise_deg: 0.001,
        ..RobotStreamModel::default()
    };
    passes
        .iter()
        .enumerate()
        .map(|(i, pass)| {
            let config = SweepConfig {
                speed_mm_s: pass.speed_mm_s,
                profile_spacing_mm: capture.spacing_mm,
                flange_from_sensor: true_mount(),
                flange_from_tcp: tool(),
                robot,
                start_time_nanos: 1_000_000_000 * (i as i64 + 1),
                seed: capture.seed * 100 + i as u64 + capture.sweep_seed_offset,
                ..SweepConfig::default()
            };
            let path = calibration_tcp_path(pass, 280.0, &true_mount(), &tool()).unwrap();
            let rec = simulate_sweep_on(&surface, &sensor, &path, &config).unwrap();
            SweepData {
                profiles: rec.profiles,
                base_from_tcp: rec.poses.iter().map(|p| (p.stamp_nanos, p.base_from_tcp)).collect(),
                flange_from_tcp: tool(),
            }
        })
        .collect()
}

/// Marker top centre, base frame, mm (the built-in scene `tcp-marker`).
pub const MARKER: [f64; 3] = MARKER_TOP_MM;

/// The built-in `tcp-marker` scene: a 4 mm-radius disc of reflectance 0.95 on a dark
/// 200 × 200 × 5 mm plate (0.05), its top at [`MARKER`].
pub fn marker_scene() -> Scene {
    builtin_scene("tcp-marker").unwrap()
}

/// The TCP frame: the sensor frame moved to the line middle at 380 mm.
pub fn tcp_frame() -> Iso3 {
    true_mount() * Iso3::translation(0.0, 0.0, 380.0)
}

/// Passes over the marker as planned by [`swath_twin::plans::marker_touch_tcp_path`]: 10 mm/s,
/// profiles 0.1 mm apart, pass `i` starting at `(i + 1)` s, true mount and [`tcp_frame`].
pub fn marker_passes(robot: RobotStreamModel, sensor: &ProfilerModel, touches: &MarkerTouches) -> Vec<MarkerPass> {
    let scene = marker_scene();
    let raycaster = scene.raycaster().unwrap();
    let surface = Surface::new(&raycaster, scene.triangle_reflectance()).unwrap();
    (0..MARKER_TOUCH_VIEWS.len())
        .map(|i| {
            let path = marker_touch_tcp_path(i, touches, &true_mount(), &tcp_frame()).unwrap();
            let config = SweepConfig {
                speed_mm_s: 10.0,
                profile_spacing_mm: 0.1,
                flange_from_sensor: true_mount(),
                flange_from_tcp: tcp_frame(),
                robot,
                start_time_nanos: 1_000_000_000 * (i as i64 + 1),
                seed: touches.seed_base + i as u64,
                ..SweepConfig::default()
            };
            let rec = simulate_sweep_on(&surface, sensor, &path, &config).unwrap();
            let stream: Vec<(i64, Iso3)> = rec.poses.iter().map(|p| (p.stamp_nanos, p.base_from_tcp)).collect();
            let trajectory = FlangeTrajectory::new(&stream, &tcp_frame()).unwrap();
            let base_from_flange = rec.profiles.iter().map(|p| trajectory.base_from_flange_at(p.stamp_nanos, 0.0)).collect();
            MarkerPass { profiles: rec.profiles, base_from_flange }
        })
        .collect()
}
