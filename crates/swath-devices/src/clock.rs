//! A device's millisecond clock mapped to host time.
//!
//! Devices count milliseconds in a counter that wraps (Hokuyo: 24 bits, every 4.66 h). The
//! mapping unwraps the counter, then takes host time as `offset + device time × (1 + drift)`,
//! fitted by least squares to pairs (device ms, host ns) — from the device's own clock queries
//! (SCIP `TM1`: each pair's host time the midpoint of the query's round trip) or, where a
//! protocol has none, from arrival times. A stamp that disagrees with the mapping by more than
//! [`JUMP_TOLERANCE_NS`] is a clock jump (reset, reboot, or a wrap missed across a long gap):
//! it is flagged, and the caller resynchronises.

/// How far a stamp may stray from the mapping before it counts as a jump, ns (hokuyolx resyncs
/// at the same 300 ms).
pub const JUMP_TOLERANCE_NS: i64 = 300_000_000;

/// Unwraps a counter of `bits` bits into a continuous count.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Unwrapper {
    bits: u32,
    last: Option<u32>,
    wraps: i64,
}

impl Unwrapper {
    /// An unwrapper for a counter of `bits` bits (1..=32).
    pub fn new(bits: u32) -> Self {
        Self { bits: bits.clamp(1, 32), last: None, wraps: 0 }
    }

    fn modulus(&self) -> i64 {
        1i64 << self.bits
    }

    /// The continuous count of `raw`: a step back by more than half the range is a wrap.
    pub fn unwrap(&mut self, raw: u32) -> i64 {
        let m = self.modulus();
        let raw = raw as i64 & (m - 1);
        if let Some(last) = self.last {
            let last = last as i64;
            if raw < last && last - raw > m / 2 {
                self.wraps += 1;
            } else if raw > last && raw - last > m / 2 && self.wraps > 0 {
                self.wraps -= 1; // a late stamp from before the wrap
            }
        }
        self.last = Some(raw as u32);
        self.wraps * m + raw
    }
}

/// The fitted mapping from unwrapped device milliseconds to host nanoseconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClockMap {
    /// Host time at device time 0, ns.
    pub offset_ns: f64,
    /// Rate error of the device clock: host ns per device ns − 1 (e.g. 20e-6 = 20 ppm fast host).
    pub drift: f64,
    /// RMS of the pairs about the fit, ns: the sync quality.
    pub rms_ns: f64,
    /// Number of pairs fitted.
    pub pairs: usize,
}

impl ClockMap {
    /// The least-squares mapping through (device ms, host ns) pairs; the drift is 0 for fewer
    /// than two distinct device times. `None` for no pairs.
    pub fn fit(pairs: &[(i64, i64)]) -> Option<Self> {
        let n = pairs.len();
        if n == 0 {
            return None;
        }
        let t0 = pairs[0].0 as f64 * 1e6;
        let h0 = pairs[0].1 as f64;
        let (mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0);
        for &(d, h) in pairs {
            let (x, y) = (d as f64 * 1e6 - t0, h as f64 - h0);
            sx += x;
            sy += y;
            sxx += x * x;
            sxy += x * y;
        }
        let nf = n as f64;
        let var = sxx - sx * sx / nf;
        let slope = if var > 1e6 { (sxy - sx * sy / nf) / var } else { 1.0 };
        let intercept = (sy - slope * sx) / nf;
        let offset_ns = h0 + intercept - slope * t0;
        let map = Self { offset_ns, drift: slope - 1.0, rms_ns: 0.0, pairs: n };
        let ss: f64 = pairs.iter().map(|&(d, h)| (h as f64 - map.host_ns(d) as f64).powi(2)).sum();
        Some(Self { rms_ns: (ss / nf).sqrt(), ..map })
    }

    /// Host time of unwrapped device time `device_ms`, ns.
    pub fn host_ns(&self, device_ms: i64) -> i64 {
        (self.offset_ns + device_ms as f64 * 1e6 * (1.0 + self.drift)).round() as i64
    }

    /// Whether a stamp mapped to `mapped_ns` that arrived at `arrival_ns` shows a clock jump: it
    /// would have been taken in the future, or more than [`JUMP_TOLERANCE_NS`] before it arrived.
    pub fn is_jump(&self, mapped_ns: i64, arrival_ns: i64) -> bool {
        let age = arrival_ns - mapped_ns;
        !(-JUMP_TOLERANCE_NS / 10..=JUMP_TOLERANCE_NS).contains(&age)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_24_bit_counter_unwraps_across_its_wrap() {
        let mut u = Unwrapper::new(24);
        let m = 1i64 << 24;
        assert_eq!(u.unwrap((m - 10) as u32), m - 10);
        assert_eq!(u.unwrap(5), m + 5);
        assert_eq!(u.unwrap((m - 3) as u32), m - 3, "a late stamp from before the wrap");
        assert_eq!(u.unwrap(20), m + 20);
    }

    #[test]
    fn the_fit_recovers_offset_and_drift() {
        // Independent truth: host = 1.7e18 + device·1e6·(1 + 50 ppm).
        let pairs: Vec<(i64, i64)> = (0..50).map(|k| (k * 1000, (1.7e18 + (k * 1000) as f64 * 1e6 * 1.000_05) as i64)).collect();
        let map = ClockMap::fit(&pairs).unwrap();
        assert!((map.drift - 50e-6).abs() < 1e-9, "{}", map.drift);
        assert!((map.host_ns(123_456) as f64 - (1.7e18 + 123_456e6 * 1.000_05)).abs() < 1e3);
        assert!(map.rms_ns < 1e3);
        let single = ClockMap::fit(&pairs[..1]).unwrap();
        assert_eq!(single.drift, 0.0);
        assert!(ClockMap::fit(&[]).is_none());
    }

    #[test]
    fn jumps_are_told_from_latency() {
        let map = ClockMap { offset_ns: 0.0, drift: 0.0, rms_ns: 0.0, pairs: 1 };
        assert!(!map.is_jump(1_000_000_000, 1_010_000_000));
        assert!(map.is_jump(1_000_000_000, 1_400_000_000));
        assert!(map.is_jump(1_100_000_000, 1_000_000_000));
    }
}
