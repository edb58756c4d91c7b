//! A rotary stage turning a 2D LiDAR about a vertical axis (the double-hull system's 360°
//! sweep).
//!
//! Frames: the stage frame's Z axis is the rotation axis, through its origin;
//! `base_from_stage(α) = base_from_stage_zero · Rz(α)`. The LiDAR is mounted on the turning
//! part: `base_from_sensor(α) = base_from_stage(α) · stage_from_sensor`. The stage turns at a
//! constant `speed_rad_s` from `start_angle_rad`; the LiDAR scans at its own rate
//! (`info().max_rate_hz`) while the stage covers `sweep_rad`, so scan k is exposed at
//! `t_k = start + k / rate` at angle `α_k = start_angle + speed · k / rate`. The reported angle
//! is `α_k` quantised to the stage encoder (`encoder_counts_per_rev`, 0 = exact).
//!
//! Every scan is cast from the pose at its exposure time: the stage's motion during one scan is
//! neglected (see [`crate::lidar`]).

use std::f64::consts::{FRAC_PI_2, TAU};

use swath_cloud::Profile;
use swath_geom::{Iso3, UnitQuat, Vector3};

use crate::error::{Error, Result};
use crate::noise::mix64;
use crate::scanner::{SimulatedSensor, Surface};
use crate::sweep::{exposure_times, measure_all, reseeded, Stamping};

/// The rotary stage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotaryStage {
    /// The stage at angle 0 in the base frame; its Z axis is the rotation axis, mm.
    pub base_from_stage_zero: Iso3,
    /// Angular speed, rad/s (sign = direction, right-handed about stage Z).
    pub speed_rad_s: f64,
    /// Angle at the capture start, rad.
    pub start_angle_rad: f64,
    /// Encoder counts per revolution for the reported angle; 0 reports the exact angle.
    pub encoder_counts_per_rev: u32,
}

impl Default for RotaryStage {
    fn default() -> Self {
        Self { base_from_stage_zero: Iso3::identity(), speed_rad_s: 0.5, start_angle_rad: 0.0, encoder_counts_per_rev: 0 }
    }
}

impl RotaryStage {
    /// `base_from_stage` at stage angle `angle_rad`.
    pub fn base_from_stage(&self, angle_rad: f64) -> Iso3 {
        self.base_from_stage_zero * Iso3::rotation(Vector3::z() * angle_rad)
    }

    /// The angle the stage reports for a true angle, rad (quantised to its encoder).
    pub fn reported_angle_rad(&self, angle_rad: f64) -> f64 {
        if self.encoder_counts_per_rev == 0 {
            return angle_rad;
        }
        let step = TAU / self.encoder_counts_per_rev as f64;
        (angle_rad / step).round() * step
    }
}

/// A LiDAR mount whose scan plane contains the stage axis: sensor Z (beam at angle 0) points
/// along stage +X (horizontally outwards), sensor X along stage +Z (up), sensor Y = −stage Y;
/// the sensor origin sits `height_mm` above the stage origin on the axis. A 270° LiDAR mounted
/// like this sees floor, walls and ceiling; half a turn covers the whole sphere but the gap.
pub fn vertical_scan_mount(height_mm: f64) -> Iso3 {
    let rotation =
        UnitQuat::from_axis_angle(&Vector3::y_axis(), FRAC_PI_2) * UnitQuat::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI);
    Iso3::from_parts(Vector3::new(0.0, 0.0, height_mm).into(), rotation)
}

/// How to record a rotary LiDAR sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct RotarySweepConfig {
    /// The stage.
    pub stage: RotaryStage,
    /// The LiDAR on the turning part of the stage, mm.
    pub stage_from_sensor: Iso3,
    /// Angle covered by the capture, rad (e.g. 2π).
    pub sweep_rad: f64,
    /// Which clock stamps the scans.
    pub profile_stamping: Stamping,
    /// True time at which the capture starts, ns.
    pub start_time_nanos: i64,
    /// Seed of this capture's randomness.
    pub seed: u64,
}

/// The rotary capture and its ground truth.
#[derive(Debug, Clone, PartialEq)]
pub struct RotaryRecording {
    /// The scans in exposure order.
    pub profiles: Vec<Profile>,
    /// Stage angle reported with every scan, rad.
    pub stage_angle_rad: Vec<f64>,
    /// Ground truth: the stage angle at every exposure, rad.
    pub true_stage_angle_rad: Vec<f64>,
    /// Ground truth: the sensor pose at every exposure, mm.
    pub true_base_from_sensor: Vec<Iso3>,
    /// Ground truth: true exposure times, ns.
    pub true_exposure_nanos: Vec<i64>,
}

/// Simulates a rotary sweep of `sensor` over `surface` (see the module docs).
pub fn simulate_rotary<S: SimulatedSensor>(surface: &Surface<'_>, sensor: &S, config: &RotarySweepConfig) -> Result<RotaryRecording> {
    let stage = config.stage;
    for (what, v) in [("rotary stage speed |rad/s|", stage.speed_rad_s.abs()), ("rotary sweep angle (rad)", config.sweep_rad)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::BadParameter { what: what.into(), value: v, why: "must be finite and > 0".into() });
        }
    }
    let rate_hz = sensor.info().max_rate_hz;
    let duration_s = config.sweep_rad / stage.speed_rad_s.abs();
    let true_exposure_nanos = exposure_times(config.start_time_nanos, duration_s, rate_hz)?;
    let true_stage_angle_rad: Vec<f64> = true_exposure_nanos
        .iter()
        .map(|&t| stage.start_angle_rad + stage.speed_rad_s * (t - config.start_time_nanos) as f64 * 1e-9)
        .collect();
    let true_base_from_sensor: Vec<Iso3> =
        true_stage_angle_rad.iter().map(|&a| stage.base_from_stage(a) * config.stage_from_sensor).collect();
    let stage_angle_rad = true_stage_angle_rad.iter().map(|&a| stage.reported_angle_rad(a)).collect();
    let stamps = config.profile_stamping.stamps(&true_exposure_nanos, mix64(config.seed ^ 2))?;
    let profiles = measure_all(&reseeded(sensor, config.seed), surface, &true_base_from_sensor, &stamps)?;
    Ok(RotaryRecording { profiles, stage_angle_rad, true_stage_angle_rad, true_base_from_sensor, true_exposure_nanos })
}
