//! Every path of the scanner device with plain values: a store that only counts, commands as
//! JSON, stamps in ns.

use std::path::Path;

use serde_json::{json, Value};
use swath_cloud::Profile;
use swath_geom::Iso3;

use super::*;
use crate::wire::{message, parse_command, result};

const MS: i64 = 1_000_000;

#[derive(Default)]
struct CountingStore {
    poses: Vec<PoseSample>,
    profiles: Vec<Profile>,
    cap_after: Option<usize>,
    recorded: Vec<std::path::PathBuf>,
}

impl Store for CountingStore {
    fn push_pose(&mut self, pose: &PoseSample) -> Result<(), StoreError> {
        self.poses.push(*pose);
        Ok(())
    }
    fn push_profile(&mut self, profile: Profile) -> Result<(), StoreError> {
        if self.cap_after.is_some_and(|n| self.profiles.len() >= n) {
            return Err(StoreError::DiskCap("4 GB under /tmp/spill".to_string()));
        }
        self.profiles.push(profile);
        Ok(())
    }
    fn stats(&self) -> StoreStats {
        StoreStats {
            profiles: self.profiles.len() as u64,
            points: self.profiles.iter().map(|p| p.valid_count() as u64).sum(),
            poses: self.poses.len() as u64,
            ..Default::default()
        }
    }
    fn export(&mut self, dir: &Path, formats: &[ExportFormat]) -> Result<ExportSummary, StoreError> {
        let files = formats
            .iter()
            .map(|f| dir.join(if *f == ExportFormat::Stl { "mesh.stl".to_string() } else { format!("cloud.{}", f.name()) }))
            .collect::<Vec<_>>();
        for f in &files {
            std::fs::write(f, b"x").map_err(|e| StoreError::Failed(e.to_string()))?;
        }
        let s = self.stats();
        Ok(ExportSummary { files, profiles: s.profiles, unposed_profiles: 0, seq_gaps: 0, points: s.points })
    }
    fn record(&mut self, path: &Path) -> Result<(), StoreError> {
        self.recorded.push(path.to_path_buf());
        Ok(())
    }
    fn clear(&mut self) {
        self.profiles.clear();
        self.poses.clear();
    }
    fn single_line(&self, profile: &Profile, base_from_tcp: &Iso3) -> Result<Vec<[f32; 3]>, StoreError> {
        let t = base_from_tcp.translation.vector;
        Ok(profile.x_mm.iter().zip(&profile.z_mm).map(|(x, z)| [t.x as f32 + x, t.y as f32, t.z as f32 - z]).collect())
    }
    fn voxelled_cloud(&self, _voxel_mm: f64) -> Result<swath_cloud::PointCloud, StoreError> {
        // One point per profile, at most ten: fewer than DetectEdge's neighbourhood (20) needs.
        let positions = self.profiles.iter().take(10).map(|p| [p.x_mm[0], p.seq as f32, 0.0]).collect();
        Ok(swath_cloud::PointCloud::from_positions(positions))
    }
}

fn device() -> ScannerDevice<CountingStore> {
    ScannerDevice::new(ScannerConfig::new("scanner1", "robot1"), CountingStore::default())
}

fn profile(t: i64, seq: u64) -> Profile {
    Profile::new(t, seq, vec![-1.0, 0.0, 1.0], vec![380.0, 380.0, f32::NAN]).unwrap()
}

fn pose(t: i64, x: f64) -> PoseSample {
    PoseSample {
        base_from_tcp: Iso3::translation(x, 0.0, 500.0),
        source_nanos: Some(t),
        seq: Some((t / (20 * MS)) as u64),
        arrival_nanos: t + 8 * MS,
    }
}

/// Sends a command; an export or detection it starts runs at once (job_tests.rs holds them).
fn send(d: &mut ScannerDevice<CountingStore>, json: Value, now: i64) {
    d.on_command(&parse_command(json.to_string().as_bytes()).unwrap(), now);
    if let Some(job) = d.take_job() {
        let finished = job.run();
        d.on_job_done(finished, now);
    }
}

