//! Back-wall echo detection: envelope, main-bang gate, echo train.
//!
//! The envelope is |x| averaged over ± a quarter period of the lowest frequency expected
//! (0.25 µs by default, enough from 2 MHz up). The main bang (the excitation at the start of
//! the record) is gated out up to the first sample whose envelope falls below
//! [`EchoOptions::main_bang_fraction`] of the record's maximum, or up to
//! [`EchoOptions::gate_start_us`] when given. Echo candidates are the envelope's local maxima
//! after the gate above [`EchoOptions::min_snr`] × the noise floor (the envelope's lower quartile),
//! one per [`EchoOptions::min_separation_us`].
//!
//! Which two are the 1st and 2nd back-wall echo? The record's t = 0 is the firing, so the
//! 1st back-wall echo arrives one round trip (their spacing s) after the probe's own delay:
//! t₁ − s = 2t₁ − t₂ is that delay, never negative (up to [`EchoOptions::peak_slack_us`] of
//! envelope-peak error) and at most [`EchoOptions::max_probe_delay_us`]. Pairs in that window
//! are back-wall pairs if the train goes on: where the record holds the echo one spacing
//! after the 2nd, its envelope must rise above the floor there. The strongest such pair (by
//! its weaker echo) wins. This rejects the main bang's tail and flaw or
//! side-wall echoes that can be stronger than a far back wall (the real aluminium block's
//! elements 46–64 see one at 6 µs, stronger than the back wall at 12.7 µs). A 3rd echo is
//! taken where the record holds it whole one spacing after the 2nd.

use crate::error::{Error, Result};

/// Options of echo detection.
#[derive(Debug, Clone, PartialEq)]
pub struct EchoOptions {
    /// Half-width of the envelope's moving maximum, µs.
    pub envelope_half_width_us: f64,
    /// The main bang ends where the envelope falls below this fraction of its maximum.
    pub main_bang_fraction: f64,
    /// Start of the echo gate, µs, instead of the automatic main-bang end.
    pub gate_start_us: Option<f64>,
    /// An echo's extent: where its envelope stays above this fraction of its peak.
    pub extent_fraction: f64,
    /// An echo candidate must exceed this multiple of the noise floor (the envelope's lower quartile after the gate: echoes may fill half a dense record).
    pub min_snr: f64,
    /// Echo candidates closer than this are one echo (the stronger), µs.
    pub min_separation_us: f64,
    /// Longest probe delay (firing at t = 0 to the front wall and back, incl. the pulse's own
    /// rise), µs: a delay-line probe needs more than the default.
    pub max_probe_delay_us: f64,
    /// How far an envelope peak may sit from its echo's true time, µs.
    pub peak_slack_us: f64,
}

impl Default for EchoOptions {
    fn default() -> Self {
        Self {
            envelope_half_width_us: 0.25,
            main_bang_fraction: 0.05,
            gate_start_us: None,
            extent_fraction: 0.1,
            min_snr: 3.0,
            min_separation_us: 1.0,
            max_probe_delay_us: 1.0,
            peak_slack_us: 0.1,
        }
    }
}

impl EchoOptions {
    /// Checks the options' ranges.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: &str| Err(Error::BadParameter(what.to_string()));
        if !(self.envelope_half_width_us.is_finite() && self.envelope_half_width_us >= 0.0) {
            return bad("envelope half-width must be ≥ 0 µs");
        }
        for (name, f) in [("main-bang fraction", self.main_bang_fraction), ("extent fraction", self.extent_fraction)] {
            if !(f > 0.0 && f < 1.0) {
                return bad(&format!("{name} must lie in (0, 1), got {f}"));
            }
        }
        if !(self.min_snr.is_finite() && self.min_snr >= 0.0) {
            return bad("minimum SNR must be ≥ 0");
        }
        for (name, v) in [
            ("minimum separation", self.min_separation_us),
            ("peak slack", self.peak_slack_us),
            ("maximum probe delay", self.max_probe_delay_us),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(&format!("{name} must be > 0 µs, got {v}"));
            }
        }
        if let Some(g) = self.gate_start_us {
            if !g.is_finite() {
                return bad("gate start must be finite");
            }
        }
        Ok(())
    }
}

/// One detected echo, in samples of its trace.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Echo {
    /// Sample index of the envelope peak.
    pub peak: usize,
    /// First and last sample of the echo's extent (inclusive).
    pub start: usize,
    /// Last sample of the extent (inclusive).
    pub end: usize,
    /// Envelope peak value (trace units).
    pub amplitude: f32,
}

/// |x| averaged over ± `half` samples.
pub fn envelope(x: &[f32], half: usize) -> Vec<f32> {
    let n = x.len();
    let mut prefix = vec![0.0_f64; n + 1];
    for (i, v) in x.iter().enumerate() {
        prefix[i + 1] = prefix[i] + f64::from(v.abs());
    }
    (0..n)
        .map(|i| {
            let lo = i.saturating_sub(half);
            let hi = (i + half + 1).min(n);
            ((prefix[hi] - prefix[lo]) / (hi - lo) as f64) as f32
        })
        .collect()
}

