//! Robust circle fit of one profile in the laser plane (sensor X–Z, mm).
//!
//! RANSAC over point triples (circumcircle, inliers within `inlier_mm`) gives a start that
//! outliers cannot drag; Levenberg–Marquardt with a Cauchy loss (scale `inlier_mm`) then
//! refines centre and radius on ALL points: outliers are down-weighted, never dropped.
//! The reported RMS is plain: every point counts.

use crate::error::{Error, Result};
use crate::lm::{minimize, LeastSquares, LmOptions, Loss};

/// Settings of [`fit_circle`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CircleOptions {
    /// RANSAC trials.
    pub ransac_iterations: usize,
    /// Inlier band of RANSAC and scale of the Cauchy loss, mm.
    pub inlier_mm: f64,
    /// Seed of the deterministic sampler.
    pub seed: u64,
}

impl Default for CircleOptions {
    fn default() -> Self {
        Self { ransac_iterations: 300, inlier_mm: 0.2, seed: 0x5eed }
    }
}

/// A circle in the sensor X–Z plane, mm.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Circle {
    /// Centre x (sensor X), mm.
    pub center_x_mm: f64,
    /// Centre z (sensor Z), mm.
    pub center_z_mm: f64,
    /// Radius, mm.
    pub radius_mm: f64,
    /// RMS of |‖p − c‖ − r| over every point given, mm.
    pub rms_mm: f64,
    /// Points within `inlier_mm` of the circle.
    pub inliers: usize,
    /// Points given.
    pub points: usize,
}

/// Fits a circle to `points` (x, z in mm).
pub fn fit_circle(points: &[[f64; 2]], options: &CircleOptions) -> Result<Circle> {
    if points.len() < 3 {
        return Err(Error::TooFewPoints { got: points.len(), needed: 3 });
    }
    let start = ransac(points, options)
        .ok_or_else(|| Error::NoCircle { points: points.len(), reason: "every sampled triple is collinear".to_string() })?;
    let problem = CircleProblem { points };
    let refined = minimize(&problem, start, Loss::Cauchy { scale: options.inlier_mm }, &LmOptions::default()).state;
    let [cx, cz, r] = refined;
    let (mut sum_sq, mut inliers) = (0.0, 0);
    for p in points {
        let d = ((p[0] - cx).powi(2) + (p[1] - cz).powi(2)).sqrt() - r;
        sum_sq += d * d;
        inliers += usize::from(d.abs() <= options.inlier_mm);
    }
    let rms_mm = (sum_sq / points.len() as f64).sqrt();
    if !(rms_mm.is_finite() && r > 0.0) {
        return Err(Error::NoCircle { points: points.len(), reason: format!("refinement gave radius {r} mm") });
    }
    Ok(Circle { center_x_mm: cx, center_z_mm: cz, radius_mm: r, rms_mm, inliers, points: points.len() })
}

/// Best circumcircle of random triples by inlier count; `None` when every triple is degenerate.
fn ransac(points: &[[f64; 2]], options: &CircleOptions) -> Option<[f64; 3]> {
    let mut rng = SplitMix64(options.seed);
    let n = points.len() as u64;
    let mut best: Option<([f64; 3], usize)> = None;
    for _ in 0..options.ransac_iterations.max(1) {
        let (i, j, k) = (rng.below(n), rng.below(n), rng.below(n));
        if i == j || j == k || i == k {
            continue;
        }
        let Some(c) = circumcircle(points[i as usize], points[j as usize], points[k as usize]) else {
            continue;
        };
        let count =
            points.iter().filter(|p| (((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2)).sqrt() - c[2]).abs() <= options.inlier_mm).count();
        if best.is_none_or(|(_, b)| count > b) {
            best = Some((c, count));
        }
    }
    best.map(|(c, _)| c).or_else(|| spread_triple(points))
}

/// Circumcircle of the first, middle and last points (fallback when sampling found nothing).
fn spread_triple(points: &[[f64; 2]]) -> Option<[f64; 3]> {
    let n = points.len();
    circumcircle(points[0], points[n / 2], points[n - 1])
}

