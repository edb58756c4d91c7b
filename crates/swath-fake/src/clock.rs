//! The fake device's clock: milliseconds since it was switched on, in a 24-bit counter that
//! wraps every 2²⁴ ms (4 h 39 min) — one clock for the time queries and the scan stamps, as on
//! the real device.

use std::time::Instant;

/// The wrap of a 24-bit millisecond counter.
pub const WRAP_MS: u64 = 1 << 24;

/// A device clock: real time since `origin`, plus a start value (to test wraps without waiting
/// hours).
#[derive(Debug, Clone, Copy)]
pub struct DeviceClock {
    origin: Instant,
    start_ms: u64,
}

impl DeviceClock {
    /// A clock that reads `start_ms` now and counts real milliseconds.
    pub fn new(start_ms: u64) -> Self {
        Self { origin: Instant::now(), start_ms }
    }

    /// Continuous milliseconds since the clock's (virtual) zero: `start_ms` + elapsed real time.
    pub fn elapsed_ms(&self) -> f64 {
        self.start_ms as f64 + self.origin.elapsed().as_secs_f64() * 1e3
    }

    /// The 24-bit counter at continuous time `ms`.
    pub fn counter(ms: f64) -> u32 {
        (ms.max(0.0) as u64 % WRAP_MS) as u32
    }

    /// Sets the clock to read 0 now (`RS`/`RT`).
    pub fn reset(&mut self) {
        *self = Self::new(0);
    }
}
