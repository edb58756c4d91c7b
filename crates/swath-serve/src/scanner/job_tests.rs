//! Exports and detections off the command loop, on the real capture store: a small simulated
//! capture of the twin's steel node (swath-twin's profiler at the poses of a 60 mm sweep from the
//! cell's home, the robot states stamped with their source time), truth from swath-twin.

use std::path::Path;

use serde_json::{json, Value};
use swath_capture::{Capture, CaptureConfig, PoseTime};
use swath_geom::Iso3;
use swath_twin::scenes::steel_node::weld_junctions;
use swath_twin::seam_truth::{score_seams, ReportedPath};
use swath_twin::{ProfilerModel, SimulatedSensor, Surface};

use super::*;
use crate::wire::{message, parse_command, result};

const MS: i64 = 1_000_000;
/// Capture start, ns (any epoch works; not 0, to catch sign slips).
const T0: i64 = 1_000_000_000_000;

/// Robot states (50 Hz) and profiles (200 Hz, 400 samples) of a 60 mm sweep in +X from home at
/// 50 mm/s, ray cast on the cell's steel-node scene at the true pose.
struct Sweep {
    poses: Vec<PoseSample>,
    profiles: Vec<Profile>,
}

fn sweep() -> Sweep {
    let cell = swath_simcell::steel_node_cell().unwrap();
    let scene = swath_simcell::steel_node_scene(&cell).unwrap();
    let caster = scene.raycaster().unwrap();
    let surface = Surface::from_scene(&caster, &scene).unwrap();
    let model = ProfilerModel { samples: 400, ..ProfilerModel::lj_x8400() };
    let home = cell.home_base_from_tcp;
    let at = |t: i64| Iso3::translation(50.0 * (t - T0) as f64 * 1e-9, 0.0, 0.0) * home;
    let end = T0 + 1200 * MS;
    let poses = (0..)
        .map(|k| T0 - 100 * MS + k * 20 * MS)
        .take_while(|&t| t <= end + 100 * MS)
        .enumerate()
        .map(|(k, t)| PoseSample {
            base_from_tcp: at(t.max(T0).min(end)),
            source_nanos: Some(t),
            seq: Some(k as u64),
            arrival_nanos: t + 8 * MS,
        })
        .collect();
    let profiles = (0..)
        .map(|k| T0 + k * 5 * MS)
        .take_while(|&t| t < end)
        .enumerate()
        .map(|(k, t)| model.measure(&surface, &cell.base_from_sensor(&at(t)), t, k as u64).unwrap())
        .collect();
    Sweep { poses, profiles }
}

fn capture_device(spill: &Path) -> ScannerDevice<Capture> {
    let cell = swath_simcell::steel_node_cell().unwrap();
    let capture =
        Capture::new(CaptureConfig { cell, time: PoseTime::Source, spill_dir: spill.to_path_buf(), ..CaptureConfig::default() }).unwrap();
    ScannerDevice::new(ScannerConfig::new("scanner1", "robot1"), capture)
}

fn send<S: Store>(d: &mut ScannerDevice<S>, name: &str, id: &str, args: Value, now: i64) {
    let payload = json!({"command": name, "id": id, "args": args}).to_string();
    d.on_command(&parse_command(payload.as_bytes()).unwrap(), now);
}

fn replies<S: Store>(d: &mut ScannerDevice<S>) -> Vec<Reply> {
    d.drain().into_iter().filter_map(|e| if let Effect::Reply(r) = e { Some(r) } else { None }).collect()
}

fn states(effects: &[Effect]) -> Vec<DeviceState> {
    effects.iter().filter_map(|e| if let Effect::State(s) = e { Some((**s).clone()) } else { None }).collect()
}

/// The sweep captured: start, every state and profile in time order, stop (covered at once).
fn captured(d: &mut ScannerDevice<Capture>, sweep: &Sweep) {
    for p in sweep.poses.iter().filter(|p| p.source_nanos.unwrap() < T0) {
        d.on_pose(*p, p.arrival_nanos);
    }
    send(d, "CapturePointCloud", "start", json!({"action": "start"}), T0);
    let mut poses = sweep.poses.iter().filter(|p| p.source_nanos.unwrap() >= T0).peekable();
    for profile in &sweep.profiles {
        while let Some(p) = poses.next_if(|p| p.arrival_nanos <= profile.stamp_nanos + MS) {
            d.on_pose(*p, p.arrival_nanos);
        }
        d.on_profile(profile.clone(), profile.stamp_nanos + MS);
    }
    let stop = sweep.profiles.last().unwrap().stamp_nanos + 2 * MS;
    send(d, "CapturePointCloud", "stop", json!({"action": "stop"}), stop);
    for p in poses {
        d.on_pose(*p, p.arrival_nanos);
    }
    let r = replies(d);
    assert_eq!(r.len(), 2, "{r:?}");
    assert!(r.iter().all(Reply::is_ok), "{r:?}");
    assert_eq!(result(&r[1])["profiles"], sweep.profiles.len());
    assert_eq!(result(&r[1])["unposed_profiles"], 0);
}

