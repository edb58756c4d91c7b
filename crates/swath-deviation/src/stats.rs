//! Statistics of signed deviations (mm).

use crate::error::{Error, Result};

/// Summary of signed distances, NaNs ignored. Mean and the extremes keep their sign; RMS, P95
/// and `max_abs_mm` are of |d|.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeviationStats {
    /// Finite distances summarised.
    pub count: usize,
    /// Mean signed distance, mm (positive: the scan lies outside the reference on average).
    pub mean_mm: f64,
    /// Root mean square distance, mm.
    pub rms_mm: f64,
    /// 95th percentile of |d| (nearest rank), mm.
    pub p95_abs_mm: f64,
    /// Largest |d|, mm.
    pub max_abs_mm: f64,
    /// Most negative signed distance (deepest inside), mm.
    pub min_signed_mm: f64,
    /// Most positive signed distance (farthest outside), mm.
    pub max_signed_mm: f64,
    /// The tolerance the share refers to, mm.
    pub tolerance_mm: f64,
    /// Share of the finite distances with |d| ≤ tolerance, 0 … 1.
    pub within_tolerance_share: f64,
}

/// Statistics of `distances` (mm) at `tolerance_mm`; errors when none is finite.
pub fn deviation_stats(distances: &[f32], tolerance_mm: f64) -> Result<DeviationStats> {
    let finite: Vec<f64> = distances.iter().filter(|d| d.is_finite()).map(|&d| f64::from(d)).collect();
    if finite.is_empty() {
        return Err(Error::NoPoints { points: distances.len() });
    }
    let n = finite.len() as f64;
    let mean_mm = finite.iter().sum::<f64>() / n;
    let rms_mm = (finite.iter().map(|d| d * d).sum::<f64>() / n).sqrt();
    let mut absolute: Vec<f64> = finite.iter().map(|d| d.abs()).collect();
    let rank = ((0.95 * n).ceil() as usize).clamp(1, absolute.len()) - 1;
    let p95_abs_mm = *absolute.select_nth_unstable_by(rank, f64::total_cmp).1;
    let max_abs_mm = absolute.iter().copied().fold(0.0, f64::max);
    let min_signed_mm = finite.iter().copied().fold(f64::INFINITY, f64::min);
    let max_signed_mm = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let within = finite.iter().filter(|d| d.abs() <= tolerance_mm).count();
    Ok(DeviationStats {
        count: finite.len(),
        mean_mm,
        rms_mm,
        p95_abs_mm,
        max_abs_mm,
        min_signed_mm,
        max_signed_mm,
        tolerance_mm,
        within_tolerance_share: within as f64 / n,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_of_minus_fifty_to_fifty() {
        // −50 … 50 without 0, and a NaN: |d| = 1 … 50 twice.
        let mut d: Vec<f32> = (1..=50).flat_map(|i| [i as f32, -(i as f32)]).collect();
        d.push(f32::NAN);
        let s = deviation_stats(&d, 10.0).expect("stats");
        assert_eq!(s.count, 100);
        assert!(s.mean_mm.abs() < 1e-12);
        // RMS of 1..50 = sqrt(50·51·101/6 / 50) = sqrt(858.5).
        assert!((s.rms_mm - 858.5f64.sqrt()).abs() < 1e-9);
        assert_eq!(s.p95_abs_mm, 48.0); // the 95th of 1,1,2,2,…,50,50
        assert_eq!((s.max_abs_mm, s.min_signed_mm, s.max_signed_mm), (50.0, -50.0, 50.0));
        assert!((s.within_tolerance_share - 0.2).abs() < 1e-12);
    }

    #[test]
    fn nothing_finite_is_an_error() {
        assert_eq!(deviation_stats(&[f32::NAN], 1.0), Err(Error::NoPoints { points: 1 }));
    }
}
