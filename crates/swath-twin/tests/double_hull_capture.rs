//! The shared double-hull capture: the LiDAR at the nominal position (the cell's centre,
//! 800 mm above the floor), its scan plane across the block at the start, the points mapped
//! through the true poses, and truth boxes that match the scene where a part is fully seen.

#![allow(clippy::unwrap_used)] // test scaffolding

use swath_geom::{Point3, Vector3};
use swath_twin::{double_hull_cloud, NOMINAL_LIDAR_MM};

#[test]
fn the_capture_stands_at_the_nominal_position_and_its_truth_matches_the_scene() {
    let capture = double_hull_cloud(0.0, 1).unwrap();
    let first = capture.recording.true_base_from_sensor[0];
    assert!((first.translation.vector - Vector3::from(NOMINAL_LIDAR_MM)).norm() < 1e-9);
    assert_eq!(NOMINAL_LIDAR_MM, [0.0, 0.0, 800.0]);
    // The scan plane (sensor x–z) is vertical and across the block (no x component) at the start.
    for axis in [Vector3::x(), Vector3::z()] {
        assert!((first.rotation * axis).x.abs() < 1e-9, "{:?}", first.rotation * axis);
    }
    let cloud = &capture.cloud;
    let sensors = cloud.sensor_position.as_ref().unwrap();
    assert!(sensors.iter().all(|s| (Vector3::new(s[0] as f64, s[1] as f64, s[2] as f64) - Vector3::from(NOMINAL_LIDAR_MM)).norm() < 1e-3));
    assert_eq!(cloud.grid.map(|g| g.rows), Some(capture.recording.profiles.len()));
    // A point is its scan's (x, 0, z) through the scan's true pose.
    let (row, col) = (10, 375);
    let cols = cloud.grid.unwrap().cols;
    let (x, z) = (capture.recording.profiles[row].x_mm[col] as f64, capture.recording.profiles[row].z_mm[col] as f64);
    let p = capture.recording.true_base_from_sensor[row] * Point3::new(x, 0.0, z);
    let q = cloud.positions[row * cols + col];
    assert!((p - Point3::new(q[0] as f64, q[1] as f64, q[2] as f64)).norm() < 1e-2);
    // robot-b (400 × 300 × 300 at (400, 0) on the floor) is seen on every side but its bottom.
    let robot = capture.obstacles.iter().find(|o| o.name == "robot-b").unwrap();
    let want = ([200.0, -150.0, 0.0], [600.0, 150.0, 300.0]);
    for k in 0..3 {
        assert!((robot.min[k] - want.0[k]).abs() < 2.0 && (robot.max[k] - want.1[k]).abs() < 2.0, "{robot:?}");
    }
    assert_eq!(capture.obstacles.len(), 6);
}
