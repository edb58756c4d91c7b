//! A-scans on one uniform time base.

use crate::error::{Error, Result};

/// A set of A-scans sharing one uniform time base.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// Time of the first sample, µs.
    pub t0_us: f64,
    /// Sampling interval, µs (read from the time column: 0.04 µs at 25 MHz).
    pub dt_us: f64,
    /// Trace names (e.g. `el01`).
    pub names: Vec<String>,
    /// `traces[k][i]`: amplitude of trace `k` at `t0_us + i · dt_us` (arbitrary units).
    pub traces: Vec<Vec<f32>>,
}

/// Relative tolerance on each time step against the mean step.
const STEP_TOLERANCE: f64 = 0.01;

impl Record {
    /// A record from a time column (µs) and traces of the same length. The time base must be
    /// finite, strictly increasing and uniform within 1 % per step; at least 16 samples.
    pub fn new(time_us: &[f64], names: Vec<String>, traces: Vec<Vec<f32>>) -> Result<Self> {
        let n = time_us.len();
        if n < 16 {
            return Err(Error::BadRecord(format!("{n} time samples; at least 16 are needed")));
        }
        if traces.is_empty() {
            return Err(Error::BadRecord("no traces".into()));
        }
        if names.len() != traces.len() {
            return Err(Error::BadRecord(format!("{} names for {} traces", names.len(), traces.len())));
        }
        if let Some((k, t)) = traces.iter().enumerate().find(|(_, t)| t.len() != n) {
            return Err(Error::BadRecord(format!("trace {} has {} samples, the time column {n}", names[k], t.len())));
        }
        if let Some(k) = traces.iter().position(|t| t.iter().any(|v| !v.is_finite())) {
            return Err(Error::BadRecord(format!("trace {} holds a non-finite amplitude", names[k])));
        }
        if time_us.iter().any(|t| !t.is_finite()) {
            return Err(Error::BadRecord("the time column holds a non-finite value".into()));
        }
        let dt = (time_us[n - 1] - time_us[0]) / (n - 1) as f64;
        if dt <= 0.0 {
            return Err(Error::BadRecord("the time column does not increase".into()));
        }
        if let Some(i) = time_us.windows(2).position(|w| ((w[1] - w[0]) - dt).abs() > STEP_TOLERANCE * dt) {
            return Err(Error::BadRecord(format!(
                "non-uniform time base: step {} → {} is {:.6} µs, the mean step {dt:.6} µs",
                i + 1,
                i + 2,
                time_us[i + 1] - time_us[i]
            )));
        }
        Ok(Self { t0_us: time_us[0], dt_us: dt, names, traces })
    }

    /// Sampling rate, MHz.
    pub fn sampling_mhz(&self) -> f64 {
        1.0 / self.dt_us
    }

    /// Number of samples per trace.
    pub fn len(&self) -> usize {
        self.traces.first().map_or(0, Vec::len)
    }

    /// True when the record holds no samples (never for a record built by [`Record::new`]).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}
