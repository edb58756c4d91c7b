//! Statistical and radius outlier removal: injected outliers go, the surface stays.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_cloud::{Grid, PointCloud};
use swath_filter::{
    radius_outlier_mask, remove_radius_outliers, remove_statistical_outliers, statistical_outlier_mask, Error, RadiusOptions,
    StatisticalOptions,
};

/// A 0.1 mm grid of 100 × 100 points in z = 0 with 50 outliers 1–5 mm above or below it,
/// spread over the same area (indices 10 000 …).
fn plane_with_outliers() -> (PointCloud, usize) {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut positions: Vec<[f32; 3]> = (0..10_000).map(|i| [(i % 100) as f32 * 0.1, (i / 100) as f32 * 0.1, 0.0]).collect();
    let inliers = positions.len();
    for _ in 0..50 {
        let z: f32 = rng.random_range(1.0..5.0) * if rng.random::<bool>() { 1.0 } else { -1.0 };
        positions.push([rng.random_range(0.0..9.9), rng.random_range(0.0..9.9), z]);
    }
    (PointCloud::from_positions(positions), inliers)
}

#[test]
fn statistical_removal_drops_the_outliers_and_keeps_the_plane() {
    let (cloud, inliers) = plane_with_outliers();
    let mask = statistical_outlier_mask(&cloud, &StatisticalOptions { k: 20, std_ratio: 2.0 }).expect("sor");
    assert!(mask[inliers..].iter().all(|k| !k), "every outlier removed");
    // On a regular grid all inner points have the same mean distance: only the rim can go.
    assert!(mask[..inliers].iter().all(|&k| k), "kept {} of {inliers}", mask[..inliers].iter().filter(|&&k| k).count());
    assert_eq!(remove_statistical_outliers(&cloud, &StatisticalOptions { k: 20, std_ratio: 2.0 }).expect("sor").len(), inliers);
}

#[test]
fn radius_removal_drops_isolated_points_and_keeps_the_plane() {
    let (cloud, inliers) = plane_with_outliers();
    // Within 0.35 mm a grid point has ≥ 11 others (a corner: a quarter disc); outliers ≥ 1 mm
    // off the plane and far apart have hardly any.
    let options = RadiusOptions { radius_mm: 0.35, min_neighbours: 8 };
    let mask = radius_outlier_mask(&cloud, &options).expect("radius");
    assert!(mask[..inliers].iter().all(|&k| k));
    assert!(mask[inliers..].iter().all(|k| !k));
    assert_eq!(remove_radius_outliers(&cloud, &options).expect("radius").len(), inliers);
}

#[test]
fn an_organised_cloud_keeps_its_grid_and_nan_points_are_skipped() {
    // 3 rows × 40 cols along a line, one NaN sample, one sample 10 mm off: removed as NaN.
    let mut positions: Vec<[f32; 3]> = (0..120).map(|i| [(i % 40) as f32 * 0.1, (i / 40) as f32 * 0.1, 0.0]).collect();
    positions[7] = [f32::NAN; 3];
    positions[50] = [1.0, 0.1, 10.0];
    let cloud = PointCloud { grid: Some(Grid { rows: 3, cols: 40 }), ..PointCloud::from_positions(positions) };
    let out = remove_radius_outliers(&cloud, &RadiusOptions { radius_mm: 0.25, min_neighbours: 3 }).expect("radius");
    assert_eq!(out.grid, cloud.grid);
    assert_eq!(out.len(), 120);
    assert_eq!(out.valid_count(), 118);
    assert!(!out.is_valid(7) && !out.is_valid(50) && out.is_valid(49));
}

#[test]
fn bad_parameters_and_empty_clouds_are_refused() {
    let (cloud, _) = plane_with_outliers();
    for options in [StatisticalOptions { k: 0, std_ratio: 2.0 }, StatisticalOptions { k: 20, std_ratio: 0.0 }] {
        assert!(matches!(statistical_outlier_mask(&cloud, &options), Err(Error::InvalidParameter { .. })));
    }
    for options in [RadiusOptions { radius_mm: 0.0, min_neighbours: 3 }, RadiusOptions { radius_mm: 1.0, min_neighbours: 0 }] {
        assert!(matches!(radius_outlier_mask(&cloud, &options), Err(Error::InvalidParameter { .. })));
    }
    let nan = PointCloud::from_positions(vec![[f32::NAN; 3]; 3]);
    assert!(matches!(statistical_outlier_mask(&nan, &StatisticalOptions { k: 5, std_ratio: 2.0 }), Err(Error::EmptyCloud { .. })));
    assert!(matches!(
        radius_outlier_mask(&PointCloud::default(), &RadiusOptions { radius_mm: 1.0, min_neighbours: 1 }),
        Err(Error::EmptyCloud { .. })
    ));
}
