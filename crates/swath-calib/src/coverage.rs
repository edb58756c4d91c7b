//! Coverage of a reported σ: over repeated trials with known truth, the fraction of parameter
//! estimates whose true error lies within `k` reported σ (Gaussian: 99.7 % for k = 3; fewer
//! degrees of freedom or an optimistic σ give less).

use crate::error::{Error, Result};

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
    let mut out = Coverage { k_sigma, checked: errors_and_sigmas.len(), covered: 0, fraction: 0.0, worst_ratio: 0.0 };
    for &(error, sigma) in errors_and_sigmas {
        if !(sigma.is_finite() && sigma > 0.0 && error.is_finite()) {
            return Err(Error::BadOption { name: "reported σ", value: sigma, expected: "a positive finite σ and a finite error" });
        }
        let ratio = error.abs() / sigma;
        out.worst_ratio = out.worst_ratio.max(ratio);
        if ratio <= k_sigma {
            out.covered += 1;
        }
    }
    out.fraction = out.covered as f64 / out.checked as f64;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_errors_within_k_sigma() {
        let c = coverage(&[(0.1, 0.1), (-0.29, 0.1), (0.31, 0.1), (0.0, 1.0)], 3.0).unwrap();
        assert_eq!((c.checked, c.covered), (4, 3));
        assert!((c.fraction - 0.75).abs() < 1e-15 && (c.worst_ratio - 3.1).abs() < 1e-12);
        assert!(coverage(&[(0.1, f64::NAN)], 3.0).is_err());
        assert!(coverage(&[], 3.0).is_err());
    }
}
