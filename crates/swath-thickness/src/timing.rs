//! Sub-sample delay between two echoes of one trace.
//!
//! The first echo's samples (its extent) are the template; it is cross-correlated with the
//! trace at lags around the coarse spacing of the two envelope peaks; the lag of the largest
//! |correlation| wins (a phase-inverted echo correlates negatively), and the peak is refined
//! to a fraction of a sample by fitting a cosine through the three correlation values around
//! it — exact for a narrow-band echo, whose correlation is a cosine under a slow envelope,
//! where a parabola would be biased by up to a tenth of a sample at 5 samples per period.

use crate::echoes::Echo;

/// Delay of echo `b` after echo `a` in trace `x`, samples (fractional). `reach` is how many
/// samples either side of the envelope peaks' spacing are searched. `None` when the windows do
/// not fit in the trace or the correlation is flat.
pub fn echo_delay_samples(x: &[f32], a: &Echo, b: &Echo, reach: usize) -> Option<f64> {
    let coarse = b.peak.checked_sub(a.peak)?;
    let correlation =
        |lag: usize| -> f64 { (a.start..=a.end).filter(|i| i + lag < x.len()).map(|i| f64::from(x[i]) * f64::from(x[i + lag])).sum() };
    let lo = coarse.saturating_sub(reach).max(1);
    let hi = coarse + reach;
    let (best, value) = (lo..=hi).map(|lag| (lag, correlation(lag))).max_by(|p, q| p.1.total_cmp(&q.1))?;
    if value <= 0.0 || !value.is_finite() {
        return None;
    }
    let (m, c, p) = (correlation(best - 1), value, correlation(best + 1));
    Some(best as f64 + cosine_peak_offset(m, c, p).unwrap_or_else(|| parabolic_peak_offset(m, c, p)))
}

/// Delay of echo `b` after echo `a`, µs, for sampling interval `dt_us` (see
/// [`echo_delay_samples`]).
pub fn echo_delay_us(x: &[f32], a: &Echo, b: &Echo, reach: usize, dt_us: f64) -> Option<f64> {
    echo_delay_samples(x, a, b, reach).map(|s| s * dt_us)
}

/// Offset (samples, in (−1, 1)) of the peak of A·cos(ω(k − δ)) through the values at k = −1, 0, 1.
pub fn cosine_peak_offset(m: f64, c: f64, p: f64) -> Option<f64> {
    if c <= 0.0 {
        return None;
    }
    let cos_w = (m + p) / (2.0 * c);
    if !(cos_w > -1.0 && cos_w < 1.0) {
        return None;
    }
    let w = cos_w.acos();
    let delta = ((p - m) / (2.0 * c * w.sin())).atan() / w;
    (delta.is_finite() && delta.abs() < 1.0).then_some(delta)
}

/// Offset (samples, clamped to [−0.5, 0.5]) of the vertex of the parabola through k = −1, 0, 1.
pub fn parabolic_peak_offset(m: f64, c: f64, p: f64) -> f64 {
    let denominator = m - 2.0 * c + p;
    if denominator >= 0.0 {
        return 0.0;
    }
    (0.5 * (m - p) / denominator).clamp(-0.5, 0.5)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cosine_fit_is_exact_for_a_cosine() {
        let (w, delta) = (2.0 * std::f64::consts::PI / 5.0, 0.37);
        let f = |k: f64| (w * (k - delta)).cos();
        let got = cosine_peak_offset(f(-1.0), f(0.0), f(1.0)).expect("a peak");
        assert!((got - delta).abs() < 1e-12, "{got}");
    }

    #[test]
    fn the_parabola_is_biased_at_five_samples_per_period() {
        let (w, delta) = (2.0 * std::f64::consts::PI / 5.0, 0.3);
        let f = |k: f64| (w * (k - delta)).cos();
        let got = parabolic_peak_offset(f(-1.0), f(0.0), f(1.0));
        assert!((got - delta).abs() > 0.02, "{got}");
    }
}
