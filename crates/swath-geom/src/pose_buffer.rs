//! Time-indexed pose buffer: stamped poses (ns) kept sorted, queried by interpolation.
//!
//! A robot or stage reports `base_from_flange` at its own rate; profiles arrive at theirs.
//! [`PoseBuffer`] holds the robot stream (bounded, oldest dropped first) and answers "where
//! was the flange at stamp t?" by interpolating between the two poses that bracket `t`
//! (see [`crate::interpolate::interpolate`]). It refuses, with an error carrying the numbers,
//! when the bracketing poses are too far apart ([`Error::Gap`]) or `t` is outside the
//! buffer by more than the allowed extrapolation ([`Error::OutOfRange`]).
//!
//! All stamps are `i64` nanoseconds on one clock (the clock of the poses); the buffer does
//! not convert between clocks.
//!
//! ```
//! use swath_geom::{Iso3, PoseBuffer, PoseBufferConfig, Vector3};
//! let mut base_from_flange = PoseBuffer::new(PoseBufferConfig::default());
//! base_from_flange.insert(0, Iso3::translation(0.0, 0.0, 0.0));
//! base_from_flange.insert(10_000_000, Iso3::translation(10.0, 0.0, 0.0)); // 10 ms later
//! let at_2_5_ms = base_from_flange.query(2_500_000).unwrap();
//! assert!((at_2_5_ms.translation.x - 2.5).abs() < 1e-12);
//! ```

use std::collections::VecDeque;

use crate::interpolate::interpolate;
use crate::{Error, Iso3, Result, StampNanos};

/// Limits of a [`PoseBuffer`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PoseBufferConfig {
    /// Longest time (ns) between the two bracketing poses across which [`PoseBuffer::query`]
    /// still interpolates; longer gaps give [`Error::Gap`]. Default 100 ms (100 000 000 ns).
    /// Negative values act as 0 (only exact stamps are answered).
    pub max_gap_nanos: i64,
    /// How far (ns) before the first or after the last pose a query may extrapolate from the
    /// two end poses. Default 0: no extrapolation. Negative values act as 0.
    pub max_extrapolation_nanos: i64,
    /// Most poses held; inserting beyond it drops the oldest pose (counted by
    /// [`PoseBuffer::dropped_count`]). Default 2²⁰ = 1 048 576 (about 17 min at 1 kHz).
    /// Memory is allocated as poses arrive, not up front.
    pub capacity: usize,
}

impl Default for PoseBufferConfig {
    fn default() -> Self {
        PoseBufferConfig { max_gap_nanos: 100_000_000, max_extrapolation_nanos: 0, capacity: 1 << 20 }
    }
}

/// Stamped poses (ns, one clock), sorted by stamp, bounded by
/// [`PoseBufferConfig::capacity`]. Poses are rigid transforms of one frame pair, e.g.
/// `base_from_flange`, translation in mm.
///
/// Appending in stamp order is O(1) amortised; an out-of-order insert is placed where it
/// belongs (O(n) shift in the worst case); queries are O(log n).
#[derive(Debug, Clone)]
pub struct PoseBuffer {
    config: PoseBufferConfig,
    poses: VecDeque<(StampNanos, Iso3)>,
    dropped: u64,
}

impl Default for PoseBuffer {
    /// An empty buffer with [`PoseBufferConfig::default`].
    fn default() -> Self {
        PoseBuffer::new(PoseBufferConfig::default())
    }
}

/// Where a stamp falls relative to the held poses.
/// Two consecutive held poses and where a queried stamp lies between them
/// ([`PoseBuffer::segment`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// The earlier pose, `(stamp_nanos, pose)`.
    pub start: (StampNanos, Iso3),
    /// The later pose, `(stamp_nanos, pose)`.
    pub end: (StampNanos, Iso3),
    /// `(stamp − start) / (end − start)`: within [0, 1] between the poses, outside it when
    /// extrapolating.
    pub fraction: f64,
}

enum Bracket {
    Exact(usize),
    Between(usize, usize),
    BeforeFirst,
    AfterLast,
}

impl PoseBuffer {
    /// An empty buffer with the given limits.
    pub fn new(config: PoseBufferConfig) -> Self {
        PoseBuffer { config, poses: VecDeque::new(), dropped: 0 }
    }

