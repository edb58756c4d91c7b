//! Empty, tiny and NaN-laden clouds and bad parameters get clear errors, never a panic.

use swath_cloud::PointCloud;
use swath_obstacles::{detect_obstacles, Error, ObstacleOptions};

#[test]
fn empty_tiny_and_all_nan_clouds_are_refused_clearly() {
    for cloud in [
        PointCloud::from_positions(Vec::new()),
        PointCloud::from_positions(vec![[0.0, 0.0, 0.0]; 10]),
        PointCloud::from_positions(vec![[f32::NAN; 3]; 1000]),
    ] {
        let err = detect_obstacles(&cloud, &ObstacleOptions::default()).unwrap_err();
        assert!(err.to_string().contains("finite points"), "{err}");
    }
}

#[test]
fn a_floor_alone_has_no_wall_to_frame_the_block() {
    let floor: Vec<[f32; 3]> = (0..10_000).map(|k| [(k % 100) as f32 * 20.0, (k / 100) as f32 * 20.0, 0.0]).collect();
    let mut cloud = PointCloud::from_positions(floor);
    cloud.positions[7] = [f32::NAN, 0.0, 0.0];
    let err = detect_obstacles(&cloud, &ObstacleOptions::default()).unwrap_err();
    assert!(matches!(err, Error::NoBlockFrame(_)) && err.to_string().contains("wall"), "{err}");
}

#[test]
fn bad_parameters_are_named() {
    let cloud = PointCloud::from_positions(vec![[0.0, 0.0, 0.0]; 10]);
    for (options, name) in [
        (ObstacleOptions { stiffener_spacing_mm: 0.0, ..ObstacleOptions::default() }, "stiffener spacing"),
        (ObstacleOptions { stiffener_height_mm: f64::NAN, ..ObstacleOptions::default() }, "stiffener height"),
        (ObstacleOptions { voxel_mm: -1.0, ..ObstacleOptions::default() }, "voxel"),
        (ObstacleOptions { plane_threshold_mm: f64::INFINITY, ..ObstacleOptions::default() }, "plane threshold"),
        (ObstacleOptions { min_points: 0, ..ObstacleOptions::default() }, "min points"),
        (ObstacleOptions { merge_gap_mm: -5.0, ..ObstacleOptions::default() }, "merge gap"),
    ] {
        let err = detect_obstacles(&cloud, &options).unwrap_err();
        assert!(err.to_string().contains(name), "{err}");
    }
}
