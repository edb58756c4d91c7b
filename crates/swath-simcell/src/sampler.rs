//! Which robot state to publish, and when: the robot controller's state stream.
//!
//! Sample `k` describes the robot at the TRUE time `t_k = first_t_nanos + round(k · 1e9 /
//! rate_hz)` (its `t`, Unix-epoch ns) with `seq = k` (0, 1, 2, … with no gaps). It is handed
//! over for publishing at `t_k + latency_ns + j_k`, the jitter `j_k` drawn uniformly from
//! `[−jitter_ns, +jitter_ns]` by a ChaCha8 RNG seeded with `seed`, never before `t_k` and never
//! before the previous sample's publish time (a controller does not reorder its stream).
//! The pose is `plan.pose_at(t_k)` for the plan in force when the sample is taken: an exact
//! sample of the true motion.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_geom::Iso3;

use crate::error::{Error, Result};
use crate::plan::MotionPlan;

/// Timing of the state stream.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SamplerConfig {
    /// Samples per second, Hz (default 50).
    pub rate_hz: f64,
    /// Transport latency from sample time to publishing, ns (default 8 ms).
    pub latency_ns: i64,
    /// Half-width of the uniform publishing jitter, ns (default 2 ms).
    pub jitter_ns: i64,
    /// Seed of the jitter.
    pub seed: u64,
}

impl Default for SamplerConfig {
    fn default() -> Self {
        Self { rate_hz: 50.0, latency_ns: 8_000_000, jitter_ns: 2_000_000, seed: 0 }
    }
}

/// One state to publish.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledState {
    /// When to publish it, Unix-epoch ns (≥ `t_nanos`).
    pub publish_at_nanos: i64,
    /// The true `base_from_tcp` at `t_nanos`, mm.
    pub base_from_tcp: Iso3,
    /// The true sample time, Unix-epoch ns (the payload's `t`).
    pub t_nanos: i64,
    /// Sequence number, from 0 without gaps (the payload's `seq`).
    pub seq: u64,
}

/// The state stream: yields [`SampledState`]s one after the other (see the module docs).
#[derive(Debug, Clone)]
pub struct StateSampler {
    config: SamplerConfig,
    first_t_nanos: i64,
    next_seq: u64,
    last_publish_nanos: i64,
    rng: ChaCha8Rng,
}

impl StateSampler {
    /// A stream whose first sample is taken at `first_t_nanos` (Unix-epoch ns). Errors on a
    /// rate ≤ 0 or above 1 MHz, a negative latency or jitter.
    pub fn new(config: SamplerConfig, first_t_nanos: i64) -> Result<Self> {
        if !(config.rate_hz.is_finite() && config.rate_hz > 0.0 && config.rate_hz <= 1e6) {
            return Err(Error::bad_config("state rate (Hz)", config.rate_hz, "must be in (0, 1e6]"));
        }
        if config.latency_ns < 0 {
            return Err(Error::bad_config("state latency (ns)", config.latency_ns as f64, "must be ≥ 0"));
        }
        if config.jitter_ns < 0 {
            return Err(Error::bad_config("state jitter (ns)", config.jitter_ns as f64, "must be ≥ 0"));
        }
        let rng = ChaCha8Rng::seed_from_u64(config.seed);
        Ok(Self { config, first_t_nanos, next_seq: 0, last_publish_nanos: i64::MIN, rng })
    }

    /// The timing in force.
    pub fn config(&self) -> &SamplerConfig {
        &self.config
    }

    /// True time of the next sample, Unix-epoch ns.
    pub fn next_t_nanos(&self) -> i64 {
        self.first_t_nanos + (self.next_seq as f64 * 1e9 / self.config.rate_hz).round() as i64
    }