/// Runs the job the last command started, at once, and returns its reply.
fn run_now(d: &mut ScannerDevice<Capture>, now: i64) -> Reply {
    let job = d.take_job().expect("a job was started");
    d.on_job_done(job.run(), now);
    let r = replies(d);
    assert_eq!(r.len(), 1, "{r:?}");
    r.into_iter().next().unwrap()
}

#[test]
fn detect_edge_replies_the_seams_json_of_the_capture_near_the_true_junctions() {
    let sweep = sweep();
    let spill = tempfile::tempdir().unwrap();
    let mut d = capture_device(spill.path());
    captured(&mut d, &sweep);
    let out = tempfile::tempdir().unwrap();
    let now = T0 + 5000 * MS;
    send(&mut d, "DetectEdge", "edges", json!({"voxel": 0.5, "dir": out.path()}), now);
    assert_eq!(d.mode(), ModeName::Detecting);
    let effects = d.drain();
    assert!(states(&effects).last().is_some_and(|s| s.mode == DeviceMode::Detecting), "published at once: {effects:?}");
    let r = run_now(&mut d, now + 100 * MS);
    assert!(r.is_ok(), "{r:?}");
    assert_eq!(d.mode(), ModeName::Idle);
    let value = result(&r);
    let seams = value["seams"].as_array().expect("seams");
    println!("{} voxelled points, {} seams, stats {}", value["points"], seams.len(), value["stats"]);
    assert!(value["points"].as_u64().unwrap() > 10_000, "{}", value["points"]);
    assert!(value.get("edges").is_none(), "convex edges only with all_edges");
    // The shape `swath seams --json` prints: points, length, closed, tangents, normals, flags.
    let mut points_of = Vec::new();
    let mut closed = Vec::new();
    for s in seams {
        for key in ["kind", "points", "length_mm", "closed", "tangents", "normals", "extrapolated"] {
            assert!(s.get(key).is_some(), "{key} in {s}");
        }
        assert_eq!(s["kind"], "concave");
        let points: Vec<[f64; 3]> = serde_json::from_value(s["points"].clone()).unwrap();
        assert_eq!(s["tangents"].as_array().unwrap().len(), points.len());
        closed.push(s["closed"].as_bool().unwrap());
        points_of.push(points);
    }
    // The seams lie on the node's true junctions (swath-twin's truth, the twin's base frame =
    // this cell's world: the cell puts the part where the twin builds it).
    let paths: Vec<ReportedPath> = points_of.iter().zip(&closed).map(|(p, &c)| ReportedPath { points: p, closed: c }).collect();
    let score = score_seams(&[], &paths, &weld_junctions());
    println!("{score:?}");
    assert!(!paths.is_empty(), "a sweep over the RO foot shows some of its seam");
    assert!(score.reported_mm > 20.0, "{score:?}");
    assert!(score.false_mm <= 3.0, "false seam length {} mm (target ≤ 20)", score.false_mm);
    // dir: seams.json holds the reply's seams, seams.ply one point per path point.
    let written: Value = serde_json::from_str(&std::fs::read_to_string(out.path().join("seams.json")).unwrap()).unwrap();
    assert_eq!(written["seams"], value["seams"]);
    let ply = swath_io::read_cloud_file(&out.path().join("seams.ply")).unwrap();
    assert_eq!(ply.len(), paths.iter().map(|p| p.points.len()).sum::<usize>());
    // all_edges adds the convex edges (none in this sweep over the flange: every junction it
    // fits is concave), the seams unchanged.
    send(&mut d, "DetectEdge", "all", json!({"all_edges": true}), now + 200 * MS);
    let all = result(&run_now(&mut d, now + 300 * MS));
    assert!(all["edges"].is_array(), "{all}");
    assert_eq!(all["seams"], value["seams"], "the same seams");
}

