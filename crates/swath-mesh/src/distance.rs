//! Unsigned point-to-surface distances and their statistics (mm): what deviation analysis,
//! registration residuals and the twin's ground-truth accuracy all measure.
//!
//! Points and surface share one frame, mm. The search runs over the [`Raycaster`]'s f64 BVH in
//! parallel (rayon) over fixed chunks of points, each query bounded from the start by its
//! predecessor's closest triangle.

use crate::error::Result;
use crate::{Raycaster, TriMesh};
use rayon::prelude::*;

/// Summary of point-to-surface distances (mm), NaNs ignored.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DistanceStats {
    /// Number of finite distances summarised.
    pub count: usize,
    /// Mean distance, mm (0 when `count` is 0).
    pub mean_mm: f64,
    /// Root mean square distance, mm (0 when `count` is 0).
    pub rms_mm: f64,
    /// 99th percentile (nearest rank), mm (0 when `count` is 0).
    pub p99_mm: f64,
    /// Largest distance, mm (0 when `count` is 0).
    pub max_mm: f64,
}

/// Points per parallel work item: consecutive points share their search bound (see
/// [`Raycaster::closest_distances`]); fixed chunks keep the result independent of scheduling.
const CHUNK_POINTS: usize = 4096;

/// Unsigned distance (mm) from every point to the surface of `surface`; a point with a NaN or
/// infinite coordinate gets NaN. Parallel over fixed chunks of points; fastest when the points
/// come in scan order (neighbours close together).
pub fn distances_to_surface(surface: &Raycaster, points: &[[f32; 3]]) -> Vec<f32> {
    let mut distances = vec![0.0f32; points.len()];
    distances
        .par_chunks_mut(CHUNK_POINTS)
        .zip(points.par_chunks(CHUNK_POINTS))
        .for_each(|(out, chunk)| surface.closest_distances(chunk, out));
    distances
}

/// [`distances_to_surface`] against a mesh (builds its BVH first; errors on an empty or invalid mesh).
pub fn distances_to_mesh(mesh: &TriMesh, points: &[[f32; 3]]) -> Result<Vec<f32>> {
    Ok(distances_to_surface(&Raycaster::new(mesh)?, points))
}

/// Count, mean, RMS, 99th percentile (nearest rank) and maximum of the non-NaN distances (mm).
pub fn stats(distances: &[f32]) -> DistanceStats {
    let mut finite: Vec<f32> = distances.iter().copied().filter(|d| !d.is_nan()).collect();
    let count = finite.len();
    if count == 0 {
        return DistanceStats { count, mean_mm: 0.0, rms_mm: 0.0, p99_mm: 0.0, max_mm: 0.0 };
    }
    let n = count as f64;
    let mean_mm = finite.iter().map(|&d| f64::from(d)).sum::<f64>() / n;
    let rms_mm = (finite.iter().map(|&d| f64::from(d).powi(2)).sum::<f64>() / n).sqrt();
    let max_mm = finite.iter().copied().fold(f32::NEG_INFINITY, f32::max) as f64;
    // Nearest rank: the ⌈0.99·n⌉-th smallest value.
    let rank = ((0.99 * n).ceil() as usize).clamp(1, count) - 1;
    let (_, p99, _) = finite.select_nth_unstable_by(rank, f32::total_cmp);
    DistanceStats { count, mean_mm, rms_mm, p99_mm: f64::from(*p99), max_mm }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_of_one_to_hundred_ignore_nan() {
        let mut d: Vec<f32> = (1..=100).map(|i| i as f32).collect();
        d.push(f32::NAN);
        let s = stats(&d);
        assert_eq!(s.count, 100);
        assert!((s.mean_mm - 50.5).abs() < 1e-12);
        // RMS of 1..100 = sqrt(100·101·201/6 / 100) = sqrt(3383.5).
        assert!((s.rms_mm - 3383.5f64.sqrt()).abs() < 1e-9);
        assert_eq!(s.p99_mm, 99.0);
        assert_eq!(s.max_mm, 100.0);
    }

    #[test]
    fn stats_of_nothing_count_zero() {
        assert_eq!(stats(&[f32::NAN]).count, 0);
    }
}
