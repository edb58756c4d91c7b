//! Conveyor (encoder) and rotary-stage modes against analytic geometry.

use nalgebra::{Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use swath_acquire::{build_cloud_encoder, build_cloud_rotary, unwrap_counts, EncoderConfig, RotaryConfig};
use swath_cloud::Profile;
use swath_geom::Iso3;

fn rotation_from_columns(x: Vector3<f64>, y: Vector3<f64>, z: Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z])))
}

#[test]
fn encoder_counter_unwraps_across_u32_overflow() {
    let counts = [u32::MAX - 2, u32::MAX, 1, 4, 2, u32::MAX - 1];
    assert_eq!(unwrap_counts(&counts), vec![0, 2, 4, 7, 5, 1]);
}

#[test]
fn conveyor_ramp_is_reconstructed_in_the_belt_frame_across_a_counter_wrap() {
    // A ramp z = 0.2·x (belt frame) rides along base +X; the sensor looks down from 400 mm at x = 0,
    // its line along base Y. Sensor axes: X → base Y, Z → base −Z (Y → base X).
    let base_from_sensor =
        Iso3::from_parts(Translation3::new(0.0, 0.0, 400.0), rotation_from_columns(Vector3::y(), Vector3::x(), -Vector3::z()));
    let counts_per_mm = 25.0;
    let slope = 0.2;
    let start = u32::MAX - 1000; // wraps after 40 mm of travel
    let (mut profiles, mut counts) = (Vec::new(), Vec::new());
    for i in 0..60u64 {
        let travel_mm = i as f64 * 2.0; // 2 mm = 50 counts per profile
        let count = start.wrapping_add((travel_mm * counts_per_mm) as u32);
        // Under the sensor (base x = 0) is belt point x = −travel: height 0.2·(−travel).
        let height = slope * -travel_mm;
        let x = vec![-10.0f32, 0.0, 10.0];
        let z = vec![(400.0 - height) as f32; 3];
        profiles.push(Profile::new(i as i64 * 1_000_000, i, x, z).unwrap());
        counts.push(count);
    }
    let config = EncoderConfig {
        counts_per_mm,
        belt_direction_in_base: Vector3::new(3.0, 0.0, 0.0),
        base_from_sensor,
        with_sensor_position: false,
        scan_id: None,
    };
    let (cloud, report) = build_cloud_encoder(&profiles, &counts, &config).unwrap();
    assert_eq!(report.posed, 60);
    for (i, p) in cloud.positions.iter().enumerate() {
        let (row, col) = (i / 3, i % 3);
        let travel = row as f64 * 2.0;
        assert!((p[0] as f64 + travel).abs() < 1e-3, "row {row}: belt x {} mm, expected {}", p[0], -travel);
        assert!((p[1] as f64 - [-10.0, 0.0, 10.0][col]).abs() < 1e-3);
        assert!((p[2] as f64 - slope * p[0] as f64).abs() < 1e-3, "row {row}: off the ramp by {} mm", p[2] as f64 - slope * p[0] as f64);
    }
    assert!(build_cloud_encoder(&profiles, &counts[1..], &config).is_err());
    let zero = EncoderConfig { counts_per_mm: 0.0, ..config };
    assert!(build_cloud_encoder(&profiles, &counts, &zero).unwrap_err().to_string().contains("counts_per_mm"));
}

