//! Recall and false-seam length of reported seams against the node's true junctions: swath-twin's
//! `score_seams` on the seam paths.

use swath_cloud::PointCloud;
use swath_seams::Seams;
use swath_twin::seam_truth::{score_seams, Junction, Polyline, SeamScore};

/// The seams (not the edges) of a detection as the polylines the twin scores.
pub fn polylines(seams: &Seams) -> Vec<Polyline> {
    seams.seams.iter().map(|s| Polyline { points: s.points.iter().map(|p| p.position).collect(), closed: s.closed }).collect()
}

/// Recall of each weld junction (both surfaces seen) within 0.5 mm, and the seam length farther
/// than 3 mm from every true junction.
pub fn score(cloud: &PointCloud, seams: &Seams, junctions: &[Junction]) -> SeamScore {
    score_seams(cloud, &polylines(seams), junctions)
}
