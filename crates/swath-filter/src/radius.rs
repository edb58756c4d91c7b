//! Radius outlier removal: drop points with fewer than `min_neighbours` other points within
//! `radius_mm`. NaN points are skipped (never kept, never neighbours).

use rayon::prelude::*;
use swath_cloud::PointCloud;

use crate::error::{positive, Error, Result};
use crate::keep::keep_mask;
use crate::neighbours::{Neighbourhood, PointTree};

/// Options of radius outlier removal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadiusOptions {
    /// Search radius, mm, > 0.
    pub radius_mm: f64,
    /// Points needed within the radius besides the point itself, ≥ 1 (Open3D's `nb_points`
    /// counts the point itself: ours is one less for the same result).
    pub min_neighbours: usize,
}

/// Which points are kept (true) by radius outlier removal; NaN points are false.
pub fn radius_outlier_mask(cloud: &PointCloud, options: &RadiusOptions) -> Result<Vec<bool>> {
    positive("radius", options.radius_mm)?;
    if options.min_neighbours < 1 {
        return Err(Error::InvalidParameter { name: "min neighbours", value: "0".into(), rule: "must be at least 1" });
    }
    cloud.validate()?;
    let tree = PointTree::new(cloud, "radius outlier removal")?;
    // Enough to decide: the point itself and `min_neighbours` others.
    let hood = Neighbourhood::Hybrid { radius_mm: options.radius_mm, max_nn: options.min_neighbours + 1 };
    let keep: Vec<bool> = tree
        .indices()
        .par_iter()
        .map_init(Vec::new, |found, &i| {
            tree.neighbours(&cloud.positions[i as usize], hood, found);
            found.len() > options.min_neighbours
        })
        .collect();
    let mut mask = vec![false; cloud.len()];
    for (&i, &k) in tree.indices().iter().zip(&keep) {
        mask[i as usize] = k;
    }
    Ok(mask)
}

/// The cloud without its radius outliers; an organised cloud keeps its grid (see [`keep_mask`]).
pub fn remove_radius_outliers(cloud: &PointCloud, options: &RadiusOptions) -> Result<PointCloud> {
    Ok(keep_mask(cloud, &radius_outlier_mask(cloud, options)?))
}
