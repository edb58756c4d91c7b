//! A conveyor belt carrying the part past a fixed sensor, with an incremental encoder.
//!
//! Frames: the scene is given in the belt frame at the capture start (`scene`, = base at
//! t₀); the belt moves the part along +X at `speed_mm_s`. After the belt has travelled `b` mm
//! the part is at `T(+b·x̂)·scene`, which is the same as the fixed sensor moving by `−b` in the
//! scene: `scene_from_sensor(b) = T(−b·x̂) · base_from_sensor`. That is how the twin ray casts
//! the static scene mesh.
//!
//! The encoder counts `counts_per_mm` per mm of belt travel on a `u32` counter that wraps
//! (`counter = encoder_start + round(b · counts_per_mm) mod 2³²`). The sensor is triggered
//! every `trigger_counts` counts (like a profiler's encoder input), so profile k is exposed at
//! belt travel `b_k = k · trigger_counts / counts_per_mm`, true time `start + b_k / speed`, and
//! reports counter `encoder_start + k · trigger_counts` (wrapping).

use swath_cloud::Profile;
use swath_geom::Iso3;

use crate::error::{Error, Result};
use crate::noise::mix64;
use crate::scanner::{SimulatedSensor, Surface};
use crate::sweep::{check_rate, measure_all, reseeded, Stamping, MAX_PROFILES};

/// The belt and its encoder.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConveyorModel {
    /// Belt speed along +X, mm/s.
    pub speed_mm_s: f64,
    /// Encoder resolution, counts per mm of belt travel (e.g. 100).
    pub counts_per_mm: f64,
    /// Counter value at the capture start (wraps at 2³²).
    pub encoder_start: u32,
}

impl Default for ConveyorModel {
    fn default() -> Self {
        Self { speed_mm_s: 100.0, counts_per_mm: 100.0, encoder_start: 0 }
    }
}

impl ConveyorModel {
    /// Counter value after `belt_mm` of travel (wrapping u32).
    pub fn encoder_counts(&self, belt_mm: f64) -> u32 {
        let counts = (belt_mm * self.counts_per_mm).round() as i64;
        (self.encoder_start as i64).wrapping_add(counts) as u32
    }

    /// Belt travel (mm) between two counter readings, assuming less than 2³¹ counts between them.
    pub fn travel_mm(&self, from_counts: u32, to_counts: u32) -> f64 {
        to_counts.wrapping_sub(from_counts) as i32 as f64 / self.counts_per_mm
    }

    /// Checks speed and resolution are finite and > 0.
    pub fn validate(&self) -> Result<()> {
        for (what, v) in [("conveyor speed (mm/s)", self.speed_mm_s), ("conveyor encoder counts per mm", self.counts_per_mm)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::BadParameter { what: what.into(), value: v, why: "must be finite and > 0".into() });
            }
        }
        Ok(())
    }
}

/// How to record a part passing under a fixed sensor.
#[derive(Debug, Clone, PartialEq)]
pub struct ConveyorSweepConfig {
    /// The belt.
    pub conveyor: ConveyorModel,
    /// The fixed sensor in the base (belt at t₀) frame, mm.
    pub base_from_sensor: Iso3,
    /// Belt travel covered by the capture, mm.
    pub length_mm: f64,
    /// Encoder counts between two profiles (trigger divider, ≥ 1).
    pub trigger_counts: u32,
    /// Which clock stamps the profiles.
    pub profile_stamping: Stamping,
    /// True time at which the capture starts (belt travel 0), ns.
    pub start_time_nanos: i64,
    /// Seed of this capture's randomness.
    pub seed: u64,
}

/// The conveyor capture and its ground truth.
#[derive(Debug, Clone, PartialEq)]
pub struct ConveyorRecording {
    /// The profiles in exposure order.
    pub profiles: Vec<Profile>,
    /// Encoder counter latched with every profile (wrapping u32).
    pub encoder_counts: Vec<u32>,
    /// Ground truth: belt travel at every exposure, mm.
    pub true_belt_mm: Vec<f64>,
    /// Ground truth: the sensor in the scene frame (the belt at t₀) at every exposure, mm.
    pub true_scene_from_sensor: Vec<Iso3>,
    /// Ground truth: true exposure times, ns.
    pub true_exposure_nanos: Vec<i64>,
}

/// Simulates a conveyor capture (see the module docs); `surface` is the scene in the belt
/// frame at t₀.
pub fn simulate_conveyor<S: SimulatedSensor>(surface: &Surface<'_>, sensor: &S, config: &ConveyorSweepConfig) -> Result<ConveyorRecording> {
    let belt = config.conveyor;
    belt.validate()?;
    if config.trigger_counts == 0 || !(config.length_mm.is_finite() && config.length_mm >= 0.0) {
        return Err(Error::BadParameter {
            what: "conveyor trigger counts / length (mm)".into(),
            value: if config.trigger_counts == 0 { 0.0 } else { config.length_mm },
            why: "trigger must be ≥ 1 count and length finite and ≥ 0".into(),
        });
    }
    let spacing_mm = config.trigger_counts as f64 / belt.counts_per_mm;
    check_rate(sensor, belt.speed_mm_s / spacing_mm)?;
    let count = (config.length_mm / spacing_mm + 1e-9).floor() as usize + 1;
    if count > MAX_PROFILES {
        return Err(Error::BadParameter {
            what: "profiles in one conveyor capture".into(),
            value: count as f64,
            why: format!("must be ≤ {MAX_PROFILES}"),
        });
    }
    let true_belt_mm: Vec<f64> = (0..count).map(|k| k as f64 * spacing_mm).collect();
    let true_exposure_nanos: Vec<i64> =
        true_belt_mm.iter().map(|b| config.start_time_nanos + (b / belt.speed_mm_s * 1e9).round() as i64).collect();
    let true_scene_from_sensor: Vec<Iso3> =
        true_belt_mm.iter().map(|&b| Iso3::translation(-b, 0.0, 0.0) * config.base_from_sensor).collect();
    let encoder_counts = (0..count as u32).map(|k| belt.encoder_start.wrapping_add(k.wrapping_mul(config.trigger_counts))).collect();
    let stamps = config.profile_stamping.stamps(&true_exposure_nanos, mix64(config.seed ^ 2))?;
    let profiles = measure_all(&reseeded(sensor, config.seed), surface, &true_scene_from_sensor, &stamps)?;
    Ok(ConveyorRecording { profiles, encoder_counts, true_belt_mm, true_scene_from_sensor, true_exposure_nanos })
}
