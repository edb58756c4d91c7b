//! Thickness per trace from the spacing of successive back-wall echoes, and the wave speed
//! calibrated on a reference of known thickness.
//!
//! The pair timed is the 2nd and 3rd back-wall echo where the record holds a 3rd (as the NDE
//! system did: both have crossed the plate the same extra way, so the probe's delay and the
//! coupling layer cancel), else the 1st and 2nd.

use crate::echoes::{find_echoes, median, EchoOptions};
use crate::error::{Error, Result};
use crate::record::Record;
use crate::timing::echo_delay_us;

/// The gauge's settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Gauge {
    /// Echo detection.
    pub echoes: EchoOptions,
    /// Lags searched either side of the envelope peaks' spacing, µs.
    pub reach_us: f64,
}

impl Default for Gauge {
    fn default() -> Self {
        Self { echoes: EchoOptions::default(), reach_us: 0.3 }
    }
}

/// One trace's timing.
#[derive(Debug, Clone, PartialEq)]
pub struct Reading {
    /// The trace's name.
    pub trace: String,
    /// Back-wall echoes found (2 or 3).
    pub echoes_found: usize,
    /// Which echoes were timed, 1-based (`[2, 3]` or `[1, 2]`).
    pub pair: [usize; 2],
    /// Envelope-peak times of the echoes found, µs.
    pub echo_times_us: Vec<f64>,
    /// Round-trip time through the plate: the sub-sample delay between the timed pair, µs.
    pub delay_us: f64,
}

impl Gauge {
    /// Times every trace of `record`; fails on the first trace without two echoes, naming it.
    pub fn read_all(&self, record: &Record) -> Result<Vec<Reading>> {
        (0..record.traces.len()).map(|k| self.read(record, k)).collect()
    }

    /// Times trace `k` of `record` (its median, a DC offset, removed first).
    pub fn read(&self, record: &Record, k: usize) -> Result<Reading> {
        if !(self.reach_us.is_finite() && self.reach_us > 0.0) {
            return Err(Error::BadParameter(format!("correlation reach must be > 0 µs, got {}", self.reach_us)));
        }
        let name = record.names.get(k).cloned().unwrap_or_else(|| format!("#{}", k + 1));
        let x = record.traces.get(k).ok_or_else(|| Error::BadParameter(format!("no trace {}", k + 1)))?;
        let name_it = |e: Error| match e {
            Error::NoEchoes { reason, .. } => Error::NoEchoes { trace: name.clone(), reason },
            other => other,
        };
        let offset = median(x);
        let x: Vec<f32> = x.iter().map(|v| v - offset).collect();
        let x = &x[..];
        let echoes = find_echoes(x, record.t0_us, record.dt_us, &self.echoes).map_err(name_it)?;
        let (a, b, pair) = if echoes.len() >= 3 { (echoes[1], echoes[2], [2, 3]) } else { (echoes[0], echoes[1], [1, 2]) };
        let reach = ((self.reach_us / record.dt_us).round() as usize).max(2);
        let delay_us = echo_delay_us(x, &a, &b, reach, record.dt_us)
            .ok_or_else(|| Error::NoEchoes { trace: name.clone(), reason: "the echoes do not correlate".into() })?;
        Ok(Reading {
            trace: name.clone(),
            echoes_found: echoes.len(),
            pair,
            echo_times_us: echoes.iter().map(|e| record.t0_us + e.peak as f64 * record.dt_us).collect(),
            delay_us,
        })
    }
}

/// Thickness, mm, from a round-trip time `delay_us` (µs) at wave speed `velocity_m_s`:
/// d = c · Δt / 2.
pub fn thickness_mm(delay_us: f64, velocity_m_s: f64) -> f64 {
    velocity_m_s * delay_us * 1e-3 / 2.0
}

/// Wave speed, m/s, that makes a round trip of `delay_us` (µs) through `thickness_mm` (mm).
pub fn calibrate_velocity(delay_us: f64, thickness_mm: f64) -> Result<f64> {
    if !(thickness_mm.is_finite() && thickness_mm > 0.0) {
        return Err(Error::BadParameter(format!("reference thickness must be > 0 mm, got {thickness_mm}")));
    }
    if !(delay_us.is_finite() && delay_us > 0.0) {
        return Err(Error::BadParameter(format!("reference round trip must be > 0 µs, got {delay_us}")));
    }
    Ok(2.0 * thickness_mm / (delay_us * 1e-3))
}

/// Checks a wave speed given on the command line, m/s.
pub fn check_velocity(velocity_m_s: f64) -> Result<()> {
    if velocity_m_s.is_finite() && velocity_m_s > 0.0 {
        Ok(())
    } else {
        Err(Error::BadParameter(format!("wave speed must be > 0 m/s, got {velocity_m_s}")))
    }
}
