//! Oriented crop box against a hand-rotated truth.

use nalgebra::{Translation3, UnitQuaternion, Vector3};
use swath_cloud::{Grid, PointCloud};
use swath_filter::{crop, crop_mask, Error, OrientedBox};
use swath_geom::Iso3;

/// A box of half extents (10, 5, 2) mm at (100, 50, 0), turned 30° about z.
fn turned_box() -> OrientedBox {
    let cloud_from_box =
        Iso3::from_parts(Translation3::new(100.0, 50.0, 0.0), UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 30f64.to_radians()));
    OrientedBox { cloud_from_box, half_extents_mm: [10.0, 5.0, 2.0] }
}

/// Box-frame point (u, v, w) in the cloud's frame, rotated by hand: x = cx + u·cos − v·sin …
fn place(u: f64, v: f64, w: f64) -> [f32; 3] {
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    [(100.0 + u * c - v * s) as f32, (50.0 + u * s + v * c) as f32, w as f32]
}

#[test]
fn a_rotated_box_keeps_exactly_the_points_inside() {
    let mut positions = Vec::new();
    let mut truth = Vec::new();
    for i in -12..=12 {
        for j in -7..=7 {
            for k in -3..=3 {
                // Steps avoid the faces (±10, ±5, ±2 are never hit exactly).
                let (u, v, w) = (f64::from(i) * 0.97, f64::from(j) * 0.93, f64::from(k) * 0.71);
                positions.push(place(u, v, w));
                truth.push(u.abs() <= 10.0 && v.abs() <= 5.0 && w.abs() <= 2.0);
            }
        }
    }
    positions.push([f32::NAN; 3]);
    truth.push(false);
    let cloud = PointCloud::from_positions(positions);
    let mask = crop_mask(&cloud, &turned_box()).expect("crop");
    assert_eq!(mask, truth);
    assert_eq!(crop(&cloud, &turned_box()).expect("crop").len(), truth.iter().filter(|&&t| t).count());
    // The same points against an unturned box disagree somewhere: the rotation matters.
    let mut unturned = turned_box();
    unturned.cloud_from_box.rotation = UnitQuaternion::identity();
    assert_ne!(crop_mask(&cloud, &unturned).expect("crop"), truth);
}

#[test]
fn an_organised_cloud_keeps_its_grid() {
    let positions = vec![place(0.0, 0.0, 0.0), place(20.0, 0.0, 0.0), place(1.0, 1.0, 1.0), place(0.0, 6.0, 0.0)];
    let cloud =
        PointCloud { grid: Some(Grid { rows: 2, cols: 2 }), intensity: Some(vec![1, 2, 3, 4]), ..PointCloud::from_positions(positions) };
    let out = crop(&cloud, &turned_box()).expect("crop");
    assert_eq!((out.grid, out.valid_count(), out.intensity.clone()), (cloud.grid, 2, cloud.intensity.clone()));
    assert!(out.is_valid(0) && !out.is_valid(1) && out.is_valid(2) && !out.is_valid(3));
}

#[test]
fn bad_boxes_and_empty_clouds_are_refused() {
    let cloud = PointCloud::from_positions(vec![[0.0; 3]]);
    for h in [[0.0, 1.0, 1.0], [1.0, -1.0, 1.0], [1.0, 1.0, f64::NAN]] {
        let b = OrientedBox { half_extents_mm: h, ..turned_box() };
        assert!(matches!(crop_mask(&cloud, &b), Err(Error::InvalidParameter { .. })));
    }
    let mut b = turned_box();
    b.cloud_from_box.translation.x = f64::NAN;
    assert!(matches!(crop_mask(&cloud, &b), Err(Error::InvalidParameter { .. })));
    assert!(matches!(crop_mask(&PointCloud::default(), &turned_box()), Err(Error::EmptyCloud { .. })));
}
