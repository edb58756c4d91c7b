//! The store's limits and error paths, on synthetic profiles and poses (no twin needed).

use std::time::Instant;

use swath_capture::{Capture, CaptureConfig, CaptureError, ExportFormat, PoseSample, PoseTime};
use swath_cloud::Profile;
use swath_geom::Iso3;

const SAMPLES: usize = 3200;
/// Bytes of one stored 3200-sample profile without intensity: stamp + seq + x + z.
const RECORD: usize = 16 + SAMPLES * 8;

fn profile(seq: u64, samples: usize) -> Profile {
    let x: Vec<f32> = (0..samples).map(|i| i as f32 * 0.02 - 32.0).collect();
    let z = (0..samples).map(|i| if i % 97 == 0 { f32::NAN } else { 300.0 + (i as f32 * 0.01).sin() }).collect();
    Profile::new(1_000_000_000 + seq as i64 * 500_000, seq, x, z).expect("profile")
}

fn sample(seq: u64, t: i64, x: f64) -> PoseSample {
    PoseSample { base_from_tcp: Iso3::translation(x, 0.0, 500.0), source_nanos: Some(t), seq: Some(seq), arrival_nanos: t + 8_000_000 }
}

fn config(spill: &std::path::Path) -> CaptureConfig {
    CaptureConfig { spill_dir: spill.to_path_buf(), ..CaptureConfig::default() }
}

#[test]
fn memory_stays_bounded_and_the_spill_file_holds_the_rest() {
    let spill = tempfile::tempdir().expect("spill");
    let limit = 1 << 20;
    let mut capture = Capture::new(CaptureConfig { memory_limit_bytes: limit, ..config(spill.path()) }).expect("capture");
    let n = 300;
    let mut most = 0;
    for seq in 0..n {
        capture.push_profile(profile(seq, SAMPLES)).expect("push");
        most = most.max(capture.stats().bytes_in_memory);
    }
    assert!(most <= limit + RECORD, "memory peaked at {most} bytes (limit {limit} + one profile {RECORD})");
    let stats = capture.stats();
    let path = capture.spill_path().expect("spilled");
    let on_disk = std::fs::metadata(&path).expect("spill file").len();
    assert_eq!(on_disk, stats.bytes_on_disk);
    let in_file = (on_disk - 24) as usize / RECORD;
    let in_memory = (n as usize) - in_file;
    assert_eq!((on_disk - 24) as usize % RECORD, 0, "whole records");
    assert!(in_memory * RECORD <= limit && in_file > 200, "{in_file} in the file, {in_memory} in memory");
    assert_eq!(stats.points, n * (SAMPLES as u64 - 33));
    // Read back across the file/memory boundary, bit for bit.
    let back = capture.profiles(in_file - 2, in_file + 2).expect("read");
    for p in &back {
        let want = profile(p.seq, SAMPLES);
        assert_eq!(p.z_mm.iter().map(|v| v.to_bits()).collect::<Vec<_>>(), want.z_mm.iter().map(|v| v.to_bits()).collect::<Vec<_>>());
    }
    assert_eq!(back.iter().map(|p| p.seq as usize).collect::<Vec<_>>(), (in_file - 2..in_file + 2).collect::<Vec<_>>());
    capture.clear();
    assert!(!path.exists(), "clear deletes the spill file");
    assert_eq!((capture.len(), capture.stats().bytes_on_disk), (0, 0));
}

#[test]
fn pushing_a_3200_sample_profile_is_cheap() {
    // The device runs 2 kHz × 3200 with capture on: 0.5 ms per profile is the budget for
    // everything, so a push must take a small part of it. Measured ≈ 100 µs in the opt-level-1
    // test build on two cores shared with a load of 10 (≈ 20 µs of CPU); release builds are
    // held to half the budget even so, test builds to 5× the budget.
    let spill = tempfile::tempdir().expect("spill");
    let mut capture = Capture::new(CaptureConfig { memory_limit_bytes: 8 << 20, ..config(spill.path()) }).expect("capture");
    let profiles: Vec<Profile> = (0..400).map(|s| profile(s, SAMPLES)).collect();
    let start = Instant::now();
    for p in &profiles {
        capture.push_profile(p).expect("push");
    }
    let per = start.elapsed().as_secs_f64() / profiles.len() as f64;
    println!("push_profile: {:.1} µs per 3200-sample profile (spilling included)", per * 1e6);
    let limit = if cfg!(debug_assertions) { 2.5e-3 } else { 2.5e-4 };
    assert!(per < limit, "{per} s per profile");
}

