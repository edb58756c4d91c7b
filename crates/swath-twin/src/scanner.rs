//! The simulated side of the scanner interface: sensors that need the TRUE pose.
//!
//! The driver interface real sensors and recordings implement is [`swath_acquire::Scanner`]:
//! it hands out stamped profiles and never takes the robot's pose. A simulated sensor must ray
//! cast from the true sensor pose at each exposure (`world_from_sensor`, mm), so it takes that
//! pose through its own types here. Profile samples are always in the sensor frame (X along
//! the line, Z the measuring direction, mm).
//!
//! The simulated devices ([`crate::profiler::ProfilerModel`], [`crate::lidar::LidarModel`])
//! implement [`SimulatedSensor`], a pure `&self` function of (surface, pose, stamp, seq), so a
//! whole sweep can be simulated in parallel; [`Simulated`] wraps one into a stateful device
//! that numbers its profiles, and [`SimulatedScanner`] drives it through a list of true
//! exposures so that it is a [`Scanner`] like any other.

use std::collections::VecDeque;

use swath_acquire::scanner::{Scanner, ScannerInfo};
use swath_cloud::Profile;
use swath_geom::Iso3;

use crate::error::{Error, Result};
use swath_mesh::Raycaster;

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

    /// The next profile, measured from the true sensor pose `world_from_sensor` (mm) and
    /// stamped `stamp_nanos`.
    pub fn measure_next(&mut self, world_from_sensor: &Iso3, stamp_nanos: i64) -> Result<Profile> {
        let profile = self.sensor.measure(self.surface, world_from_sensor, stamp_nanos, self.next_seq)?;
        self.next_seq += 1;
        Ok(profile)
    }

    /// A [`Scanner`] that measures at each of `exposures` in turn: (stamp ns, true
    /// `world_from_sensor`, mm), then ends.
    pub fn along(self, exposures: impl IntoIterator<Item = (i64, Iso3)>) -> SimulatedScanner<'a, S> {
        SimulatedScanner { device: self, exposures: exposures.into_iter().collect() }
    }
}

/// A simulated sensor driven through a fixed list of true exposures: the adapter that makes
/// it a [`Scanner`] (the pose stays on the simulated side).
pub struct SimulatedScanner<'a, S: SimulatedSensor> {
    device: Simulated<'a, S>,
    exposures: VecDeque<(i64, Iso3)>,
}

impl<S: SimulatedSensor> SimulatedScanner<'_, S> {
    /// Exposures not yet measured.
    pub fn remaining(&self) -> usize {
        self.exposures.len()
    }
}

impl<S: SimulatedSensor> Scanner for SimulatedScanner<'_, S> {
    type Error = Error;

    fn info(&self) -> ScannerInfo {
        self.device.sensor.info()
    }

    fn next_profile(&mut self) -> Result<Option<Profile>> {
        let Some((stamp_nanos, world_from_sensor)) = self.exposures.pop_front() else {
            return Ok(None);
        };
        self.device.measure_next(&world_from_sensor, stamp_nanos).map(Some)
    }
}
