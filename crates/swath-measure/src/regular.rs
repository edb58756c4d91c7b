//! A regular polygon fitted to a border, with an along-y scale: the scale that makes the
//! border most regular (how an unknown encoder's mm per tick is found from a part known to be
//! a regular hexagon).
//!
//! Model: a regular `sides`-gon of centre c, circumradius R and rotation θ; a border point
//! (x, y) is first stretched along y about c, q = (x − cₓ, s (y − c_y)), and its residual is
//! the polygon's signed distance max_k (n_k · R(−θ) q − R cos(π/sides)) (exact inside and on
//! the sides, a little short near the corners outside). Robust LM (Huber 1 mm, swath-solve)
//! over (cₓ, c_y, R, θ, ln s), from the polygon's area moments (s₀ making them isotropic)
//! and a few start angles. σ of s: the larger of the Jacobian and the jackknife over twelve
//! contiguous stretches of the border (neighbouring border points share their errors).

use nalgebra::DVector;
use swath_solve::covariance::{jackknife_covariance, jacobian_covariance};
use swath_solve::lm::evaluate_full;
use swath_solve::{minimize, LeastSquares, LmOptions, Loss};

use crate::error::{Error, Result};

/// The fitted polygon.
#[derive(Debug, Clone, PartialEq)]
pub struct RegularFit {
    /// Sides of the polygon.
    pub sides: usize,
    /// Centre, mm (in the input's unscaled coordinates).
    pub center: [f64; 2],
    /// Circumradius after the scale, mm.
    pub circumradius_mm: f64,
    /// Rotation of the first corner from +x, rad.
    pub rotation_rad: f64,
    /// The y scale s that makes the border most regular.
    pub y_scale: f64,
    /// Standard uncertainty of `y_scale` (max of Jacobian and jackknife).
    pub y_scale_sigma: f64,
    /// RMS residual, mm.
    pub rms_mm: f64,
    /// Side lengths after the scale, mm (all equal by construction: R · 2 sin(π/sides)).
    pub side_mm: f64,
}

struct Problem<'a> {
    points: &'a [[f64; 2]],
    sides: usize,
}

impl Problem<'_> {
    fn residual(&self, s: &[f64; 5], p: &[f64; 2]) -> f64 {
        let [cx, cy, r, theta, ln_scale] = *s;
        let (qx, qy) = (p[0] - cx, ln_scale.exp() * (p[1] - cy));
        let apothem = r * (std::f64::consts::PI / self.sides as f64).cos();
        (0..self.sides)
            .map(|k| {
                let a = theta + std::f64::consts::PI * (2 * k + 1) as f64 / self.sides as f64;
                qx * a.cos() + qy * a.sin() - apothem
            })
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

impl LeastSquares for Problem<'_> {
    type State = [f64; 5];
    fn parameter_count(&self) -> usize {
        5
    }
    fn residual_count(&self) -> usize {
        self.points.len()
    }
    fn evaluate(&self, state: &[f64; 5], residuals: &mut [f64], jacobian: Option<&mut [f64]>) {
        for (r, p) in residuals.iter_mut().zip(self.points) {
            *r = self.residual(state, p);
        }
        if let Some(j) = jacobian {
            let steps = [1e-4, 1e-4, 1e-4, 1e-7, 1e-7];
            for (k, h) in steps.iter().enumerate() {
                let (mut up, mut down) = (*state, *state);
                up[k] += h;
                down[k] -= h;
                for (i, p) in self.points.iter().enumerate() {
                    j[i * 5 + k] = (self.residual(&up, p) - self.residual(&down, p)) / (2.0 * h);
                }
            }
        }
    }
    fn retract(&self, state: &[f64; 5], delta: &[f64]) -> [f64; 5] {
        let mut s = *state;
        for (v, d) in s.iter_mut().zip(delta) {
            *v += d;
        }
        s
    }
}

