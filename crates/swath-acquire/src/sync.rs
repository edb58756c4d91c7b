//! Robot mode: time-stamped profiles + a `base_from_tcp` pose stream → organised cloud.
//!
//! Each profile stamped `t` (sensor or arrival clock) takes the robot pose interpolated at
//! `t + δ` on the robot clock, where δ = [`AcquireConfig::time_offset_nanos`] (positive δ: the
//! pose stamps lag the motion). Sensor-time and arrival-time stamping differ only in the stamps
//! and therefore in δ: with arrival stamps, δ absorbs the transport latency.
//!
//! The chain per profile is
//! `world_from_sensor = world_from_base · base_from_tcp(t + δ) · tcp_from_flange · flange_from_sensor (· sensor_from_beam)`.
//! The stream's `base_from_tcp` samples are converted to `base_from_flange` once, and the
//! flange pose is interpolated (linear translation + SLERP, [`PoseBuffer::query`]) — never the
//! nearest sample. Rows whose pose cannot be interpolated (a gap in the stream, a stamp outside
//! it) stay in the organised cloud as NaN and are listed with their reason in
//! [`AcquireReport::unposed`].

use rayon::prelude::*;
use swath_cloud::{chain, map_profiles, MapOptions, PointCloud, Profile};
use swath_geom::{Iso3, PoseBuffer, PoseBufferConfig};

use crate::error::{Error, Result};

/// Frames, clock offset and limits of robot-mode acquisition. Transforms in mm.
#[derive(Debug, Clone, PartialEq)]
pub struct AcquireConfig {
    /// Sensor in the flange frame (hand-eye calibration).
    pub flange_from_sensor: Iso3,
    /// Robot base in the world frame.
    pub world_from_base: Iso3,
    /// Active TCP in the flange frame; the stream reports `base_from_tcp`, so
    /// `base_from_flange = base_from_tcp · tcp_from_flange`.
    pub flange_from_tcp: Iso3,
    /// Clock offset δ, ns: the profile stamped t takes the pose at t + δ.
    pub time_offset_nanos: i64,
    /// Gap and extrapolation limits of the pose interpolation. In batch mode
    /// ([`build_cloud`]) the capacity is raised to hold every pose given.
    pub pose_buffer: PoseBufferConfig,
    /// For a scanner that reports in its own beam frame: the beam frame in the sensor frame.
    pub sensor_from_beam: Option<Iso3>,
    /// Store the sensor origin per point.
    pub with_sensor_position: bool,
    /// Tag every point with this scan id.
    pub scan_id: Option<u16>,
}

impl Default for AcquireConfig {
    /// Identity frames, no offset, the default pose-buffer limits.
    fn default() -> Self {
        Self {
            flange_from_sensor: Iso3::identity(),
            world_from_base: Iso3::identity(),
            flange_from_tcp: Iso3::identity(),
            time_offset_nanos: 0,
            pose_buffer: PoseBufferConfig::default(),
            sensor_from_beam: None,
            with_sensor_position: false,
            scan_id: None,
        }
    }
}

impl AcquireConfig {
    /// The frames and clock offset of a cell configuration, default pose-buffer limits.
    pub fn from_cell(cell: &swath_cell::CellConfig) -> Self {
        Self {
            flange_from_sensor: cell.flange_from_sensor,
            world_from_base: cell.world_from_base,
            flange_from_tcp: cell.flange_from_tcp,
            time_offset_nanos: cell.time_offset_nanos(),
            sensor_from_beam: cell.sensor_from_beam,
            ..Self::default()
        }
    }
}

/// A profile kept without a pose (all NaN in the cloud), and why.
#[derive(Debug, Clone, PartialEq)]
pub struct UnposedRow {
    /// Row of the organised cloud (index of the profile).
    pub row: usize,
    /// The profile's sequence number.
    pub seq: u64,
    /// The profile's stamp, ns (before the offset).
    pub stamp_nanos: i64,
    /// Why no pose: the interpolation error, with its numbers.
    pub reason: String,
}

/// What happened to the profiles of one acquisition.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AcquireReport {
    /// Profiles given (= rows of the cloud).
    pub profiles: usize,
    /// Profiles that got a pose.
    pub posed: usize,
    /// Profiles that did not, with reasons.
    pub unposed: Vec<UnposedRow>,
    /// Jumps in the sequence numbers: `(seq before, seq after)` wherever `after ≠ before + 1`
    /// (lost or reordered profiles).
    pub sequence_gaps: Vec<(u64, u64)>,
    /// Points with a finite position in the cloud.
    pub points_valid: usize,
}

