//! Paths and the steel-node sweep layout against independent geometry.

use approx::assert_relative_eq;
use swath_geom::{Iso3, Point3, UnitQuat, Vector3};
use swath_twin::motion::{spherical_sweeps, steel_node_sweeps, ArcOrientation, ArcPath, LinearPath, MotionProfile, Path, Trajectory};

#[test]
fn linear_path_interpolates_position_and_orientation() {
    let start = Iso3::from_parts(Vector3::new(100.0, 0.0, 50.0).into(), UnitQuat::identity());
    let end = Iso3::from_parts(Vector3::new(100.0, 300.0, 450.0).into(), UnitQuat::from_axis_angle(&Vector3::z_axis(), 0.8));
    let path = LinearPath::new(start, end).unwrap();
    assert_relative_eq!(path.length_mm(), 500.0, epsilon = 1e-12); // mm (3-4-5 triangle)
    let mid = path.pose_at(125.0);
    assert_relative_eq!(mid.translation.vector, Vector3::new(100.0, 75.0, 150.0), epsilon = 1e-12); // mm
    assert_relative_eq!(mid.rotation.angle(), 0.2, epsilon = 1e-12); // rad, a quarter of 0.8
    assert_relative_eq!(path.pose_at(-10.0), start, epsilon = 1e-12);
    assert_relative_eq!(path.pose_at(1e6), end, epsilon = 1e-12);
    assert!(LinearPath::new(start, start).is_err());
}

#[test]
fn arc_through_three_points_stays_on_its_circle() {
    // A circle of radius 200 mm about (100, 50, 20) in a plane tilted 30° about X.
    let center = Vector3::new(100.0, 50.0, 20.0);
    let plane = UnitQuat::from_axis_angle(&Vector3::x_axis(), 30f64.to_radians());
    let on_circle = |deg: f64| center + plane * Vector3::new(200.0 * deg.to_radians().cos(), 200.0 * deg.to_radians().sin(), 0.0);
    let start = Iso3::from_parts(on_circle(10.0).into(), UnitQuat::identity());
    let end_rotation = UnitQuat::from_axis_angle(&Vector3::y_axis(), 0.5);
    let end = Iso3::from_parts(on_circle(130.0).into(), end_rotation);
    let arc = ArcPath::new(start, on_circle(70.0).into(), end, ArcOrientation::Interpolate).unwrap();
    assert_relative_eq!(arc.center().coords, center, epsilon = 1e-9); // mm
    assert_relative_eq!(arc.radius_mm(), 200.0, epsilon = 1e-9); // mm
    assert_relative_eq!(arc.length_mm(), 200.0 * 120f64.to_radians(), epsilon = 1e-9); // mm
    for k in 0..=10 {
        let s = arc.length_mm() * k as f64 / 10.0;
        let p = arc.pose_at(s).translation.vector;
        assert_relative_eq!(p, on_circle(10.0 + 12.0 * k as f64), epsilon = 1e-9);
        // mm
    }
    assert_relative_eq!(arc.pose_at(arc.length_mm() / 2.0).rotation.angle(), 0.25, epsilon = 1e-12); // rad
    let fixed = ArcPath::new(start, on_circle(70.0).into(), end, ArcOrientation::Fixed).unwrap();
    assert_relative_eq!(fixed.pose_at(arc.length_mm()).rotation.angle(), 0.0, epsilon = 1e-12);
    // The via point decides the way round: through 250° the arc is the long one (240°).
    let long = ArcPath::new(start, on_circle(250.0).into(), end, ArcOrientation::Fixed).unwrap();
    assert_relative_eq!(long.length_mm(), 200.0 * 240f64.to_radians(), epsilon = 1e-9);
    assert!(
        ArcPath::new(Iso3::identity(), Point3::new(150.0, 0.0, 0.0), Iso3::translation(300.0, 0.0, 0.0), ArcOrientation::Fixed).is_err()
    );
}

#[test]
fn steel_node_sweeps_keep_the_standoff_and_cross_the_line() {
    let center = Point3::new(800.0, 0.0, 150.0);
    let sweeps = steel_node_sweeps(center).unwrap();
    assert_eq!(sweeps.len(), 6);
    let angles = [(-40.0f64, -20.0f64), (-40.0, 20.0), (0.0, -20.0), (0.0, 20.0), (40.0, -20.0), (40.0, 20.0)];
    for (path, (phi, theta)) in sweeps.iter().zip(angles) {
        assert_relative_eq!(path.length_mm(), 150.0, epsilon = 1e-9); // mm
        let mid = path.pose_at(75.0);
        let z_axis = mid.rotation * Vector3::z();
        let to_center = center.coords - mid.translation.vector;
        // The centre is on the sensor's Z axis at exactly 380 mm.
        assert_relative_eq!(to_center, z_axis * 380.0, epsilon = 1e-9); // mm
                                                                        // View direction from an independent formula: (sin φ cos θ, −sin θ, cos φ cos θ).
        let (p, t) = (phi.to_radians(), theta.to_radians());
        let d = Vector3::new(p.sin() * t.cos(), -t.sin(), p.cos() * t.cos());
        assert_relative_eq!(-z_axis, d, epsilon = 1e-12);
        // The pass runs perpendicular to the laser line (X) and to the measuring axis (Z).
        let travel = (path.pose_at(150.0).translation.vector - path.pose_at(0.0).translation.vector).normalize();
        let x_axis = mid.rotation * Vector3::x();
        assert!(travel.dot(&x_axis).abs() < 1e-12 && travel.dot(&z_axis).abs() < 1e-12);
        // Ends are sqrt(380² + 75²) from the centre.
        let end_distance = (center.coords - path.pose_at(0.0).translation.vector).norm();
        assert_relative_eq!(end_distance, (380.0f64.powi(2) + 75.0f64.powi(2)).sqrt(), epsilon = 1e-9);
    }
    assert!(spherical_sweeps(center, -1.0, &[0.0], &[0.0], 100.0).is_err());
    assert!(spherical_sweeps(center, 380.0, &[95.0], &[0.0], 100.0).is_err());
}

#[test]
fn trajectory_holds_the_end_poses_outside_the_move() {
    let start = Iso3::translation(0.0, 0.0, 0.0);
    let end = Iso3::translation(0.0, 50.0, 0.0);
    let path = LinearPath::new(start, end).unwrap();
    let trajectory = Trajectory { path: &path, motion: MotionProfile::constant(25.0), start_time_nanos: 1_000_000_000 };
    assert_eq!(trajectory.end_time_nanos(), 3_000_000_000);
    assert_relative_eq!(trajectory.pose_at_nanos(0), start, epsilon = 1e-12);
    assert_relative_eq!(trajectory.pose_at_nanos(2_000_000_000).translation.vector.y, 25.0, epsilon = 1e-9); // mm
    assert_relative_eq!(trajectory.pose_at_nanos(9_000_000_000), end, epsilon = 1e-12);
    assert!(MotionProfile::constant(0.0).validate().is_err());
    assert!(MotionProfile { speed_mm_s: 10.0, accel_mm_s2: -1.0 }.validate().is_err());
}