fn replies(d: &mut ScannerDevice<CountingStore>) -> Vec<Reply> {
    d.drain().into_iter().filter_map(|e| if let Effect::Reply(r) = e { Some(r) } else { None }).collect()
}

fn one_reply(d: &mut ScannerDevice<CountingStore>) -> Reply {
    let r = replies(d);
    assert_eq!(r.len(), 1, "{r:?}");
    r.into_iter().next().unwrap()
}

fn cmd(name: &str, id: &str, args: Value) -> Value {
    json!({"command": name, "id": id, "args": args})
}

/// Robot states every 20 ms and profiles every 5 ms over [from, to) ns.
fn stream(d: &mut ScannerDevice<CountingStore>, from: i64, to: i64) {
    let mut t = from;
    while t < to {
        if t % (20 * MS) == 0 {
            d.on_pose(pose(t, t as f64 * 1e-7), t + 8 * MS);
        }
        d.on_profile(profile(t, (t / (5 * MS)) as u64), t + MS);
        t += 5 * MS;
    }
}

#[test]
fn a_capture_start_stop_export_cycle() {
    let mut d = device();
    stream(&mut d, 0, 1000 * MS); // idle: nothing held
    assert_eq!(d.store().unwrap().profiles.len(), 0);
    send(&mut d, cmd("CapturePointCloud", "1", json!({"action": "start"})), 1000 * MS);
    let r = one_reply(&mut d);
    assert!(r.is_ok(), "{r:?}");
    assert_eq!(d.mode(), ModeName::Capturing);
    // The states of the second before the start went into the store.
    assert!(d.store().unwrap().poses.len() >= 40, "{}", d.store().unwrap().poses.len());
    stream(&mut d, 1000 * MS, 1600 * MS);
    send(&mut d, cmd("CapturePointCloud", "2", json!({"action": "stop"})), 1600 * MS);
    assert_eq!(d.mode(), ModeName::Stopping);
    assert!(replies(&mut d).is_empty(), "the stop waits for the pose after the last profile");
    stream(&mut d, 1600 * MS, 1700 * MS); // profiles after the stop are not captured
    let r = one_reply(&mut d);
    assert_eq!(r.id.as_deref(), Some("2"));
    let stopped = result(&r);
    assert_eq!(stopped["profiles"], 120);
    assert_eq!(stopped["points"], 240);
    assert_eq!(stopped["last_profile_posed"], true);
    assert_eq!(d.mode(), ModeName::Idle);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("new/sub");
    send(&mut d, cmd("ExportPointCloud", "3", json!({"dir": out, "formats": ["ply", "pcd", "txt", "stl"]})), 1800 * MS);
    let r = one_reply(&mut d);
    assert!(r.is_ok(), "{r:?}");
    assert_eq!(result(&r)["profiles"], 120);
    for f in ["cloud.ply", "cloud.pcd", "cloud.txt", "mesh.stl"] {
        assert!(out.join(f).exists(), "{f}");
    }
    // Exported captures stay held; ClearPointCloud forgets them.
    send(&mut d, cmd("ClearPointCloud", "4", json!({})), 1900 * MS);
    assert_eq!(result(&one_reply(&mut d))["cleared_profiles"], 120);
    send(&mut d, cmd("ExportPointCloud", "5", json!({"dir": out})), 1900 * MS);
    assert_eq!(one_reply(&mut d).code(), Some(ErrorCode::WrongState));
}