    /// The next sample of `plan` (take it once its `t` has come, so `plan` is the one in force).
    pub fn next_state(&mut self, plan: &MotionPlan) -> SampledState {
        let t_nanos = self.next_t_nanos();
        let j = self.config.jitter_ns;
        let jitter = if j > 0 { self.rng.random_range(-j..=j) } else { 0 };
        let publish_at_nanos = (t_nanos + self.config.latency_ns + jitter).max(t_nanos).max(self.last_publish_nanos);
        self.last_publish_nanos = publish_at_nanos;
        let seq = self.next_seq;
        self.next_seq += 1;
        SampledState { publish_at_nanos, base_from_tcp: plan.pose_at(t_nanos), t_nanos, seq }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::RobotEngine;
    use swath_geom::pose::iso_from_kuka;

    #[test]
    fn states_are_exact_samples_of_the_plan_on_the_schedule() {
        let home = iso_from_kuka([770.0, 0.0, 670.0, 90.0, 0.0, 180.0]);
        let mut robot = RobotEngine::new(home).unwrap();
        let t0 = 1_765_800_000_000_000_000;
        let target = iso_from_kuka([830.0, 0.0, 670.0, 90.0, 0.0, 180.0]);
        let plan = robot.move_linear(target, 60.0, t0 + 100_000_000).unwrap();
        let config = SamplerConfig { rate_hz: 50.0, latency_ns: 8_000_000, jitter_ns: 2_000_000, seed: 7 };
        let mut sampler = StateSampler::new(config, t0).unwrap();
        let states: Vec<SampledState> = (0..80).map(|_| sampler.next_state(robot.plan())).collect();
        let mut last_publish = i64::MIN;
        let mut moving = 0;
        for (k, s) in states.iter().enumerate() {
            assert_eq!(s.seq, k as u64);
            assert_eq!(s.t_nanos, t0 + k as i64 * 20_000_000);
            // The pose is the plan's own at t, evaluated independently here …
            assert_eq!(s.base_from_tcp, plan.pose_at(s.t_nanos));
            // … and matches the independent kinematics: x = 770 + s(t) of a 60 mm/s, 1000 mm/s²
            // trapezoid started at t0 + 0.1 s.
            let tau = (s.t_nanos - (t0 + 100_000_000)) as f64 * 1e-9;
            let total = 0.12 + 56.4 / 60.0;
            let along = if tau <= 0.0 {
                0.0
            } else if tau < 0.06 {
                500.0 * tau * tau
            } else if tau < total - 0.06 {
                1.8 + 60.0 * (tau - 0.06)
            } else if tau < total {
                60.0 - 500.0 * (total - tau).powi(2)
            } else {
                60.0
            };
            assert!((s.base_from_tcp.translation.vector.x - (770.0 + along)).abs() < 1e-6, "k = {k}");
            moving += usize::from(along > 0.0 && along < 60.0);
            let delay = s.publish_at_nanos - s.t_nanos;
            assert!((6_000_000..=10_000_000).contains(&delay) || s.publish_at_nanos == last_publish, "delay {delay} ns");
            assert!(s.publish_at_nanos >= last_publish);
            last_publish = s.publish_at_nanos;
        }
        assert!(moving > 40, "{moving} samples during the move");
        // Seeded: the same seed gives the same publish times, another seed others.
        let again: Vec<i64> = {
            let mut s = StateSampler::new(config, t0).unwrap();
            (0..80).map(|_| s.next_state(robot.plan()).publish_at_nanos).collect()
        };
        assert_eq!(again, states.iter().map(|s| s.publish_at_nanos).collect::<Vec<_>>());
        let mut other = StateSampler::new(SamplerConfig { seed: 8, ..config }, t0).unwrap();
        let others: Vec<i64> = (0..80).map(|_| other.next_state(robot.plan()).publish_at_nanos).collect();
        assert_ne!(again, others);
    }

    #[test]
    fn bad_timing_is_refused() {
        for config in [
            SamplerConfig { rate_hz: 0.0, ..SamplerConfig::default() },
            SamplerConfig { rate_hz: f64::NAN, ..SamplerConfig::default() },
            SamplerConfig { latency_ns: -1, ..SamplerConfig::default() },
            SamplerConfig { jitter_ns: -1, ..SamplerConfig::default() },
        ] {
            assert!(StateSampler::new(config, 0).is_err(), "{config:?}");
        }
    }
}
