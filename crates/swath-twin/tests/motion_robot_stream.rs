//! The robot pose stream: rate, the stamp sign convention, jitter, drops, noise, KUKA angles.

use approx::assert_relative_eq;
use swath_geom::{Iso3, UnitQuat, Vector3};
use swath_twin::robot::{PoseSample, RobotStreamModel};

/// A robot moving along +X at 200 mm/s from x = 0 at τ = 0 (pose = τ-proportional translation).
fn moving(tau_nanos: i64) -> Iso3 {
    let rotation = UnitQuat::from_axis_angle(&Vector3::z_axis(), 0.3);
    Iso3::from_parts(Vector3::new(200.0 * tau_nanos as f64 * 1e-9, 10.0, 500.0).into(), rotation)
}

/// Linear interpolation of the stream's X at `stamp` (the consumer's lookup).
fn x_at_stamp(poses: &[PoseSample], stamp: i64) -> f64 {
    let k = poses.partition_point(|p| p.stamp_nanos <= stamp);
    let (a, b) = (&poses[k - 1], &poses[k]);
    let f = (stamp - a.stamp_nanos) as f64 / (b.stamp_nanos - a.stamp_nanos) as f64;
    a.base_from_tcp.translation.x + f * (b.base_from_tcp.translation.x - a.base_from_tcp.translation.x)
}

#[test]
fn stamps_follow_the_sign_convention() {
    let model = RobotStreamModel { latency_nanos: 7_000_000, clock_offset_nanos: 3_000_000, ..Default::default() };
    let delta = 10_000_000;
    assert_eq!(model.offset_nanos(), delta);
    let poses = model.stream(moving, 0, 1_000_000_000, 1).unwrap();
    assert_eq!(poses.len(), 51); // 50 Hz over 1 s, both ends included
    for (k, p) in poses.iter().enumerate() {
        let tau = k as i64 * 20_000_000;
        // The pose describing the robot at true time τ is stamped τ + latency + clock offset.
        assert_eq!(p.stamp_nanos, tau + delta);
        assert_relative_eq!(p.base_from_tcp.translation.x, 200.0 * tau as f64 * 1e-9, epsilon = 1e-9);
        // mm
    }
    // So a profile exposed at true t must look the stream up at t + δ to get the true pose.
    for t in [123_456_789i64, 500_000_000, 977_000_001] {
        assert_relative_eq!(x_at_stamp(&poses, t + delta), 200.0 * t as f64 * 1e-9, epsilon = 1e-6); // mm
        assert!((x_at_stamp(&poses, t) - 200.0 * t as f64 * 1e-9).abs() > 1.9); // 10 ms at 200 mm/s = 2 mm
    }
}

#[test]
fn jitter_has_its_sigma_and_never_reorders() {
    let model = RobotStreamModel { rate_hz: 250.0, jitter_nanos: 200_000.0, ..Default::default() };
    let poses = model.stream(moving, 0, 4_000_000_000, 5).unwrap();
    assert_eq!(poses.len(), 1001);
    let errors: Vec<f64> = poses.iter().enumerate().map(|(k, p)| (p.stamp_nanos - k as i64 * 4_000_000) as f64).collect();
    let sigma = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
    assert!((sigma - 200_000.0).abs() < 20_000.0, "jitter σ {sigma} ns");
    assert!(poses.windows(2).all(|w| w[1].stamp_nanos > w[0].stamp_nanos));
}

#[test]
fn drops_and_pose_noise_have_their_rates() {
    let model =
        RobotStreamModel { rate_hz: 1000.0, drop_probability: 0.2, pose_noise_mm: 0.05, pose_noise_deg: 0.01, ..Default::default() };
    let poses = model.stream(moving, 0, 2_000_000_000, 9).unwrap();
    let kept = poses.len() as f64 / 2001.0;
    assert!((kept - 0.8).abs() < 0.04, "kept {kept}"); // 4.5σ of binomial(2001, 0.2)
    let mut sq_mm = 0.0;
    let mut sq_deg = 0.0;
    for p in &poses {
        let truth = moving(p.stamp_nanos); // no latency: stamp = τ
        sq_mm += (p.base_from_tcp.translation.vector - truth.translation.vector).norm_squared() / 3.0;
        sq_deg += (truth.rotation.inverse() * p.base_from_tcp.rotation).angle().to_degrees().powi(2) / 3.0;
    }
    let n = poses.len() as f64;
    assert!(((sq_mm / n).sqrt() - 0.05).abs() < 0.005, "position σ");
    assert!(((sq_deg / n).sqrt() - 0.01).abs() < 0.001, "orientation σ");
    let same = model.stream(moving, 0, 2_000_000_000, 9).unwrap();
    assert_eq!(poses, same);
}

#[test]
fn kuka_values_rebuild_the_reported_pose() {
    let rotation = UnitQuat::from_axis_angle(&nalgebra::Unit::new_normalize(Vector3::new(1.0, -2.0, 0.5)), 1.1);
    let pose = Iso3::from_parts(Vector3::new(812.5, -40.0, 300.0).into(), rotation);
    let poses = RobotStreamModel::default().stream(|_| pose, 0, 0, 0).unwrap();
    let [x, y, z, a, b, c] = poses[0].kuka_xyzabc;
    assert_eq!([x, y, z], [812.5, -40.0, 300.0]);
    let rebuilt = UnitQuat::from_axis_angle(&Vector3::z_axis(), a.to_radians())
        * UnitQuat::from_axis_angle(&Vector3::y_axis(), b.to_radians())
        * UnitQuat::from_axis_angle(&Vector3::x_axis(), c.to_radians());
    assert!(rebuilt.angle_to(&rotation) < 1e-12);
}

#[test]
fn bad_stream_parameters_are_errors() {
    for bad in [
        RobotStreamModel { rate_hz: f64::NAN, ..Default::default() },
        RobotStreamModel { jitter_nanos: -1.0, ..Default::default() },
        RobotStreamModel { drop_probability: 1.5, ..Default::default() },
        RobotStreamModel { pose_noise_mm: -0.1, ..Default::default() },
    ] {
        assert!(bad.stream(moving, 0, 100, 0).is_err());
    }
    assert!(RobotStreamModel::default().stream(moving, 10, 0, 0).is_err());
}
