//! Streaming robot mode: push profiles and poses as they arrive, take posed rows out as soon
//! as the pose stream has passed their stamp.
//!
//! Sans-IO: [`StreamingAcquirer`] does no I/O and spawns nothing; the caller (a file replay, the
//! MQTT service) feeds it and drains it. A profile stamped t is *ready* once a pose stamped at
//! or after `t + δ` has arrived (then interpolation is final: a later pose cannot fall between
//! the bracketing pair unless it arrives out of order), or once it is hopeless (`t + δ` is
//! before the oldest pose held beyond the allowed extrapolation). Rows leave in the order their
//! profiles arrived. [`StreamingAcquirer::finish`] resolves whatever is still waiting at the end
//! of a capture. The poses, reasons and row numbers are exactly those of [`build_cloud`] on the
//! same input, provided the pose buffer's capacity holds the poses still needed.
//!
//! [`build_cloud`]: crate::build_cloud

use std::collections::VecDeque;

use swath_cloud::{PointCloud, Profile};
use swath_geom::{Iso3, PoseBuffer};

use crate::error::Result;
use crate::sync::{insert_flange_pose, map_rows, row_pose, AcquireConfig, AcquireReport};

/// One profile with its pose (or the reason it has none), in arrival order.
#[derive(Debug, Clone, PartialEq)]
pub struct PosedRow {
    /// Arrival index of the profile (its row in a cloud of the whole capture).
    pub row: usize,
    /// The profile as pushed.
    pub profile: Profile,
    /// `world_from_sensor` (or `world_from_beam`), or the reason there is none.
    pub world_from_sensor: Result<Iso3, String>,
}

/// Event-driven robot-mode acquisition (see the module docs).
#[derive(Debug, Clone)]
pub struct StreamingAcquirer {
    config: AcquireConfig,
    buffer: PoseBuffer,
    waiting: VecDeque<(usize, Profile)>,
    next_row: usize,
    poses_seen: usize,
}

impl StreamingAcquirer {
    /// A new acquisition; the pose buffer keeps `config.pose_buffer.capacity` poses.
    pub fn new(config: AcquireConfig) -> Self {
        let buffer = PoseBuffer::new(config.pose_buffer);
        Self { config, buffer, waiting: VecDeque::new(), next_row: 0, poses_seen: 0 }
    }

    /// Adds one robot pose `base_from_tcp` (mm) stamped on the robot clock (ns).
    ///
    /// # Errors
    /// A non-finite pose (it is not added).
    pub fn push_pose(&mut self, stamp_nanos: i64, base_from_tcp: Iso3) -> Result<()> {
        insert_flange_pose(&mut self.buffer, stamp_nanos, &base_from_tcp, &self.config.flange_from_tcp, self.poses_seen)?;
        self.poses_seen += 1;
        Ok(())
    }

    /// Adds one profile; it waits until its pose is decided.
    pub fn push_profile(&mut self, profile: Profile) {
        self.waiting.push_back((self.next_row, profile));
        self.next_row += 1;
    }

    /// Profiles still waiting for poses.
    pub fn waiting(&self) -> usize {
        self.waiting.len()
    }

    /// Takes the rows whose pose is decided, in arrival order (stops at the first undecided).
    pub fn drain_ready(&mut self) -> Vec<PosedRow> {
        let mut out = Vec::new();
        while let Some((_, profile)) = self.waiting.front() {
            if !self.is_decided(profile.stamp_nanos) {
                break;
            }
            if let Some((row, profile)) = self.waiting.pop_front() {
                out.push(self.pose_row(row, profile));
            }
        }
        out
    }

    /// End of capture: every waiting row is resolved now (extrapolating within the limits, or
    /// unposed with its reason).
    pub fn finish(&mut self) -> Vec<PosedRow> {
        let waiting: Vec<(usize, Profile)> = self.waiting.drain(..).collect();
        waiting.into_iter().map(|(row, profile)| self.pose_row(row, profile)).collect()
    }

    fn is_decided(&self, stamp_nanos: i64) -> bool {
        let wanted = stamp_nanos.saturating_add(self.config.time_offset_nanos);
        let (Some(first), Some(last)) = (self.buffer.first_stamp(), self.buffer.last_stamp()) else {
            return false;
        };
        let extrapolation = self.config.pose_buffer.max_extrapolation_nanos.max(0);
        let hopeless = wanted < first.saturating_sub(extrapolation);
        // Before the first pose, extrapolation needs the two end poses, which are final once held.
        let final_bracket = last >= wanted && (wanted >= first || self.buffer.len() >= 2);
        hopeless || final_bracket
    }

    fn pose_row(&self, row: usize, profile: Profile) -> PosedRow {
        let world_from_sensor = row_pose(&self.buffer, profile.stamp_nanos, &self.config);
        PosedRow { row, profile, world_from_sensor }
    }
}

/// The organised cloud and report of posed rows (e.g. everything a [`StreamingAcquirer`]
/// emitted), in the order given.
///
/// # Errors
/// Ragged or inconsistent profiles.
pub fn cloud_from_rows(rows: Vec<PosedRow>, with_sensor_position: bool, scan_id: Option<u16>) -> Result<(PointCloud, AcquireReport)> {
    let (profiles, poses): (Vec<Profile>, Vec<Result<Iso3, String>>) = rows.into_iter().map(|r| (r.profile, r.world_from_sensor)).unzip();
    map_rows(&profiles, poses, with_sensor_position, scan_id)
}
