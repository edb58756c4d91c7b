//! Recall and false-seam length of reported seams against the node's true junctions.

use swath_cloud::PointCloud;
use swath_seams::Seams;

use super::{sample, to_junction, to_segment, Junction, FLANGE_Z};

/// Scores of one detection.
#[derive(Debug)]
pub struct Score {
    /// Per weld junction: (name, seen length mm, share of it within 0.5 mm of a seam).
    pub recall: Vec<(&'static str, f64, f64)>,
    /// Reported seam length more than 3 mm from every true junction, mm.
    pub false_mm: f64,
    /// Reported seam length in all, mm.
    pub reported_mm: f64,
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

/// Distance from `p` to the nearest reported seam path.
fn to_seams(p: [f64; 3], seams: &Seams) -> f64 {
    let mut best = f64::INFINITY;
    for s in &seams.seams {
        let n = s.points.len();
        let segments = if s.closed { n } else { n.saturating_sub(1) };
        for i in 0..segments {
            best = best.min(to_segment(p, s.points[i].position, s.points[(i + 1) % n].position));
        }
        if n == 1 {
            best = best.min(to_segment(p, s.points[0].position, s.points[0].position));
        }
    }
    best
}

/// Recall of each weld junction (where both surfaces were seen, sampled every 0.25 mm) within
/// 0.5 mm, and the seam length farther than 3 mm from every true junction.
pub fn score(cloud: &PointCloud, seams: &Seams, junctions: &[Junction]) -> Score {
    let step = 0.25;
    let mut recall = Vec::new();
    for j in junctions.iter().filter(|j| j.weld) {
        let seen_points: Vec<[f64; 3]> = sample(j, step).into_iter().filter(|&p| seen(cloud, p, j)).collect();
        let hit = seen_points.iter().filter(|&&p| to_seams(p, seams) <= 0.5).count();
        let share = if seen_points.is_empty() { f64::NAN } else { hit as f64 / seen_points.len() as f64 };
        recall.push((j.name, seen_points.len() as f64 * step, share));
    }
    let (mut false_mm, mut reported_mm) = (0.0, 0.0);
    for s in &seams.seams {
        let n = s.points.len();
        let segments = if s.closed { n } else { n.saturating_sub(1) };
        for i in 0..segments {
            let (a, b) = (s.points[i].position, s.points[(i + 1) % n].position);
            let len = to_segment(a, b, b);
            let mid = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])];
            reported_mm += len;
            if junctions.iter().all(|j| to_junction(mid, j) > 3.0) {
                false_mm += len;
            }
        }
    }
    Score { recall, false_mm, reported_mm }
}