#[test]
fn a_stop_without_the_covering_pose_replies_at_its_deadline() {
    let mut d = device();
    send(&mut d, cmd("CapturePointCloud", "1", json!({"action": "start"})), 0);
    one_reply(&mut d);
    for i in 0..10 {
        d.on_profile(profile(i * 5 * MS, i as u64), i * 5 * MS);
    }
    send(&mut d, cmd("CapturePointCloud", "2", json!({"action": "stop"})), 50 * MS);
    d.tick(1000 * MS);
    assert!(replies(&mut d).is_empty());
    d.tick(2050 * MS);
    let r = one_reply(&mut d);
    assert_eq!(result(&r)["last_profile_posed"], false);
    // Robot states that arrive late (after a reconnect) but fall in the capture still count.
    d.on_pose(pose(40 * MS, 0.0), 3000 * MS);
    d.on_pose(pose(60 * MS, 0.0), 3000 * MS);
    d.on_pose(pose(10_000 * MS, 0.0), 10_000 * MS);
    assert_eq!(d.store().unwrap().poses.len(), 2);
}

#[test]
fn captures_accumulate_until_cleared() {
    let mut d = device();
    for round in 0..2 {
        let t0 = round * 1000 * MS;
        send(&mut d, cmd("CapturePointCloud", "a", json!({"action": "start"})), t0);
        stream(&mut d, t0, t0 + 100 * MS);
        send(&mut d, cmd("CapturePointCloud", "b", json!({"action": "stop"})), t0 + 100 * MS);
        stream(&mut d, t0 + 100 * MS, t0 + 200 * MS);
    }
    let r = replies(&mut d);
    assert_eq!(result(r.last().unwrap())["profiles"], 40);
    assert_eq!(result(&r[2])["continued_profiles"], 20);
    // No robot state went into the store twice.
    let mut stamps: Vec<i64> = d.store().unwrap().poses.iter().map(|p| p.source_nanos.unwrap()).collect();
    let n = stamps.len();
    stamps.dedup();
    assert_eq!(stamps.len(), n);
}

#[test]
fn wrong_uses_reply_wrong_state_and_the_device_goes_on() {
    let mut d = device();
    send(&mut d, cmd("CapturePointCloud", "1", json!({"action": "stop"})), 0);
    let r = one_reply(&mut d);
    assert_eq!((r.id.as_deref(), r.code()), (Some("1"), Some(ErrorCode::WrongState)));
    assert!(message(&r).contains("no capture is running"));
    let dir = tempfile::tempdir().unwrap();
    send(&mut d, cmd("ExportPointCloud", "2", json!({"dir": dir.path()})), 0);
    assert_eq!(one_reply(&mut d).code(), Some(ErrorCode::WrongState), "nothing captured");
    send(&mut d, cmd("CapturePointCloud", "3", json!({"action": "start"})), 0);
    assert!(one_reply(&mut d).is_ok());
    send(&mut d, cmd("CapturePointCloud", "4", json!({"action": "start"})), 0);
    assert_eq!(one_reply(&mut d).code(), Some(ErrorCode::WrongState));
    send(&mut d, cmd("ExportPointCloud", "5", json!({"dir": dir.path()})), 0);
    assert_eq!(one_reply(&mut d).code(), Some(ErrorCode::WrongState), "export while capturing");
    send(&mut d, cmd("ClearPointCloud", "6", json!({})), 0);
    assert_eq!(one_reply(&mut d).code(), Some(ErrorCode::WrongState), "clear while capturing");
    d.on_profile(profile(MS, 0), MS);
    send(&mut d, cmd("CapturePointCloud", "7", json!({"action": "stop"})), 2 * MS);
    send(&mut d, cmd("CapturePointCloud", "8", json!({"action": "start"})), 2 * MS);
    let r = one_reply(&mut d);
    assert_eq!((r.id.as_deref(), r.code()), (Some("8"), Some(ErrorCode::WrongState)), "start while stopping");
    d.tick(3000 * MS);
    assert!(one_reply(&mut d).is_ok());
    send(&mut d, cmd("Status", "9", json!({})), 3000 * MS);
    assert_eq!(result(&one_reply(&mut d))["state"]["mode"], "idle");
}

