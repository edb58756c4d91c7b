//! Event rates over the last whole second, for the device state.

/// Counts events and reports their rate over the last complete window (1 s by default).
#[derive(Debug, Clone)]
pub struct RateMeter {
    window_nanos: i64,
    window_start: Option<i64>,
    count: u64,
    rate_hz: f64,
    total: u64,
}

impl Default for RateMeter {
    fn default() -> Self {
        Self::new(1_000_000_000)
    }
}

impl RateMeter {
    /// A meter over windows of `window_nanos` (ns, > 0).
    pub fn new(window_nanos: i64) -> Self {
        RateMeter { window_nanos: window_nanos.max(1), window_start: None, count: 0, rate_hz: 0.0, total: 0 }
    }

    /// One event at `now` (ns).
    pub fn record(&mut self, now: i64) {
        self.roll(now);
        self.count += 1;
        self.total += 1;
    }

    /// The rate (Hz) over the last complete window before `now`; 0 after a silent window.
    pub fn rate_hz(&mut self, now: i64) -> f64 {
        self.roll(now);
        self.rate_hz
    }

    /// Events recorded since the meter was made.
    pub fn total(&self) -> u64 {
        self.total
    }

    fn roll(&mut self, now: i64) {
        let start = *self.window_start.get_or_insert(now);
        let elapsed = now - start;
        if elapsed >= self.window_nanos {
            // The window just closed holds `count`; any further whole windows were silent.
            self.rate_hz = if elapsed >= 2 * self.window_nanos { 0.0 } else { self.count as f64 * 1e9 / self.window_nanos as f64 };
            self.count = 0;
            self.window_start = Some(now - elapsed % self.window_nanos);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rate_of_a_steady_stream_and_of_silence() {
        let mut m = RateMeter::default();
        for i in 0..300 {
            m.record(i * 5_000_000); // 200 Hz for 1.5 s
        }
        assert_eq!(m.rate_hz(1_500_000_000), 200.0);
        assert_eq!(m.rate_hz(4_000_000_000), 0.0);
        assert_eq!(m.total(), 300);
    }
}
