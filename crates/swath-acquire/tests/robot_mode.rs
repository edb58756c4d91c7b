//! Robot mode against independent geometry: a sensor moving along a known path over a known
//! plane. Ground truth is the analytic sensor pose and the analytic ray–plane intersection.

use nalgebra::{Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use swath_acquire::{build_cloud, cloud_from_rows, AcquireConfig, StreamingAcquirer};
use swath_cloud::{map_profiles, MapOptions, Profile};
use swath_geom::{Iso3, PoseBuffer, PoseBufferConfig};

const MS: i64 = 1_000_000;

/// Sensor looking straight down: sensor X → world Y, sensor Z → world −Z (so sensor Y → world X).
fn looking_down() -> UnitQuaternion<f64> {
    let r = Matrix3::from_columns(&[Vector3::y(), Vector3::x(), -Vector3::z()]);
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r))
}

/// The true world_from_sensor at `t` of a straight move along world X at `speed_mm_s`.
fn linear_world_from_sensor(t_nanos: i64, speed_mm_s: f64) -> Iso3 {
    let x = 100.0 + speed_mm_s * t_nanos as f64 * 1e-9;
    Iso3::from_parts(Translation3::new(x, 20.0, 300.0), looking_down())
}

/// A cell with every frame non-trivial.
fn cell() -> AcquireConfig {
    AcquireConfig {
        world_from_base: Iso3::new(Vector3::new(15.0, -7.0, 2.0), Vector3::new(0.0, 0.0, 0.2)),
        flange_from_tcp: Iso3::new(Vector3::new(0.0, 5.0, 150.0), Vector3::new(0.1, 0.0, 0.0)),
        flange_from_sensor: Iso3::new(Vector3::new(30.0, 0.0, 80.0), Vector3::new(0.0, -0.3, 0.1)),
        ..AcquireConfig::default()
    }
}

/// The robot's base_from_tcp that puts the sensor at `world_from_sensor` in `cell`.
fn base_from_tcp_for(world_from_sensor: &Iso3, c: &AcquireConfig) -> Iso3 {
    c.world_from_base.inverse() * world_from_sensor * c.flange_from_sensor.inverse() * c.flange_from_tcp
}

/// Plane n·p = d in world, n not parallel to any axis.
fn plane() -> (Vector3<f64>, f64) {
    (Vector3::new(0.1, -0.15, 1.0).normalize(), 12.0)
}

const LINE_X_MM: [f64; 5] = [-30.0, -12.5, 0.0, 7.25, 30.0];

/// A profile of the plane seen from `world_from_sensor` (exact ray–plane intersections).
fn plane_profile(stamp_nanos: i64, seq: u64, world_from_sensor: &Iso3) -> Profile {
    let (n, d) = plane();
    let o = world_from_sensor.translation.vector;
    let xs = world_from_sensor.rotation * Vector3::x();
    let zs = world_from_sensor.rotation * Vector3::z();
    let z: Vec<f32> = LINE_X_MM.iter().map(|&x| ((d - n.dot(&o) - x * n.dot(&xs)) / n.dot(&zs)) as f32).collect();
    Profile::new(stamp_nanos, seq, LINE_X_MM.iter().map(|&x| x as f32).collect(), z).expect("a valid profile")
}

/// Poses every `period` from 0 to `end` (inclusive), stamped `lag` after the motion they show.
fn pose_stream(end: i64, period: i64, lag: i64, c: &AcquireConfig, truth: impl Fn(i64) -> Iso3) -> Vec<(i64, Iso3)> {
    (0..=end / period).map(|k| (k * period + lag, base_from_tcp_for(&truth(k * period), c))).collect()
}

fn point(cloud: &swath_cloud::PointCloud, i: usize) -> Vector3<f64> {
    let p = cloud.positions[i];
    Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64)
}

