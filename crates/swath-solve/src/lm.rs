//! A small dense Levenberg–Marquardt solver with a robust loss (IRLS weights).
//!
//! Why our own: the `levenberg-marquardt` crate (0.15) is built on nalgebra 0.34 while the
//! workspace is on nalgebra 0.35; two nalgebra versions would mean converting every type at
//! the boundary. Our problems have ≤ ~12 parameters and ≤ ~10⁵ residuals, so a dense
//! normal-equation solver is all we need.
//!
//! Each iteration (Madsen, Nielsen & Tingleff, "Methods for non-linear least squares", §3.2):
//! 1. residuals `r` and Jacobian `J` (row-major, one row per residual) at the current state;
//! 2. IRLS weights `wᵢ = ρ'(rᵢ)/rᵢ` of the robust loss ρ (Huber or Cauchy; 1 for squared);
//! 3. `(JᵀWJ + λ·diag(JᵀWJ)) δ = −JᵀWr`, solved by SVD with tiny singular values zeroed, so
//!    directions the data cannot see are left alone instead of drifting;
//! 4. the state is moved by `retract(state, δ)` (the problem decides how: plain addition, or a
//!    small rotation applied to a current rotation); the step is kept when the robust cost
//!    `Σ ρ(rᵢ)` drops (λ ÷ 10), rejected otherwise (λ × 10).

use nalgebra::{DMatrix, DVector};
use rayon::prelude::*;

/// A non-linear least-squares problem: residuals of a state and their Jacobian.
pub trait LeastSquares: Sync {
    /// The state being estimated (e.g. a transform plus a few scalars).
    type State: Clone + Send + Sync;
    /// Number of parameters of a step (the columns of the Jacobian).
    fn parameter_count(&self) -> usize;
    /// Number of residuals (the rows of the Jacobian).
    fn residual_count(&self) -> usize;
    /// Writes the residuals at `state` (units of the problem, usually mm) and, when asked, the
    /// Jacobian row-major: `jacobian[i * parameter_count + k] = ∂rᵢ/∂δₖ` at δ = 0.
    fn evaluate(&self, state: &Self::State, residuals: &mut [f64], jacobian: Option<&mut [f64]>);
    /// The state moved by the step `delta` (one value per parameter).
    fn retract(&self, state: &Self::State, delta: &[f64]) -> Self::State;
}

/// Robust loss ρ(r) applied to every residual; scales are in the residual's unit (mm).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum Loss {
    /// Plain least squares, ρ = r²/2.
    Squared,
    /// Huber: quadratic up to `scale`, linear beyond.
    Huber {
        /// Transition, residual units.
        scale: f64,
    },
    /// Cauchy (Lorentzian): ρ = c²/2 · ln(1 + (r/c)²).
    Cauchy {
        /// Scale c, residual units.
        scale: f64,
    },
}

impl Loss {
    /// ρ(r).
    pub fn rho(&self, r: f64) -> f64 {
        match *self {
            Loss::Squared => 0.5 * r * r,
            Loss::Huber { scale } if r.abs() <= scale => 0.5 * r * r,
            Loss::Huber { scale } => scale * (r.abs() - 0.5 * scale),
            Loss::Cauchy { scale } => 0.5 * scale * scale * (r / scale).powi(2).ln_1p(),
        }
    }

    /// IRLS weight ρ'(r)/r (1 for small residuals).
    pub fn weight(&self, r: f64) -> f64 {
        match *self {
            Loss::Squared => 1.0,
            Loss::Huber { scale } if r.abs() <= scale => 1.0,
            Loss::Huber { scale } => scale / r.abs(),
            Loss::Cauchy { scale } => 1.0 / (1.0 + (r / scale).powi(2)),
        }
    }
}

/// Stopping rules of [`minimize`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LmOptions {
    /// Most iterations (accepted or rejected steps).
    pub max_iterations: usize,
    /// Starting damping λ (relative to diag(JᵀWJ)).
    pub initial_lambda: f64,
    /// Stop when a step changes no parameter by more than this (parameter units: mm, rad).
    pub step_tolerance: f64,
    /// Stop when an accepted step lowers the robust cost by less than this fraction.
    pub cost_tolerance: f64,
    /// Singular values of the damped system below this fraction of the largest are zeroed.
    pub rank_tolerance: f64,
}