    /// The limits this buffer was made with.
    pub fn config(&self) -> &PoseBufferConfig {
        &self.config
    }

    /// Adds `pose` at `stamp_nanos`. Stamps may come in any order: an out-of-order pose is put
    /// in its place, and a pose with a stamp already held replaces the old one. When the buffer
    /// then holds more than `capacity` poses, the oldest are dropped and counted.
    pub fn insert(&mut self, stamp_nanos: StampNanos, pose: Iso3) {
        match self.poses.back() {
            None => self.poses.push_back((stamp_nanos, pose)),
            Some(&(last, _)) if stamp_nanos > last => self.poses.push_back((stamp_nanos, pose)),
            Some(_) => self.insert_in_place(stamp_nanos, pose),
        }
        while self.poses.len() > self.config.capacity {
            self.poses.pop_front();
            self.dropped += 1;
        }
    }

    fn insert_in_place(&mut self, stamp_nanos: StampNanos, pose: Iso3) {
        match self.poses.binary_search_by_key(&stamp_nanos, |&(s, _)| s) {
            Ok(i) => self.poses[i].1 = pose,
            Err(i) => self.poses.insert(i, (stamp_nanos, pose)),
        }
    }

    /// The pose at `stamp_nanos`: the stored pose for an exact stamp, otherwise linear
    /// translation + SLERP between the two bracketing poses. Before the first or after the last
    /// pose it extrapolates from the two end poses, up to `max_extrapolation_nanos`.
    ///
    /// # Errors
    /// [`Error::EmptyBuffer`]; [`Error::OutOfRange`] beyond the allowed extrapolation;
    /// [`Error::Gap`] when the bracketing (or, extrapolating, the two end) poses are more than
    /// `max_gap_nanos` apart; [`Error::CannotExtrapolate`] when extrapolation is needed but only
    /// one pose is held.
    pub fn query(&self, stamp_nanos: StampNanos) -> Result<Iso3> {
        if let Bracket::Exact(i) = self.locate(stamp_nanos)? {
            return Ok(self.poses[i].1);
        }
        let segment = self.segment(stamp_nanos)?;
        Ok(interpolate(&segment.start.1, &segment.end.1, segment.fraction))
    }

    /// The two consecutive held poses that [`PoseBuffer::query`] interpolates (or extrapolates)
    /// between for `stamp_nanos`, and where the stamp lies on that segment — for callers that
    /// also need the segment itself (a rate of change, a sub-nanosecond offset). An exact stamp
    /// gets the segment that starts at it (the last segment for the newest pose).
    ///
    /// # Errors
    /// As [`PoseBuffer::query`]; a single held pose has no segment ([`Error::CannotExtrapolate`]).
    pub fn segment(&self, stamp_nanos: StampNanos) -> Result<Segment> {
        let last_segment = self.poses.len().saturating_sub(2);
        let (lo, hi) = match self.locate(stamp_nanos)? {
            Bracket::Exact(i) => self.end_pair(stamp_nanos, i.min(last_segment))?,
            Bracket::Between(lo, hi) => (lo, hi),
            Bracket::BeforeFirst => self.end_pair(stamp_nanos, 0)?,
            Bracket::AfterLast => self.end_pair(stamp_nanos, last_segment)?,
        };
        let (start, end) = (self.poses[lo], self.poses[hi]);
        self.check_gap(stamp_nanos, start.0, end.0)?;
        let fraction = nanos_between(start.0, stamp_nanos) / nanos_between(start.0, end.0);
        Ok(Segment { start, end, fraction })
    }