#[test]
fn the_disk_cap_stops_the_capture_and_keeps_what_it_holds() {
    let spill = tempfile::tempdir().expect("spill");
    let cap = 24 + 10 * RECORD as u64;
    let config = CaptureConfig { memory_limit_bytes: 4 * RECORD, disk_cap_bytes: cap, ..config(spill.path()) };
    let mut capture = Capture::new(config).expect("capture");
    for k in 0..4 {
        capture.push_pose(sample(k, 1_000_000_000 + k as i64 * 20_000_000 - 20_000_000, k as f64)).expect("pose");
    }
    let mut refused = None;
    for seq in 0..30 {
        if let Err(e) = capture.push_profile(profile(seq, SAMPLES)) {
            refused = Some((seq, e));
            break;
        }
    }
    let (seq, err) = refused.expect("the cap is hit");
    let held = capture.len();
    assert!(matches!(err, CaptureError::DiskCapReached { cap: c, held: h } if c == cap && h == held), "{err}");
    assert!(err.to_string().contains("disk cap"), "{err}");
    assert_eq!(held as u64, seq, "every profile before the refused one is held");
    assert!(held >= 8, "two spills (8 profiles) fit under the cap, {held} held");
    assert!(capture.stopped());
    assert!(matches!(capture.push_profile(profile(99, SAMPLES)), Err(CaptureError::DiskCapReached { .. })));
    let stats = capture.stats();
    assert_eq!(stats.dropped, 2);
    assert!(stats.stopped && stats.bytes_on_disk <= cap);
    let out = tempfile::tempdir().expect("out");
    let report = capture.export(out.path(), &[ExportFormat::Ply]).expect("export after the cap");
    assert_eq!(report.profiles, held);
    let cloud = swath_io::read_cloud_file(&out.path().join("cloud.ply")).expect("read");
    assert_eq!(cloud.grid.map(|g| g.rows), Some(held));
}

#[test]
fn a_nan_pose_is_rejected_with_a_clear_error() {
    let spill = tempfile::tempdir().expect("spill");
    let mut capture = Capture::new(config(spill.path())).expect("capture");
    let bad = PoseSample { base_from_tcp: Iso3::translation(f64::NAN, 0.0, 0.0), ..sample(0, 0, 0.0) };
    let err = capture.push_pose(bad).expect_err("NaN");
    assert!(matches!(err, CaptureError::BadPose(_)) && err.to_string().contains("non-finite"), "{err}");
    assert_eq!(capture.pose_count(), 0);
    assert!(capture.single_line(&profile(0, 4), &bad.base_from_tcp).is_err());
}

#[test]
fn exporting_an_empty_capture_is_a_clear_error_and_writes_nothing() {
    let spill = tempfile::tempdir().expect("spill");
    let capture = Capture::new(config(spill.path())).expect("capture");
    let out = tempfile::tempdir().expect("out");
    let err = capture.export(out.path(), &ExportFormat::ALL).expect_err("empty");
    assert!(matches!(err, CaptureError::Empty) && err.to_string().contains("empty"), "{err}");
    assert_eq!(std::fs::read_dir(out.path()).expect("dir").count(), 0);
    assert!(matches!(capture.record(&out.path().join("s.mcap")), Err(CaptureError::Empty)));
}

#[test]
fn a_bad_export_dir_is_a_clear_error() {
    let spill = tempfile::tempdir().expect("spill");
    let mut capture = Capture::new(config(spill.path())).expect("capture");
    capture.push_profile(profile(0, 8)).expect("push");
    let out = tempfile::tempdir().expect("out");
    let file = out.path().join("a-file");
    std::fs::write(&file, b"x").expect("file");
    let err = capture.export(&file.join("sub"), &[ExportFormat::Ply]).expect_err("under a file");
    assert!(matches!(err, CaptureError::ExportDir { .. }) && err.to_string().contains("a-file"), "{err}");
    assert!("obj".parse::<ExportFormat>().is_err());
    assert_eq!("PLY".parse::<ExportFormat>().expect("ply"), ExportFormat::Ply);
}

#[test]
fn a_bad_spill_dir_stops_the_capture_with_a_clear_error_at_the_first_spill() {
    let mut capture = Capture::new(CaptureConfig {
        spill_dir: "/nonexistent/swath-spill".into(),
        memory_limit_bytes: RECORD,
        ..CaptureConfig::default()
    })
    .expect("capture");
    capture.push_profile(profile(0, SAMPLES)).expect("in memory");
    let err = capture.push_profile(profile(1, SAMPLES)).expect_err("cannot spill");
    assert!(matches!(err, CaptureError::Spill { .. }) && err.to_string().contains("/nonexistent/swath-spill"), "{err}");
    assert_eq!(capture.len(), 1);
}

#[test]
fn seq_gaps_filled_by_late_samples_are_not_gaps_and_duplicates_are_ignored() {
    let spill = tempfile::tempdir().expect("spill");
    let mut capture = Capture::new(config(spill.path())).expect("capture");
    for k in [0u64, 1, 3, 4, 7] {
        capture.push_pose(sample(k, k as i64 * 20_000_000, k as f64)).expect("pose");
    }
    let s = capture.stats();
    assert_eq!((s.seq_gaps, s.missing_poses), (2, 3));
    capture.push_pose(sample(2, 40_000_000, 2.0)).expect("late");
    capture.push_pose(sample(3, 60_000_000, 3.0)).expect("duplicate");
    let s = capture.stats();
    assert_eq!((s.seq_gaps, s.missing_poses, s.duplicate_poses, s.poses), (1, 2, 1, 6));
    let times: Vec<i64> = capture.poses().iter().map(|p| p.0).collect();
    assert!(times.windows(2).all(|w| w[0] < w[1]), "sorted by source time: {times:?}");
}

