//! One 360° capture of the double hull by its rotating LiDAR at the nominal position, with the
//! truth the obstacle acceptance is judged against (issue 10 item 3) — the fixture the
//! obstacle tests and the CLI tests share.
//!
//! The LiDAR (the UHG-08LX model) stands at [`NOMINAL_LIDAR_MM`], the cell's centre 800 mm
//! above the floor, its scan plane vertical and containing the stage's vertical axis
//! ([`vertical_scan_mount`] 200 mm above the stage); the stage starts with the scan plane
//! across the block (along y) and turns once (2π at 0.25 rad/s). The points are the scans
//! mapped through their true poses by swath-cloud's [`map_profiles`], each with its sensor
//! origin.
//!
//! Truth, independent of any detector: the same beams (the true sensor poses, the model's beam
//! angles) cast noise-free into the scene mesh, each hit assigned to the part whose triangle it
//! hit and kept under the LiDAR's range and incidence limits; per obstacle of
//! [`DOUBLE_HULL_OBSTACLES`] (touching parts are one obstacle) the box of those hits, in the
//! scene's base frame — the box of the surfaces the LiDAR can see.

use std::f64::consts::{FRAC_PI_2, TAU};

use swath_cloud::{map_profiles, MapOptions, PointCloud};
use swath_geom::{Iso3, Vector3};

use crate::error::Result;
use crate::lidar::LidarModel;
use crate::rotary::{simulate_rotary, vertical_scan_mount, RotaryRecording, RotaryStage, RotarySweepConfig};
use crate::scanner::Surface;
use crate::scenes::double_hull::{build, DoubleHullConfig};
use crate::sweep::Stamping;

/// The LiDAR's nominal origin in the double hull's base frame: the cell's centre, 800 mm above
/// the floor (the sensors issue's default for the Hokuyo fake), mm.
pub const NOMINAL_LIDAR_MM: [f64; 3] = [0.0, 0.0, 800.0];

/// Height of the LiDAR's origin above the rotary stage's origin on its axis, mm.
const MOUNT_HEIGHT_MM: f64 = 200.0;

/// The placed obstacles of the double hull: name → the scene parts it is made of (parts that
/// touch — feeder and hose drum, table top and legs — are one obstacle).
pub const DOUBLE_HULL_OBSTACLES: [(&str, &[&str]); 6] = [
    ("pipe-165", &["pipe-165"]),
    ("pipe-115", &["pipe-115"]),
    ("robot-a", &["robot-a"]),
    ("robot-b", &["robot-b"]),
    ("hose-feeder", &["hose-feeder", "hose-drum"]),
    ("table", &["table-top", "table-leg-0", "table-leg-1", "table-leg-2", "table-leg-3"]),
];

/// The box of one obstacle's LiDAR-visible surfaces, base frame, mm.
#[derive(Debug, Clone, PartialEq)]
pub struct ObstacleTruth {
    /// The obstacle's name (see [`DOUBLE_HULL_OBSTACLES`]).
    pub name: &'static str,
    /// Lower corner, mm.
    pub min: [f64; 3],
    /// Upper corner, mm.
    pub max: [f64; 3],
}

impl ObstacleTruth {
    /// Centre of the box, mm.
    pub fn centre(&self) -> [f64; 3] {
        [0, 1, 2].map(|k| 0.5 * (self.min[k] + self.max[k]))
    }
}

/// The capture and its truth.
#[derive(Debug, Clone)]
pub struct DoubleHullCapture {
    /// The LiDAR's points in the base frame (organised: one row per scan, NaN where a beam
    /// returned nothing), with `sensor_position` and intensity, mm.
    pub cloud: PointCloud,
    /// Per placed obstacle, the box of its visible surfaces (order of [`DOUBLE_HULL_OBSTACLES`]).
    pub obstacles: Vec<ObstacleTruth>,
    /// The raw rotary recording (scans, stage angles, true poses and times).
    pub recording: RotaryRecording,
}

/// The rotary stage of the nominal capture: its axis vertical through [`NOMINAL_LIDAR_MM`],
/// 0.25 rad/s, starting with the scan plane across the block (along y).
pub fn nominal_stage() -> RotaryStage {
    let [x, y, z] = NOMINAL_LIDAR_MM;
    RotaryStage {
        base_from_stage_zero: Iso3::translation(x, y, z - MOUNT_HEIGHT_MM),
        speed_rad_s: 0.25,
        start_angle_rad: FRAC_PI_2, // the scan plane across the block
        ..RotaryStage::default()
    }
}

/// The LiDAR's pose where the nominal capture starts, `base_from_sensor` (mm): at
/// [`NOMINAL_LIDAR_MM`], its scan plane vertical and across the block — where the sensors
/// issue's Hokuyo fake stands by default.
pub fn nominal_base_from_lidar() -> Iso3 {
    let stage = nominal_stage();
    stage.base_from_stage(stage.start_angle_rad) * vertical_scan_mount(MOUNT_HEIGHT_MM)
}

/// Captures the default double hull from [`NOMINAL_LIDAR_MM`] with `noise_mm` range noise
/// (σ, mm; 0 for noise-free ranges); `seed` sets every random draw.
pub fn double_hull_cloud(noise_mm: f64, seed: u64) -> Result<DoubleHullCapture> {
    let scene = build(&DoubleHullConfig::default())?;
    let raycaster = scene.raycaster()?;
    let surface = Surface::from_scene(&raycaster, &scene)?;
    let lidar = LidarModel { range_noise_mm: noise_mm, ..LidarModel::hokuyo_uhg08lx().with_seed(seed) };
    let config = RotarySweepConfig {
        stage: nominal_stage(),
        stage_from_sensor: vertical_scan_mount(MOUNT_HEIGHT_MM),
        sweep_rad: TAU,
        profile_stamping: Stamping::SensorClock,
        start_time_nanos: 0,
        seed: seed ^ 0x5eed,
    };
    let recording = simulate_rotary(&surface, &lidar, &config)?;
    let poses: Vec<Option<Iso3>> = recording.true_base_from_sensor.iter().copied().map(Some).collect();
    let cloud = map_profiles(&recording.profiles, &poses, &MapOptions { with_sensor_position: true, scan_id: None })?.cloud;
    let part_of = |triangle: usize| scene.parts.iter().find(|p| p.triangles.contains(&triangle)).map(|p| p.name.as_str());
    let mut obstacles = Vec::with_capacity(DOUBLE_HULL_OBSTACLES.len());
    for (name, parts) in DOUBLE_HULL_OBSTACLES {
        let (mut min, mut max) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for pose in &recording.true_base_from_sensor {
            for i in 0..lidar.beams {
                let a = lidar.beam_angle_rad(i);
                let dir = pose.rotation * Vector3::new(a.sin(), 0.0, a.cos());
                let Some(hit) = raycaster.cast(pose.translation.vector.into(), dir.into(), lidar.max_range_mm) else { continue };
                let seen = -Vector3::from(hit.normal).dot(&dir) >= lidar.max_incidence_rad.cos();
                if hit.distance_mm < lidar.min_range_mm || !seen || !part_of(hit.triangle as usize).is_some_and(|p| parts.contains(&p)) {
                    continue;
                }
                for k in 0..3 {
                    min[k] = min[k].min(hit.point[k]);
                    max[k] = max[k].max(hit.point[k]);
                }
            }
        }
        obstacles.push(ObstacleTruth { name, min, max });
    }
    Ok(DoubleHullCapture { cloud, obstacles, recording })
}
