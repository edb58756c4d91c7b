//! Ground truth for weld-seam detection: a scene's true junction curves and issue 10's measure
//! of reported seam paths against them — one implementation for the seam tests and `swath demo`.
//!
//! - **Recall** of a weld junction: its curve is sampled every [`SAMPLE_STEP_MM`]; of the
//!   samples where both surfaces were seen (within [`SEEN_RADIUS_MM`], a point of the plane
//!   outside the part and a point of the part's wall 0.5–2 mm above the plane), the share within
//!   [`RECALL_RADIUS_MM`] of a reported path.
//! - **False length**: reported path (segment midpoints) farther than [`FALSE_DISTANCE_MM`] from
//!   every true junction, mm.
//!
//! The junctions are closed polygons on a horizontal plane (z = `plane_z`), the part standing on
//! it above — the shape of every junction of the built-in scenes. Base frame, mm.

use rayon::prelude::*;
use swath_filter::CellGrid;

/// Spacing of the samples along a true junction, mm.
pub const SAMPLE_STEP_MM: f64 = 0.25;
/// A sample is recalled when a reported path passes within this, mm (issue 10).
pub const RECALL_RADIUS_MM: f64 = 0.5;
/// Reported path farther than this from every true junction is false, mm (issue 10).
pub const FALSE_DISTANCE_MM: f64 = 3.0;
/// Both surfaces count as seen at a sample when points of each lie within this, mm.
pub const SEEN_RADIUS_MM: f64 = 2.0;

/// A true junction of a part with the plane it stands on: a closed polygon at z = `plane_z`.
#[derive(Debug, Clone, PartialEq)]
pub struct TrueJunction {
    /// Name, for reports (e.g. "ro outer").
    pub name: &'static str,
    /// Vertices (x, y mm), closed: the last joins the first.
    pub polygon: Vec<[f64; 2]>,
    /// The plane's height, mm.
    pub plane_z: f64,
    /// A weld seam proper (the outside of a part), where recall is measured; inside a hollow
    /// section a junction still is one (it is not false), but no torch reaches it.
    pub weld: bool,
}

/// One reported path: points in order (mm), closed when the last joins the first.
#[derive(Debug, Clone, Copy)]
pub struct ReportedPath<'a> {
    /// Path points, mm, base frame.
    pub points: &'a [[f64; 3]],
    /// The last point joins the first.
    pub closed: bool,
}

/// Recall of one weld junction.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JunctionRecall {
    /// The junction's name.
    pub name: &'static str,
    /// Its whole length, mm.
    pub length_mm: f64,
    /// Length where both surfaces were seen, mm.
    pub seen_mm: f64,
    /// Share of the seen length within [`RECALL_RADIUS_MM`] of a reported path (NaN when none
    /// was seen).
    pub recall: f64,
}

/// Scores of a set of reported paths against the true junctions.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SeamScore {
    /// Per weld junction, in the order given.
    pub recall: Vec<JunctionRecall>,
    /// Recall over every weld junction, weighted by seen length (NaN when nothing was seen).
    pub overall_recall: f64,
    /// Reported length farther than [`FALSE_DISTANCE_MM`] from every true junction, mm.
    pub false_mm: f64,
    /// Reported length in all, mm.
    pub reported_mm: f64,
}

impl SeamScore {
    /// The recall of the junction called `name`.
    pub fn of(&self, name: &str) -> Option<&JunctionRecall> {
        self.recall.iter().find(|r| r.name == name)
    }
}

