//! The fixed real-time exposure schedule both simulated profilers keep, and their stop signal.
//!
//! Exposure `k` happens at `start + round(k · 1e9 / rate_hz)` ns: on the monotonic clock for
//! waiting, stamped on the system clock (Unix-epoch ns, read once at the start so the stamps
//! are evenly spaced). Nothing a profiler does moves later exposures: what is late is dropped.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::error::{Error, Result};

/// Exposure times of a profiler running at a fixed rate.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Schedule {
    start: Instant,
    start_epoch_nanos: i64,
    period_nanos: f64,
}

impl Schedule {
    /// A schedule at `rate_hz` whose exposure 0 is now; errors on a rate ≤ 0, above `max_hz`
    /// or not finite.
    pub(crate) fn starting_now(rate_hz: f64, max_hz: f64) -> Result<Self> {
        if !(rate_hz.is_finite() && rate_hz > 0.0 && rate_hz <= max_hz) {
            return Err(Error::bad_config("profile rate (Hz)", rate_hz, &format!("must be in (0, {max_hz}]")));
        }
        Ok(Self { start: Instant::now(), start_epoch_nanos: crate::now_nanos(), period_nanos: 1e9 / rate_hz })
    }

    /// Period, ns.
    pub(crate) fn period_nanos(&self) -> f64 {
        self.period_nanos
    }

    fn offset_nanos(&self, k: u64) -> u64 {
        (k as f64 * self.period_nanos).round() as u64
    }

    /// When exposure `k` happens on the monotonic clock.
    pub(crate) fn instant(&self, k: u64) -> Instant {
        self.start + Duration::from_nanos(self.offset_nanos(k))
    }

    /// The stamp of exposure `k`, Unix-epoch ns.
    pub(crate) fn stamp_nanos(&self, k: u64) -> i64 {
        self.start_epoch_nanos + self.offset_nanos(k) as i64
    }

    /// The first exposure whose time has not come by `now`.
    pub(crate) fn first_after(&self, now: Instant) -> u64 {
        let elapsed = now.saturating_duration_since(self.start).as_nanos() as f64;
        let mut k = (elapsed / self.period_nanos).floor() as u64;
        while self.instant(k) <= now {
            k += 1;
        }
        k
    }
}

/// What a profiler thread and its handle share: the stop flag and the counters.
#[derive(Debug, Default)]
pub(crate) struct Shared {
    pub(crate) stop: AtomicBool,
    pub(crate) delivered: AtomicU64,
    pub(crate) dropped_late: AtomicU64,
    pub(crate) dropped_full: AtomicU64,
    pub(crate) failed: AtomicU64,
}

impl Shared {
    pub(crate) fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }

    pub(crate) fn count(counter: &AtomicU64, n: u64) {
        counter.fetch_add(n, Ordering::Relaxed);
    }
}

/// Sleeps until `when` or until the handle is dropped (it unparks the thread).
pub(crate) fn sleep_until(when: Instant, shared: &Shared) {
    loop {
        let now = Instant::now();
        if now >= when || shared.stopped() {
            return;
        }
        std::thread::park_timeout(when - now);
    }
}

/// A running profiler thread: stops it and waits for it on drop.
#[derive(Debug)]
pub(crate) struct Runner {
    pub(crate) shared: Arc<Shared>,
    thread: Option<JoinHandle<()>>,
}

impl Runner {
    /// Runs `body` on a thread named `name`.
    pub(crate) fn spawn(name: &str, shared: Arc<Shared>, body: impl FnOnce() + Send + 'static) -> Result<Self> {
        let thread = std::thread::Builder::new()
            .name(name.into())
            .spawn(body)
            .map_err(|e| Error::bad_config(&format!("profiler thread ({e})"), f64::NAN, "could not be started"))?;
        Ok(Self { shared, thread: Some(thread) })
    }
}

impl Drop for Runner {
    fn drop(&mut self) {
        self.shared.stop.store(true, Ordering::Relaxed);
        if let Some(thread) = self.thread.take() {
            thread.thread().unpark();
            // A panicking profiler thread has nothing left to clean up; its counters stay.
            let _ = thread.join();
        }
    }
}
