//! A cheap synthetic profiler for throughput and memory tests: no ray casting, one fixed
//! profile pattern with a changing stamp and `seq`, on the same fixed real-time schedule.
//!
//! The pattern (sensor frame, mm): `samples` points evenly across 210 mm at
//! `z = 380 + 5·sin(2π·i/samples)`, intensity 1000, width 60 — valid everywhere. Each
//! exposure is a copy of that one template (four allocations of the column sizes: the
//! [`Profile`] itself; nothing else is allocated per profile). At high rates the thread wakes
//! up, sends every exposure that has come due (stamped with its scheduled time, `seq` = its
//! index) and sleeps until the next; a backlog of more than 20 ms of exposures (the thread did
//! not get the CPU) is dropped and counted, as is a profile the full sink does not take.

use std::sync::atomic::Ordering;
use std::sync::mpsc::{SyncSender, TrySendError};
use std::sync::Arc;
use std::time::Instant;

use swath_cloud::Profile;

use crate::error::{Error, Result};
use crate::schedule::{sleep_until, Runner, Schedule, Shared};

/// Highest synthetic rate accepted, Hz.
pub const MAX_SYNTHETIC_RATE_HZ: f64 = 1e6;

/// Longest backlog kept when the thread falls behind, s.
const MAX_BACKLOG_S: f64 = 0.02;

/// How the synthetic profiler runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SyntheticConfig {
    /// Exposures per second, Hz (default 16 000).
    pub rate_hz: f64,
    /// Samples per profile (default 3200).
    pub samples: usize,
}

impl Default for SyntheticConfig {
    fn default() -> Self {
        Self { rate_hz: 16_000.0, samples: 3200 }
    }
}

impl SyntheticConfig {
    /// The fixed profile every exposure copies (stamp and seq 0).
    pub fn template(&self) -> Profile {
        let n = self.samples;
        let x_mm = (0..n).map(|i| (210.0 * (i as f64 / (n.max(2) - 1) as f64 - 0.5)) as f32).collect();
        let z_mm = (0..n).map(|i| (380.0 + 5.0 * (std::f64::consts::TAU * i as f64 / n as f64).sin()) as f32).collect();
        Profile { stamp_nanos: 0, seq: 0, x_mm, z_mm, intensity: Some(vec![1000; n]), width: Some(vec![60; n]) }
    }
}

/// The running synthetic profiler; dropping it stops the thread.
#[derive(Debug)]
pub struct SyntheticProfiler {
    runner: Runner,
}

impl SyntheticProfiler {
    /// Starts exposing now into `sink`; errors on a rate outside (0, 1 MHz] or 0 samples.
    pub fn spawn(config: SyntheticConfig, sink: SyncSender<Profile>) -> Result<Self> {
        if config.samples == 0 {
            return Err(Error::bad_config("synthetic samples per profile", 0.0, "must be ≥ 1"));
        }
        let schedule = Schedule::starting_now(config.rate_hz, MAX_SYNTHETIC_RATE_HZ)?;
        let shared = Arc::new(Shared::default());
        let backlog = ((config.rate_hz * MAX_BACKLOG_S).ceil() as u64).max(1);
        let template = config.template();
        let thread_shared = shared.clone();
        let runner = Runner::spawn("swath-synthetic-profiler", shared, move || run(&template, &schedule, backlog, &sink, &thread_shared))?;
        Ok(Self { runner })
    }

    /// Profiles handed to the sink.
    pub fn delivered(&self) -> u64 {
        self.runner.shared.delivered.load(Ordering::Relaxed)
    }

    /// Exposures dropped: the thread fell more than 20 ms behind, or the sink was full.
    pub fn dropped(&self) -> u64 {
        self.dropped_late() + self.dropped_full()
    }

    /// Exposures dropped because the thread fell behind.
    pub fn dropped_late(&self) -> u64 {
        self.runner.shared.dropped_late.load(Ordering::Relaxed)
    }

    /// Profiles dropped because the sink was full.
    pub fn dropped_full(&self) -> u64 {
        self.runner.shared.dropped_full.load(Ordering::Relaxed)
    }
}

fn run(template: &Profile, schedule: &Schedule, backlog: u64, sink: &SyncSender<Profile>, shared: &Shared) {
    let mut k = 0u64;
    while !shared.stopped() {
        let due_end = schedule.first_after(Instant::now());
        if due_end <= k {
            sleep_until(schedule.instant(k), shared);
            continue;
        }
        if due_end - k > backlog {
            Shared::count(&shared.dropped_late, due_end - backlog - k);
            k = due_end - backlog;
        }
        while k < due_end {
            let profile = Profile { stamp_nanos: schedule.stamp_nanos(k), seq: k, ..template.clone() };
            match sink.try_send(profile) {
                Ok(()) => Shared::count(&shared.delivered, 1),
                Err(TrySendError::Full(_)) => Shared::count(&shared.dropped_full, 1),
                Err(TrySendError::Disconnected(_)) => return,
            }
            k += 1;
        }
    }
}
