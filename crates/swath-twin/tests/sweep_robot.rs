//! Whole robot sweeps over a flat plate: timing, poses, stamps, the pose stream's coverage and
//! reproducibility, checked against the plate's analytic geometry.

mod sensor_util;

use approx::assert_relative_eq;
use sensor_util::{aabox, looking_down_at};
use swath_geom::{Iso3, Point3, Vector3};
use swath_mesh::Raycaster;
use swath_twin::motion::{LinearPath, Path};
use swath_twin::profiler::ProfilerModel;
use swath_twin::robot::RobotStreamModel;
use swath_twin::scanner::Surface;
use swath_twin::sweep::{simulate_sweep_on, Stamping, SweepConfig};

fn small_profiler() -> ProfilerModel {
    ProfilerModel { samples: 48, range_noise_mm: 0.0, ..ProfilerModel::lj_x8400() }
}

/// Plate top z = 0; a 2 mm pass along world −Y at 400 mm height (the TCP is the sensor).
fn plate_and_path() -> (Raycaster, LinearPath) {
    let raycaster = Raycaster::new(&aabox([-300.0, -300.0, -5.0], [300.0, 300.0, 0.0])).expect("plate mesh");
    let path = LinearPath::new(looking_down_at([0.0, 1.0, 400.0]), looking_down_at([0.0, -1.0, 400.0])).expect("2 mm pass");
    (raycaster, path)
}

#[test]
fn profiles_are_spaced_timed_and_posed_as_configured() {
    let (raycaster, path) = plate_and_path();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let config = SweepConfig { speed_mm_s: 50.0, profile_spacing_mm: 0.1, start_time_nanos: 1_000_000, ..Default::default() };
    let rec = simulate_sweep_on(&surface, &small_profiler(), &path, &config).unwrap();
    assert_eq!(rec.profiles.len(), 21); // 2 mm / 0.1 mm + 1
    for (k, profile) in rec.profiles.iter().enumerate() {
        // 0.1 mm at 50 mm/s = 2 ms per profile.
        assert_eq!(rec.true_exposure_nanos[k], 1_000_000 + k as i64 * 2_000_000);
        assert_eq!((profile.seq, profile.stamp_nanos), (k as u64, rec.true_exposure_nanos[k]));
        let y = 1.0 - 0.1 * k as f64;
        assert_relative_eq!(rec.true_base_from_sensor[k].translation.vector, Vector3::new(0.0, y, 400.0), epsilon = 1e-9);
        assert_eq!(profile.valid_count(), 48);
        assert!(profile.z_mm.iter().all(|&z| (z - 400.0).abs() < 1e-4)); // mm
    }
}

#[test]
fn hand_eye_and_tcp_compose_into_the_sensor_pose() {
    let (raycaster, _) = plate_and_path();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    // The TCP 330 mm above the plate, so the sensor (70 mm above it) is ~400 mm away.
    let path = LinearPath::new(looking_down_at([0.0, 1.0, 330.0]), looking_down_at([0.0, -1.0, 330.0])).unwrap();
    // Sensor 30 mm below the flange (along flange Z) and tilted 5° about Y; TCP 100 mm out.
    let flange_from_sensor =
        Iso3::from_parts(Vector3::new(0.0, 0.0, 30.0).into(), swath_geom::UnitQuat::from_axis_angle(&Vector3::y_axis(), 5f64.to_radians()));
    let flange_from_tcp = Iso3::translation(0.0, 0.0, 100.0);
    let config = SweepConfig { flange_from_sensor, flange_from_tcp, ..Default::default() };
    let rec = simulate_sweep_on(&surface, &small_profiler(), &path, &config).unwrap();
    for (k, pose) in rec.true_base_from_sensor.iter().enumerate() {
        let base_from_tcp = path.pose_at(0.1 * k as f64);
        let expected = base_from_tcp * flange_from_tcp.inverse() * flange_from_sensor;
        assert_relative_eq!(*pose, expected, epsilon = 1e-9);
        // Sensor origin: the TCP is 100 mm along its Z (down), the sensor 70 mm above the TCP.
        assert_relative_eq!(pose.translation.z, 330.0 + 70.0, epsilon = 1e-9); // mm
                                                                               // Every valid sample maps back onto the plate z = 0.
        let profile = &rec.profiles[k];
        assert_eq!(profile.valid_count(), 48);
        for i in (0..profile.len()).filter(|&i| profile.is_valid(i)) {
            let p = pose * Point3::new(profile.x_mm[i] as f64, 0.0, profile.z_mm[i] as f64);
            assert!(p.z.abs() < 1e-4, "profile {k} sample {i}: {} mm", p.z); // mm
        }
    }
}

