//! Conveyor mode: a fixed sensor, the part carried along a belt, one encoder count per profile.
//!
//! The encoder counter (`u32`, wrapping) is unwrapped into a signed travel
//! `d_i = (count_i − count_0) / counts_per_mm` (mm; consecutive counts may differ by less than
//! 2³¹ counts). The cloud is expressed in the *belt frame*: the frame that moves with the belt
//! and coincides with `base` at the first profile. A belt point seen at base position `p` when
//! the belt has travelled `d` along the unit `belt_direction_in_base` sits at `p − d · dir` in
//! the belt frame, so `belt_from_sensor_i = Translation(−d_i · dir) · base_from_sensor`.

use swath_cloud::{PointCloud, Profile};
use swath_geom::{Iso3, Vector3};

use crate::error::{Error, Result};
use crate::sync::{map_rows, AcquireReport};

/// Geometry of a conveyor scan.
#[derive(Debug, Clone, PartialEq)]
pub struct EncoderConfig {
    /// Encoder counts per mm of belt travel (non-zero; negative when the counter runs backwards).
    pub counts_per_mm: f64,
    /// Direction the belt (and the part) moves in, base frame; normalised here.
    pub belt_direction_in_base: Vector3,
    /// The fixed sensor in the base frame, mm.
    pub base_from_sensor: Iso3,
    /// Store the sensor origin per point (in the belt frame).
    pub with_sensor_position: bool,
    /// Tag every point with this scan id.
    pub scan_id: Option<u16>,
}

/// Unwraps a wrapping `u32` counter into signed counts since the first sample.
pub fn unwrap_counts(counts: &[u32]) -> Vec<i64> {
    let mut total = 0i64;
    let mut out = Vec::with_capacity(counts.len());
    let mut previous = counts.first().copied();
    for &c in counts {
        if let Some(p) = previous {
            total += i64::from(c.wrapping_sub(p) as i32);
        }
        previous = Some(c);
        out.push(total);
    }
    out
}

/// Builds the organised cloud in the belt frame (see the module docs) from profiles and the
/// encoder count latched with each profile.
///
/// # Errors
/// Length mismatch, zero or non-finite `counts_per_mm` or belt direction, ragged profiles.
pub fn build_cloud_encoder(profiles: &[Profile], encoder_counts: &[u32], config: &EncoderConfig) -> Result<(PointCloud, AcquireReport)> {
    if encoder_counts.len() != profiles.len() {
        return Err(Error::BadInput(format!("{} profiles but {} encoder counts", profiles.len(), encoder_counts.len())));
    }
    if !(config.counts_per_mm.is_finite() && config.counts_per_mm != 0.0) {
        return Err(Error::BadInput(format!("counts_per_mm must be finite and non-zero, got {}", config.counts_per_mm)));
    }
    let norm = config.belt_direction_in_base.norm();
    if !(norm.is_finite() && norm > 1e-12) {
        return Err(Error::BadInput(format!("belt direction must be a non-zero vector, got {:?}", config.belt_direction_in_base)));
    }
    let direction = config.belt_direction_in_base / norm;
    let rows = unwrap_counts(encoder_counts)
        .into_iter()
        .map(|counts| {
            let travel_mm = counts as f64 / config.counts_per_mm;
            Ok(Iso3::translation(-travel_mm * direction.x, -travel_mm * direction.y, -travel_mm * direction.z) * config.base_from_sensor)
        })
        .collect();
    map_rows(profiles, rows, config.with_sensor_position, config.scan_id)
}