impl Default for LmOptions {
    fn default() -> Self {
        Self { max_iterations: 100, initial_lambda: 1e-3, step_tolerance: 1e-10, cost_tolerance: 1e-14, rank_tolerance: 1e-12 }
    }
}

/// Result of [`minimize`].
#[derive(Debug, Clone)]
pub struct LmOutcome<S> {
    /// Final state.
    pub state: S,
    /// Iterations run.
    pub iterations: usize,
    /// Final robust cost Σ ρ(rᵢ).
    pub cost: f64,
    /// True when a tolerance (not the iteration limit or λ blow-up) ended the run.
    pub converged: bool,
}

/// Residuals and row-major Jacobian of `problem` at `state`.
pub fn evaluate_full<P: LeastSquares>(problem: &P, state: &P::State) -> (Vec<f64>, Vec<f64>) {
    let (m, n) = (problem.residual_count(), problem.parameter_count());
    let mut residuals = vec![0.0; m];
    let mut jacobian = vec![0.0; m * n];
    problem.evaluate(state, &mut residuals, Some(&mut jacobian));
    (residuals, jacobian)
}

/// `JᵀWJ` and `JᵀWr` with the loss's IRLS weights (`Loss::Squared` gives `JᵀJ`, `Jᵀr`).
pub fn normal_equations(residuals: &[f64], jacobian: &[f64], n: usize, loss: Loss) -> (DMatrix<f64>, DVector<f64>) {
    let zero = || (DMatrix::<f64>::zeros(n, n), DVector::<f64>::zeros(n));
    let (mut h, g) = residuals
        .par_iter()
        .zip(jacobian.par_chunks(n.max(1)))
        .fold(zero, |(mut h, mut g), (&r, row)| {
            let w = loss.weight(r);
            for a in 0..n {
                let wa = w * row[a];
                g[a] += wa * r;
                for b in a..n {
                    h[(a, b)] += wa * row[b];
                }
            }
            (h, g)
        })
        .reduce(zero, |(h1, g1), (h2, g2)| (h1 + h2, g1 + g2));
    for a in 0..n {
        for b in 0..a {
            h[(a, b)] = h[(b, a)];
        }
    }
    (h, g)
}

/// Solves `a x = b` through the SVD, zeroing singular values below `rank_tolerance · σ_max`.
pub fn solve_truncated(a: &DMatrix<f64>, b: &DVector<f64>, rank_tolerance: f64) -> DVector<f64> {
    let svd = a.clone().svd(true, true);
    let largest = svd.singular_values.max();
    let cut = (largest * rank_tolerance).max(f64::MIN_POSITIVE);
    svd.solve(b, cut).unwrap_or_else(|_| DVector::zeros(b.len()))
}

/// Robust cost Σ ρ(rᵢ).
pub fn robust_cost(residuals: &[f64], loss: Loss) -> f64 {
    residuals.par_iter().map(|&r| loss.rho(r)).sum()
}