#[test]
fn linear_motion_over_a_plane_maps_every_point_onto_it() {
    let c = cell();
    let speed = 80.0; // mm/s
    let truth = |t| linear_world_from_sensor(t, speed);
    let poses = pose_stream(500 * MS, 4 * MS, 0, &c, truth);
    // Profiles at ~330 Hz, off the pose grid.
    let profiles: Vec<Profile> =
        (0..150).map(|i| (i as i64 * 3_030_303 + 777, i as u64)).map(|(t, s)| plane_profile(t, s, &truth(t))).collect();
    let (cloud, report) = build_cloud(&profiles, &poses, &c).unwrap();
    assert_eq!((report.profiles, report.posed, report.points_valid), (150, 150, 150 * LINE_X_MM.len()));
    assert!(report.unposed.is_empty() && report.sequence_gaps.is_empty());
    assert_eq!(cloud.grid, Some(swath_cloud::Grid { rows: 150, cols: LINE_X_MM.len() }));
    let (n, d) = plane();
    for (row, p) in profiles.iter().enumerate() {
        let w = truth(p.stamp_nanos);
        for (col, &x) in LINE_X_MM.iter().enumerate() {
            let got = point(&cloud, row * LINE_X_MM.len() + col);
            assert!((n.dot(&got) - d).abs() < 1e-3, "row {row} col {col}: {} mm off the plane", n.dot(&got) - d);
            let expect = w * nalgebra::Point3::new(x, 0.0, p.z_mm[col] as f64);
            assert!((got - expect.coords).norm() < 1e-3, "row {row} col {col}: {got} vs {expect}");
        }
    }
}

/// Largest |mapped − expected| over all points, where expected = truth-mapped points shifted by `shift`.
fn worst_error(profiles: &[Profile], cloud: &swath_cloud::PointCloud, truth: impl Fn(i64) -> Iso3, shift: Vector3<f64>) -> f64 {
    let mut worst: f64 = 0.0;
    for (row, p) in profiles.iter().enumerate() {
        for col in 0..p.len() {
            let expect = truth(p.stamp_nanos) * nalgebra::Point3::new(p.x_mm[col] as f64, 0.0, p.z_mm[col] as f64);
            worst = worst.max((point(cloud, row * p.len() + col) - expect.coords - shift).norm());
        }
    }
    worst
}

#[test]
fn time_offset_sign_and_uncorrected_latency_shift() {
    let c = cell();
    let speed = 120.0; // mm/s along world +X
    let latency = 20 * MS;
    let truth = |t| linear_world_from_sensor(t, speed);
    // Pose stamps lag the motion by 20 ms: the pose stamped s shows where the robot was at s − 20 ms.
    let poses = pose_stream(600 * MS, 4 * MS, latency, &c, truth);
    let profiles: Vec<Profile> = (0..100).map(|i| 50 * MS + i as i64 * 5 * MS + 1234).map(|t| plane_profile(t, 0, &truth(t))).collect();

    let corrected = AcquireConfig { time_offset_nanos: latency, ..c.clone() };
    let (cloud, _) = build_cloud(&profiles, &poses, &corrected).unwrap();
    assert!(worst_error(&profiles, &cloud, truth, Vector3::zeros()) < 1e-3, "δ = +20 ms removes the latency");

    // Uncorrected: the profile at t takes the pose of t − 20 ms, so points land v·20 ms = 2.4 mm behind (−X).
    let (cloud, _) = build_cloud(&profiles, &poses, &c).unwrap();
    let shift = Vector3::new(-speed * 0.020, 0.0, 0.0);
    assert!(worst_error(&profiles, &cloud, truth, shift) < 1e-3, "δ = 0 shifts every point by −v·20 ms");

    // The wrong sign doubles the shift.
    let wrong = AcquireConfig { time_offset_nanos: -latency, ..c };
    let (cloud, _) = build_cloud(&profiles, &poses, &wrong).unwrap();
    assert!(worst_error(&profiles, &cloud, truth, shift * 2.0) < 1e-3, "δ = −20 ms shifts by −2·v·20 ms");
}

/// Sensor on an arc of radius 200 mm about world Z at `speed_mm_s`, turning with it.
fn arc_world_from_sensor(t_nanos: i64, speed_mm_s: f64) -> Iso3 {
    let radius = 200.0;
    let phi = speed_mm_s * t_nanos as f64 * 1e-9 / radius;
    let turn = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), phi);
    Iso3::from_parts(Translation3::new(radius * phi.cos(), radius * phi.sin(), 250.0), turn * looking_down())
}