/// The back-wall echoes of one trace (two or three), in time order. `dt_us` is the sampling
/// interval and `t0_us` the time of sample 0 (the firing is at t = 0).
pub fn find_echoes(x: &[f32], t0_us: f64, dt_us: f64, options: &EchoOptions) -> Result<Vec<Echo>> {
    options.validate()?;
    let fail = |reason: String| Error::NoEchoes { trace: String::new(), reason };
    let half = (options.envelope_half_width_us / dt_us).round() as usize;
    let env = envelope(x, half);
    let gate = match options.gate_start_us {
        Some(g) => (((g - t0_us) / dt_us).ceil().max(0.0) as usize).min(env.len()),
        None => main_bang_end(&env, options.main_bang_fraction),
    };
    if env.len().saturating_sub(gate) < 3 {
        return Err(fail("no samples after the main bang".into()));
    }
    let noise = f64::from(quantile(&env[gate..], 0.25));
    let floor = (options.min_snr * noise) as f32;
    let separation = (options.min_separation_us / dt_us).round() as usize;
    let candidates = candidates(&env, gate, floor, separation);
    if candidates.len() < 2 {
        return Err(fail(format!(
            "{} echo(es) above {} × the noise floor after the main bang; two are needed",
            candidates.len(),
            options.min_snr
        )));
    }
    let time = |i: usize| t0_us + i as f64 * dt_us;
    let mut best: Option<(usize, usize)> = None;
    for (ia, &a) in candidates.iter().enumerate() {
        for &b in &candidates[ia + 1..] {
            let implied_delay = 2.0 * time(a) - time(b);
            if implied_delay < -options.peak_slack_us || implied_delay > options.max_probe_delay_us {
                continue;
            }
            let next = 2 * b - a;
            let slack = (options.peak_slack_us / dt_us).round() as usize;
            if next + slack < env.len() && env[next.saturating_sub(slack)..=next + slack].iter().all(|v| *v <= floor) {
                continue;
            }
            let strength = env[a].min(env[b]);
            if best.is_none_or(|(p, q)| env[p].min(env[q]) < strength) {
                best = Some((a, b));
            }
        }
    }
    let (a, b) = best.ok_or_else(|| {
        fail(format!(
            "no pair of echoes whose spacing matches the first echo's time (a probe delay of 0–{} µs after firing at t = 0)",
            options.max_probe_delay_us
        ))
    })?;
    let spacing = b - a;
    let (first, second) = (extent(&env, a, options.extent_fraction, spacing), extent(&env, b, options.extent_fraction, spacing));
    let mut echoes = vec![first, second];
    let slack = (spacing / 20).max(separation / 2);
    let third = candidates
        .iter()
        .copied()
        .filter(|&c| c + slack >= b + spacing && c <= b + spacing + slack)
        .max_by(|p, q| env[*p].total_cmp(&env[*q]))
        .map(|c| extent(&env, c, options.extent_fraction, spacing));
    if let Some(third) = third {
        if third.end < env.len() - 1 {
            echoes.push(third);
        }
    }
    Ok(echoes)
}

/// Local maxima of `env` from `gate` on above `floor`, the strongest of any closer than
/// `separation` samples kept, in time order.
fn candidates(env: &[f32], gate: usize, floor: f32, separation: usize) -> Vec<usize> {
    let mut peaks: Vec<usize> =
        (gate.max(1)..env.len().saturating_sub(1)).filter(|&i| env[i] > floor && env[i] >= env[i - 1] && env[i] > env[i + 1]).collect();
    peaks.sort_by(|p, q| env[*q].total_cmp(&env[*p]));
    let mut kept: Vec<usize> = Vec::new();
    for p in peaks {
        if kept.iter().all(|k| k.abs_diff(p) >= separation) {
            kept.push(p);
        }
    }
    kept.sort_unstable();
    kept
}

/// First sample whose envelope falls below `fraction` of the maximum envelope.
fn main_bang_end(env: &[f32], fraction: f64) -> usize {
    let max = env.iter().fold(0.0_f32, |m, v| m.max(*v));
    let limit = (fraction * f64::from(max)) as f32;
    env.iter().position(|v| *v < limit).unwrap_or(env.len())
}

/// The echo around `peak`: contiguous samples whose envelope stays ≥ `fraction` of the peak,
/// at most half the echo `spacing` either side.
fn extent(env: &[f32], peak: usize, fraction: f64, spacing: usize) -> Echo {
    let limit = (fraction * f64::from(env[peak])) as f32;
    let reach = (spacing / 2).max(1);
    let mut start = peak;
    while start > 0 && peak - start < reach && env[start - 1] >= limit {
        start -= 1;
    }
    let mut end = peak;
    while end + 1 < env.len() && end - peak < reach && env[end + 1] >= limit {
        end += 1;
    }
    Echo { peak, start, end, amplitude: env[peak] }
}

/// Median of a slice (0 for an empty one).
pub fn median(v: &[f32]) -> f32 {
    quantile(v, 0.5)
}

/// The `q` quantile (0…1, nearest rank) of a slice (0 for an empty one).
pub fn quantile(v: &[f32], q: f64) -> f32 {
    let mut s = v.to_vec();
    s.sort_by(f32::total_cmp);
    let rank = ((s.len() as f64 * q) as usize).min(s.len().saturating_sub(1));
    s.get(rank).copied().unwrap_or(0.0)
}
