//! The networked cell's acceptance checks (issue 9, "Done when"), through the interface they
//! name: `swath serve --broker … --scanner-id ID --robot-id RID --scene steel-node` and `swath
//! robot-sim --broker … --robot-id RID` in the background, driven by an independent client
//! (paho-mqtt 2.1, `tests/mqtt/paho_client.py`), each test on a real Mosquitto and again on
//! serve's embedded broker:
//!
//! * a full capture → export (PLY, PCD, TXT, STL) checked against the twin's true surface;
//! * every error path of the command protocol, each answered with its code, the devices going on;
//! * an outage mid-capture with nothing lost: on Mosquitto a broker restart; the embedded broker
//!   lives and dies with `swath serve`, so there the robot's connection is dropped instead.
//!
//! Needs `SWATH_PYTHON` (a python with paho-mqtt 2.1.0) and Mosquitto: `./scripts/test` sets both
//! up. About 40 s in a debug build.

mod common;

use std::net::SocketAddr;
use std::time::{Duration, Instant};

use serde_json::{json, Value};
use swath_testdata::cell::{Cell, CellBroker, CellSpec};
use swath_testdata::mosquitto::free_port;
use swath_testdata::proxy::CutProxy;
use swath_testdata::Paho;

use common::cell::{
    code, command_until_replied, f, home, ok_result, shifted, start_cell, sweep, truth_of, wait_pose_stream, Broker, TestCell,
};
use common::{s, swath};

/// Capture → export of the 60 mm sweep; every file written, the cloud on the true surface.
fn capture_and_export_match_the_twin(broker: Broker) {
    let out = tempfile::tempdir().expect("tempdir");
    let record = out.path().join("sessions");
    let (scanner, robot) = (format!("scan-e2e-{}", broker.name()), format!("robot-e2e-{}", broker.name()));
    let tc = start_cell(broker, &scanner, &robot, &["--record", s(&record)]);
    let dir = out.path().join("export");
    let r = sweep(&tc.cell, &dir, &["ply", "pcd", "txt", "stl"]);
    assert_eq!(r.stopped["last_profile_posed"], true, "{}", r.stopped);
    let e = &r.exported;
    let profiles = e["profiles"].as_u64().expect("profiles");
    // 1 s of motion at 200 profiles/s plus the standstill around it.
    assert!(profiles > 150, "{e}");
    assert_eq!((e["unposed_profiles"].as_u64(), e["seq_gaps"].as_u64()), (Some(0), Some(0)), "{e}");
    let truth = truth_of(&dir.join("cloud.ply"));
    eprintln!(
        "{}: {profiles} profiles, {} points, RMS {:.4} mm, P99 {:.4} mm to the true surface; MoveLinear reply {:.0} ms",
        broker.name(),
        truth.points,
        truth.rms_mm,
        truth.p99_mm,
        r.move_ms
    );
    assert!(truth.points > 20_000, "{truth:?}");
    // Measured RMS 0.018–0.019 mm, P99 0.049–0.050 mm (the profiler's noise); the bound leaves
    // room and still fails a cloud posed one 8 ms latency off (0.5 mm at 60 mm/s).
    assert!(truth.rms_mm < 0.05 && truth.p99_mm < 0.15, "{truth:?}");
    // The other formats hold the same points (PCD and TXT read back independently of PLY).
    for other in ["cloud.pcd", "cloud.txt"] {
        let t = truth_of(&dir.join(other));
        assert_eq!(t.points, truth.points, "{other}");
    }
    let stl = std::fs::read(dir.join("mesh.stl")).expect("mesh.stl");
    let triangles = u32::from_le_bytes(stl[80..84].try_into().expect("STL header"));
    assert!(triangles > 10_000 && stl.len() == 84 + 50 * triangles as usize, "{triangles} triangles, {} bytes", stl.len());
    assert_eq!(e["points"].as_u64(), Some(truth.points as u64), "{e}");

    // The recorded session, rebuilt by `swath build`, is the exported cloud byte for byte.
    let session = r.stopped["session"].as_str().expect("--record saved the capture");
    let rebuilt = out.path().join("rebuilt.ply");
    let (built, _, stderr) = swath(&["build", session, "--organised", "--out", s(&rebuilt)]);
    assert!(built, "{stderr}");
    let same = std::fs::read(&rebuilt).expect("rebuilt") == std::fs::read(dir.join("cloud.ply")).expect("cloud.ply");
    assert!(same, "the rebuilt session differs from the export, byte for byte");
}