#[test]
fn stats_report_rates_pose_age_latency_and_interpolation_gaps() {
    let spill = tempfile::tempdir().expect("spill");
    let mut capture = Capture::new(config(spill.path())).expect("capture");
    // 50 Hz poses over 2 s with latencies 6, 8, 10 ms repeating (mean 8, σ √(8/3) ms); a
    // 100 ms hole (5 periods > 3) at 1.0 s.
    let (mut seq, mut last_arrival) = (0, 0);
    for k in 0..=100i64 {
        if (51..=54).contains(&k) {
            continue;
        }
        let t = 1_000_000_000 + k * 20_000_000;
        let latency = [6_000_000, 8_000_000, 10_000_000][(seq % 3) as usize];
        let s = PoseSample { arrival_nanos: t + latency, ..sample(k as u64, t, k as f64) };
        last_arrival = last_arrival.max(s.arrival_nanos);
        capture.push_pose(s).expect("pose");
        seq += 1;
    }
    // 2 kHz profiles from 1.0 s to 3.2 s: 0.5 ms apart (stamps as in `profile`).
    for s in 0..4400 {
        capture.push_profile(profile(s, 8)).expect("profile");
    }
    let st = capture.stats_at(last_arrival + 25_000_000);
    assert_eq!(st.pose_age_ms, Some(25.0));
    assert!((st.profile_rate_hz - 2000.0).abs() < 1.0, "{}", st.profile_rate_hz);
    // The last second of arrivals (2.0 … 3.0 s) holds 47 poses (4 of the hole are missing).
    assert!((st.pose_rate_hz - 46.0).abs() < 0.5, "{}", st.pose_rate_hz);
    assert_eq!(st.pose_period_ms, Some(20.0));
    let (mean, sigma) = (st.latency_mean_ms.expect("mean"), st.latency_sigma_ms.expect("sigma"));
    assert!((mean - 8.0).abs() < 0.05 && (sigma - (8.0f64 / 3.0).sqrt()).abs() < 0.05, "{mean} {sigma}");
    // The hole spans 2.0 s … 2.1 s of pose time: the 199 profiles strictly inside it are
    // posed across it (100 ms ≤ the 100 ms gap limit) but flagged; the 399 profiles after the
    // last pose (3.0 s) have none.
    assert_eq!(st.interpolation_gaps, 199, "profiles strictly inside the 100 ms hole");
    assert_eq!(st.unposed_profiles, 399);
    assert_eq!(st.seq_gaps, 1);
}

#[test]
fn source_or_arrival_time_places_the_pose() {
    let spill = tempfile::tempdir().expect("spill");
    let pose = sample(0, 1_000, 1.0);
    let mut by_source = Capture::new(config(spill.path())).expect("capture");
    by_source.push_pose(pose).expect("pose");
    // Without a source time: arrival − the fallback latency (8 ms).
    by_source.push_pose(PoseSample { source_nanos: None, seq: Some(1), arrival_nanos: 20_000_000, ..pose }).expect("pose");
    assert_eq!(by_source.poses().iter().map(|p| p.0).collect::<Vec<_>>(), vec![1_000, 12_000_000]);
    let mut by_arrival =
        Capture::new(CaptureConfig { time: PoseTime::Arrival { latency_ns: 3_000_000 }, ..config(spill.path()) }).expect("c");
    by_arrival.push_pose(pose).expect("pose");
    assert_eq!(by_arrival.poses()[0].0, 1_000 + 8_000_000 - 3_000_000);
}

#[test]
fn a_single_line_is_posed_through_the_cell() {
    let spill = tempfile::tempdir().expect("spill");
    let cell = swath_cell::CellConfig {
        world_from_base: Iso3::translation(0.0, 0.0, 1000.0),
        flange_from_tcp: Iso3::identity(),
        flange_from_sensor: Iso3::identity(),
        ..Default::default()
    };
    let capture = Capture::new(CaptureConfig { cell, ..config(spill.path()) }).expect("capture");
    let line = Profile::new(0, 0, vec![-1.0, 1.0, f32::NAN], vec![200.0, 200.0, f32::NAN]).expect("profile");
    let cloud = capture.single_line(&line, &Iso3::translation(5.0, 0.0, 500.0)).expect("line");
    assert_eq!(&cloud.positions[..2], &[[4.0, 0.0, 1700.0], [6.0, 0.0, 1700.0]]);
    assert!(cloud.positions[2][0].is_nan());
    assert_eq!(cloud.sensor_position.expect("origin")[0], [5.0, 0.0, 1500.0]);
}

#[test]
fn a_capture_can_move_to_the_thread_that_serves_it() {
    fn send<T: Send>() {}
    send::<Capture>();
    send::<swath_capture::ExportReport>();
    send::<swath_capture::CaptureStats>();
}
