//! What a capture holds and how well it is synchronised, for the device state.

use std::time::{SystemTime, UNIX_EPOCH};

use serde::Serialize;

use crate::capture::Capture;
use crate::poses::rate;

/// A snapshot of a capture. Rates over [`CaptureConfig::rate_window_nanos`](crate::CaptureConfig).
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct CaptureStats {
    /// Profiles held.
    pub profiles: usize,
    /// Valid samples held (finite x and z).
    pub points: u64,
    /// Pose samples held.
    pub poses: usize,
    /// Profiles per second (from their stamps) over the window.
    pub profile_rate_hz: f64,
    /// Pose samples per second (from their arrivals) over the window.
    pub pose_rate_hz: f64,
    /// Time since the newest pose arrived, ms (`None` before the first).
    pub pose_age_ms: Option<f64>,
    /// Median time between poses, ms (`None` with fewer than two).
    pub pose_period_ms: Option<f64>,
    /// Posed profiles whose bracketing poses are more than `interpolation_gap_factor` pose
    /// periods apart.
    pub interpolation_gaps: usize,
    /// Profiles with no pose bracket within the pose buffer's gap limit (would export as NaN rows).
    pub unposed_profiles: usize,
    /// Runs of missing pose sequence numbers (0 when nothing was lost; filled holes don't count).
    pub seq_gaps: usize,
    /// Pose sequence numbers missing in those runs.
    pub missing_poses: u64,
    /// Pose samples received twice (same seq or same pose time), ignored.
    pub duplicate_poses: u64,
    /// Jumps in the profiles' own sequence numbers (profiles lost before they reached the capture).
    pub profile_seq_gaps: usize,
    /// Profiles refused because the capture had stopped (disk cap or spill error).
    pub dropped: u64,
    /// Bytes of memory held for raw profile records (the buffer's capacity; ≤ the memory limit
    /// plus one record). Not counted: 8 bytes per profile of stamps kept for these statistics.
    pub bytes_in_memory: usize,
    /// Bytes of the spill file.
    pub bytes_on_disk: u64,
    /// Mean arrival − source time of the poses that carry a source time, ms.
    pub latency_mean_ms: Option<f64>,
    /// Its standard deviation, ms.
    pub latency_sigma_ms: Option<f64>,
    /// True once the disk cap stopped the capture.
    pub stopped: bool,
}

/// Where a profile's pose time falls in the pose stream.
enum Bracket {
    /// Between two poses this far apart (0: an exact stamp), ns.
    Posed(i64),
    /// No pose can be interpolated.
    Unposed,
}

impl Capture {
    /// The capture's statistics now (system clock).
    pub fn stats(&self) -> CaptureStats {
        let now = SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| d.as_nanos() as i64);
        self.stats_at(now)
    }

    /// The capture's statistics at `now_nanos` (Unix-epoch ns; only the pose age depends on it).
    /// Cost: O(profiles · log poses) over the profiles' stamps (in memory, never the spill file).
    pub fn stats_at(&self, now_nanos: i64) -> CaptureStats {
        let period = self.poses.period_nanos();
        let gap_limit = period.map_or(i64::MAX, |p| (p as f64 * self.config.interpolation_gap_factor).round() as i64);
        let (mut unposed, mut interpolation_gaps) = (0, 0);
        for &stamp in &self.stamps {
            match self.bracket(stamp.saturating_add(self.acquire.time_offset_nanos)) {
                Bracket::Unposed => unposed += 1,
                Bracket::Posed(gap) if gap > gap_limit => interpolation_gaps += 1,
                Bracket::Posed(_) => {}
            }
        }
        let (seq_gaps, missing_poses) = self.poses.seq_gaps();
        let latency = self.poses.latency.mean_sigma();
        CaptureStats {
            profiles: self.store.len(),
            points: self.valid_points,
            poses: self.poses.poses.len(),
            profile_rate_hz: rate(&self.recent_profiles),
            pose_rate_hz: self.poses.rate_hz(),
            pose_age_ms: self.poses.last_arrival.map(|a| (now_nanos - a) as f64 * 1e-6),
            pose_period_ms: period.map(|p| p as f64 * 1e-6),
            interpolation_gaps,
            unposed_profiles: unposed,
            seq_gaps,
            missing_poses,
            duplicate_poses: self.poses.duplicates,
            profile_seq_gaps: self.profile_seq_gaps,
            dropped: self.refused,
            bytes_in_memory: self.store.memory_bytes(),
            bytes_on_disk: self.store.disk_bytes(),
            latency_mean_ms: latency.map(|(m, _)| m * 1e-6),
            latency_sigma_ms: latency.map(|(_, s)| s * 1e-6),
            stopped: self.store.stopped(),
        }
    }

    /// The bracket of pose time `t`, by the rules of `PoseBuffer::query` with the export's limits.
    fn bracket(&self, t: i64) -> Bracket {
        let poses = &self.poses.poses;
        let limits = &self.acquire.pose_buffer;
        let i = poses.partition_point(|&(s, _)| s < t);
        if poses.get(i).is_some_and(|&(s, _)| s == t) {
            return Bracket::Posed(0);
        }
        let (lo, hi, outside) = match i {
            _ if poses.len() < 2 => return Bracket::Unposed,
            0 => (0, 1, poses[0].0 - t),
            i if i == poses.len() => (i - 2, i - 1, t - poses[i - 1].0),
            i => (i - 1, i, 0),
        };
        let gap = poses[hi].0 - poses[lo].0;
        if outside > limits.max_extrapolation_nanos.max(0) || gap > limits.max_gap_nanos.max(0) {
            Bracket::Unposed
        } else {
            Bracket::Posed(gap)
        }
    }
}
