//! Voxel downsampling against hand-computed centroids, means, modes and nearest points.

use swath_cloud::{Grid, PointCloud};
use swath_filter::{voxel_downsample, Error};

fn close(a: [f32; 3], b: [f32; 3]) -> bool {
    (0..3).all(|k| (a[k] - b[k]).abs() < 1e-5)
}

/// Two voxels of edge 1 mm (grid origin (−0.5, −0.5, −0.5): half a voxel below the minimum), one NaN point.
fn hand_made() -> PointCloud {
    let positions = vec![[0.0, 0.0, 0.0], [0.4, 0.4, 0.4], [1.0, 0.1, 0.1], [1.2, 0.3, 0.1], [f32::NAN, 0.0, 0.0], [1.4, 0.2, 0.4]];
    PointCloud {
        intensity: Some(vec![100, 200, 10, 20, 999, 40]),
        width: Some(vec![1, 2, 3, 3, 9, 4]),
        scan_id: Some(vec![7, 7, 2, 1, 0, 2]),
        row: Some(vec![0, 1, 2, 3, 4, 5]),
        col: Some(vec![10, 11, 12, 13, 14, 15]),
        sensor_position: Some(vec![
            [0.0, 0.0, 300.0],
            [0.0, 2.0, 300.0],
            [3.0, 0.0, 300.0],
            [6.0, 0.0, 300.0],
            [9e9, 9e9, 9e9],
            [9.0, 3.0, 300.0],
        ]),
        ..PointCloud::from_positions(positions)
    }
}

#[test]
fn hand_made_cloud_gives_the_centroids_means_mode_and_nearest_point() {
    let out = voxel_downsample(&hand_made(), 1.0).expect("voxel");
    assert_eq!(out.len(), 2);
    assert!(out.grid.is_none());
    // Voxel (0,0,0) first (x fastest), then (1,0,0).
    assert!(close(out.positions[0], [0.2, 0.2, 0.2]), "{:?}", out.positions);
    assert!(close(out.positions[1], [1.2, 0.2, 0.2]), "{:?}", out.positions);
    let sensors = out.sensor_position.as_ref().expect("sensors kept");
    assert!(close(sensors[0], [0.0, 1.0, 300.0]) && close(sensors[1], [6.0, 1.0, 300.0]), "{sensors:?}");
    // (10 + 20 + 40) / 3 = 23.3 → 23; (3 + 3 + 4) / 3 = 3.3 → 3; scans 2, 1, 2 → 2.
    assert_eq!(out.intensity, Some(vec![150, 23]));
    assert_eq!(out.width, Some(vec![2, 3]));
    assert_eq!(out.scan_id, Some(vec![7, 2]));
    // Nearest to (1.2, 0.2, 0.2): (1.2, 0.3, 0.1) at √0.02 (the others at √0.06, √0.08).
    // Voxel 0: both points equally near; the smaller index wins (same scan).
    assert_eq!(out.row, Some(vec![0, 3]));
    assert_eq!(out.col, Some(vec![10, 13]));
}

#[test]
fn the_grid_is_anchored_half_a_voxel_below_the_minimum_as_open3d() {
    // x = 0.3, 0.5, 0.75 with 0.5 mm voxels. Open3D's origin 0.3 − 0.25 = 0.05 groups
    // {0.3, 0.5} {0.75}; a grid anchored at the minimum 0.3 would give one voxel, one anchored at
    // the frame origin {0.3} {0.5, 0.75}.
    let cloud = PointCloud::from_positions(vec![[0.3, 0.0, 0.0], [0.5, 0.0, 0.0], [0.75, 0.0, 0.0]]);
    let out = voxel_downsample(&cloud, 0.5).expect("voxel");
    assert_eq!(out.len(), 2);
    assert!(close(out.positions[0], [0.4, 0.0, 0.0]), "{:?}", out.positions);
    assert!(close(out.positions[1], [0.75, 0.0, 0.0]), "{:?}", out.positions);
}

