//! Empty, tiny and NaN-laden clouds and bad options get clear errors, never a panic.

use swath_cloud::PointCloud;
use swath_shapes::{detect_shapes, Error, Model, Params, ShapeOptions};

fn plane_cloud(n: usize) -> PointCloud {
    PointCloud::from_positions((0..n).map(|k| [(k % 30) as f32, (k / 30) as f32, 5.0]).collect())
}

#[test]
fn empty_and_tiny_clouds_are_too_few_points() {
    let options = ShapeOptions::default();
    for n in [0, 3, 50] {
        let err = detect_shapes(&plane_cloud(n), &options).unwrap_err();
        assert!(matches!(err, Error::TooFewPoints { .. }), "{err}");
        assert!(err.to_string().contains("finite points"), "{err}");
    }
}

#[test]
fn nan_points_are_skipped_and_an_all_nan_cloud_is_refused() {
    let mut cloud = plane_cloud(900);
    for k in (0..900).step_by(3) {
        cloud.positions[k] = [f32::NAN; 3];
    }
    let shapes = detect_shapes(&cloud, &ShapeOptions { threshold_mm: 0.01, ..ShapeOptions::default() }).unwrap();
    assert_eq!(shapes[0].inliers.len(), 600);
    let Params::Plane { normal, d } = shapes[0].params else { panic!() };
    assert!((normal.z - 1.0).abs() < 1e-9 && (d + 5.0).abs() < 1e-6, "normal toward +z by default: {normal:?} {d}");
    let all_nan = PointCloud::from_positions(vec![[f32::NAN; 3]; 500]);
    assert!(matches!(detect_shapes(&all_nan, &ShapeOptions::default()), Err(Error::TooFewPoints { finite: 0, .. })));
}

#[test]
fn bad_options_are_named() {
    let cloud = plane_cloud(900);
    let cases = [
        ShapeOptions { threshold_mm: 0.0, ..ShapeOptions::default() },
        ShapeOptions { threshold_mm: f64::NAN, ..ShapeOptions::default() },
        ShapeOptions { max_shapes: 0, ..ShapeOptions::default() },
        ShapeOptions { min_inliers: 2, ..ShapeOptions::default() },
        ShapeOptions { confidence: 1.0, ..ShapeOptions::default() },
        ShapeOptions { viewpoint: Some([0.0, f64::INFINITY, 0.0]), ..ShapeOptions::default() },
        ShapeOptions { model: Model::Cylinder, normal_neighbours: 2, ..ShapeOptions::default() },
    ];
    for options in cases {
        let err = detect_shapes(&cloud, &options).unwrap_err();
        assert!(matches!(err, Error::BadParameter { .. }), "{err}");
    }
    assert!("cone".parse::<Model>().unwrap_err().contains("plane, cylinder or sphere"));
}

#[test]
fn a_flat_cloud_holds_no_sphere_and_the_search_ends_cleanly() {
    let options = ShapeOptions { model: Model::Sphere, threshold_mm: 0.01, max_radius_mm: 10.0, ..ShapeOptions::default() };
    let shapes = detect_shapes(&plane_cloud(900), &options).unwrap();
    assert!(shapes.is_empty(), "{} spheres in a plane", shapes.len());
}