#[test]
fn bad_arguments_reply_bad_args_naming_what_is_wrong() {
    let mut d = device();
    let cases = [
        cmd("CapturePointCloud", "1", json!({"action": "go"})),
        cmd("CapturePointCloud", "2", json!({})),
        cmd("CapturePointCloud", "3", json!({"action": 1})),
        cmd("CapturePointCloud", "4", json!({"action": "start", "speed": 3})),
    ];
    for (i, case) in cases.into_iter().enumerate() {
        send(&mut d, case, 0);
        let r = one_reply(&mut d);
        assert_eq!(r.code(), Some(ErrorCode::BadArgs), "case {i}: {r:?}");
    }
    send(&mut d, cmd("CapturePointCloud", "s", json!({"action": "start"})), 0);
    d.on_profile(profile(MS, 0), MS);
    d.on_pose(pose(20 * MS, 0.0), 28 * MS);
    send(&mut d, cmd("CapturePointCloud", "t", json!({"action": "stop"})), 30 * MS);
    d.on_profile(profile(29 * MS, 1), 31 * MS); // exposed before the stop, read after it: taken
    d.on_profile(profile(31 * MS, 2), 32 * MS); // exposed after it: not taken
    d.on_pose(pose(40 * MS, 0.0), 48 * MS);
    assert_eq!(replies(&mut d).len(), 2, "start and stop");
    assert_eq!(d.store().unwrap().profiles.len(), 2);
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a-file");
    std::fs::write(&file, b"").unwrap();
    let cases = [
        (json!({"dir": dir.path(), "formats": ["ply", "obj"]}), "unknown format \"obj\""),
        (json!({"dir": dir.path(), "formats": []}), "formats is empty"),
        (json!({"dir": dir.path(), "formats": "ply"}), "invalid type"),
        (json!({"formats": ["ply"]}), "missing field `dir`"),
        (json!({"dir": file.join("sub"), "formats": ["ply"]}), "cannot create dir"),
        (json!({"dir": ""}), "dir is empty"),
    ];
    for (args, wanted) in cases {
        send(&mut d, cmd("ExportPointCloud", "e", args.clone()), 40 * MS);
        let r = one_reply(&mut d);
        assert_eq!(r.code(), Some(ErrorCode::BadArgs), "{args}: {r:?}");
        let message = message(&r);
        assert!(message.contains(wanted), "{args}: {message}");
    }
}

#[test]
fn unknown_commands_an_empty_detect_edge_and_bad_json() {
    let mut d = device();
    send(&mut d, cmd("Fly", "1", json!({})), 0);
    let r = one_reply(&mut d);
    assert_eq!(r.code(), Some(ErrorCode::UnknownCommand));
    assert!(message(&r).contains("CapturePointCloud"), "lists the known commands");
    send(&mut d, cmd("DetectEdge", "2", json!({})), 0);
    let r = one_reply(&mut d);
    assert_eq!(r.code(), Some(ErrorCode::WrongState), "nothing captured yet");
    assert!(message(&r).contains("nothing captured"), "{r:?}");
    d.on_bad_command(parse_command(b"{\"command\": ").unwrap_err());
    let r = one_reply(&mut d);
    assert_eq!((r.id.clone(), r.code()), (None, Some(ErrorCode::BadJson)));
}

#[test]
fn single_line_waits_for_its_profile_and_pose() {
    let mut d = device();
    send(&mut d, cmd("CaptureSingleLine", "1", json!({})), 100 * MS);
    send(&mut d, cmd("CaptureSingleLine", "2", json!({})), 100 * MS);
    assert_eq!(one_reply(&mut d).code(), Some(ErrorCode::WrongState), "one at a time");
    d.on_profile(profile(90 * MS, 0), 100 * MS); // taken before the request: not this one
    d.on_pose(pose(100 * MS, 10.0), 108 * MS);
    d.on_profile(profile(105 * MS, 1), 106 * MS);
    assert!(replies(&mut d).is_empty(), "no pose after the profile yet");
    d.on_pose(pose(120 * MS, 12.0), 128 * MS);
    let r = one_reply(&mut d);
    let result = result(&r);
    assert_eq!(result["seq"], 1);
    assert_eq!(result["count"], 3);
    // The pose interpolated at 105 ms: X = 10.5 mm.
    assert!((result["pose"]["X"].as_f64().unwrap() - 10.5).abs() < 1e-9, "{result}");
    assert!((result["points"][0][0].as_f64().unwrap() - 9.5).abs() < 1e-4);
    assert!(d.store().unwrap().profiles.is_empty(), "a single line is not captured");
}

