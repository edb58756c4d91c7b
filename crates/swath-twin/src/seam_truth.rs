//! Ground truth for weld-seam detection on the steel node: its true concave junction curves,
//! derived from the scene's dimensions ([`crate::scenes::steel_node`]) independently of any
//! detector, and the score of reported seam paths against them (recall within 0.5 mm where both
//! surfaces were seen, false length more than 3 mm from every true junction — issue 10's
//! measures). Twin base frame (the scene as [`crate::builtin_scene`] builds it), mm.

use swath_cloud::PointCloud;

use crate::scenes::steel_node::{HEA200_MM, RO_MM, SHS_MM};

/// The top flange's top face, z (mm): where every junction lies.
pub const FLANGE_Z: f64 = HEA200_MM[0];

/// A closed true junction curve on the flange plane, as a polygon (x, y mm; z = [`FLANGE_Z`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Junction {
    /// Name, for messages.
    pub name: &'static str,
    /// Vertices, closed (the last joins the first).
    pub polygon: Vec<[f64; 2]>,
    /// The weld seam proper (outside of a part), where recall is measured.
    pub weld: bool,
}

/// A reported path to score: points (mm) in order, closed or not.
#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    /// The path's points, mm.
    pub points: Vec<[f64; 3]>,
    /// The last point joins the first.
    pub closed: bool,
}

/// Scores of one detection against the true junctions.
#[derive(Debug, Clone, PartialEq)]
pub struct SeamScore {
    /// Per weld junction: (name, seen length mm, share of it within 0.5 mm of a reported path;
    /// NaN when none of it was seen).
    pub recall: Vec<(&'static str, f64, f64)>,
    /// Reported length more than 3 mm from every true junction, mm.
    pub false_mm: f64,
    /// Reported length in all, mm.
    pub reported_mm: f64,
}

impl SeamScore {
    /// Recall over every weld junction, weighted by its seen length (NaN when nothing was seen).
    pub fn total_recall(&self) -> f64 {
        let seen: f64 = self.recall.iter().filter(|r| r.2.is_finite()).map(|r| r.1).sum();
        self.recall.iter().filter(|r| r.2.is_finite()).map(|r| r.1 * r.2).sum::<f64>() / seen
    }

    /// (seen length mm, recall) of the junction called `name`.
    pub fn of(&self, name: &str) -> Option<(f64, f64)> {
        self.recall.iter().find(|r| r.0 == name).map(|r| (r.1, r.2))
    }
}

/// A rounded rectangle's outline (half-sizes, corner radius, 4 chords per corner, as the twin's
/// `rounded_rect_tube` tessellates it) about `(cx, cy)`.
fn rounded_square(cx: f64, cy: f64, half: f64, radius: f64) -> Vec<[f64; 2]> {
    let c = half - radius;
    let mut out = Vec::new();
    for (q, (sx, sy)) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)].into_iter().enumerate() {
        for k in 0..=4 {
            let a = (90.0 * q as f64 + 22.5 * k as f64).to_radians();
            out.push([cx + sx * c + radius * a.cos(), cy + sy * c + radius * a.sin()]);
        }
    }
    out
}

/// The ellipse where a tube of `radius` leaning 45° toward +y, its axis through (cx, cy) on the
/// flange, meets the flange plane.
fn leaning_tube_foot(cx: f64, cy: f64, radius: f64) -> Vec<[f64; 2]> {
    let b = radius / std::f64::consts::FRAC_PI_4.cos();
    (0..720).map(|k| (k as f64 * 0.5).to_radians()).map(|t| [cx + radius * t.cos(), cy + b * t.sin()]).collect()
}

/// The node's concave junctions on the flange: the SHS 40×40×3 (outer corner 6, inner 3) at
/// (800, −100) and the RO 42.5×2.5 at (800, 60), outside (the welds) and inside each hollow.
pub fn steel_node_junctions() -> Vec<Junction> {
    let [shs, wall, corner, _] = SHS_MM;
    let [ro, ro_wall, _] = RO_MM;
    vec![
        Junction { name: "shs outer", polygon: rounded_square(800.0, -100.0, 0.5 * shs, corner), weld: true },
        Junction { name: "shs inner", polygon: rounded_square(800.0, -100.0, 0.5 * shs - wall, corner - wall), weld: false },
        Junction { name: "ro outer", polygon: leaning_tube_foot(800.0, 60.0, 0.5 * ro), weld: true },
        Junction { name: "ro inner", polygon: leaning_tube_foot(800.0, 60.0, 0.5 * ro - ro_wall), weld: false },
    ]
}

/// Distance (mm) from `p` to segment `a`–`b`.
pub fn to_segment(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let ap = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
    let l2 = ab.iter().map(|v| v * v).sum::<f64>();
    let t = if l2 > 0.0 { (ab.iter().zip(&ap).map(|(u, v)| u * v).sum::<f64>() / l2).clamp(0.0, 1.0) } else { 0.0 };
    (0..3).map(|k| (ap[k] - t * ab[k]).powi(2)).sum::<f64>().sqrt()
}