#[test]
fn an_organised_cloud_without_row_col_gets_them_from_its_grid() {
    // 2 × 3 grid; one NaN sample; voxel of 10 mm holds all valid points.
    let positions = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [f32::NAN; 3], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0], [2.0, 1.0, 0.0]];
    let cloud = PointCloud { grid: Some(Grid { rows: 2, cols: 3 }), ..PointCloud::from_positions(positions) };
    let out = voxel_downsample(&cloud, 10.0).expect("voxel");
    assert_eq!(out.len(), 1);
    // Centroid (0.8, 0.6, 0): nearest is (1, 1, 0) = index 4 = row 1, col 1.
    assert!(close(out.positions[0], [0.8, 0.6, 0.0]));
    assert_eq!((out.row, out.col), (Some(vec![1]), Some(vec![1])));
}

#[test]
fn named_scalars_and_normals_are_averaged() {
    let mut cloud = PointCloud::from_positions(vec![[0.0, 0.0, 0.0], [0.1, 0.0, 0.0]]);
    cloud.normals = Some(vec![[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]);
    cloud.scalars.push(swath_cloud::Scalar { name: "distance_mm".into(), values: vec![1.0, 2.0] });
    let out = voxel_downsample(&cloud, 1.0).expect("voxel");
    let h = std::f32::consts::FRAC_1_SQRT_2;
    assert!(close(out.normals.expect("normals")[0], [0.0, h, h]));
    assert_eq!(out.scalars[0].values, vec![1.5]);
}

#[test]
fn bad_input_is_refused_clearly() {
    let cloud = hand_made();
    for size in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let err = voxel_downsample(&cloud, size).expect_err("bad size");
        assert!(matches!(err, Error::InvalidParameter { name: "voxel size", .. }), "{err}");
    }
    let empty = voxel_downsample(&PointCloud::default(), 0.5).expect_err("empty");
    assert!(matches!(empty, Error::EmptyCloud { .. }), "{empty}");
    let all_nan = voxel_downsample(&PointCloud::from_positions(vec![[f32::NAN; 3]; 4]), 0.5).expect_err("all NaN");
    assert!(all_nan.to_string().contains("no finite points"), "{all_nan}");
    let huge = PointCloud::from_positions(vec![[-1e30, -1e30, -1e30], [1e30, 1e30, 1e30]]);
    assert!(matches!(voxel_downsample(&huge, 1e-6), Err(Error::GridTooLarge { .. })));
    let mut ragged = hand_made();
    ragged.intensity = Some(vec![1]);
    assert!(matches!(voxel_downsample(&ragged, 1.0), Err(Error::Cloud(_))));
}

#[test]
fn wide_keys_and_large_scan_ids_give_the_same_voxels() {
    // 10⁷ × 10⁷ cells (47-bit keys) with 16-bit scan ids, and with small ones (3 bits): the
    // same voxels either way (an older sort packed key, scan and index into 63 bits).
    let positions = vec![[0.0, 0.0, 0.0], [1e5, 1e5, 0.0], [1e5, 1e5, 0.001], [0.001, 0.0, 0.0]];
    let wide = PointCloud { scan_id: Some(vec![65_535, 1, 1, 65_535]), ..PointCloud::from_positions(positions.clone()) };
    let narrow = PointCloud { scan_id: Some(vec![4, 1, 1, 4]), ..PointCloud::from_positions(positions) };
    let (a, b) = (voxel_downsample(&wide, 0.01).expect("wide"), voxel_downsample(&narrow, 0.01).expect("narrow"));
    assert_eq!(a.positions, b.positions);
    assert_eq!(a.len(), 2);
    assert!(close(a.positions[0], [0.0005, 0.0, 0.0]) && close(a.positions[1], [1e5, 1e5, 0.0005]), "{:?}", a.positions);
    assert_eq!((a.scan_id, b.scan_id), (Some(vec![65_535, 1]), Some(vec![4, 1])));
}