/// Scores `paths` against `junctions`; `cloud` (mm, NaN points skipped) is the cloud the paths
/// were detected in, which decides where both surfaces were seen.
pub fn score_seams(cloud: &[[f32; 3]], paths: &[ReportedPath], junctions: &[TrueJunction]) -> SeamScore {
    let finite: Vec<[f32; 3]> = cloud.iter().filter(|p| p.iter().all(|v| v.is_finite())).copied().collect();
    let grid = CellGrid::new(&finite, SEEN_RADIUS_MM as f32);
    let mut recall = Vec::new();
    for j in junctions.iter().filter(|j| j.weld) {
        let samples = sample(j, SAMPLE_STEP_MM);
        let seen: Vec<[f64; 3]> = samples.par_iter().copied().filter(|&p| sides_seen(&finite, &grid, p, j) == (true, true)).collect();
        let hit = seen.par_iter().filter(|&&p| to_paths(p, paths) <= RECALL_RADIUS_MM).count();
        let share = if seen.is_empty() { f64::NAN } else { hit as f64 / seen.len() as f64 };
        recall.push(JunctionRecall {
            name: j.name,
            length_mm: samples.len() as f64 * SAMPLE_STEP_MM,
            seen_mm: seen.len() as f64 * SAMPLE_STEP_MM,
            recall: share,
        });
    }
    let seen_total: f64 = recall.iter().map(|r| r.seen_mm).sum();
    let hit_total: f64 = recall.iter().filter(|r| r.seen_mm > 0.0).map(|r| r.recall * r.seen_mm).sum();
    let overall_recall = if seen_total > 0.0 { hit_total / seen_total } else { f64::NAN };
    let (mut false_mm, mut reported_mm) = (0.0, 0.0);
    for path in paths {
        for (a, b) in segments(path) {
            let len = to_segment(a, b, b);
            let mid = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])];
            reported_mm += len;
            if distance_to_junctions(mid, junctions) > FALSE_DISTANCE_MM {
                false_mm += len;
            }
        }
    }
    SeamScore { recall, overall_recall, false_mm, reported_mm }
}

/// One sample of a junction and which of its two surfaces were seen there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoverageSample {
    /// On the junction, mm.
    pub point: [f64; 3],
    /// The plane (outside the part) was seen within [`SEEN_RADIUS_MM`].
    pub plane: bool,
    /// The part's wall (0.5–2 mm above the plane) was seen within [`SEEN_RADIUS_MM`].
    pub wall: bool,
}

/// Which surfaces `cloud` (mm, NaN points skipped) shows along `junction`, every
/// [`SAMPLE_STEP_MM`].
pub fn junction_coverage(cloud: &[[f32; 3]], junction: &TrueJunction) -> Vec<CoverageSample> {
    let finite: Vec<[f32; 3]> = cloud.iter().filter(|p| p.iter().all(|v| v.is_finite())).copied().collect();
    let grid = CellGrid::new(&finite, SEEN_RADIUS_MM as f32);
    sample(junction, SAMPLE_STEP_MM)
        .into_par_iter()
        .map(|point| {
            let (plane, wall) = sides_seen(&finite, &grid, point, junction);
            CoverageSample { point, plane, wall }
        })
        .collect()
}

/// Distance (mm) from `p` to the nearest of `junctions` (infinite when there are none).
pub fn distance_to_junctions(p: [f64; 3], junctions: &[TrueJunction]) -> f64 {
    junctions.iter().map(|j| to_junction(p, j)).fold(f64::INFINITY, f64::min)
}

/// Distance (mm) from `p` to the closed junction polygon.
pub fn to_junction(p: [f64; 3], j: &TrueJunction) -> f64 {
    let n = j.polygon.len();
    (0..n)
        .map(|i| {
            let (a, b) = (j.polygon[i], j.polygon[(i + 1) % n]);
            to_segment(p, [a[0], a[1], j.plane_z], [b[0], b[1], j.plane_z])
        })
        .fold(f64::INFINITY, f64::min)
}

/// The segments of a path (with the closing one when closed; a single point as a zero-length
/// segment).
fn segments<'a>(path: &ReportedPath<'a>) -> impl Iterator<Item = ([f64; 3], [f64; 3])> + 'a {
    let points = path.points;
    let n = points.len();
    let count = if n == 1 {
        1
    } else if path.closed {
        n
    } else {
        n.saturating_sub(1)
    };
    (0..count).map(move |i| (points[i], points[(i + 1) % n]))
}

/// Distance from `p` to the nearest reported path, mm.
fn to_paths(p: [f64; 3], paths: &[ReportedPath]) -> f64 {
    paths.iter().flat_map(segments).map(|(a, b)| to_segment(p, a, b)).fold(f64::INFINITY, f64::min)
}