#[test]
fn single_line_timeouts_name_what_is_missing() {
    let mut d = device();
    send(&mut d, cmd("CaptureSingleLine", "1", json!({})), 0);
    d.tick(1000 * MS);
    let r = one_reply(&mut d);
    assert_eq!(r.code(), Some(ErrorCode::NotAvailable));
    assert!(message(&r).contains("no profile"));
    send(&mut d, cmd("CaptureSingleLine", "2", json!({})), 2000 * MS);
    d.on_profile(profile(2001 * MS, 0), 2001 * MS);
    d.tick(3001 * MS);
    let r = one_reply(&mut d);
    assert_eq!(r.code(), Some(ErrorCode::WrongState));
    let message = message(&r);
    assert!(message.contains("robot1/state") && message.contains("none ever arrived"), "{message}");
}

#[test]
fn the_disk_cap_stops_the_capture_and_keeps_it() {
    let mut d = ScannerDevice::new(ScannerConfig::new("s", "r"), CountingStore { cap_after: Some(5), ..Default::default() });
    send(&mut d, cmd("CapturePointCloud", "1", json!({"action": "start"})), 0);
    stream(&mut d, 0, 100 * MS);
    assert_eq!(d.mode(), ModeName::Idle);
    assert_eq!(d.store().unwrap().profiles.len(), 5);
    let states: Vec<DeviceState> = d.drain().into_iter().filter_map(|e| if let Effect::State(s) = e { Some(*s) } else { None }).collect();
    let last = states.last().unwrap();
    assert!(last.last_error.as_deref().unwrap().contains("disk cap reached"), "{last:?}");
    assert_eq!(last.mode, DeviceMode::Error, "published at once, as an error mode");
    send(&mut d, cmd("CapturePointCloud", "2", json!({"action": "stop"})), 100 * MS);
    let r = one_reply(&mut d);
    assert_eq!(r.code(), Some(ErrorCode::WrongState));
    assert!(message(&r).contains("disk cap reached"));
    let dir = tempfile::tempdir().unwrap();
    send(&mut d, cmd("ExportPointCloud", "3", json!({"dir": dir.path(), "formats": ["ply"]})), 100 * MS);
    assert_eq!(result(&one_reply(&mut d))["profiles"], 5);
    send(&mut d, cmd("ClearPointCloud", "4", json!({})), 100 * MS);
    assert_eq!(d.device_state(100 * MS).mode, DeviceMode::Idle, "a clear ends the error mode");
}

#[test]
fn the_device_state_is_periodic_and_on_mode_changes() {
    let mut config = ScannerConfig::new("s", "r");
    config.latency_nanos = 8 * MS;
    let mut d = ScannerDevice::new(config, CountingStore::default());
    d.set_external(ExternalCounters { profiler_dropped: 3, link_connected: true, link_reconnects: 1 });
    stream(&mut d, 0, 2000 * MS);
    d.on_bad_robot_state("key \"X\" is NaN");
    d.tick(2000 * MS);
    d.tick(2500 * MS); // not due
    let states: Vec<DeviceState> = d.drain().into_iter().filter_map(|e| if let Effect::State(s) = e { Some(*s) } else { None }).collect();
    assert_eq!(states.len(), 1);
    let s = &states[0];
    assert_eq!((s.mode, s.profile_rate_hz, s.pose_rate_hz), (DeviceMode::Idle, 200.0, 50.0));
    assert_eq!((s.dropped_profiles, s.reconnects), (3, 1));
    assert!((s.pose_age_ms.unwrap() - 12.0).abs() < 1e-9, "{s:?}"); // last state arrived at 1980 + 8 ms
    let sync = s.sync;
    assert_eq!(sync.source, SyncSource::RobotTime);
    assert!((sync.latency_ms - 8.0).abs() < 1e-9 && sync.sigma_ms.unwrap() < 1e-9);
    assert!(s.last_error.as_deref().unwrap().contains("NaN"));
    send(&mut d, cmd("CapturePointCloud", "1", json!({"action": "start"})), 2600 * MS);
    let effects = d.drain();
    assert!(matches!(&effects[0], Effect::State(s) if s.mode == DeviceMode::Capturing), "{effects:?}");
    d.tick(3000 * MS);
    d.tick(3600 * MS);
    assert_eq!(d.drain().len(), 1, "periodic after the mode change");
    let json = serde_json::to_value(d.device_state(3600 * MS)).unwrap();
    for key in ["mode", "points", "profile_rate_hz", "pose_rate_hz", "pose_age_ms", "interpolation_gaps", "last_error", "sync"] {
        assert!(json.get(key).is_some(), "{key}");
    }
}