#[test]
fn an_export_runs_off_the_loop_and_writes_the_same_bytes_as_one_made_when_idle() {
    let sweep = sweep();
    let spill = tempfile::tempdir().unwrap();
    let mut d = capture_device(spill.path());
    captured(&mut d, &sweep);
    let idle = tempfile::tempdir().unwrap();
    let busy = tempfile::tempdir().unwrap();
    let mut now = T0 + 5000 * MS;
    send(&mut d, "ExportPointCloud", "idle", json!({"dir": idle.path(), "formats": ["ply", "stl"]}), now);
    let r = run_now(&mut d, now);
    assert!(r.is_ok(), "{r:?}");

    // The second export's job is held: the device is exporting until it is handed back.
    send(&mut d, "ExportPointCloud", "slow", json!({"dir": busy.path(), "formats": ["ply", "stl"]}), now);
    let job = d.take_job().expect("job");
    assert_eq!((job.kind(), job.id()), (JobKind::Export, "slow"));
    assert!(d.take_job().is_none(), "handed out once");
    assert!(d.store().is_none(), "the job owns the capture; nothing was copied");
    let effects = d.drain();
    assert!(effects.iter().all(|e| matches!(e, Effect::State(_))), "no reply before it has finished: {effects:?}");
    assert_eq!(states(&effects).last().unwrap().mode, DeviceMode::Exporting);
    // Meanwhile: profiles and robot states keep arriving (counted), one state of the held
    // capture arrives late (queued), Status answers, conflicting commands are refused.
    for k in 0..400 {
        now += 5 * MS;
        let mut p = sweep.profiles[k % sweep.profiles.len()].clone();
        p.stamp_nanos = now - MS;
        d.on_profile(p, now);
        if k % 4 == 0 {
            let t = now - 8 * MS;
            d.on_pose(PoseSample { source_nanos: Some(t), arrival_nanos: now, seq: Some(1000 + k as u64), ..sweep.poses[0] }, now);
        }
    }
    d.on_pose(sweep.poses[10], now);
    d.tick(now);
    send(&mut d, "Status", "st", json!({}), now);
    let r = replies(&mut d);
    let status = result(&r[0]);
    assert_eq!(status["mode"], "exporting");
    assert_eq!(status["state"]["mode"], "exporting");
    assert_eq!(status["job"]["command_id"], "slow");
    assert_eq!(status["queued_poses"], 1, "the late state of the capture waits for the store");
    assert_eq!(status["state"]["profiles"], sweep.profiles.len(), "the held capture's counts");
    assert!(status["state"]["profile_rate_hz"].as_f64().unwrap() > 150.0, "{}", status["state"]);
    assert!(status["state"]["pose_rate_hz"].as_f64().unwrap() > 40.0, "{}", status["state"]);
    d.tick(now + 1100 * MS);
    let periodic = states(&d.drain());
    assert_eq!(periodic.last().map(|s| s.mode), Some(DeviceMode::Exporting), "the periodic state says exporting");
    for (name, args) in [
        ("ClearPointCloud", json!({})),
        ("CapturePointCloud", json!({"action": "start"})),
        ("ExportPointCloud", json!({"dir": idle.path()})),
        ("DetectEdge", json!({})),
    ] {
        send(&mut d, name, "x", args, now);
        let r = replies(&mut d);
        assert_eq!(r.len(), 1, "{name}: {r:?}");
        assert_eq!(r[0].code(), Some(ErrorCode::WrongState), "{name}: {r:?}");
        assert!(message(&r[0]).contains("\"slow\""), "{name}: {}", message(&r[0]));
    }
    // The worker: a thread of its own, as `swath serve` runs it.
    let finished = std::thread::spawn(move || job.run()).join().unwrap();
    d.on_job_done(finished, now);
    let r = replies(&mut d);
    assert_eq!(r.len(), 1, "{r:?}");
    assert_eq!((r[0].id.as_deref(), r[0].is_ok()), (Some("slow"), true), "{r:?}");
    assert_eq!(d.mode(), ModeName::Idle);
    assert_eq!(d.store().unwrap().pose_count(), sweep.poses.len(), "the queued state (a repeat) went in, nothing lost");
    for name in ["cloud.ply", "mesh.stl"] {
        let (a, b) = (std::fs::read(idle.path().join(name)).unwrap(), std::fs::read(busy.path().join(name)).unwrap());
        assert!(a == b && a.len() > 100_000, "{name}: {} vs {} bytes", a.len(), b.len());
    }
    send(&mut d, "ClearPointCloud", "clear", json!({}), now);
    assert!(replies(&mut d)[0].is_ok(), "idle again: clear works");
}
