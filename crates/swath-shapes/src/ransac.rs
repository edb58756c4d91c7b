//! One RANSAC search over the points still unclaimed: seeded minimal samples, hypotheses
//! scored in parallel (rayon) on a random subset, adaptive stopping at the wanted confidence,
//! then the best hypothesis's inliers over all points and a least-squares refinement,
//! repeated until the inlier set settles.

use rand::seq::index::sample;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use swath_geom::Vector3;

use crate::minimal::hypothesis;
use crate::model::{Model, Params};
use crate::refine::refine;

/// Points scored per hypothesis at most (a random subset of the candidates).
const SCORE_SUBSET: usize = 40_000;
/// Hypotheses generated and scored together.
const BATCH: usize = 64;

/// What one search needs besides the points.
#[derive(Debug, Clone, Copy)]
pub struct SearchParams {
    /// Model to fit.
    pub model: Model,
    /// Largest |distance| of an inlier, mm.
    pub threshold_mm: f64,
    /// Smallest |cos| between a point's normal and the surface normal of an inlier (used when
    /// normals are given).
    pub min_normal_cos: f64,
    /// Largest radius of a sphere or cylinder hypothesis, mm.
    pub max_radius_mm: f64,
    /// Wanted probability of drawing one all-inlier sample.
    pub confidence: f64,
    /// Most hypotheses.
    pub max_hypotheses: usize,
}

/// Whether point `p` (normal `n`, if any) is an inlier of `shape`.
pub fn is_inlier(shape: &Params, p: &Vector3, n: Option<&Vector3>, search: &SearchParams) -> bool {
    if shape.distance(p).abs() > search.threshold_mm {
        return false;
    }
    match n {
        Some(n) if n.iter().all(|x| x.is_finite()) => shape.normal_at(p).dot(n).abs() >= search.min_normal_cos,
        Some(_) => false,
        None => true,
    }
}

/// The best shape among `candidates` (indices into `points`) and its inliers (sorted
/// indices), or `None` when no hypothesis could be formed.
pub fn search(
    points: &[Vector3],
    normals: Option<&[Vector3]>,
    candidates: &[usize],
    search: &SearchParams,
    rng: &mut ChaCha8Rng,
) -> Option<(Params, Vec<usize>)> {
    let m = search.model.sample_size();
    if candidates.len() < m.max(3) {
        return None;
    }
    let subset: Vec<usize> = if candidates.len() > SCORE_SUBSET {
        sample(rng, candidates.len(), SCORE_SUBSET).into_iter().map(|k| candidates[k]).collect()
    } else {
        candidates.to_vec()
    };
    let score = |shape: &Params| subset.iter().filter(|&&i| is_inlier(shape, &points[i], normals.map(|n| &n[i]), search)).count();
    let (mut best, mut best_score, mut tried) = (None::<Params>, 0usize, 0usize);
    let mut needed = search.max_hypotheses as f64;
    while (tried as f64) < needed.min(search.max_hypotheses as f64) {
        let batch: Vec<Params> = (0..BATCH)
            .filter_map(|_| {
                let picks: Vec<usize> = (0..m).map(|_| candidates[rng.random_range(0..candidates.len())]).collect();
                let ps: Vec<Vector3> = picks.iter().map(|&i| points[i]).collect();
                let ns: Vec<Vector3> = normals.map(|n| picks.iter().map(|&i| n[i]).collect()).unwrap_or_default();
                if search.model == Model::Cylinder && ns.len() < m {
                    return None;
                }
                hypothesis(search.model, &ps, &ns, search.max_radius_mm)
            })
            .collect();
        tried += BATCH;
        if let Some((shape, s)) = batch.par_iter().map(|h| (*h, score(h))).max_by_key(|&(_, s)| s) {
            if s > best_score {
                (best, best_score) = (Some(shape), s);
                let w = (best_score as f64 / subset.len() as f64).clamp(1e-9, 1.0 - 1e-12);
                let miss = (1.0 - w.powi(m as i32)).max(1e-300);
                needed = ((1.0 - search.confidence).ln() / miss.ln()).max(BATCH as f64);
            }
        }
    }
    let mut shape = best?;
    let mut inliers = gather(points, normals, candidates, &shape, search);
    for _ in 0..4 {
        let ps: Vec<Vector3> = inliers.iter().map(|&i| points[i]).collect();
        let Some(refined) = refine(shape, &ps) else { break };
        let next = gather(points, normals, candidates, &refined, search);
        let settled = next == inliers;
        (shape, inliers) = (refined, next);
        if settled {
            break;
        }
    }
    Some((shape, inliers))
}

/// The inliers of `shape` among `candidates`, in parallel.
fn gather(points: &[Vector3], normals: Option<&[Vector3]>, candidates: &[usize], shape: &Params, search: &SearchParams) -> Vec<usize> {
    candidates.par_iter().copied().filter(|&i| is_inlier(shape, &points[i], normals.map(|n| &n[i]), search)).collect()
}

/// A deterministic generator for shape `k` of a run seeded with `seed`.
pub fn rng_for(seed: u64, k: usize) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed ^ (k as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15))
}