#[test]
fn record_saves_each_capture_once() {
    let dir = tempfile::tempdir().unwrap();
    let mut config = ScannerConfig::new("s", "r");
    config.record_dir = Some(dir.path().to_path_buf());
    let mut d = ScannerDevice::new(config, CountingStore::default());
    send(&mut d, cmd("CapturePointCloud", "1", json!({"action": "start"})), 0);
    stream(&mut d, 0, 100 * MS);
    send(&mut d, cmd("CapturePointCloud", "2", json!({"action": "stop"})), 100 * MS);
    stream(&mut d, 100 * MS, 200 * MS);
    // The session is written on the worker: the stop replies once it is done.
    assert_eq!(replies(&mut d).len(), 1, "only the start's reply so far");
    assert_eq!(d.mode(), ModeName::Exporting);
    let job = d.take_job().expect("the stop's recording");
    assert_eq!(job.kind(), JobKind::Record);
    d.on_job_done(job.run(), 200 * MS);
    let r = replies(&mut d);
    assert_eq!(d.mode(), ModeName::Idle);
    assert_eq!(result(&r[0])["session"], json!(dir.path().join("s-1.mcap")));
    assert_eq!(result(&r[0])["profiles"], 20);
    // Robot states after the stop that still fall in the capture changed it: saved again.
    send(&mut d, cmd("ExportPointCloud", "3", json!({"dir": dir.path(), "formats": ["ply"]})), 300 * MS);
    assert_eq!(result(&one_reply(&mut d))["session"], json!(dir.path().join("s-1.mcap")));
    assert_eq!(d.store().unwrap().recorded.len(), 2);
    send(&mut d, cmd("ExportPointCloud", "4", json!({"dir": dir.path(), "formats": ["ply"]})), 400 * MS);
    assert!(one_reply(&mut d).is_ok());
    assert_eq!(d.store().unwrap().recorded.len(), 2, "unchanged since: not written again");
}