#[test]
fn rotary_lidar_sees_a_cylinder_around_its_axis() {
    // Stage at (500, 200, 0) turned 30° about base Z; axis = base Z. A LiDAR 50 mm up the axis,
    // scan plane vertical: sensor X → stage Z (up), sensor Z → stage X (outwards), Y → stage −Y.
    // A cylinder wall of radius 800 mm about the axis: a beam at angle α from sensor Z hits it at
    // z = 800 mm, x = 800·tan α.
    let yaw0 = 30f64.to_radians();
    let base_from_stage_zero =
        Iso3::from_parts(Translation3::new(500.0, 200.0, 0.0), UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw0));
    let stage_from_sensor =
        Iso3::from_parts(Translation3::new(0.0, 0.0, 50.0), rotation_from_columns(Vector3::z(), -Vector3::y(), Vector3::x()));
    let radius = 800.0;
    let alphas = [-0.6f64, -0.2, 0.0, 0.3, 0.7];
    let rate = 1.3; // rad/s
                    // Stage angles at 100 Hz for 6 s, reported wrapped into [0, 2π).
    let stage: Vec<(i64, f64)> = (0..=600).map(|k| (k * 10_000_000, (rate * k as f64 * 0.01).rem_euclid(std::f64::consts::TAU))).collect();
    let delta = 3_000_000; // the stage clock runs 3 ms behind: profile t takes the angle at t + 3 ms
    let profiles: Vec<Profile> = (0..230)
        .map(|i| {
            let t = 1_234_567 + i as i64 * 25_000_000;
            let x = alphas.iter().map(|a| (radius * a.tan()) as f32).collect();
            Profile::new(t, i as u64, x, vec![radius as f32; alphas.len()]).unwrap()
        })
        .collect();
    let config = RotaryConfig {
        axis_in_base: Vector3::new(0.0, 0.0, 2.0),
        base_from_stage_zero,
        stage_from_sensor,
        world_from_base: Iso3::identity(),
        time_offset_nanos: delta,
        max_gap_nanos: 50_000_000,
        with_sensor_position: false,
        scan_id: None,
    };
    let (cloud, report) = build_cloud_rotary(&profiles, &stage, &config).unwrap();
    assert_eq!(report.posed, 230);
    for (row, p) in profiles.iter().enumerate() {
        let theta = rate * (p.stamp_nanos + delta) as f64 * 1e-9;
        for (col, &alpha) in alphas.iter().enumerate() {
            let q = cloud.positions[row * alphas.len() + col];
            let (dx, dy) = (q[0] as f64 - 500.0, q[1] as f64 - 200.0);
            assert!(((dx * dx + dy * dy).sqrt() - radius).abs() < 2e-3, "row {row}: radius {}", (dx * dx + dy * dy).sqrt());
            assert!((q[2] as f64 - (50.0 + radius * alpha.tan())).abs() < 1e-3, "row {row}: height {}", q[2]);
            let azimuth_error =
                (dy.atan2(dx) - (yaw0 + theta) + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
            assert!(azimuth_error.abs() * radius < 2e-3, "row {row}: azimuth off by {azimuth_error} rad");
        }
    }
}

#[test]
fn rotary_rows_outside_the_stage_stream_are_flagged() {
    let stage = [(0i64, 0.0f64), (10, 0.1), (200, 0.2)];
    let profiles: Vec<Profile> = [5i64, 100, 300].iter().map(|&t| Profile::new(t, 0, vec![0.0], vec![1.0]).unwrap()).collect();
    let config = RotaryConfig {
        axis_in_base: Vector3::z(),
        base_from_stage_zero: Iso3::identity(),
        stage_from_sensor: Iso3::identity(),
        world_from_base: Iso3::identity(),
        time_offset_nanos: 0,
        max_gap_nanos: 100,
        with_sensor_position: false,
        scan_id: None,
    };
    let (cloud, report) = build_cloud_rotary(&profiles, &stage, &config).unwrap();
    assert_eq!(report.unposed.iter().map(|u| u.row).collect::<Vec<_>>(), vec![1, 2]);
    assert!(report.unposed[0].reason.contains("190 ns gap"), "{}", report.unposed[0].reason);
    assert!(report.unposed[1].reason.contains("outside"), "{}", report.unposed[1].reason);
    assert!(cloud.is_valid(0) && !cloud.is_valid(1) && !cloud.is_valid(2));
    let unsorted = [(10i64, 0.0f64), (5, 0.1)];
    assert!(build_cloud_rotary(&profiles, &unsorted, &config).unwrap_err().to_string().contains("increase"));
}
