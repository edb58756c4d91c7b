//! What the source's normals do for point-to-plane ICP.
//!
//! A curved surface: two samplings of one cylinder, interleaved, in the
//! same frame (the truth is the identity). Along the target's normal a source point between two
//! target points sits `R (1 − cos(Δθ / 2))` inside the tangent plane, always on the same side,
//! so plain point-to-plane pushes the source off the truth; along the mean of both normals
//! (symmetric point-to-plane) two points of one circle have a zero residual.
//!
//! A crease: the source saw a face the target did not; its points near the edge find the
//! target's other face within the correspondence distance, unless the normals' angle refuses
//! them.

use nalgebra::{Isometry3, Vector3};
use swath_cloud::PointCloud;
use swath_register::{icp, Error, IcpOptions, WeakDirections};

/// Radius of the cylinder (axis along y through the origin), mm.
const RADIUS_MM: f64 = 20.0;

/// Points on the arc θ ∈ ±40° about +z, every 0.5 mm along it and along the axis (y ∈ ±20 mm),
/// shifted by half a step in both when `shifted`; radial normals, sensor 300 mm above.
fn cylinder(shifted: bool) -> PointCloud {
    let step_rad = 0.5 / RADIUS_MM;
    let offset = if shifted { 0.5 } else { 0.0 };
    let (mut positions, mut normals) = (Vec::new(), Vec::new());
    for k in -56..56 {
        let theta = (f64::from(k) + offset) * step_rad;
        for j in -40..40 {
            let y = (f64::from(j) + offset) * 0.5;
            let n = Vector3::new(theta.sin(), 0.0, theta.cos());
            let p = n * RADIUS_MM + Vector3::new(0.0, y, 0.0);
            positions.push([p.x as f32, p.y as f32, p.z as f32]);
            normals.push([n.x as f32, n.y as f32, n.z as f32]);
        }
    }
    let mut cloud = PointCloud::from_positions(positions);
    cloud.sensor_position = Some(vec![[0.0, 0.0, 300.0]; cloud.len()]);
    cloud.normals = Some(normals);
    cloud
}

#[test]
fn symmetric_point_to_plane_leaves_a_cylinder_where_it_is() {
    let (source, target) = (cylinder(true), cylinder(false));
    // The axis direction is free on a cylinder: solve the rest.
    let options = IcpOptions { weak_directions: WeakDirections::Constrain, ..IcpOptions::default() };
    let plain = icp(&source, &target, &Isometry3::identity(), &options).expect("plain");
    let symmetric = icp(&source, &target, &Isometry3::identity(), &IcpOptions { symmetric_normals: true, ..options }).expect("symmetric");
    // The tangent-plane gap: R (1 − cos(Δθ / 2)) = 20 · (1 − cos 0.0125) ≈ 0.0016 mm.
    let gap = RADIUS_MM * (1.0 - (0.25 / RADIUS_MM).cos());
    let off = plain.target_from_source.translation.vector.norm();
    assert!(off > 0.5 * gap, "plain point-to-plane moved the source {off} mm (gap {gap} mm)");
    let off = symmetric.target_from_source.translation.vector.norm();
    assert!(off < 1e-5, "symmetric point-to-plane moved it {off} mm");
    assert!(symmetric.rms_mm < 1e-5 && plain.rms_mm > 100.0 * symmetric.rms_mm, "{} vs {}", symmetric.rms_mm, plain.rms_mm);
}

/// The top face z = 0 of a box, x, y ∈ [0, 20] mm every 0.25 mm, normals +z; with `edge_face`
/// also its side x = 20, z ∈ [−10, 0), normals +x (what a sweep from the side sees).
fn top_and_side(edge_face: bool) -> PointCloud {
    let (mut positions, mut normals) = (Vec::new(), Vec::new());
    for i in 0..=80 {
        for j in 0..=80 {
            positions.push([i as f32 * 0.25, j as f32 * 0.25, 0.0]);
            normals.push([0.0, 0.0, 1.0]);
        }
    }
    if edge_face {
        for k in 1..=40 {
            for j in 0..=80 {
                positions.push([20.0, j as f32 * 0.25, -(k as f32) * 0.25]);
                normals.push([1.0, 0.0, 0.0]);
            }
        }
    }
    let mut cloud = PointCloud::from_positions(positions);
    cloud.sensor_position = Some(vec![[60.0, 10.0, 60.0]; cloud.len()]);
    cloud.normals = Some(normals);
    cloud
}

#[test]
fn the_normals_angle_refuses_pairs_across_a_crease() {
    let (source, target) = (top_and_side(true), top_and_side(false));
    let options = IcpOptions { weak_directions: WeakDirections::Constrain, max_iterations: 1, ..IcpOptions::default() };
    let checked = IcpOptions { max_normal_angle_rad: Some(30f64.to_radians()), ..options };
    // One step from the truth, which it should not leave.
    let (plain, refused) = (
        icp(&source, &target, &Isometry3::identity(), &options),
        icp(&source, &target, &Isometry3::identity(), &checked).expect("registered"),
    );
    // The side's first 4 rows (z ≥ −1 mm) lie within 1 mm of the top face's edge: 4 × 81 pairs.
    let top = 81 * 81;
    assert_eq!(refused.correspondences, top, "only the top face matches");
    assert!(refused.rms_mm < 1e-9 && refused.target_from_source.translation.vector.norm() < 1e-9, "{refused:?}");
    // Without the check the side's points match the top face and pull the source off the truth
    // (measured: a first step of 0.0047 mm / 0.080°, RMS 0.145 mm).
    match plain {
        Err(Error::NotConverged { last_step_rad, rms_mm, .. }) => {
            assert!(last_step_rad > 1e-4 && rms_mm > 0.05, "{last_step_rad} {rms_mm}")
        }
        other => panic!("the side's points should have pulled it: {other:?}"),
    }
}