/// Distance (mm) from `p` to segment `a`–`b`.
fn to_segment(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let ap = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
    let l2 = ab.iter().map(|v| v * v).sum::<f64>();
    let t = if l2 > 0.0 { (ab.iter().zip(&ap).map(|(u, v)| u * v).sum::<f64>() / l2).clamp(0.0, 1.0) } else { 0.0 };
    (0..3).map(|k| (ap[k] - t * ab[k]).powi(2)).sum::<f64>().sqrt()
}

/// Points of the junction every `step` mm along it (at z = `plane_z`).
fn sample(j: &TrueJunction, step: f64) -> Vec<[f64; 3]> {
    let n = j.polygon.len();
    let mut out = Vec::new();
    for i in 0..n {
        let (a, b) = (j.polygon[i], j.polygon[(i + 1) % n]);
        let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        let m = (len / step).ceil().max(1.0) as usize;
        for s in 0..m {
            let f = s as f64 / m as f64;
            out.push([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), j.plane_z]);
        }
    }
    out
}

/// Even-odd test of `p`'s (x, y) against the polygon.
fn inside(p: [f64; 3], polygon: &[[f64; 2]]) -> bool {
    let mut odd = false;
    let n = polygon.len();
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]) {
            odd = !odd;
        }
    }
    odd
}

/// Which surfaces were seen at sample `p` of `j`, (plane, wall): within [`SEEN_RADIUS_MM`], a
/// point of the plane (within 0.25 mm of it) outside the part and more than 0.5 mm from the
/// junction; a point of the wall 0.5–2 mm above the plane.
fn sides_seen(cloud: &[[f32; 3]], grid: &CellGrid, p: [f64; 3], j: &TrueJunction) -> (bool, bool) {
    let (mut plane, mut wall) = (false, false);
    let r2 = (SEEN_RADIUS_MM * SEEN_RADIUS_MM) as f32;
    grid.within(&p.map(|v| v as f32), r2, |_, i| {
        if plane && wall {
            return;
        }
        let q = cloud[i].map(f64::from);
        if !plane && (q[2] - j.plane_z).abs() < 0.25 && !inside(q, &j.polygon) && to_junction(q, j) > 0.5 {
            plane = true;
        }
        if (j.plane_z + 0.5..j.plane_z + 2.0).contains(&q[2]) {
            wall = true;
        }
    });
    (plane, wall)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> TrueJunction {
        TrueJunction { name: "square", polygon: vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]], plane_z: 5.0, weld: true }
    }

    #[test]
    fn a_path_on_the_junction_recalls_it_and_one_far_off_is_false() {
        // Both surfaces seen along the whole square: plane points outside, wall points above.
        let mut cloud = Vec::new();
        for s in sample(&square(), 0.5) {
            let out = [
                if s[0] <= 0.0 {
                    -1.0
                } else if s[0] >= 10.0 {
                    1.0
                } else {
                    0.0
                },
                if s[1] <= 0.0 {
                    -1.0
                } else if s[1] >= 10.0 {
                    1.0
                } else {
                    0.0
                },
            ];
            cloud.push([(s[0] + out[0]) as f32, (s[1] + out[1]) as f32, 5.0]);
            cloud.push([s[0] as f32, s[1] as f32, 6.0]);
        }
        cloud.push([f32::NAN; 3]);
        let on = [[0.0, 0.0, 5.0], [10.0, 0.0, 5.0], [10.0, 10.0, 5.0], [0.0, 10.0, 5.0]];
        let far = [[0.0, 20.0, 5.0], [10.0, 20.0, 5.0]];
        let paths = [ReportedPath { points: &on, closed: true }, ReportedPath { points: &far, closed: false }];
        let score = score_seams(&cloud, &paths, &[square()]);
        let r = score.of("square").expect("square");
        assert!((r.length_mm - 40.0).abs() < 1e-9 && r.seen_mm > 35.0, "{r:?}");
        assert!(r.recall > 0.999, "{r:?}");
        assert!((score.false_mm - 10.0).abs() < 1e-9 && (score.reported_mm - 50.0).abs() < 1e-9, "{score:?}");
        // Nothing seen: recall undefined, not 0 or 1.
        let blind = score_seams(&[], &paths[..1], &[square()]);
        assert!(blind.overall_recall.is_nan() && blind.false_mm == 0.0);
    }
}
