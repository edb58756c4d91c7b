//! Coverage of a reported σ: over repeated trials with known truth, the fraction of parameter
//! estimates whose true error lies within `k` reported σ (Gaussian: 99.7 % for k = 3; fewer
//! degrees of freedom or an optimistic σ give less).

use crate::error::{Error, Result};
use crate::report::median;

/// How often the true error stayed within `k_sigma` reported σ.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Coverage {
    /// The multiple of σ tested.
    pub k_sigma: f64,
    /// Parameter estimates checked (trials × parameters).
    pub checked: usize,
    /// Estimates with |error| ≤ k·σ.
    pub covered: usize,
    /// `covered / checked`.
    pub fraction: f64,
    /// Largest |error| / σ seen.
    pub worst_ratio: f64,
    /// Median |error| / σ: 0.674 for an honest Gaussian σ; far below it for an inflated σ,
    /// above it for an optimistic one (the two-sided check).
    pub median_ratio: f64,
    /// Fraction with |error| ≤ 1 σ: 68.3 % for an honest Gaussian σ.
    pub within_one_sigma: f64,
}

/// Coverage of `(error, sigma)` pairs (same unit per pair, e.g. mm or ms).
///
/// Errors: no pairs, or a σ that is not a positive finite number (a missing σ must not count
/// as covered).
pub fn coverage(errors_and_sigmas: &[(f64, f64)], k_sigma: f64) -> Result<Coverage> {
    if errors_and_sigmas.is_empty() {
        return Err(Error::BadOption { name: "coverage trials", value: 0.0, expected: "at least one (error, σ) pair" });
    }
    if !(k_sigma.is_finite() && k_sigma > 0.0) {
        return Err(Error::BadOption { name: "k_sigma", value: k_sigma, expected: "finite and > 0" });
    }
    let mut ratios = Vec::with_capacity(errors_and_sigmas.len());
    for &(error, sigma) in errors_and_sigmas {
        if !(sigma.is_finite() && sigma > 0.0 && error.is_finite()) {
            return Err(Error::BadOption { name: "reported σ", value: sigma, expected: "a positive finite σ and a finite error" });
        }
        ratios.push(error.abs() / sigma);
    }
    let checked = ratios.len();
    let covered = ratios.iter().filter(|r| **r <= k_sigma).count();
    Ok(Coverage {
        k_sigma,
        checked,
        covered,
        fraction: covered as f64 / checked as f64,
        worst_ratio: ratios.iter().copied().fold(0.0, f64::max),
        median_ratio: median(&ratios),
        within_one_sigma: ratios.iter().filter(|r| **r <= 1.0).count() as f64 / checked as f64,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_errors_within_k_sigma() {
        let c = coverage(&[(0.1, 0.1), (-0.29, 0.1), (0.31, 0.1), (0.0, 1.0)], 3.0).unwrap();
        assert_eq!((c.checked, c.covered), (4, 3));
        assert!((c.fraction - 0.75).abs() < 1e-15 && (c.worst_ratio - 3.1).abs() < 1e-12);
        // Ratios 1, 2.9, 3.1, 0: median (1 + 2.9) / 2, two of four within 1 σ.
        assert!((c.median_ratio - 1.95).abs() < 1e-12 && c.within_one_sigma == 0.5, "{c:?}");
        assert!(coverage(&[(0.1, f64::NAN)], 3.0).is_err());
        assert!(coverage(&[], 3.0).is_err());
    }
}
