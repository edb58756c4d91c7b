//! Seams completed where one of the two joined surfaces was not seen: from each end of an open
//! seam path the two surfaces are fitted again a step further along it
//! ([`crate::junction::fit_extrapolated`]: one side may stop short of the junction, e.g. the
//! flange in a tube's shadow), the path follows their intersection line, and every point added
//! this way is flagged `extrapolated`. The march stops where the fit fails (neither surface
//! reaches the line, or they no longer meet as an inside corner), where it turns by more than
//! [`MAX_TURN_RAD`] in one step, where it comes back to a path, or after
//! `max_extrapolation_mm`. A path whose two ends meet this way is closed.

use nalgebra::Vector3;

use crate::junction::{fit_extrapolated, Surfaces};
use crate::options::SeamOptions;
use crate::seam::{Seam, SeamPoint};

/// The march stops where one step turns the path by more than this, rad.
const MAX_TURN_RAD: f64 = 0.5;

/// Extends every open path of `seams` at both ends (see the module doc); returns the points
/// added in all.
pub fn extend_open_ends(seams: &mut [Seam], surfaces: &Surfaces, options: &SeamOptions) -> usize {
    let mut added = 0;
    for i in 0..seams.len() {
        if seams[i].closed || seams[i].points.len() < 2 || options.max_extrapolation_mm <= 0.0 {
            continue;
        }
        for reverse in [false, true] {
            if reverse {
                flip(&mut seams[i].points);
            }
            let others: Vec<[f64; 3]> =
                seams.iter().enumerate().filter(|(k, _)| *k != i).flat_map(|(_, s)| s.points.iter().map(|p| p.position)).collect();
            let (tail, closes) = march(&seams[i].points, &others, surfaces, options);
            added += tail.len();
            seams[i].points.extend(tail);
            if closes {
                seams[i].closed = true;
                break;
            }
        }
        if !seams[i].closed {
            flip(&mut seams[i].points);
        }
        seams[i].length_mm = length(&seams[i]);
    }
    added
}

/// Points beyond the last of `points`, `step_mm` apart, and whether the march reached the path's
/// own first point (it closes).
fn march(points: &[SeamPoint], others: &[[f64; 3]], surfaces: &Surfaces, options: &SeamOptions) -> (Vec<SeamPoint>, bool) {
    let step = options.step_mm;
    let last = points[points.len() - 1];
    let before = points[points.len() - 2];
    let mut here = vector(last.position);
    let mut heading = (here - vector(before.position)).try_normalize(1e-12).unwrap_or_else(|| vector(last.tangent));
    let first = vector(points[0].position);
    let mut out = Vec::new();
    let mut travelled = 0.0;
    while travelled + step <= options.max_extrapolation_mm {
        if travelled > 2.0 * step && (here - first).norm() <= 1.5 * step && points.len() > 4 {
            return (out, true);
        }
        let probe = here + heading * step;
        let Some(j) = fit_extrapolated(surfaces, probe, heading, options) else { break };
        if !j.concave {
            break;
        }
        // The next point: on the fitted intersection line, one step from here.
        let tangent = if j.tangent.dot(&heading) < 0.0 { -j.tangent } else { j.tangent };
        let foot = j.point + tangent * (here - j.point).dot(&tangent);
        let next = foot + tangent * step;
        let direction = (next - here).try_normalize(1e-12).unwrap_or(tangent);
        if direction.dot(&heading) < MAX_TURN_RAD.cos() || (next - probe).norm() > step {
            break;
        }
        let near = |p: &[f64; 3]| (vector(*p) - next).norm() < step;
        if others.iter().any(near) {
            break;
        }
        out.push(SeamPoint { position: array(next), tangent: array(tangent), normals: j.normals.map(array), extrapolated: true });
        travelled += (next - here).norm();
        here = next;
        heading = direction;
    }
    (out, false)
}

/// The path the other way round (tangents turned with it).
fn flip(points: &mut [SeamPoint]) {
    points.reverse();
    for p in points {
        p.tangent = p.tangent.map(|v| -v);
    }
}

fn length(seam: &Seam) -> f64 {
    let p: Vec<Vector3<f64>> = seam.points.iter().map(|p| vector(p.position)).collect();
    let open: f64 = p.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
    if seam.closed && p.len() > 1 {
        open + (p[0] - p[p.len() - 1]).norm()
    } else {
        open
    }
}

fn vector(p: [f64; 3]) -> Vector3<f64> {
    Vector3::new(p[0], p[1], p[2])
}

fn array(v: Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}