#[test]
fn interpolation_beats_nearest_sample_at_50_hz() {
    let c = AcquireConfig::default();
    println!("pose stream 50 Hz, arc radius 200 mm; worst point error, mm");
    println!("| speed mm/s | interpolated | nearest sample |");
    println!("|---|---|---|");
    for speed in [3.0, 50.0, 250.0] {
        let truth = |t| arc_world_from_sensor(t, speed);
        let poses = pose_stream(1000 * MS, 20 * MS, 0, &c, truth);
        let profiles: Vec<Profile> = (0..197)
            .map(|i| 10 * MS + i as i64 * 4_900_000 + 333)
            .map(|t| Profile::new(t, 0, vec![-20.0, 0.0, 20.0], vec![240.0, 250.0, 260.0]).unwrap())
            .collect();
        let (interpolated, _) = build_cloud(&profiles, &poses, &c).unwrap();
        let mut buffer = PoseBuffer::new(PoseBufferConfig::default());
        poses.iter().for_each(|(s, p)| buffer.insert(*s, *p));
        let nearest_poses: Vec<Option<Iso3>> = profiles.iter().map(|p| buffer.nearest(p.stamp_nanos).ok()).collect();
        let nearest = map_profiles(&profiles, &nearest_poses, &MapOptions::default()).unwrap().cloud;
        let e_interp = worst_error(&profiles, &interpolated, truth, Vector3::zeros());
        let e_nearest = worst_error(&profiles, &nearest, truth, Vector3::zeros());
        println!("| {speed} | {e_interp:.5} | {e_nearest:.4} |");
        // Nearest: up to half a period of travel, v·10 ms (plus the turn's lever arm).
        assert!(e_nearest > 0.8 * speed * 0.010, "{speed} mm/s: nearest error {e_nearest} mm is implausibly small");
        assert!(e_interp < e_nearest / 20.0, "{speed} mm/s: interpolated {e_interp} mm vs nearest {e_nearest} mm");
        // Linear interpolation of an arc: chord sagitta (v·20 ms)² / (8 R) plus f32 rounding.
        assert!(e_interp < (speed * 0.020f64).powi(2) / (8.0 * 200.0) * 2.0 + 2e-4, "{speed} mm/s: {e_interp} mm");
    }
}

#[test]
fn profiles_beyond_a_stopped_stream_or_in_a_gap_are_flagged_not_dropped() {
    let c = AcquireConfig::default();
    let truth = |t| linear_world_from_sensor(t, 50.0);
    // Poses every 10 ms from 0 to 1000 ms, but none in (400, 600) ms: a 200 ms gap (> 100 ms limit).
    let poses: Vec<(i64, Iso3)> =
        pose_stream(1000 * MS, 10 * MS, 0, &c, truth).into_iter().filter(|(s, _)| *s <= 400 * MS || *s >= 600 * MS).collect();
    // Profiles every 10 ms from 5 ms to 1195 ms; seq 50 is lost.
    let profiles: Vec<Profile> = (0..120u64)
        .filter(|&i| i != 50)
        .map(|i| plane_profile(5 * MS + i as i64 * 10 * MS, i, &truth(5 * MS + i as i64 * 10 * MS)))
        .collect();
    let (cloud, report) = build_cloud(&profiles, &poses, &c).unwrap();
    let in_gap: Vec<usize> = (0..profiles.len()).filter(|&r| (400 * MS..600 * MS).contains(&profiles[r].stamp_nanos)).collect();
    let after_end: Vec<usize> = (0..profiles.len()).filter(|&r| profiles[r].stamp_nanos > 1000 * MS).collect();
    assert_eq!((in_gap.len(), after_end.len()), (19, 20)); // 405..595 minus the lost 505; 1005..1195
    assert_eq!(report.profiles, 119);
    assert_eq!(report.posed, 119 - 19 - 20);
    assert_eq!(cloud.len(), 119 * LINE_X_MM.len(), "every profile keeps its row");
    let rows = |needle: &str| report.unposed.iter().filter(|u| u.reason.contains(needle)).map(|u| u.row).collect::<Vec<_>>();
    assert_eq!(rows("gap"), in_gap);
    assert_eq!(rows("outside"), after_end);
    for u in &report.unposed {
        assert_eq!((u.seq, u.stamp_nanos), (profiles[u.row].seq, profiles[u.row].stamp_nanos));
        assert!((0..LINE_X_MM.len()).all(|col| !cloud.is_valid(u.row * LINE_X_MM.len() + col)));
    }
    assert_eq!(report.points_valid, 80 * LINE_X_MM.len());
    assert_eq!(report.sequence_gaps, vec![(49, 51)]);
}

