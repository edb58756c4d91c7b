//! One conveyor scanner's footprints registered onto another's: the in-plane part of their
//! unknown mounting, from the objects' borders.
//!
//! Model, in the board plane (y along the belt in both frames): a point p of the source maps to
//! `R(θ) · (m pₓ, p_y + s · m pₓ) + t`, with m = ±1 (the source's fan sweeps the same or the
//! other way round across the belt: a reflection), s = tan of the scan planes' relative yaw
//! (the cloud's y shifts by x tan θ when the scan plane is not square to the belt) and (θ, t) a
//! rigid motion. Fitted by Gauss–Newton on point-to-border distances (each source border point
//! to the nearest segment of the same object's reference border, re-paired every iteration),
//! from the rigid motion taking the first two objects' centres onto the reference's, for both
//! m; the reflection with the smaller median residual wins.

use nalgebra::{Matrix4, Vector4};

use crate::error::{Error, Result};

/// The registration found.
#[derive(Debug, Clone, PartialEq)]
pub struct Mounting {
    /// The source's x is reflected (m = −1).
    pub mirrored: bool,
    /// Rotation of the rigid part, rad.
    pub angle_rad: f64,
    /// Translation of the rigid part, mm.
    pub translation: [f64; 2],
    /// Shear s = tan(relative yaw) (0 when not fitted).
    pub shear: f64,
    /// Median distance of the mapped source border points to the reference borders, mm.
    pub median_residual_mm: f64,
    /// The same with the other reflection (its own best fit), mm.
    pub other_reflection_median_mm: f64,
}

impl Mounting {
    /// Maps a source point into the reference frame, mm.
    pub fn apply(&self, p: [f64; 2]) -> [f64; 2] {
        map(&self.params(), if self.mirrored { -1.0 } else { 1.0 }, p)
    }

    fn params(&self) -> [f64; 4] {
        [self.translation[0], self.translation[1], self.angle_rad, self.shear]
    }
}

fn map(q: &[f64; 4], m: f64, p: [f64; 2]) -> [f64; 2] {
    let (x, y) = (m * p[0], p[1] + q[3] * m * p[0]);
    let (c, s) = (q[2].cos(), q[2].sin());
    [c * x - s * y + q[0], s * x + c * y + q[1]]
}

/// The nearest point of the closed polyline `border` to `p`.
fn nearest(border: &[[f64; 2]], p: [f64; 2]) -> [f64; 2] {
    let mut best = (f64::INFINITY, p);
    for (i, a) in border.iter().enumerate() {
        let b = border[(i + 1) % border.len()];
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let l2 = dx * dx + dy * dy;
        let t = if l2 > 0.0 { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0) } else { 0.0 };
        let c = [a[0] + t * dx, a[1] + t * dy];
        let d = (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2);
        if d < best.0 {
            best = (d, c);
        }
    }
    best.1
}

fn residuals(source: &[Vec<[f64; 2]>], reference: &[Vec<[f64; 2]>], q: &[f64; 4], m: f64) -> Vec<f64> {
    let mut d: Vec<f64> = source
        .iter()
        .zip(reference)
        .flat_map(|(s, r)| {
            s.iter().map(move |p| {
                let a = map(q, m, *p);
                let b = nearest(r, a);
                (a[0] - b[0]).hypot(a[1] - b[1])
            })
        })
        .collect();
    d.sort_by(f64::total_cmp);
    d
}

/// Gauss–Newton from `start`; `with_shear` frees s.
fn solve(source: &[Vec<[f64; 2]>], reference: &[Vec<[f64; 2]>], start: [f64; 4], m: f64, with_shear: bool) -> [f64; 4] {
    let mut q = start;
    for _ in 0..15 {
        let (mut jtj, mut jtr) = (Matrix4::<f64>::zeros(), Vector4::<f64>::zeros());
        for (s, r) in source.iter().zip(reference) {
            for p in s {
                let a = map(&q, m, *p);
                let b = nearest(r, a);
                let res = [a[0] - b[0], a[1] - b[1]];
                let mut j = [[0.0; 2]; 4];
                for (k, jk) in j.iter_mut().enumerate() {
                    let mut up = q;
                    up[k] += 1e-6;
                    let a2 = map(&up, m, *p);
                    *jk = [(a2[0] - a[0]) / 1e-6, (a2[1] - a[1]) / 1e-6];
                }
                for d in 0..2 {
                    for i in 0..4 {
                        jtr[i] -= j[i][d] * res[d];
                        for (l, jl) in j.iter().enumerate() {
                            jtj[(i, l)] += j[i][d] * jl[d];
                        }
                    }
                }
            }
        }
        if !with_shear {
            for i in 0..4 {
                jtj[(3, i)] = 0.0;
                jtj[(i, 3)] = 0.0;
            }
            jtj[(3, 3)] = 1.0;
            jtr[3] = 0.0;
        }
        let Some(step) = jtj.lu().solve(&jtr) else { break };
        for (v, d) in q.iter_mut().zip(step.iter()) {
            *v += d;
        }
        if step.iter().take(2).all(|d| d.abs() < 1e-4) && step[2].abs() < 1e-8 && step[3].abs() < 1e-8 {
            break;
        }
    }
    q
}