/// Fits a regular `sides`-gon with a y scale to the ordered `border` (module doc). Errors:
/// fewer than 3 sides, fewer than 4 × 12 border points, a degenerate border.
pub fn fit_regular_polygon(border: &[[f64; 2]], sides: usize) -> Result<RegularFit> {
    if sides < 3 {
        return Err(Error::BadParameter(format!("a regular polygon needs ≥ 3 sides, got {sides}")));
    }
    if border.len() < 48 || border.iter().any(|p| !(p[0].is_finite() && p[1].is_finite())) {
        return Err(Error::BadCloud(format!("{} border points (finite, ≥ 48 needed) to fit a regular polygon", border.len())));
    }
    let (area, c, scale0) = moments(border).ok_or_else(|| Error::BadCloud("the border encloses no area".into()))?;
    let r0 = (area * scale0 / (0.5 * sides as f64 * (2.0 * std::f64::consts::PI / sides as f64).sin())).sqrt();
    let best = fit(border, sides, c, r0, scale0).ok_or_else(|| Error::BadCloud("the regular-polygon fit did not converge".into()))?;
    let problem = Problem { points: border, sides };
    let (residuals, jacobian) = evaluate_full(&problem, &best);
    let rms_mm = (residuals.iter().map(|r| r * r).sum::<f64>() / residuals.len() as f64).sqrt();
    let sigma_jacobian = jacobian_covariance(&residuals, &jacobian, 5).map_or(f64::NAN, |c| c[(4, 4)].sqrt());
    let groups = 12;
    let left_out: Vec<DVector<f64>> = (0..groups)
        .filter_map(|g| {
            let kept: Vec<[f64; 2]> = border.iter().enumerate().filter(|(i, _)| i * groups / border.len() != g).map(|(_, p)| *p).collect();
            let s = run(&kept, sides, best)?;
            Some(DVector::from_vec(vec![s[4]]))
        })
        .collect();
    let sigma_jackknife = jackknife_covariance(&left_out).map_or(f64::NAN, |c| c[(0, 0)].sqrt());
    let scale = best[4].exp();
    let sigma_ln = sigma_jacobian.max(sigma_jackknife);
    let radius = best[2];
    Ok(RegularFit {
        sides,
        center: [best[0], best[1]],
        circumradius_mm: radius,
        rotation_rad: best[3],
        y_scale: scale,
        y_scale_sigma: scale * sigma_ln,
        rms_mm,
        side_mm: 2.0 * radius * (std::f64::consts::PI / sides as f64).sin(),
    })
}

/// The best of LM runs from several start rotations.
fn fit(border: &[[f64; 2]], sides: usize, c: [f64; 2], r0: f64, scale0: f64) -> Option<[f64; 5]> {
    let period = 2.0 * std::f64::consts::PI / sides as f64;
    let problem = Problem { points: border, sides };
    (0..8)
        .filter_map(|k| {
            let start = [c[0], c[1], r0, period * k as f64 / 8.0, scale0.ln()];
            let s = run(border, sides, start)?;
            let (r, _) = evaluate_full(&problem, &s);
            Some((r.iter().map(|v| v * v).sum::<f64>(), s))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, s)| s)
}

fn run(points: &[[f64; 2]], sides: usize, start: [f64; 5]) -> Option<[f64; 5]> {
    let problem = Problem { points, sides };
    let out = minimize(&problem, start, Loss::Huber { scale: 1.0 }, &LmOptions::default());
    (out.state.iter().all(|v| v.is_finite()) && out.state[2] > 0.0).then_some(out.state)
}

/// The y scale that makes the second area moments of the polygon through `border` equal,
/// √(Iₓₓ / I_yy): exact for a circle's border at any rotation, an independent check of
/// [`fit_regular_polygon`]'s scale (None for a degenerate border).
pub fn isotropy_scale(border: &[[f64; 2]]) -> Option<f64> {
    moments(border).map(|m| m.2)
}

/// Area, area centroid and the y scale making the polygon's second area moments about its
/// centroid equal (√(Iₓₓ / I_yy), Iₓₓ = ∫(x − cₓ)²).
fn moments(poly: &[[f64; 2]]) -> Option<(f64, [f64; 2], f64)> {
    let (area, c) = crate::part::polygon_centroid(poly)?;
    let (mut ixx, mut iyy, mut a2) = (0.0, 0.0, 0.0);
    for (i, p) in poly.iter().enumerate() {
        let q = poly[(i + 1) % poly.len()];
        let (x0, y0, x1, y1) = (p[0] - c[0], p[1] - c[1], q[0] - c[0], q[1] - c[1]);
        let cross = x0 * y1 - x1 * y0;
        a2 += cross;
        ixx += cross * (x0 * x0 + x0 * x1 + x1 * x1);
        iyy += cross * (y0 * y0 + y0 * y1 + y1 * y1);
    }
    let (ixx, iyy) = ((ixx / (12.0 * a2.signum())).abs(), (iyy / (12.0 * a2.signum())).abs());
    (iyy > 0.0).then(|| (area, c, (ixx / iyy).sqrt()))
}
