//! Conveyor and rotary-stage captures against analytic geometry.

mod sensor_util;

use approx::assert_relative_eq;
use sensor_util::{aabox, boxes};
use std::f64::consts::PI;
use swath_geom::{Iso3, Point3, UnitQuat, Vector3};
use swath_mesh::Raycaster;
use swath_twin::conveyor::{simulate_conveyor, ConveyorModel, ConveyorSweepConfig};
use swath_twin::lidar::LidarModel;
use swath_twin::profiler::ProfilerModel;
use swath_twin::rotary::{simulate_rotary, vertical_scan_mount, RotaryStage, RotarySweepConfig};
use swath_twin::scanner::Surface;
use swath_twin::sweep::Stamping;

/// Sensor at (100, 0, 400) looking down with its laser line along base Y (across the belt):
/// sensor X = base Y, sensor Y = base X, sensor Z = base −Z.
fn across_the_belt() -> Iso3 {
    let m = nalgebra::Matrix3::from_columns(&[Vector3::y(), Vector3::x(), -Vector3::z()]);
    let rotation = UnitQuat::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(m));
    Iso3::from_parts(Vector3::new(100.0, 0.0, 400.0).into(), rotation)
}

#[test]
fn conveyor_moves_the_block_under_the_sensor_and_counts_wrap() {
    // Belt top z = 0; a block x ∈ [20, 60], y ∈ [−50, 50], 30 mm high, moving along +X.
    let mesh = boxes(&[([-500.0, -200.0, -5.0], [500.0, 200.0, 0.0]), ([20.0, -50.0, 0.0], [60.0, 50.0, 30.0])]);
    let raycaster = Raycaster::new(&mesh).unwrap();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let profiler = ProfilerModel { samples: 65, range_noise_mm: 0.0, ..ProfilerModel::lj_x8400() };
    let conveyor = ConveyorModel { speed_mm_s: 200.0, counts_per_mm: 100.0, encoder_start: u32::MAX - 5_000 };
    let config = ConveyorSweepConfig {
        conveyor,
        base_from_sensor: across_the_belt(),
        length_mm: 120.0,
        trigger_counts: 100,
        profile_stamping: Stamping::SensorClock,
        start_time_nanos: 0,
        seed: 1,
    };
    let rec = simulate_conveyor(&surface, &profiler, &config).unwrap();
    assert_eq!(rec.profiles.len(), 121); // one per mm over 120 mm
    let camera_shift = 30.0 * (380.0 * 25f64.to_radians().tan()) / 400.0; // shadow length at the block top, mm
    for (k, profile) in rec.profiles.iter().enumerate() {
        assert_eq!(rec.encoder_counts[k], (u32::MAX - 5_000).wrapping_add(100 * k as u32));
        assert_relative_eq!(conveyor.travel_mm(rec.encoder_counts[0], rec.encoder_counts[k]), k as f64, epsilon = 1e-12);
        assert_eq!(rec.true_exposure_nanos[k], k as i64 * 5_000_000); // 1 mm at 200 mm/s
                                                                      // The line sits at scene x = 100 − k; centre sample 32 looks straight down.
        let x_line = 100.0 - k as f64;
        let z = profile.z_mm[32];
        if x_line > 20.5 && x_line < 59.5 {
            assert!((z - 370.0).abs() < 1e-4, "profile {k}: block top expected, z = {z}");
        } else if x_line > 60.5 && x_line < 60.0 + camera_shift - 0.5 {
            assert!(z.is_nan(), "profile {k}: in the block's camera shadow, z = {z}");
        } else if x_line < 19.5 || x_line > 60.0 + camera_shift + 0.5 {
            assert!((z - 400.0).abs() < 1e-4, "profile {k}: belt expected, z = {z}");
        }
    }
    assert!(rec.encoder_counts[120] < rec.encoder_counts[0], "the counter wrapped");
    let bad = ConveyorSweepConfig { trigger_counts: 0, ..config.clone() };
    assert!(simulate_conveyor(&surface, &profiler, &bad).is_err());
    let too_fast = ConveyorSweepConfig { trigger_counts: 1, ..config }; // 0.01 mm at 200 mm/s = 20 kHz
    assert!(simulate_conveyor(&surface, &profiler, &too_fast).is_err());
}

#[test]
fn vertical_mount_puts_the_scan_plane_through_the_axis() {
    let mount = vertical_scan_mount(250.0);
    assert_relative_eq!(mount * Vector3::z(), Vector3::x(), epsilon = 1e-12);
    assert_relative_eq!(mount * Vector3::x(), Vector3::z(), epsilon = 1e-12);
    assert_relative_eq!(mount.translation.vector, Vector3::new(0.0, 0.0, 250.0), epsilon = 1e-12);
}

#[test]
fn rotary_lidar_points_land_on_the_room_walls() {
    let (lo, hi) = ([-1200.0, -1600.0, -800.0], [1200.0, 1600.0, 800.0]);
    let raycaster = Raycaster::new(&aabox(lo, hi)).unwrap();
    let surface = Surface::uniform(&raycaster, 0.6).unwrap();
    let lidar = LidarModel { range_noise_mm: 0.0, ..LidarModel::hokuyo_uhg08lx() };
    let stage = RotaryStage {
        base_from_stage_zero: Iso3::translation(100.0, -50.0, -300.0),
        speed_rad_s: PI,
        start_angle_rad: 0.2,
        encoder_counts_per_rev: 3600,
    };
    let config = RotarySweepConfig {
        stage,
        stage_from_sensor: vertical_scan_mount(300.0),
        sweep_rad: PI,
        profile_stamping: Stamping::SensorClock,
        start_time_nanos: 0,
        seed: 2,
    };
    let rec = simulate_rotary(&surface, &lidar, &config).unwrap();
    assert_eq!(rec.profiles.len(), 15); // 1 s at 1/67 ms = 14.9 Hz, both ends included
    let step = 2.0 * PI / 3600.0;
    for k in 0..rec.profiles.len() {
        let t_s = k as f64 * 0.067;
        assert_eq!(rec.true_exposure_nanos[k], k as i64 * 67_000_000);
        assert_relative_eq!(rec.true_stage_angle_rad[k], 0.2 + PI * t_s, epsilon = 1e-9); // rad
        let reported = rec.stage_angle_rad[k];
        assert!((reported - rec.true_stage_angle_rad[k]).abs() <= step / 2.0 + 1e-12);
        assert_relative_eq!((reported / step).round() * step, reported, epsilon = 1e-12);
        // The sensor sits on the axis, 300 mm above the stage origin.
        assert_relative_eq!(rec.true_base_from_sensor[k].translation.vector, Vector3::new(100.0, -50.0, 0.0), epsilon = 1e-9);
        let profile = &rec.profiles[k];
        assert!(profile.valid_count() > 700);
        for i in (0..profile.len()).filter(|&i| profile.is_valid(i)) {
            let p = rec.true_base_from_sensor[k] * Point3::new(profile.x_mm[i] as f64, 0.0, profile.z_mm[i] as f64);
            let to_wall = (0..3).map(|a| (p[a] - lo[a]).abs().min((p[a] - hi[a]).abs())).fold(f64::INFINITY, f64::min);
            assert!(to_wall < 1e-3, "scan {k} beam {i}: {to_wall} mm from the nearest wall");
            // mm
        }
    }
}