#[test]
fn pose_stream_brackets_every_profile_and_negative_margin_does_not() {
    let (raycaster, path) = plate_and_path();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let robot = RobotStreamModel { rate_hz: 250.0, latency_nanos: 4_000_000, clock_offset_nanos: -1_000_000, ..Default::default() };
    let config = SweepConfig { speed_mm_s: 20.0, robot, ..Default::default() };
    let rec = simulate_sweep_on(&surface, &small_profiler(), &path, &config).unwrap();
    let delta = robot.offset_nanos();
    let first = rec.poses.first().unwrap().stamp_nanos;
    let last = rec.poses.last().unwrap().stamp_nanos;
    for &t in &rec.true_exposure_nanos {
        assert!(first < t + delta && t + delta < last);
    }
    // Every pose is the true TCP pose at (stamp − δ) (no jitter or noise configured).
    for p in &rec.poses {
        let tau_s = (p.stamp_nanos - delta) as f64 * 1e-9;
        let s = (tau_s * 20.0).clamp(0.0, 2.0);
        assert_relative_eq!(p.base_from_tcp, path.pose_at(s), epsilon = 1e-9);
    }
    let short = SweepConfig { pose_margin_nanos: -20_000_000, ..config };
    let rec = simulate_sweep_on(&surface, &small_profiler(), &path, &short).unwrap();
    let first = rec.poses.first().unwrap().stamp_nanos;
    let last = rec.poses.last().unwrap().stamp_nanos;
    assert!(rec.true_exposure_nanos[0] + delta < first);
    assert!(*rec.true_exposure_nanos.last().unwrap() + delta > last);
}

#[test]
fn arrival_stamps_add_latency_and_jitter() {
    let (raycaster, path) = plate_and_path();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let stamping = Stamping::Arrival { latency_nanos: 3_000_000, jitter_nanos: 0.0 };
    let rec =
        simulate_sweep_on(&surface, &small_profiler(), &path, &SweepConfig { profile_stamping: stamping, ..Default::default() }).unwrap();
    for (p, t) in rec.profiles.iter().zip(&rec.true_exposure_nanos) {
        assert_eq!(p.stamp_nanos, t + 3_000_000);
    }
    let jittery = Stamping::Arrival { latency_nanos: 3_000_000, jitter_nanos: 100_000.0 };
    let rec =
        simulate_sweep_on(&surface, &small_profiler(), &path, &SweepConfig { profile_stamping: jittery, ..Default::default() }).unwrap();
    let offsets: Vec<i64> = rec.profiles.iter().zip(&rec.true_exposure_nanos).map(|(p, t)| p.stamp_nanos - t - 3_000_000).collect();
    assert!(offsets.iter().any(|&o| o != 0) && offsets.iter().all(|o| o.abs() < 600_000));
}

#[test]
fn sweeps_reproduce_bit_for_bit_and_seeds_change_the_noise() {
    let (raycaster, path) = plate_and_path();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let noisy = ProfilerModel { samples: 256, ..ProfilerModel::lj_x8400() };
    let robot = RobotStreamModel { jitter_nanos: 50_000.0, pose_noise_mm: 0.01, ..Default::default() };
    let config = SweepConfig { robot, seed: 21, ..Default::default() };
    let a = simulate_sweep_on(&surface, &noisy, &path, &config).unwrap();
    let b = simulate_sweep_on(&surface, &noisy, &path, &config).unwrap();
    assert_eq!(a, b);
    let c = simulate_sweep_on(&surface, &noisy, &path, &SweepConfig { seed: 22, ..config }).unwrap();
    assert_ne!(a.profiles[0].z_mm, c.profiles[0].z_mm);
    assert_ne!(a.poses[0].stamp_nanos, c.poses[0].stamp_nanos);
    // Within one sweep, neighbouring profiles get independent noise.
    assert_ne!(a.profiles[0].z_mm, a.profiles[1].z_mm);
}

#[test]
fn too_fast_a_profile_rate_is_an_error() {
    let (raycaster, path) = plate_and_path();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    // 2000 mm/s at 0.1 mm = 20 kHz > 16 kHz.
    let err = simulate_sweep_on(&surface, &small_profiler(), &path, &SweepConfig { speed_mm_s: 2000.0, ..Default::default() });
    assert!(err.is_err());
    let bad_spacing = simulate_sweep_on(&surface, &small_profiler(), &path, &SweepConfig { profile_spacing_mm: 0.0, ..Default::default() });
    assert!(bad_spacing.is_err());
    // 10 km at 0.1 mm would be 1e8 profiles: refused instead of allocating them.
    let endless = LinearPath::new(looking_down_at([0.0, 0.0, 400.0]), looking_down_at([0.0, 1e7, 400.0])).unwrap();
    assert!(simulate_sweep_on(&surface, &small_profiler(), &endless, &SweepConfig::default()).is_err());
}

#[test]
fn trapezoidal_motion_bunches_profiles_in_the_ramps() {
    let raycaster = Raycaster::new(&aabox([-300.0, -300.0, -5.0], [300.0, 300.0, 0.0])).unwrap();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    // 10 mm at 50 mm/s with 500 mm/s²: 0.1 s ramps covering 2.5 mm each, 0.1 s cruise, 0.3 s total.
    let path = LinearPath::new(looking_down_at([0.0, 5.0, 400.0]), looking_down_at([0.0, -5.0, 400.0])).unwrap();
    let config = SweepConfig { speed_mm_s: 50.0, accel_mm_s2: 500.0, profile_spacing_mm: 0.5, ..Default::default() };
    let rec = simulate_sweep_on(&surface, &small_profiler(), &path, &config).unwrap();
    assert_eq!(rec.profiles.len(), 31); // 0.3 s at 100 Hz, both ends included
    for (k, pose) in rec.true_base_from_sensor.iter().enumerate() {
        let t = k as f64 * 0.01;
        let s = if t <= 0.1 {
            0.5 * 500.0 * t * t
        } else if t <= 0.2 {
            2.5 + 50.0 * (t - 0.1)
        } else {
            10.0 - 0.5 * 500.0 * (0.3 - t).powi(2)
        };
        assert_relative_eq!(pose.translation.y, 5.0 - s, epsilon = 1e-9); // mm
    }
}
