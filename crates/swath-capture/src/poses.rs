//! The robot's pose samples, kept sorted by pose time whatever order they arrive in.

use std::collections::{BTreeSet, VecDeque};

use swath_geom::Iso3;

use crate::config::PoseTime;
use crate::error::{CaptureError, Result};

/// One robot state as received: `base_from_tcp` (mm) with its optional source stamp and
/// sequence number, and the local arrival time (Unix-epoch ns, system clock).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseSample {
    /// The active TCP in the robot base, mm.
    pub base_from_tcp: Iso3,
    /// The source's own stamp (`"t"`), Unix-epoch ns, when it sends one.
    pub source_nanos: Option<i64>,
    /// The source's sequence number (`"seq"`), when it sends one.
    pub seq: Option<u64>,
    /// When the sample arrived here, Unix-epoch ns.
    pub arrival_nanos: i64,
}

impl PoseSample {
    /// The time the pose stands for (Unix-epoch ns): the source stamp when present, else the
    /// arrival less `latency_nanos`.
    pub fn time_nanos(&self, latency_nanos: i64) -> i64 {
        self.source_nanos.unwrap_or(self.arrival_nanos - latency_nanos)
    }
}

/// Running mean and variance (Welford).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Running {
    n: u64,
    mean: f64,
    m2: f64,
}

impl Running {
    pub(crate) fn push(&mut self, x: f64) {
        self.n += 1;
        let d = x - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (x - self.mean);
    }

    /// `(mean, σ)` (population σ), `None` before the first value.
    pub(crate) fn mean_sigma(&self) -> Option<(f64, f64)> {
        (self.n > 0).then(|| (self.mean, (self.m2 / self.n as f64).sqrt()))
    }
}

/// Pose samples sorted by pose time, with what the statistics need.
#[derive(Debug, Default)]
pub(crate) struct PoseStore {
    /// `(pose time ns, base_from_tcp)`, sorted, unique times.
    pub(crate) poses: Vec<(i64, Iso3)>,
    seqs: BTreeSet<u64>,
    pub(crate) duplicates: u64,
    pub(crate) latency: Running,
    pub(crate) last_arrival: Option<i64>,
    arrivals: VecDeque<i64>,
}

impl PoseStore {
    /// Adds a sample at its pose time (see [`PoseTime`]); a repeated sequence number or pose
    /// time is a duplicate (QoS 1 may deliver twice) and is counted, not added.
    pub(crate) fn insert(&mut self, sample: &PoseSample, time: PoseTime, fallback_latency_ns: i64, window_ns: i64) -> Result<()> {
        if !swath_geom::pose_is_finite(&sample.base_from_tcp) {
            return Err(CaptureError::BadPose(format!("non-finite or non-unit base_from_tcp: {}", sample.base_from_tcp)));
        }
        let latency = match (time, sample.source_nanos) {
            (PoseTime::Source, Some(t)) => return self.place(sample, t, window_ns),
            (PoseTime::Source, None) => fallback_latency_ns,
            (PoseTime::Arrival { latency_ns }, _) => latency_ns,
        };
        let t = sample
            .arrival_nanos
            .checked_sub(latency)
            .ok_or_else(|| CaptureError::BadPose(format!("arrival {} ns − latency {latency} ns overflows", sample.arrival_nanos)))?;
        self.place(sample, t, window_ns)
    }

    fn place(&mut self, sample: &PoseSample, t: i64, window_ns: i64) -> Result<()> {
        self.last_arrival = Some(self.last_arrival.map_or(sample.arrival_nanos, |a| a.max(sample.arrival_nanos)));
        self.arrivals.push_back(sample.arrival_nanos);
        trim(&mut self.arrivals, window_ns);
        if let Some(seq) = sample.seq {
            if !self.seqs.insert(seq) {
                self.duplicates += 1;
                return Ok(());
            }
        }
        if let Some(source) = sample.source_nanos {
            self.latency.push((sample.arrival_nanos - source) as f64);
        }
        let at = self.poses.partition_point(|&(s, _)| s < t);
        if self.poses.get(at).is_some_and(|&(s, _)| s == t) {
            self.duplicates += 1;
        } else {
            self.poses.insert(at, (t, sample.base_from_tcp));
        }
        Ok(())
    }

    /// `(gaps, missing)`: runs of sequence numbers missing between the smallest and largest
    /// received, and how many numbers they hold. A late sample that fills a hole removes it.
    pub(crate) fn seq_gaps(&self) -> (usize, u64) {
        let mut gaps = 0;
        let mut missing = 0;
        let mut prev: Option<u64> = None;
        for &s in &self.seqs {
            if let Some(p) = prev {
                if s > p + 1 {
                    gaps += 1;
                    missing += s - p - 1;
                }
            }
            prev = Some(s);
        }
        (gaps, missing)
    }

    /// Median time between consecutive poses, ns (`None` with fewer than two poses).
    pub(crate) fn period_nanos(&self) -> Option<i64> {
        let mut d: Vec<i64> = self.poses.windows(2).map(|w| w[1].0 - w[0].0).collect();
        if d.is_empty() {
            return None;
        }
        let mid = d.len() / 2;
        Some(*d.select_nth_unstable(mid).1)
    }

    /// Pose arrivals per second over the window ending at the newest arrival.
    pub(crate) fn rate_hz(&self) -> f64 {
        rate(&self.arrivals)
    }
}

/// Drops stamps older than `window_ns` before the last one pushed.
pub(crate) fn trim(stamps: &mut VecDeque<i64>, window_ns: i64) {
    let newest = stamps.back().copied().unwrap_or(0);
    while stamps.front().is_some_and(|&s| s < newest.saturating_sub(window_ns)) {
        stamps.pop_front();
    }
}

/// Events per second from the stamps in a window: (n − 1) / span.
pub(crate) fn rate(stamps: &VecDeque<i64>) -> f64 {
    let (Some(lo), Some(hi)) = (stamps.iter().min(), stamps.iter().max()) else { return 0.0 };
    if stamps.len() < 2 || hi <= lo {
        return 0.0;
    }
    (stamps.len() - 1) as f64 * 1e9 / (hi - lo) as f64
}
