//! One driver interface for every scanner: simulated devices now, recorded sessions and real
//! hardware later.
//!
//! A [`Scanner`] produces one [`Profile`] per call. The caller passes the TRUE pose of the
//! sensor at the exposure (`world_from_sensor`, mm) and the stamp to put on the profile: a
//! simulated scanner ray casts from that pose; a recorded session or a hardware driver ignores
//! the pose (the real world supplies it) and returns what it read. Profile samples are always
//! in the sensor frame (X along the line, Z the measuring direction, mm).
//!
//! The simulated devices ([`crate::profiler::ProfilerModel`], [`crate::lidar::LidarModel`])
//! implement [`SimulatedSensor`], a pure `&self` function of (surface, pose, stamp, seq), so a
//! whole sweep can be simulated in parallel; [`Simulated`] wraps one into a stateful
//! [`Scanner`] that numbers its profiles.

use swath_cloud::Profile;
use swath_geom::Iso3;

use crate::error::{Error, Result};
use swath_mesh::Raycaster;

/// How a scanner measures distance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScannerKind {
    /// Laser triangulation (a line profiler: laser fan plus an offset camera).
    Triangulation,
    /// Time of flight (a 2D LiDAR).
    TimeOfFlight,
}

/// What a scanner is: the facts a pipeline needs before the first profile arrives.
#[derive(Debug, Clone, PartialEq)]
pub struct ScannerInfo {
    /// Model name, e.g. "Keyence LJ-X8400 (simulated)".
    pub model: String,
    /// Measuring principle.
    pub kind: ScannerKind,
    /// Samples in every profile (valid or not).
    pub samples_per_profile: usize,
    /// Highest profile (scan) rate, Hz.
    pub max_rate_hz: f64,
    /// Nearest measurable distance along Z (profiler) or the beam (LiDAR), mm.
    pub min_range_mm: f64,
    /// Farthest measurable distance along Z (profiler) or the beam (LiDAR), mm.
    pub max_range_mm: f64,
}

/// A source of profiles.
pub trait Scanner {
    /// Model, kind, samples per profile, rate and range limits.
    fn info(&self) -> ScannerInfo;
    /// The next profile, stamped `stamp_nanos`. `world_from_sensor` is the true sensor pose at
    /// the exposure (mm); simulated scanners measure from it, recorded or real ones ignore it.
    fn next_profile(&mut self, world_from_sensor: &Iso3, stamp_nanos: i64) -> Result<Profile>;
}

/// The scene as a simulated sensor sees it: a ray caster (world frame, mm) plus the diffuse
/// reflectance (0…1) of every triangle.
#[derive(Debug, Clone)]
pub struct Surface<'a> {
    raycaster: &'a Raycaster,
    reflectance: Vec<f32>,
}

impl<'a> Surface<'a> {
    /// A surface with one reflectance (0…1) per triangle of the ray caster's mesh.
    pub fn new(raycaster: &'a Raycaster, reflectance: Vec<f32>) -> Result<Self> {
        if reflectance.len() != raycaster.triangle_count() {
            return Err(Error::BadParameter {
                what: "reflectance values per triangle (count)".into(),
                value: reflectance.len() as f64,
                why: format!("the mesh has {} triangles", raycaster.triangle_count()),
            });
        }
        if let Some(&bad) = reflectance.iter().find(|r| !(0.0..=1.0).contains(*r)) {
            return Err(Error::BadParameter {
                what: "triangle reflectance".into(),
                value: bad as f64,
                why: "must be within [0, 1]".into(),
            });
        }
        Ok(Self { raycaster, reflectance })
    }

    /// A surface whose every triangle reflects `reflectance` (0…1).
    pub fn uniform(raycaster: &'a Raycaster, reflectance: f32) -> Result<Self> {
        Self::new(raycaster, vec![reflectance; raycaster.triangle_count()])
    }

    /// A surface from a scene: each triangle gets its material's reflectance; a material
    /// index past the scene's material list is an error (never a silent default).
    pub fn from_scene(raycaster: &'a Raycaster, scene: &crate::scene::Scene) -> Result<Self> {
        let reflectance = scene
            .triangle_material
            .iter()
            .enumerate()
            .map(|(t, &m)| {
                scene.materials.get(m as usize).map(|mat| mat.reflectance).ok_or_else(|| Error::BadParameter {
                    what: format!("material index of triangle {t}"),
                    value: m as f64,
                    why: format!("scene '{}' has {} materials", scene.name, scene.materials.len()),
                })
            })
            .collect::<Result<Vec<f32>>>()?;
        Self::new(raycaster, reflectance)
    }

    /// The ray caster (world frame, mm).
    pub fn raycaster(&self) -> &Raycaster {
        self.raycaster
    }

    /// Reflectance (0…1) of triangle `triangle`; 0 for an index past the end.
    pub fn reflectance(&self, triangle: u32) -> f32 {
        self.reflectance.get(triangle as usize).copied().unwrap_or(0.0)
    }
}

/// A simulated device: a pure function from (surface, true pose, stamp, sequence number) to
/// a profile, deterministic for a given seed.
pub trait SimulatedSensor: Sync + Clone {
    /// Model, kind, samples per profile, rate and range limits.
    fn info(&self) -> ScannerInfo;
    /// Seed of all the device's noise.
    fn seed(&self) -> u64;
    /// Replaces the seed of all the device's noise.
    fn set_seed(&mut self, seed: u64);
    /// One profile measured from `world_from_sensor` (mm) at `stamp_nanos` with number `seq`.
    fn measure(&self, surface: &Surface<'_>, world_from_sensor: &Iso3, stamp_nanos: i64, seq: u64) -> Result<Profile>;
}

/// A simulated sensor looking at a surface, numbering its profiles 0, 1, 2, …
pub struct Simulated<'a, S: SimulatedSensor> {
    /// The device model.
    pub sensor: S,
    surface: &'a Surface<'a>,
    next_seq: u64,
}

impl<'a, S: SimulatedSensor> Simulated<'a, S> {
    /// A scanner that measures `surface` with `sensor`, starting at sequence number 0.
    pub fn new(sensor: S, surface: &'a Surface<'a>) -> Self {
        Self { sensor, surface, next_seq: 0 }
    }
}

impl<S: SimulatedSensor> Scanner for Simulated<'_, S> {
    fn info(&self) -> ScannerInfo {
        self.sensor.info()
    }

    fn next_profile(&mut self, world_from_sensor: &Iso3, stamp_nanos: i64) -> Result<Profile> {
        let profile = self.sensor.measure(self.surface, world_from_sensor, stamp_nanos, self.next_seq)?;
        self.next_seq += 1;
        Ok(profile)
    }
}