/// The rigid motion (after reflecting x by `m`) taking centre a0 onto b0 and a0→a1 onto b0→b1.
fn start(source: &[Vec<[f64; 2]>], reference: &[Vec<[f64; 2]>], m: f64) -> Option<[f64; 4]> {
    let centre = |b: &Vec<[f64; 2]>| crate::part::polygon_centroid(b).map(|(_, c)| c);
    let (a0, a1) = (centre(&source[0])?, centre(&source[1])?);
    let (b0, b1) = (centre(&reference[0])?, centre(&reference[1])?);
    let (a0, a1) = ([m * a0[0], a0[1]], [m * a1[0], a1[1]]);
    let angle = (b1[1] - b0[1]).atan2(b1[0] - b0[0]) - (a1[1] - a0[1]).atan2(a1[0] - a0[0]);
    let angle = (angle + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
    let (c, s) = (angle.cos(), angle.sin());
    Some([b0[0] - (c * a0[0] - s * a0[1]), b0[1] - (s * a0[0] + c * a0[1]), angle, 0.0])
}

/// Registers the borders `source[i]` onto `reference[i]` (the same objects, in the same
/// order; at least two, each a closed polyline of ≥ 3 finite points, mm) as in the module
/// doc; `with_shear` also fits the relative yaw's shear. Errors: fewer than two objects,
/// mismatched lists, degenerate or non-finite borders.
pub fn register_footprints(source: &[Vec<[f64; 2]>], reference: &[Vec<[f64; 2]>], with_shear: bool) -> Result<Mounting> {
    if source.len() < 2 || source.len() != reference.len() {
        return Err(Error::BadParameter(format!(
            "registering footprints needs the same ≥ 2 objects on both sides, got {} and {}",
            source.len(),
            reference.len()
        )));
    }
    if source.iter().chain(reference).any(|b| b.len() < 3 || b.iter().any(|p| !(p[0].is_finite() && p[1].is_finite()))) {
        return Err(Error::BadCloud("every border needs ≥ 3 finite points".into()));
    }
    let mut fits = Vec::new();
    for m in [1.0, -1.0] {
        let q0 = start(source, reference, m).ok_or_else(|| Error::BadCloud("a border encloses no area".into()))?;
        let q = solve(source, reference, q0, m, with_shear);
        let d = residuals(source, reference, &q, m);
        fits.push((d[d.len() / 2], q, m));
    }
    fits.sort_by(|a, b| a.0.total_cmp(&b.0));
    let ((median, q, m), other) = (fits[0], fits[1].0);
    if !median.is_finite() || q.iter().any(|v| !v.is_finite()) {
        return Err(Error::BadCloud("the footprint registration did not converge".into()));
    }
    Ok(Mounting {
        mirrored: m < 0.0,
        angle_rad: q[2],
        translation: [q[0], q[1]],
        shear: q[3],
        median_residual_mm: median,
        other_reflection_median_mm: other,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hexagon(c: [f64; 2], r: f64, rot: f64, n: usize) -> Vec<[f64; 2]> {
        (0..n)
            .map(|i| {
                let t = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
                // A point on the regular hexagon along direction t.
                let sector = std::f64::consts::PI / 3.0;
                let local = (t - rot).rem_euclid(sector) - sector / 2.0;
                let rho = r * (sector / 2.0).cos() / local.cos();
                [c[0] + rho * t.cos(), c[1] + rho * t.sin()]
            })
            .collect()
    }

    fn disc(c: [f64; 2], r: f64, n: usize) -> Vec<[f64; 2]> {
        (0..n)
            .map(|i| {
                let t = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
                [c[0] + r * t.cos(), c[1] + r * t.sin()]
            })
            .collect()
    }

    #[test]
    fn finds_a_known_reflection_yaw_and_motion() {
        let truth = [120.0, -40.0, 0.01, 0.004];
        let reference = vec![disc([0.0, 0.0], 200.0, 200), hexagon([20.0, -1600.0], 205.0, 0.3, 240)];
        // The source is the reference seen through the inverse of the model with m = −1.
        let inverse = |p: [f64; 2]| {
            let (x, y) = (p[0] - truth[0], p[1] - truth[1]);
            let (c, s) = (truth[2].cos(), truth[2].sin());
            let (u, v) = (c * x + s * y, -s * x + c * y);
            [-u, v - truth[3] * u]
        };
        let source: Vec<Vec<[f64; 2]>> = reference.iter().map(|b| b.iter().map(|p| inverse(*p)).collect()).collect();
        let m = register_footprints(&source, &reference, true).expect("fit");
        assert!(m.mirrored, "{m:?}");
        assert!((m.angle_rad - truth[2]).abs() < 1e-4 && (m.shear - truth[3]).abs() < 1e-4, "{m:?}");
        assert!((m.translation[0] - truth[0]).abs() < 0.1 && (m.translation[1] - truth[1]).abs() < 0.1, "{m:?}");
        assert!(m.median_residual_mm < 0.05 && m.other_reflection_median_mm > 1.0, "{m:?}");
        let p = m.apply(source[1][7]);
        assert!((p[0] - reference[1][7][0]).hypot(p[1] - reference[1][7][1]) < 0.1);
    }

    #[test]
    fn bad_input_is_an_error() {
        let d = vec![disc([0.0, 0.0], 10.0, 20)];
        assert!(register_footprints(&d, &d, false).is_err());
        let two = vec![disc([0.0, 0.0], 10.0, 20), vec![[0.0, 0.0], [f64::NAN, 1.0], [1.0, 1.0]]];
        assert!(matches!(register_footprints(&two, &two, false), Err(Error::BadCloud(_))));
        let flat = vec![disc([0.0, 0.0], 10.0, 20), vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]];
        assert!(register_footprints(&flat, &flat, true).is_err());
    }
}
