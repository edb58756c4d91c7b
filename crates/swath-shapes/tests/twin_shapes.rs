//! Shapes on the twin's scenes against their true dimensions (issue 10 item 2: radii within
//! 0.05 mm, axes within 0.05°).

mod common;

use common::scan;
use swath_geom::Vector3;
use swath_shapes::{detect_shapes, Model, Params, ShapeOptions};
use swath_twin::scenes::{nde_plate, sphere, steel_node};

fn angle_deg(a: &Vector3, b: &Vector3) -> f64 {
    a.normalize().dot(&b.normalize()).clamp(-1.0, 1.0).acos().to_degrees()
}

#[test]
fn the_reference_sphere_is_found_with_its_radius_and_centre() {
    let scene = sphere::build().unwrap();
    let cloud = scan(&scene, sphere::CENTER_MM, &[-30.0, 30.0], &[0.0], 100.0, 120, 8);
    let options = ShapeOptions { model: Model::Sphere, threshold_mm: 0.1, max_radius_mm: 200.0, ..ShapeOptions::default() };
    let shapes = detect_shapes(&cloud, &options).unwrap();
    let Params::Sphere { center, radius } = shapes[0].params else { panic!("not a sphere") };
    let truth = Vector3::from(sphere::CENTER_MM);
    let (dr, dc) = (radius - sphere::RADIUS_MM, (center - truth).norm());
    println!("sphere: radius error {dr:.4} mm, centre error {dc:.4} mm, {} inliers, rms {:.4}", shapes[0].inliers.len(), shapes[0].rms_mm);
    assert!(dr.abs() < 0.01, "radius error {dr} mm (measured −0.002; issue: 0.05)");
    assert!(dc < 0.01, "centre error {dc} mm (measured 0.0003)");
}

#[test]
fn the_steel_nodes_round_tube_is_found_as_a_cylinder() {
    let scene = steel_node::build().unwrap();
    // Two passes looking at the tube from either side of its lean (+y) plane.
    let cloud = scan(&scene, [800.0, 110.0, 240.0], &[-35.0, 35.0], &[-15.0], 120.0, 150, 4);
    let options =
        ShapeOptions { model: Model::Cylinder, threshold_mm: 0.1, max_radius_mm: 100.0, max_shapes: 1, ..ShapeOptions::default() };
    let started = std::time::Instant::now();
    let shapes = detect_shapes(&cloud, &options).unwrap();
    println!("cylinder on {} points (normals estimated): {:.3} s", cloud.len(), started.elapsed().as_secs_f64());
    let Params::Cylinder { axis_point, axis_dir, radius } = shapes[0].params else { panic!("not a cylinder") };
    let lean = steel_node::RO_LEAN_RAD;
    let true_dir = Vector3::new(0.0, lean.sin(), lean.cos());
    let true_point = Vector3::new(800.0, 60.0, 190.0);
    let dr = radius - 0.5 * steel_node::RO_MM[0];
    let da = angle_deg(&axis_dir, &true_dir);
    let off = (axis_point - true_point).cross(&true_dir).norm();
    println!("tube: radius error {dr:.4} mm, axis {da:.4}°, axis offset {off:.4} mm, {} inliers", shapes[0].inliers.len());
    assert!(dr.abs() < 0.02, "radius error {dr} mm (measured −0.008 — the 96-gon; issue: 0.05)");
    assert!(da < 0.01, "axis error {da}° (measured 0.0002°; issue: 0.05°)");
    assert!(off < 0.01, "axis offset {off} mm");
    assert!(axis_dir.z > 0.0, "axis turned up (+z viewpoint convention)");
}

#[test]
fn the_nde_plates_top_face_is_found_with_its_normal_toward_the_sensor() {
    let scene = nde_plate::build().unwrap();
    let cloud = scan(&scene, [800.0, 0.0, 10.0], &[0.0], &[0.0], 150.0, 100, 8);
    let options = ShapeOptions { model: Model::Plane, threshold_mm: 0.1, ..ShapeOptions::default() };
    let shapes = detect_shapes(&cloud, &options).unwrap();
    let Params::Plane { normal, d } = shapes[0].params else { panic!("not a plane") };
    let da = angle_deg(&normal, &Vector3::z());
    println!("plate: normal {da:.5}°, d {d:.4} mm (true −10), {} inliers", shapes[0].inliers.len());
    assert!(da < 0.01, "normal error {da}° (measured 0.0001°; issue: 0.05°)");
    assert!((d + nde_plate::THICKNESS_MM).abs() < 0.01, "offset {d} mm");
}

#[test]
fn several_planes_of_the_steel_node_come_largest_first_with_normals_toward_the_sensors() {
    let scene = steel_node::build().unwrap();
    let cloud = scan(&scene, [800.0, 0.0, 190.0], &[0.0], &[20.0], 150.0, 60, 8);
    let options = ShapeOptions { model: Model::Plane, threshold_mm: 0.1, max_shapes: 3, ..ShapeOptions::default() };
    let shapes = detect_shapes(&cloud, &options).unwrap();
    assert!(shapes.len() >= 2);
    assert!(shapes.windows(2).all(|w| w[0].inliers.len() >= w[1].inliers.len()));
    // The largest is the top flange z = 190, seen from above: normal +z, d = −190.
    let Params::Plane { normal, d } = shapes[0].params else { panic!("not a plane") };
    assert!(angle_deg(&normal, &Vector3::z()) < 0.01 && (d + 190.0).abs() < 0.01, "flange: {normal:?} {d}");
    let e = (&shapes[0].extent_min, &shapes[0].extent_max);
    assert!(e.1[0] - e.0[0] > 100.0 && (e.1[2] - e.0[2]) < 0.2, "extent {e:?}");
}
