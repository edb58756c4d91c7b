//! Covariance of a least-squares estimate: from the Jacobian, and from leave-one-out re-fits.
//!
//! * Jacobian: `Σ = (JᵀJ)⁻¹ · s²`, `s² = Σ rᵢ² / (m − n)` (Hartley & Zisserman, "Multiple view
//!   geometry", §5.2): every residual an independent measurement.
//! * Jackknife (Efron & Tibshirani, "An introduction to the bootstrap", §11.2): estimates `θᵢ`
//!   with group `i` left out, `Σ = (n−1)/n · Σ (θᵢ − θ̄)(θᵢ − θ̄)ᵀ`: sees errors shared by a group.

use nalgebra::{DMatrix, DVector};

use crate::lm::{normal_equations, Loss};

/// `(JᵀJ)⁻¹ · s²` from row-major `jacobian` (m × n) and the residuals; `None` when singular
/// or with no more residuals than parameters.
pub fn jacobian_covariance(residuals: &[f64], jacobian: &[f64], n: usize) -> Option<DMatrix<f64>> {
    let m = residuals.len();
    if m <= n {
        return None;
    }
    let (h, _) = normal_equations(residuals, jacobian, n, Loss::Squared);
    let s2 = residuals.iter().map(|r| r * r).sum::<f64>() / (m - n) as f64;
    let inverse = h.try_inverse()?;
    inverse.iter().all(|v| v.is_finite()).then(|| inverse * s2)
}

/// Jackknife covariance `(n−1)/n · Σ (θᵢ − θ̄)(θᵢ − θ̄)ᵀ` of leave-one-out estimates (all of
/// one length); `None` with fewer than two.
pub fn jackknife_covariance(left_out: &[DVector<f64>]) -> Option<DMatrix<f64>> {
    let first = left_out.first()?;
    if left_out.len() < 2 {
        return None;
    }
    let n = left_out.len() as f64;
    let dim = first.len();
    let mean = left_out.iter().fold(DVector::zeros(dim), |a, t| a + t) / n;
    Some(left_out.iter().fold(DMatrix::zeros(dim, dim), |a, t| a + (t - &mean) * (t - &mean).transpose()) * ((n - 1.0) / n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobian_covariance_of_a_mean_is_variance_over_n() {
        // r_i = θ − y_i for y = [1, 2, 3, 4]: at θ = 2.5, s² = 5/3, (JᵀJ)⁻¹ = 1/4.
        let r: Vec<f64> = [1.0, 2.0, 3.0, 4.0].iter().map(|y| 2.5 - y).collect();
        let cov = jacobian_covariance(&r, &[1.0; 4], 1).unwrap();
        assert!((cov[(0, 0)] - 5.0 / 12.0).abs() < 1e-15);
        assert!(jacobian_covariance(&r[..1], &[1.0], 1).is_none());
    }

    #[test]
    fn jackknife_of_symmetric_shifts_matches_the_formula() {
        // ±a four times: θ̄ = 0, Σ(θ−θ̄)² = 4a², σ² = 3/4 · 4a² = 3a².
        let a = 0.2;
        let outs: Vec<DVector<f64>> = [a, -a, a, -a].iter().map(|&x| DVector::from_vec(vec![x, 1.0])).collect();
        let cov = jackknife_covariance(&outs).unwrap();
        assert!((cov[(0, 0)] - 3.0 * a * a).abs() < 1e-15 && cov[(1, 1)].abs() < 1e-30);
        assert!(jackknife_covariance(&outs[..1]).is_none());
    }
}
