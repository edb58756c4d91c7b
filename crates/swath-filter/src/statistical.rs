//! Statistical outlier removal: drop points whose mean distance to their `k` nearest
//! neighbours (the point itself not counted) exceeds the mean of that figure over the cloud by
//! more than `std_ratio` standard deviations. NaN points are skipped (never kept, never
//! neighbours).

use rayon::prelude::*;
use swath_cloud::PointCloud;

use crate::error::{positive, Error, Result};
use crate::keep::keep_mask;
use crate::neighbours::{Neighbourhood, PointTree};

/// Options of statistical outlier removal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StatisticalOptions {
    /// Neighbours per point besides itself, ≥ 1 (Open3D's `nb_neighbors` counts the point itself).
    pub k: usize,
    /// Threshold in standard deviations above the mean, > 0.
    pub std_ratio: f64,
}

/// Which points are kept (true) by statistical outlier removal; NaN points are false.
pub fn statistical_outlier_mask(cloud: &PointCloud, options: &StatisticalOptions) -> Result<Vec<bool>> {
    if options.k < 1 {
        return Err(Error::InvalidParameter { name: "k", value: options.k.to_string(), rule: "must be at least 1" });
    }
    positive("std ratio", options.std_ratio)?;
    cloud.validate()?;
    let tree = PointTree::new(cloud, "statistical outlier removal")?;
    let hood = Neighbourhood::Nearest { k: options.k + 1 };
    let mean_distance: Vec<f64> = tree
        .indices()
        .par_iter()
        .map_init(Vec::new, |found, &i| {
            let (mut sum, mut n, mut self_seen) = (0.0_f64, 0usize, false);
            tree.neighbours(&cloud.positions[i as usize], hood, found);
            for &(d2, j) in found.iter() {
                if j == i as usize && !self_seen {
                    self_seen = true;
                } else if n < options.k {
                    sum += f64::from(d2).sqrt();
                    n += 1;
                }
            }
            if n == 0 {
                f64::INFINITY
            } else {
                sum / n as f64
            }
        })
        .collect();
    let finite: Vec<f64> = mean_distance.iter().copied().filter(|d| d.is_finite()).collect();
    let count = finite.len().max(1) as f64;
    let mean = finite.iter().sum::<f64>() / count;
    let std = (finite.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / count).sqrt();
    let threshold = mean + options.std_ratio * std;
    let mut mask = vec![false; cloud.len()];
    for (&i, &d) in tree.indices().iter().zip(&mean_distance) {
        mask[i as usize] = d <= threshold;
    }
    Ok(mask)
}

/// The cloud without its statistical outliers; an organised cloud keeps its grid (see
/// [`keep_mask`]).
pub fn remove_statistical_outliers(cloud: &PointCloud, options: &StatisticalOptions) -> Result<PointCloud> {
    Ok(keep_mask(cloud, &statistical_outlier_mask(cloud, options)?))
}