#[test]
fn capture_and_export_match_the_twin_on_mosquitto() {
    capture_and_export_match_the_twin(Broker::Mosquitto);
}

#[test]
fn capture_and_export_match_the_twin_on_the_embedded_broker() {
    capture_and_export_match_the_twin(Broker::Embedded);
}

/// Every error path: malformed JSON (`bad_json`, id null), an unknown command, wrong argument
/// types, commands in the wrong state, garbage robot states; the devices answer each with its
/// code and go on working.
fn every_error_path_gets_its_reply(broker: Broker) {
    let (scanner, robot) = (format!("scan-err-{}", broker.name()), format!("robot-err-{}", broker.name()));
    let tc = start_cell(broker, &scanner, &robot, &[]);
    let (cell, paho) = (&tc.cell, tc.cell.client());
    let home = home(cell);
    for device in [scanner.as_str(), robot.as_str()] {
        let reply = |payload: &str| -> Value {
            paho.raw(&format!("{device}/cmd"), payload, Some(&format!("{device}/reply"))).unwrap_or_else(|e| panic!("{e}"))
        };
        for malformed in ["{\"command\": \"Status\", ", "not json", "[1, 2]", "{\"command\": \"Status\"}"] {
            let r = reply(malformed);
            assert_eq!((code(&r).as_str(), &r["id"]), ("bad_json", &Value::Null), "{malformed}: {r}");
        }
        let r = reply(r#"{"id": "no-name"}"#);
        assert_eq!((code(&r).as_str(), &r["id"]), ("bad_json", &json!("no-name")), "{r}");
        let r = reply(r#"{"command": "Status", "id": "a5", "args": 5}"#);
        assert_eq!((code(&r).as_str(), &r["id"]), ("bad_args", &json!("a5")), "{r}");
        let r = paho.command(device, "Teleport", &json!({})).expect("reply");
        assert_eq!(code(&r), "unknown_command", "{r}");
        assert!(r["error"]["message"].as_str().unwrap_or("").contains("Teleport"), "{r}");
    }

    // The scanner: wrong argument types and values, the wrong state.
    let scan = |name: &str, args: Value| cell.scanner(name, &args).unwrap_or_else(|e| panic!("{e}"));
    for (name, args, want) in [
        ("CapturePointCloud", json!({"action": "go"}), "bad_args"),
        ("CapturePointCloud", json!({"action": 5}), "bad_args"),
        ("CapturePointCloud", json!({}), "bad_args"),
        ("CapturePointCloud", json!({"action": "stop"}), "wrong_state"),
        ("ExportPointCloud", json!({"dir": "/tmp", "formats": ["obj"]}), "bad_args"),
        ("ExportPointCloud", json!({"dir": "/tmp", "formats": "ply"}), "bad_args"),
        ("ExportPointCloud", json!({"dir": 5}), "bad_args"),
        ("ExportPointCloud", json!({"dir": "/tmp", "formats": ["ply"]}), "wrong_state"),
    ] {
        let r = scan(name, args.clone());
        assert_eq!(code(&r), want, "{name} {args}: {r}");
        assert!(!r["error"]["message"].as_str().unwrap_or("").is_empty(), "{r}");
    }
    let r = scan("CapturePointCloud", json!({"action": "start"}));
    assert_eq!(r["ok"], true, "{r}");
    assert_eq!(code(&scan("CapturePointCloud", json!({"action": "start"}))), "wrong_state");
    assert_eq!(scan("CapturePointCloud", json!({"action": "stop"}))["ok"], true);
    assert_eq!(scan("ClearPointCloud", json!({}))["ok"], true);

    // The robot: wrong types, an impossible speed, a malformed target, a move while moving.
    let rob = |name: &str, args: Value| cell.robot(name, &args).unwrap_or_else(|e| panic!("{e}"));
    let r = rob("MoveLinear", json!({"target": home, "speed_mm_s": "fast"}));
    assert_eq!(code(&r), "bad_args");
    assert!(r["error"]["message"].as_str().unwrap_or("").contains("speed_mm_s"), "{r}");
    let mut no_c = home.clone();
    no_c.as_object_mut().expect("pose object").remove("C");
    for (name, args) in [
        ("MoveLinear", json!({"target": home, "speed_mm_s": 1e9})),
        ("MoveLinear", json!({"target": home, "speed_mm_s": -5.0})),
        ("MoveLinear", json!({"target": no_c, "speed_mm_s": 30.0})),
        ("MoveLinear", json!({"target": "home", "speed_mm_s": 30.0})),
        ("RunPath", json!({"targets": home, "speed_mm_s": 30.0})),
    ] {
        assert_eq!(code(&rob(name, args.clone())), "bad_args", "{name} {args}");
    }
    std::thread::scope(|scope| {
        let slow = cell.client().clone().timeout(Duration::from_secs(30));
        let robot = robot.as_str();
        let far = shifted(&home, 30.0);
        let first = scope.spawn(move || slow.command(robot, "MoveLinear", &json!({"target": far, "speed_mm_s": 15.0})));
        let deadline = Instant::now() + Duration::from_secs(20);
        while rob("Status", json!({}))["result"]["busy"] != true {
            assert!(Instant::now() < deadline, "the first MoveLinear never started");
            std::thread::sleep(Duration::from_millis(50));
        }
        assert_eq!(code(&rob("MoveLinear", json!({"target": home, "speed_mm_s": 30.0}))), "wrong_state");
        let first = first.join().expect("thread").expect("first MoveLinear's reply");
        assert_eq!(first["ok"], true, "{first}");
    });

    // Garbage on the robot's state topic (not JSON, a pose with a string, a NaN spelled out):
    // the scanner counts it and goes on posing the real states.
    let state_topic = format!("{robot}/state");
    for garbage in ["{\"X\": ", r#"{"X": "a", "Y": 0, "Z": 0, "A": 0, "B": 0, "C": 0}"#, r#"{"X": NaN}"#] {
        paho.publish(&state_topic, garbage, false).unwrap_or_else(|e| panic!("{e}"));
    }
    wait_pose_stream(cell);
    let line = scan("CaptureSingleLine", json!({}));
    assert!(f(&line["result"]["count"]) > 100.0, "{line}");
    let status = scan("Status", json!({}));
    assert_eq!(status["result"]["state"]["mode"], "idle", "{status}");
    assert_eq!(status["result"]["cell"]["name"], "steel-node (simulated)", "{status}");
    assert_eq!(rob("Status", json!({}))["ok"], true);
}

#[test]
fn every_error_path_gets_its_reply_on_mosquitto() {
    every_error_path_gets_its_reply(Broker::Mosquitto);
}

#[test]
fn every_error_path_gets_its_reply_on_the_embedded_broker() {
    every_error_path_gets_its_reply(Broker::Embedded);
}

/// A 3 s sweep (60 mm at 20 mm/s) with `outage` 0.8 s into it; then the motion's end, the
/// robot's resend of what it queued offline, stop and export: every profile posed, no seq gap,
/// on the true surface. `what` names the outage in messages.
fn sweep_through_an_outage(cell: &Cell, what: &str, outage: impl FnOnce()) -> Value {
    let (scanner, robot) = (cell.scanner_id(), cell.robot_id());
    let home = home(cell);
    wait_pose_stream(cell);
    cell.scanner_ok("CapturePointCloud", &json!({"action": "start"})).unwrap_or_else(|e| panic!("{e}"));
    // The command is published, not awaited: its reply may go out while this client cannot hear it.
    let target = shifted(&home, 60.0);
    let sweep = json!({"command": "MoveLinear", "id": "sweep", "args": {"target": target, "speed_mm_s": 20.0}});
    let paho = cell.client().clone();
    paho.publish(&format!("{robot}/cmd"), &sweep.to_string(), false).unwrap_or_else(|e| panic!("{e}"));
    std::thread::sleep(Duration::from_millis(800));
    outage();
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let status = command_until_replied(&paho, robot, "Status", &json!({}));
        if status["result"]["busy"] == false {
            assert!((f(&status["result"]["pose"]["X"]) - f(&target["X"])).abs() < 1e-6, "{status}");
            break;
        }
        assert!(Instant::now() < deadline, "{what}: the robot is still moving: {status}");
        std::thread::sleep(Duration::from_millis(200));
    }
    std::thread::sleep(Duration::from_secs(3));
    command_until_replied(&paho, scanner, "Status", &json!({}));
    let long = paho.clone().timeout(Duration::from_secs(60));
    ok_result(long.command(scanner, "CapturePointCloud", &json!({"action": "stop"})));
    let out = tempfile::tempdir().expect("tempdir");
    let e = ok_result(long.command(scanner, "ExportPointCloud", &json!({"dir": out.path(), "formats": ["ply"]})));
    let truth = truth_of(&out.path().join("cloud.ply"));
    let status = ok_result(paho.command(scanner, "Status", &json!({})));
    eprintln!(
        "{what}: {} profiles, {} unposed, {} seq gaps, scanner reconnects {}; {} points, RMS {:.4} mm, P99 {:.4} mm",
        e["profiles"], e["unposed_profiles"], e["seq_gaps"], status["state"]["reconnects"], truth.points, truth.rms_mm, truth.p99_mm
    );
    // ≥ 3 s of motion at 200 profiles/s, plus the wait before the stop.
    assert!(f(&e["profiles"]) > 600.0, "{what}: {e}");
    assert_eq!((e["unposed_profiles"].as_u64(), e["seq_gaps"].as_u64()), (Some(0), Some(0)), "{what}: {e}");
    assert!(truth.rms_mm < 0.05 && truth.p99_mm < 0.15, "{what}: {truth:?}");
    status
}

/// Mosquitto (no persistence: every session and subscription lost) killed for 1.5 s in the
/// middle of a 3 s sweep: both devices reconnect and re-subscribe, the robot resends its queued
/// states with their `t` and `seq`, and nothing is lost.
#[test]
fn a_broker_restart_mid_capture_loses_nothing() {
    let mut tc = start_cell(Broker::Mosquitto, "scan-restart", "robot-restart", &[]);
    let TestCell { cell, mosquitto } = &mut tc;
    let m = mosquitto.as_mut().expect("a Mosquitto cell");
    let status = sweep_through_an_outage(cell, "broker restart", || {
        m.stop().unwrap_or_else(|e| panic!("{e}"));
        std::thread::sleep(Duration::from_millis(1500));
        m.resume().unwrap_or_else(|e| panic!("{e}"));
    });
    assert!(f(&status["state"]["reconnects"]) >= 1.0, "{status}");
    assert_eq!(m.starts(), 2);
}

/// The embedded broker cannot restart without its scanner, so its outage is the robot's: the
/// robot-sim's connection (through a proxy) cut for 1.5 s mid-sweep and refused meanwhile; it
/// reconnects, resends what it queued, and nothing is lost.
#[test]
fn a_dropped_robot_connection_mid_capture_loses_nothing_on_the_embedded_broker() {
    let port = free_port().unwrap_or_else(|e| panic!("{e}"));
    let proxy = CutProxy::start(SocketAddr::from(([127, 0, 0, 1], port))).unwrap_or_else(|e| panic!("{e}"));
    let mut spec = CellSpec::new(env!("CARGO_BIN_EXE_swath"), "scan-drop", "robot-drop");
    spec.robot_broker = Some(proxy.url());
    let cell = Cell::start(spec, CellBroker::Embedded { port }, Paho::new(port)).unwrap_or_else(|e| panic!("{e}"));
    sweep_through_an_outage(&cell, "robot connection dropped", || {
        proxy.cut();
        std::thread::sleep(Duration::from_millis(1500));
        proxy.restore();
    });
    assert!(proxy.connections() >= 2, "the robot never reconnected through the proxy: {} connections", proxy.connections());
}