#[test]
fn detect_edge_arguments_and_states() {
    let mut d = device();
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (json!({"voxel": "fine"}), "args.voxel"),
        (json!({"voxel": -1.0}), "voxel_mm"),
        (json!({"voxel": 0}), "voxel_mm"),
        (json!({"all_edges": 1}), "args.all_edges"),
        (json!({"dir": 7}), "args.dir"),
        (json!({"edges": true}), "unknown field"),
    ];
    for (args, wanted) in cases {
        send(&mut d, cmd("DetectEdge", "d", args.clone()), 0);
        let r = one_reply(&mut d);
        assert_eq!(r.code(), Some(ErrorCode::BadArgs), "{args}: {r:?}");
        assert!(message(&r).contains(wanted), "{args}: {}", message(&r));
    }
    send(&mut d, cmd("CapturePointCloud", "1", json!({"action": "start"})), 0);
    assert!(one_reply(&mut d).is_ok());
    stream(&mut d, 0, 100 * MS);
    send(&mut d, cmd("DetectEdge", "2", json!({})), 100 * MS);
    let r = one_reply(&mut d);
    assert_eq!(r.code(), Some(ErrorCode::WrongState), "while capturing");
    assert!(message(&r).contains("stop it before DetectEdge"), "{r:?}");
    send(&mut d, cmd("CapturePointCloud", "3", json!({"action": "stop"})), 100 * MS);
    stream(&mut d, 100 * MS, 200 * MS);
    assert!(replies(&mut d).iter().all(Reply::is_ok));
    let file = dir.path().join("a-file");
    std::fs::write(&file, b"").unwrap();
    send(&mut d, cmd("DetectEdge", "4", json!({"dir": file.join("sub")})), 200 * MS);
    assert_eq!(one_reply(&mut d).code(), Some(ErrorCode::BadArgs), "an unwritable dir");
    // At most ten points here: too few for the neighbourhood, a clear wrong_state.
    send(&mut d, cmd("DetectEdge", "5", json!({"voxel": 0.5})), 200 * MS);
    let r = one_reply(&mut d);
    assert_eq!(r.code(), Some(ErrorCode::WrongState), "{r:?}");
    assert!(message(&r).contains("too few posed points"), "{}", message(&r));
    assert_eq!(d.mode(), ModeName::Idle);
}

#[test]
fn a_single_line_waits_for_a_running_export_and_late_states_are_queued() {
    let mut d = device();
    send(&mut d, cmd("CapturePointCloud", "1", json!({"action": "start"})), 0);
    stream(&mut d, 0, 100 * MS);
    send(&mut d, cmd("CapturePointCloud", "2", json!({"action": "stop"})), 100 * MS);
    stream(&mut d, 100 * MS, 200 * MS);
    assert_eq!(replies(&mut d).len(), 2);
    let dir = tempfile::tempdir().unwrap();
    // The export's job is held (not run): the device is exporting.
    d.on_command(&parse_command(cmd("ExportPointCloud", "3", json!({"dir": dir.path()})).to_string().as_bytes()).unwrap(), 200 * MS);
    let job = d.take_job().unwrap();
    assert_eq!(d.mode(), ModeName::Exporting);
    let poses_before = job.store.poses.len();
    send(&mut d, cmd("CaptureSingleLine", "4", json!({})), 200 * MS);
    stream(&mut d, 200 * MS, 300 * MS);
    d.on_pose(pose(60 * MS, 0.6), 300 * MS); // a late state inside the capture: queued
    assert!(replies(&mut d).is_empty(), "the single line waits for the store");
    send(&mut d, cmd("Status", "5", json!({})), 300 * MS);
    // The five states streamed within a second of the capture's end and the late one.
    assert_eq!(result(&one_reply(&mut d))["queued_poses"], 6);
    d.on_job_done(job.run(), 300 * MS);
    let r = replies(&mut d);
    assert_eq!(r.iter().map(|r| r.id.clone().unwrap()).collect::<Vec<_>>(), ["3", "4"], "{r:?}");
    assert!(r.iter().all(Reply::is_ok), "{r:?}");
    assert_eq!(d.store().unwrap().poses.len(), poses_before + 6, "the queued states went in");
    // A single line that the job outlasts says why.
    d.on_command(&parse_command(cmd("ExportPointCloud", "6", json!({"dir": dir.path()})).to_string().as_bytes()).unwrap(), 400 * MS);
    let job = d.take_job().unwrap();
    send(&mut d, cmd("CaptureSingleLine", "7", json!({})), 400 * MS);
    stream(&mut d, 400 * MS, 500 * MS);
    d.tick(1500 * MS);
    let r = replies(&mut d);
    assert_eq!((r.len(), r[0].code()), (1, Some(ErrorCode::WrongState)), "{r:?}");
    assert!(message(&r[0]).contains("export or detection held the capture"), "{}", message(&r[0]));
    d.on_job_done(job.run(), 1500 * MS);
    assert!(replies(&mut d)[0].is_ok());
}