/// Centre and radius of the circle through three points; `None` when they are (nearly) collinear.
pub(crate) fn circumcircle(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Option<[f64; 3]> {
    let (bx, by) = (b[0] - a[0], b[1] - a[1]);
    let (cx, cy) = (c[0] - a[0], c[1] - a[1]);
    let d = 2.0 * (bx * cy - by * cx);
    let scale = (bx * bx + by * by).max(cx * cx + cy * cy);
    if d.abs() <= 1e-12 * scale || scale == 0.0 {
        return None;
    }
    let (b2, c2) = (bx * bx + by * by, cx * cx + cy * cy);
    let ux = (cy * b2 - by * c2) / d;
    let uy = (bx * c2 - cx * b2) / d;
    Some([a[0] + ux, a[1] + uy, (ux * ux + uy * uy).sqrt()])
}

/// Deterministic 64-bit generator (Steele, Lea & Flood, "Fast splittable pseudorandom number
/// generators", 2014): enough for RANSAC sampling, no dependency.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: u64) -> u64 {
        self.next() % n.max(1)
    }
}

/// Point-to-circle residuals; state `[cx, cz, r]` in mm.
struct CircleProblem<'a> {
    points: &'a [[f64; 2]],
}

impl LeastSquares for CircleProblem<'_> {
    type State = [f64; 3];

    fn parameter_count(&self) -> usize {
        3
    }

    fn residual_count(&self) -> usize {
        self.points.len()
    }

    fn evaluate(&self, s: &[f64; 3], residuals: &mut [f64], jacobian: Option<&mut [f64]>) {
        let mut jac = jacobian;
        for (i, p) in self.points.iter().enumerate() {
            let (dx, dz) = (p[0] - s[0], p[1] - s[1]);
            let dist = (dx * dx + dz * dz).sqrt().max(1e-300);
            residuals[i] = dist - s[2];
            if let Some(j) = jac.as_deref_mut() {
                j[3 * i] = -dx / dist;
                j[3 * i + 1] = -dz / dist;
                j[3 * i + 2] = -1.0;
            }
        }
    }

    fn retract(&self, s: &[f64; 3], d: &[f64]) -> [f64; 3] {
        [s[0] + d[0], s[1] + d[1], s[2] + d[2]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Points on an arc of a known circle (independent parametric maths).
    fn arc(cx: f64, cz: f64, r: f64, from: f64, to: f64, n: usize) -> Vec<[f64; 2]> {
        (0..n)
            .map(|i| {
                let t = from + (to - from) * i as f64 / (n - 1) as f64;
                [cx + r * t.cos(), cz + r * t.sin()]
            })
            .collect()
    }

    #[test]
    fn exact_arc_gives_its_circle() {
        let pts = arc(12.0, -30.0, 25.0, 0.3, 2.2, 200);
        let c = fit_circle(&pts, &CircleOptions::default()).unwrap();
        assert!((c.center_x_mm - 12.0).abs() < 1e-8, "{c:?}"); // mm
        assert!((c.center_z_mm + 30.0).abs() < 1e-8, "{c:?}");
        assert!((c.radius_mm - 25.0).abs() < 1e-8, "{c:?}");
        assert!(c.rms_mm < 1e-8 && c.inliers == 200);
    }

    #[test]
    fn outliers_do_not_move_the_circle_and_are_counted() {
        let mut pts = arc(0.0, 0.0, 10.0, -1.0, 1.0, 100);
        for p in pts.iter_mut().step_by(10) {
            p[0] += 3.0; // 10 gross outliers, 3 mm off
        }
        let c = fit_circle(&pts, &CircleOptions::default()).unwrap();
        assert!((c.radius_mm - 10.0).abs() < 0.05, "{c:?}");
        assert!(c.center_x_mm.abs() < 0.05, "{c:?}");
        assert_eq!(c.inliers, 90);
        assert_eq!(c.points, 100);
    }

    #[test]
    fn collinear_and_tiny_inputs_are_errors() {
        let line: Vec<[f64; 2]> = (0..10).map(|i| [i as f64, 2.0 * i as f64]).collect();
        assert!(matches!(fit_circle(&line, &CircleOptions::default()), Err(Error::NoCircle { points: 10, .. })));
        assert!(matches!(fit_circle(&line[..2], &CircleOptions::default()), Err(Error::TooFewPoints { got: 2, needed: 3 })));
    }

    #[test]
    fn circumcircle_of_a_right_triangle_is_centred_on_the_hypotenuse() {
        let c = circumcircle([0.0, 0.0], [4.0, 0.0], [0.0, 3.0]).unwrap();
        assert!((c[0] - 2.0).abs() < 1e-12 && (c[1] - 1.5).abs() < 1e-12 && (c[2] - 2.5).abs() < 1e-12);
    }
}
