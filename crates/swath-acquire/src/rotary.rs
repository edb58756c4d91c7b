//! Rotary mode: a sensor (typically a 2D LiDAR) on a rotary stage, stage angles streamed with
//! stamps.
//!
//! The stage turns about `axis_in_base` through the origin of `base_from_stage_zero` (the stage
//! frame at angle 0). At angle θ
//! `base_from_stage(θ) = Rot(axis through o, θ) · base_from_stage_zero`, o = its origin, and
//! `base_from_sensor = base_from_stage(θ) · stage_from_sensor`.
//!
//! θ for a profile stamped t is interpolated linearly between the two stage samples that
//! bracket `t + δ`. Stage angles are unwrapped first (consecutive samples must differ by less
//! than π). One profile gets one angle: for a LiDAR the per-beam time within a scan is ignored,
//! which smears a beam by (stage rate × scan duration × range) — small when the stage turns
//! slowly relative to the scan rate.

use swath_cloud::{PointCloud, Profile};
use swath_geom::{Iso3, Vector3};

use crate::error::{Error, Result};
use crate::sync::{map_rows, AcquireReport};

/// Geometry, clock offset and limits of a rotary-stage scan.
#[derive(Debug, Clone, PartialEq)]
pub struct RotaryConfig {
    /// Rotation axis of the stage in the base frame (positive angles turn right-handed about it).
    pub axis_in_base: Vector3,
    /// The stage frame at angle 0 in the base frame; the axis passes through its origin. mm.
    pub base_from_stage_zero: Iso3,
    /// The sensor on the stage, mm.
    pub stage_from_sensor: Iso3,
    /// The robot base (here: stage base) in the world frame.
    pub world_from_base: Iso3,
    /// Clock offset δ, ns: the profile stamped t takes the angle at t + δ.
    pub time_offset_nanos: i64,
    /// Longest interval between two stage samples interpolated across, ns.
    pub max_gap_nanos: i64,
    /// Store the sensor origin per point.
    pub with_sensor_position: bool,
    /// Tag every point with this scan id.
    pub scan_id: Option<u16>,
}

/// Unwraps angles (rad) so consecutive values differ by at most π.
pub fn unwrap_angles(angles_rad: &[f64]) -> Vec<f64> {
    let two_pi = std::f64::consts::TAU;
    let mut out: Vec<f64> = Vec::with_capacity(angles_rad.len());
    for &a in angles_rad {
        let next = match out.last() {
            None => a,
            Some(&prev) => prev + (a - prev + std::f64::consts::PI).rem_euclid(two_pi) - std::f64::consts::PI,
        };
        out.push(next);
    }
    out
}

/// The stage angle at `stamp_nanos` by linear interpolation of sorted `(stamp, angle)` samples.
fn angle_at(samples: &[(i64, f64)], stamp_nanos: i64, max_gap_nanos: i64) -> Result<f64, String> {
    let (first, last) = match (samples.first(), samples.last()) {
        (Some(f), Some(l)) => (f.0, l.0),
        _ => return Err(format!("no stage angle for stamp {stamp_nanos} ns: the stage stream is empty")),
    };
    if stamp_nanos < first || stamp_nanos > last {
        return Err(format!("stamp {stamp_nanos} ns is outside the stage stream [{first}, {last}] ns"));
    }
    let hi = samples.partition_point(|s| s.0 < stamp_nanos);
    if samples[hi].0 == stamp_nanos {
        return Ok(samples[hi].1);
    }
    let (s0, a0) = samples[hi - 1];
    let (s1, a1) = samples[hi];
    let gap = s1 - s0;
    if gap > max_gap_nanos {
        return Err(format!("stamp {stamp_nanos} ns falls in a {gap} ns gap between stage samples (limit {max_gap_nanos} ns)"));
    }
    let t = (stamp_nanos - s0) as f64 / gap as f64;
    Ok(a0 + (a1 - a0) * t)
}

/// `base_from_stage(θ)`: the zero pose turned by θ about the axis through its origin.
pub fn base_from_stage(angle_rad: f64, axis_unit_in_base: &nalgebra::Unit<Vector3>, base_from_stage_zero: &Iso3) -> Iso3 {
    let o = base_from_stage_zero.translation.vector;
    let turn = nalgebra::UnitQuaternion::from_axis_angle(axis_unit_in_base, angle_rad);
    let about_o = Iso3::from_parts(nalgebra::Translation3::from(o - turn * o), turn);
    about_o * base_from_stage_zero
}

/// Builds the organised cloud (world frame, mm) from profiles and `(stamp_nanos, angle_rad)`
/// stage samples; see the module docs.
///
/// # Errors
/// A zero or non-finite axis, non-finite angles, stage stamps not strictly increasing,
/// ragged profiles. Profiles outside the stage stream or in a gap are NaN rows in the report.
pub fn build_cloud_rotary(profiles: &[Profile], stage: &[(i64, f64)], config: &RotaryConfig) -> Result<(PointCloud, AcquireReport)> {
    let axis = nalgebra::Unit::try_new(config.axis_in_base, 1e-12)
        .filter(|a| a.iter().all(|v| v.is_finite()))
        .ok_or_else(|| Error::BadInput(format!("stage axis must be a finite non-zero vector, got {:?}", config.axis_in_base)))?;
    if let Some(i) = stage.iter().position(|s| !s.1.is_finite()) {
        return Err(Error::BadInput(format!("stage sample {i} has a non-finite angle {}", stage[i].1)));
    }
    if let Some(i) = stage.windows(2).position(|w| w[1].0 <= w[0].0) {
        return Err(Error::BadInput(format!(
            "stage stamps must increase: sample {} at {} ns follows {} ns",
            i + 1,
            stage[i + 1].0,
            stage[i].0
        )));
    }
    let angles = unwrap_angles(&stage.iter().map(|s| s.1).collect::<Vec<_>>());
    let samples: Vec<(i64, f64)> = stage.iter().map(|s| s.0).zip(angles).collect();
    let rows = profiles
        .iter()
        .map(|p| {
            let angle = angle_at(&samples, p.stamp_nanos.saturating_add(config.time_offset_nanos), config.max_gap_nanos)?;
            Ok(config.world_from_base * base_from_stage(angle, &axis, &config.base_from_stage_zero) * config.stage_from_sensor)
        })
        .collect();
    map_rows(profiles, rows, config.with_sensor_position, config.scan_id)
}