#[test]
fn streaming_emits_early_and_matches_batch_bit_for_bit() {
    let c = AcquireConfig { time_offset_nanos: 7 * MS, with_sensor_position: true, scan_id: Some(4), ..cell() };
    let truth = |t| linear_world_from_sensor(t, 100.0);
    let poses = pose_stream(400 * MS, 4 * MS, 0, &c, truth);
    let profiles: Vec<Profile> = (0..130).map(|i| i as i64 * 3 * MS + 99).map(|t| plane_profile(t, 0, &truth(t))).collect();
    let (batch, batch_report) = build_cloud(&profiles, &poses, &c).unwrap();

    // Arrival order: each message arrives at its own stamp; profiles arrive first on ties.
    let mut events: Vec<(i64, Option<usize>, Option<usize>)> =
        profiles.iter().enumerate().map(|(i, p)| (p.stamp_nanos, Some(i), None)).collect();
    events.extend(poses.iter().enumerate().map(|(i, (s, _))| (*s, None, Some(i))));
    events.sort_by_key(|e| (e.0, e.2.is_some()));
    let mut stream = StreamingAcquirer::new(c.clone());
    let mut rows = Vec::new();
    for (_, profile, pose) in events {
        if let Some(i) = profile {
            stream.push_profile(profiles[i].clone());
        }
        if let Some(i) = pose {
            stream.push_pose(poses[i].0, poses[i].1).unwrap();
        }
        rows.extend(stream.drain_ready());
        assert!(stream.waiting() <= 4, "a profile waits at most δ + one pose period");
    }
    let early = rows.len();
    rows.extend(stream.finish());
    assert!(early >= 125, "only {early} rows emitted before the end");
    assert_eq!(rows.iter().map(|r| r.row).collect::<Vec<_>>(), (0..130).collect::<Vec<_>>());
    let (streamed, report) = cloud_from_rows(rows, true, Some(4)).unwrap();
    let bits = |v: &[[f32; 3]]| v.iter().flat_map(|p| p.map(f32::to_bits)).collect::<Vec<_>>();
    assert_eq!(bits(&streamed.positions), bits(&batch.positions));
    assert_eq!(streamed.sensor_position.as_deref().map(bits), batch.sensor_position.as_deref().map(bits));
    assert_eq!(streamed.scan_id, batch.scan_id);
    assert_eq!(report, batch_report);
}

#[test]
fn non_finite_poses_and_ragged_profiles_are_errors() {
    let c = AcquireConfig::default();
    let bad = Iso3::translation(f64::NAN, 0.0, 0.0);
    let p = Profile::new(0, 0, vec![0.0; 3], vec![1.0; 3]).unwrap();
    assert!(build_cloud(std::slice::from_ref(&p), &[(0, bad)], &c).unwrap_err().to_string().contains("non-finite"));
    let q = Profile::new(1, 1, vec![0.0; 2], vec![1.0; 2]).unwrap();
    assert!(matches!(build_cloud(&[p, q], &[(0, Iso3::identity())], &c), Err(swath_acquire::Error::Cloud(_))));
}

#[test]
fn streaming_decides_hopeless_rows_at_once_and_flags_the_rest_at_finish() {
    let c = AcquireConfig::default();
    let mut stream = StreamingAcquirer::new(c);
    stream.push_pose(100 * MS, Iso3::identity()).unwrap();
    stream.push_pose(110 * MS, Iso3::translation(1.0, 0.0, 0.0)).unwrap();
    // Before the first pose (no extrapolation allowed): decided at once, unposed.
    stream.push_profile(Profile::new(50 * MS, 0, vec![0.0], vec![1.0]).unwrap());
    // Inside: posed.
    stream.push_profile(Profile::new(105 * MS, 1, vec![0.0], vec![1.0]).unwrap());
    // After the last pose: waits for more poses.
    stream.push_profile(Profile::new(130 * MS, 2, vec![0.0], vec![1.0]).unwrap());
    let ready = stream.drain_ready();
    assert_eq!(ready.len(), 2);
    assert!(ready[0].world_from_sensor.as_ref().unwrap_err().contains("outside"));
    let posed = ready[1].world_from_sensor.as_ref().unwrap();
    assert!((posed.translation.vector.x - 0.5).abs() < 1e-12, "interpolated halfway: {posed}");
    assert_eq!(stream.waiting(), 1);
    let rest = stream.finish();
    assert_eq!((rest.len(), rest[0].row), (1, 2));
    assert!(rest[0].world_from_sensor.is_err(), "the stream ended before 130 ms");
    assert!(stream.push_pose(0, Iso3::translation(0.0, f64::INFINITY, 0.0)).is_err());
}