/// Distance (mm) from `p` to the closed junction polygon.
pub fn to_junction(p: [f64; 3], j: &Junction) -> f64 {
    let n = j.polygon.len();
    (0..n)
        .map(|i| {
            let (a, b) = (j.polygon[i], j.polygon[(i + 1) % n]);
            to_segment(p, [a[0], a[1], FLANGE_Z], [b[0], b[1], FLANGE_Z])
        })
        .fold(f64::INFINITY, f64::min)
}

/// Points of a closed polygon every `step` mm along it (at z = [`FLANGE_Z`]).
pub fn sample(j: &Junction, step: f64) -> Vec<[f64; 3]> {
    let n = j.polygon.len();
    let mut out = Vec::new();
    for i in 0..n {
        let (a, b) = (j.polygon[i], j.polygon[(i + 1) % n]);
        let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        let m = (len / step).ceil().max(1.0) as usize;
        for s in 0..m {
            let f = s as f64 / m as f64;
            out.push([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), FLANGE_Z]);
        }
    }
    out
}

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

/// Both surfaces seen at true seam point `p`: within 2 mm, a flange point outside the part and a
/// point of the part's wall 0.5–2 mm above the flange.
fn seen(cloud: &PointCloud, p: [f64; 3], j: &Junction) -> bool {
    let (mut flange, mut wall) = (false, false);
    for q in &cloud.positions {
        let q = q.map(f64::from);
        let d2 = (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) + (q[2] - p[2]).powi(2);
        if d2.is_nan() || d2 > 4.0 {
            continue;
        }
        if (q[2] - FLANGE_Z).abs() < 0.25 && !inside(q, &j.polygon) && to_junction(q, j) > 0.5 {
            flange = true;
        }
        if (FLANGE_Z + 0.5..FLANGE_Z + 2.0).contains(&q[2]) {
            wall = true;
        }
        if flange && wall {
            return true;
        }
    }
    false
}

/// The segments of a path (with the closing one when closed; one degenerate segment for a
/// single point).
fn segments(path: &Polyline) -> impl Iterator<Item = ([f64; 3], [f64; 3])> + '_ {
    let n = path.points.len();
    let count = if n == 1 {
        1
    } else if path.closed {
        n
    } else {
        n.saturating_sub(1)
    };
    (0..count).map(move |i| (path.points[i], path.points[(i + 1) % n]))
}

/// Recall of each weld junction of `junctions` (where both surfaces were seen in `cloud`,
/// sampled every 0.25 mm) within 0.5 mm of a reported path, and the reported length farther
/// than 3 mm from every true junction.
pub fn score_seams(cloud: &PointCloud, paths: &[Polyline], junctions: &[Junction]) -> SeamScore {
    let step = 0.25;
    let to_paths = |p: [f64; 3]| paths.iter().flat_map(segments).map(|(a, b)| to_segment(p, a, b)).fold(f64::INFINITY, f64::min);
    let mut recall = Vec::new();
    for j in junctions.iter().filter(|j| j.weld) {
        let seen_points: Vec<[f64; 3]> = sample(j, step).into_iter().filter(|&p| seen(cloud, p, j)).collect();
        let hit = seen_points.iter().filter(|&&p| to_paths(p) <= 0.5).count();
        let share = if seen_points.is_empty() { f64::NAN } else { hit as f64 / seen_points.len() as f64 };
        recall.push((j.name, seen_points.len() as f64 * step, share));
    }
    let (mut false_mm, mut reported_mm) = (0.0, 0.0);
    for (a, b) in paths.iter().filter(|p| p.points.len() > 1).flat_map(segments) {
        let len = to_segment(a, b, b);
        let mid = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])];
        reported_mm += len;
        if junctions.iter().all(|j| to_junction(mid, j) > 3.0) {
            false_mm += len;
        }
    }
    SeamScore { recall, false_mm, reported_mm }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_path_on_the_true_junction_scores_full_recall_and_no_false_length() {
        let junctions = steel_node_junctions();
        let ro = &junctions[2];
        let truth = sample(ro, 1.0);
        // A cloud that sees both surfaces everywhere along the RO foot: flange outside, wall above.
        let mut points = Vec::new();
        for p in &truth {
            let (dx, dy) = (p[0] - 800.0, p[1] - 60.0);
            let r = (dx * dx + dy * dy).sqrt();
            let out = [p[0] + 1.0 * dx / r, p[1] + 1.0 * dy / r, FLANGE_Z];
            points.push(out.map(|v| v as f32));
            points.push([p[0] as f32, p[1] as f32, (FLANGE_Z + 1.0) as f32]);
        }
        let cloud = PointCloud::from_positions(points);
        let on = Polyline { points: truth.clone(), closed: true };
        let off = Polyline { points: vec![[700.0, 0.0, FLANGE_Z], [710.0, 0.0, FLANGE_Z]], closed: false };
        let score = score_seams(&cloud, &[on, off], &junctions);
        let (seen, recall) = score.of("ro outer").unwrap();
        assert!(seen > 150.0 && recall > 0.99, "{score:?}");
        assert!((score.false_mm - 10.0).abs() < 1e-9, "{score:?}");
        assert!(score.of("shs outer").unwrap().1.is_nan(), "the SHS foot was not seen");
    }
}