    /// The stored pose nearest in time to `stamp_nanos` (the earlier one on a tie), with the
    /// same rules as [`PoseBuffer::query`]: inside the buffer the two neighbours must be at most
    /// `max_gap_nanos` apart; outside it, `stamp_nanos` must be within
    /// `max_extrapolation_nanos` of the end pose (which is then returned). Only for showing how
    /// much interpolation matters; use [`PoseBuffer::query`] for measurements.
    ///
    /// # Errors
    /// [`Error::EmptyBuffer`], [`Error::OutOfRange`], [`Error::Gap`].
    pub fn nearest(&self, stamp_nanos: StampNanos) -> Result<Iso3> {
        let index = match self.locate(stamp_nanos)? {
            Bracket::Exact(i) => i,
            Bracket::BeforeFirst => 0,
            Bracket::AfterLast => self.poses.len().saturating_sub(1),
            Bracket::Between(lo, hi) => {
                let (s0, s1) = (self.poses[lo].0, self.poses[hi].0);
                self.check_gap(stamp_nanos, s0, s1)?;
                let closer_to_lo = nanos_between(s0, stamp_nanos) <= nanos_between(stamp_nanos, s1);
                if closer_to_lo {
                    lo
                } else {
                    hi
                }
            }
        };
        Ok(self.poses[index].1)
    }

    /// Number of poses held (never more than the capacity).
    pub fn len(&self) -> usize {
        self.poses.len()
    }

    /// True when no pose is held.
    pub fn is_empty(&self) -> bool {
        self.poses.is_empty()
    }

    /// Stamp (ns) of the oldest pose held.
    pub fn first_stamp(&self) -> Option<StampNanos> {
        self.poses.front().map(|&(s, _)| s)
    }

    /// Stamp (ns) of the newest pose held.
    pub fn last_stamp(&self) -> Option<StampNanos> {
        self.poses.back().map(|&(s, _)| s)
    }

    /// How many poses were dropped so far because the buffer was full.
    pub fn dropped_count(&self) -> u64 {
        self.dropped
    }

    /// The poses held as `(stamp_nanos, pose)`, oldest first.
    pub fn iter(&self) -> impl DoubleEndedIterator<Item = (StampNanos, Iso3)> + ExactSizeIterator + '_ {
        self.poses.iter().copied()
    }

    /// Classifies `stamp_nanos`; errors for an empty buffer or a stamp beyond the allowed
    /// extrapolation.
    fn locate(&self, stamp_nanos: StampNanos) -> Result<Bracket> {
        let (Some(first), Some(last)) = (self.first_stamp(), self.last_stamp()) else {
            return Err(Error::EmptyBuffer { stamp_nanos });
        };
        let index = self.poses.partition_point(|&(s, _)| s < stamp_nanos);
        if index < self.poses.len() && self.poses[index].0 == stamp_nanos {
            return Ok(Bracket::Exact(index));
        }
        let outside_nanos = if stamp_nanos < first {
            i128::from(first) - i128::from(stamp_nanos)
        } else if stamp_nanos > last {
            i128::from(stamp_nanos) - i128::from(last)
        } else {
            return Ok(Bracket::Between(index - 1, index));
        };
        if outside_nanos > i128::from(self.max_extrapolation_nanos()) {
            return Err(Error::OutOfRange {
                stamp_nanos,
                first_nanos: first,
                last_nanos: last,
                max_extrapolation_nanos: self.max_extrapolation_nanos(),
            });
        }
        Ok(if stamp_nanos < first { Bracket::BeforeFirst } else { Bracket::AfterLast })
    }

    /// The two poses to extrapolate from, starting at `lo`; needs two poses.
    fn end_pair(&self, stamp_nanos: StampNanos, lo: usize) -> Result<(usize, usize)> {
        if self.poses.len() < 2 {
            return Err(Error::CannotExtrapolate { stamp_nanos, pose_stamp_nanos: self.poses.front().map_or(0, |&(s, _)| s) });
        }
        Ok((lo, lo + 1))
    }

    fn check_gap(&self, stamp_nanos: StampNanos, s0: StampNanos, s1: StampNanos) -> Result<()> {
        let gap = i128::from(s1) - i128::from(s0);
        if gap > i128::from(self.config.max_gap_nanos.max(0)) {
            return Err(Error::Gap {
                stamp_nanos,
                gap_nanos: i64::try_from(gap).unwrap_or(i64::MAX),
                max_gap_nanos: self.config.max_gap_nanos,
            });
        }
        Ok(())
    }

    fn max_extrapolation_nanos(&self) -> i64 {
        self.config.max_extrapolation_nanos.max(0)
    }
}

/// `to − from` in nanoseconds as f64, without i64 overflow.
fn nanos_between(from: StampNanos, to: StampNanos) -> f64 {
    (i128::from(to) - i128::from(from)) as f64
}
