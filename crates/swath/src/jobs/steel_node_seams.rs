//! The steel-node job's weld seams: the sweeps as they were voxelled while streaming in, merged
//! (as the cell posed them, base frame, mm) → voxelled again at 0.5 mm (the merged sweeps
//! overlap) → normals toward each point's sensor position → [`swath_seams::detect_seams`] — and,
//! when the scene's true junctions are known (the twin's steel node), their recall and false
//! length by [`swath_twin::seam_truth`], the measure the seam tests use.

use std::time::Instant;

use swath_cloud::PointCloud;
use swath_seams::{detect_seams, SeamOptions, Seams};
use swath_twin::scene::Scene;
use swath_twin::seam_truth::{distance_to_junctions, score_seams, ReportedPath, SeamScore, TrueJunction};

use crate::error::Result;

/// The voxel of seam detection, mm (the steel-node system's 0.5 mm).
pub const SEAM_VOXEL_MM: f64 = 0.5;

/// What seam detection found.
#[derive(Debug, Clone)]
pub struct SeamReport {
    /// The seam paths (concave junctions), longest first, base frame, mm.
    pub seams: Seams,
    /// Points of the merged cloud the seams were detected in (before its own voxelling).
    pub merged_points: usize,
    /// Against the scene's true junctions, when it has them.
    pub score: Option<SeamScore>,
    /// Per seam (in the order of `seams.seams`): the true junction nearest its points (by the
    /// median distance) and that median distance, mm; empty without the truth.
    pub nearest: Vec<(&'static str, f64)>,
    /// Wall-clock seconds: merging and detection, and scoring.
    pub seconds: (f64, f64),
}

/// The true junctions of `scene` when it is a built-in scene that has them (the steel node).
pub fn true_junctions(scene: &Scene) -> Option<Vec<TrueJunction>> {
    (scene.name == "steel-node").then(swath_twin::scenes::steel_node::weld_junctions)
}

/// The paths of `seams` in the form [`score_seams`] takes (points as owned lists first).
pub fn path_points(seams: &Seams) -> Vec<Vec<[f64; 3]>> {
    seams.seams.iter().map(|s| s.points.iter().map(|p| p.position).collect()).collect()
}

/// Seams of the merged `voxelled` sweeps (with sensor positions), scored against `truth`.
pub fn node_seams(voxelled: &[PointCloud], truth: Option<&[TrueJunction]>) -> Result<SeamReport> {
    let t = Instant::now();
    let mut merged = PointCloud::default();
    for sweep in voxelled {
        merged.append(sweep);
    }
    let seams = detect_seams(&merged, &SeamOptions::for_voxel(SEAM_VOXEL_MM))?;
    let detect_s = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let (score, nearest) = match truth {
        None => (None, Vec::new()),
        Some(junctions) => {
            let points = path_points(&seams);
            let paths: Vec<ReportedPath> =
                seams.seams.iter().zip(&points).map(|(s, p)| ReportedPath { points: p, closed: s.closed }).collect();
            let score = score_seams(&merged.positions, &paths, junctions);
            let nearest = points.iter().map(|p| nearest_junction(p, junctions)).collect();
            (Some(score), nearest)
        }
    };
    Ok(SeamReport { seams, merged_points: merged.len(), score, nearest, seconds: (detect_s, t.elapsed().as_secs_f64()) })
}

/// The junction nearest most of `points`: the one with the least median distance, and it (mm).
fn nearest_junction(points: &[[f64; 3]], junctions: &[TrueJunction]) -> (&'static str, f64) {
    junctions
        .iter()
        .map(|j| {
            let mut d: Vec<f64> = points.iter().map(|&p| distance_to_junctions(p, std::slice::from_ref(j))).collect();
            d.sort_by(f64::total_cmp);
            (j.name, d.get(d.len() / 2).copied().unwrap_or(f64::INFINITY))
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or(("", f64::INFINITY))
}