/// Minimises Σ ρ(rᵢ(state)) from `start` by damped Gauss–Newton (see the module doc).
pub fn minimize<P: LeastSquares>(problem: &P, start: P::State, loss: Loss, options: &LmOptions) -> LmOutcome<P::State> {
    let n = problem.parameter_count();
    let mut state = start;
    let (mut residuals, mut jacobian) = evaluate_full(problem, &state);
    let mut cost = robust_cost(&residuals, loss);
    let mut trial_residuals = vec![0.0; residuals.len()];
    let mut lambda = options.initial_lambda;
    for iteration in 1..=options.max_iterations {
        let (h, g) = normal_equations(&residuals, &jacobian, n, loss);
        let mut damped = h.clone();
        let diag_floor = h.diagonal().max() * 1e-12;
        for k in 0..n {
            damped[(k, k)] += lambda * h[(k, k)].max(diag_floor);
        }
        let delta = -solve_truncated(&damped, &g, options.rank_tolerance);
        let trial = problem.retract(&state, delta.as_slice());
        problem.evaluate(&trial, &mut trial_residuals, None);
        let trial_cost = robust_cost(&trial_residuals, loss);
        let step = delta.amax();
        if trial_cost.is_finite() && trial_cost <= cost {
            let decrease = (cost - trial_cost) / cost.max(f64::MIN_POSITIVE);
            state = trial;
            cost = trial_cost;
            (residuals, jacobian) = evaluate_full(problem, &state);
            lambda = (lambda / 10.0).max(1e-12);
            if step < options.step_tolerance || decrease < options.cost_tolerance || cost == 0.0 {
                return LmOutcome { state, iterations: iteration, cost, converged: true };
            }
        } else {
            lambda *= 10.0;
            if lambda > 1e12 || step < options.step_tolerance {
                // A negligible rejected step means we sit at the minimum (to rounding); λ
                // running away with a sizeable step means the model no longer predicts the cost.
                let converged = step < options.step_tolerance;
                return LmOutcome { state, iterations: iteration, cost, converged };
            }
        }
    }
    LmOutcome { state, iterations: options.max_iterations, cost, converged: false }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fit y = a·exp(b·x) to exact samples: a textbook non-linear problem with a known answer.
    struct ExpFit {
        xs: Vec<f64>,
        ys: Vec<f64>,
    }

    impl LeastSquares for ExpFit {
        type State = [f64; 2];
        fn parameter_count(&self) -> usize {
            2
        }
        fn residual_count(&self) -> usize {
            self.xs.len()
        }
        fn evaluate(&self, s: &[f64; 2], r: &mut [f64], j: Option<&mut [f64]>) {
            for (i, (&x, &y)) in self.xs.iter().zip(&self.ys).enumerate() {
                r[i] = s[0] * (s[1] * x).exp() - y;
            }
            if let Some(j) = j {
                for (i, &x) in self.xs.iter().enumerate() {
                    j[2 * i] = (s[1] * x).exp();
                    j[2 * i + 1] = s[0] * x * (s[1] * x).exp();
                }
            }
        }
        fn retract(&self, s: &[f64; 2], d: &[f64]) -> [f64; 2] {
            [s[0] + d[0], s[1] + d[1]]
        }
    }

    #[test]
    fn recovers_exponential_parameters_from_a_far_start() {
        let xs: Vec<f64> = (0..20).map(|i| i as f64 * 0.1).collect();
        let ys = xs.iter().map(|x| 2.5 * (-1.3 * x).exp()).collect();
        let out = minimize(&ExpFit { xs, ys }, [1.0, 0.0], Loss::Squared, &LmOptions::default());
        assert!(out.converged);
        assert!((out.state[0] - 2.5).abs() < 1e-9 && (out.state[1] + 1.3).abs() < 1e-9, "{:?}", out.state);
    }

    #[test]
    fn robust_loss_ignores_a_gross_outlier() {
        let xs: Vec<f64> = (0..30).map(|i| i as f64 * 0.1).collect();
        let mut ys: Vec<f64> = xs.iter().map(|x| 2.0 * (0.5 * x).exp()).collect();
        ys[7] += 50.0;
        let problem = ExpFit { xs, ys };
        let plain = minimize(&problem, [1.0, 0.1], Loss::Squared, &LmOptions::default());
        let robust = minimize(&problem, plain.state, Loss::Cauchy { scale: 0.1 }, &LmOptions::default());
        assert!((plain.state[0] - 2.0).abs() > 0.05, "the outlier should bias plain LS: {:?}", plain.state);
        assert!((robust.state[0] - 2.0).abs() < 1e-3 && (robust.state[1] - 0.5).abs() < 1e-3, "{:?}", robust.state);
    }

    #[test]
    fn huber_and_cauchy_weights_match_their_definitions() {
        let h = Loss::Huber { scale: 2.0 };
        assert_eq!(h.weight(1.0), 1.0);
        assert_eq!(h.weight(-4.0), 0.5);
        assert_eq!(h.rho(4.0), 2.0 * (4.0 - 1.0));
        let c = Loss::Cauchy { scale: 1.0 };
        assert!((c.weight(1.0) - 0.5).abs() < 1e-15);
        assert!((c.rho(1.0) - 0.5 * 2f64.ln()).abs() < 1e-15);
    }
}