/// A pose buffer of `base_from_flange` from `(stamp_nanos, base_from_tcp)` samples.
pub fn flange_buffer(poses: &[(i64, Iso3)], config: &AcquireConfig, capacity: usize) -> Result<PoseBuffer> {
    let mut buffer = PoseBuffer::new(PoseBufferConfig { capacity, ..config.pose_buffer });
    for (i, (stamp, base_from_tcp)) in poses.iter().enumerate() {
        insert_flange_pose(&mut buffer, *stamp, base_from_tcp, &config.flange_from_tcp, i)?;
    }
    Ok(buffer)
}

/// Adds pose `i` of the robot stream (`base_from_tcp`, mm) to the buffer as `base_from_flange`;
/// a pose with a NaN, infinite or non-unit entry is an error and not added.
pub(crate) fn insert_flange_pose(
    buffer: &mut PoseBuffer,
    stamp_nanos: i64,
    base_from_tcp: &Iso3,
    flange_from_tcp: &Iso3,
    i: usize,
) -> Result<()> {
    if !swath_geom::pose_is_finite(base_from_tcp) {
        return Err(Error::BadInput(format!("pose {i} has a non-finite value: {base_from_tcp}")));
    }
    buffer.insert(stamp_nanos, swath_cell::base_from_flange(base_from_tcp, flange_from_tcp));
    Ok(())
}

/// The world_from_sensor (or world_from_beam) of the profile stamped `stamp_nanos`, or the
/// reason there is none.
pub fn row_pose(buffer: &PoseBuffer, stamp_nanos: i64, config: &AcquireConfig) -> Result<Iso3, String> {
    let pose_stamp = stamp_nanos.saturating_add(config.time_offset_nanos);
    let base_from_flange = buffer.query(pose_stamp).map_err(|e| e.to_string())?;
    Ok(chain(&config.world_from_base, &base_from_flange, &config.flange_from_sensor, config.sensor_from_beam.as_ref()))
}

/// Builds the organised cloud (rows = profiles, world frame, mm) from profiles and the robot's
/// `(stamp_nanos, base_from_tcp)` stream; see the module docs for the timing and the chain.
///
/// # Errors
/// Ragged or inconsistent profiles, non-finite poses. Unposable rows are *not* errors: they
/// are NaN rows listed in the report.
pub fn build_cloud(profiles: &[Profile], poses: &[(i64, Iso3)], config: &AcquireConfig) -> Result<(PointCloud, AcquireReport)> {
    let capacity = config.pose_buffer.capacity.max(poses.len());
    let buffer = flange_buffer(poses, config, capacity)?;
    let row_poses: Vec<Result<Iso3, String>> = profiles.par_iter().map(|p| row_pose(&buffer, p.stamp_nanos, config)).collect();
    map_rows(profiles, row_poses, config.with_sensor_position, config.scan_id)
}

/// Maps profiles through per-row poses (or reasons) into the cloud and its report; shared by
/// every acquisition mode.
pub fn map_rows(
    profiles: &[Profile],
    row_poses: Vec<Result<Iso3, String>>,
    with_sensor_position: bool,
    scan_id: Option<u16>,
) -> Result<(PointCloud, AcquireReport)> {
    if row_poses.len() != profiles.len() {
        return Err(Error::BadInput(format!("{} profiles but {} row poses", profiles.len(), row_poses.len())));
    }
    let mut unposed = Vec::new();
    let poses: Vec<Option<Iso3>> = row_poses
        .into_iter()
        .enumerate()
        .map(|(row, r)| match r {
            Ok(pose) => Some(pose),
            Err(reason) => {
                let p = &profiles[row];
                unposed.push(UnposedRow { row, seq: p.seq, stamp_nanos: p.stamp_nanos, reason });
                None
            }
        })
        .collect();
    let mapped = map_profiles(profiles, &poses, &MapOptions { with_sensor_position, scan_id })?;
    let report = AcquireReport {
        profiles: profiles.len(),
        posed: profiles.len() - unposed.len(),
        unposed,
        sequence_gaps: sequence_gaps(profiles),
        points_valid: mapped.cloud.valid_count(),
    };
    Ok((mapped.cloud, report))
}

/// `(before, after)` for every pair of consecutive profiles whose sequence numbers do not
/// step by exactly one.
pub fn sequence_gaps(profiles: &[Profile]) -> Vec<(u64, u64)> {
    profiles.windows(2).filter(|w| w[0].seq.checked_add(1) != Some(w[1].seq)).map(|w| (w[0].seq, w[1].seq)).collect()
}
