//! The cell harness itself (`swath_testdata::cell`), run against tests/mqtt/fake_cell.py — a
//! stand-in with swath serve's and robot-sim's command line and topics — so the harness is known
//! to work before the real devices use it.

use std::ffi::OsString;
use std::time::{Duration, Instant};

use serde_json::json;
use swath_testdata::cell::{Cell, CellSpec};
use swath_testdata::{paho, workspace_root, Mosquitto, MosquittoConfig};

fn fake_spec(scanner: &str, robot: &str) -> CellSpec {
    let python = paho::python().unwrap_or_else(|e| panic!("{e}"));
    let mut spec = CellSpec::new(python, scanner, robot);
    spec.swath.push(OsString::from(workspace_root().join("tests/mqtt/fake_cell.py")));
    spec.ready_timeout = Duration::from_secs(20);
    spec
}

#[test]
fn a_cell_comes_up_on_mosquitto_and_answers_both_devices() {
    let m = Mosquitto::start(MosquittoConfig::default()).unwrap_or_else(|e| panic!("{e}"));
    let mut cell = Cell::on_mosquitto(fake_spec("scanner-7", "robot-7"), &m).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(cell.scanner_state().expect("state"), json!({"mode": "idle", "fake": true}));
    let result = cell.scanner_ok("Status", &json!({"x": 1})).expect("Status");
    assert_eq!(result, json!({"command": "Status", "args": {"x": 1}}));
    let result = cell.robot_ok("MoveLinear", &json!({"speed_mm_s": 10})).expect("MoveLinear");
    assert_eq!(result["command"], "MoveLinear");
    let bad = cell.client().raw("scanner-7/cmd", "{oops", Some("scanner-7/reply")).expect("a reply");
    assert_eq!((bad["id"].clone(), bad["error"]["code"].clone()), (json!(null), json!("bad_json")));
    // The processes' output is kept for failure messages.
    let report = cell.report();
    assert!(report.contains("fake serve scanner-7 on mqtt://127.0.0.1:"), "{report}");
    assert!(report.contains("fake robot-sim robot-7"), "{report}");
}

#[test]
fn a_device_that_exits_at_start_fails_the_cell_at_once_with_its_log() {
    // fake_cell.py has no embedded broker: serve exits 3 with a message, and the start says so
    // well before its 20 s timeout.
    let started = Instant::now();
    let err = Cell::embedded(fake_spec("scanner-8", "robot-8")).expect_err("no embedded broker in the fake");
    assert!(started.elapsed() < Duration::from_secs(15), "{:?}", started.elapsed());
    let text = err.to_string();
    assert!(text.contains("exited before its broker listened"), "{text}");
    assert!(text.contains("no embedded broker here"), "{text}");
}

#[test]
fn eight_fake_cells_share_one_mosquitto_without_crosstalk() {
    let m = Mosquitto::start(MosquittoConfig::default()).unwrap_or_else(|e| panic!("{e}"));
    let cells: Vec<Cell> =
        (1..=8).map(|i| Cell::on_mosquitto(fake_spec(&format!("s{i}"), &format!("r{i}")), &m).unwrap_or_else(|e| panic!("{e}"))).collect();
    std::thread::scope(|scope| {
        for (i, cell) in cells.iter().enumerate() {
            scope.spawn(move || {
                let got = cell.scanner_ok("Status", &json!({"cell": i})).expect("Status");
                assert_eq!(got["args"], json!({"cell": i}));
            });
        }
    });
}

#[test]
fn paho_times_repeated_commands_and_counts_message_rates() {
    let m = Mosquitto::start(MosquittoConfig::default()).unwrap_or_else(|e| panic!("{e}"));
    let cell = Cell::on_mosquitto(fake_spec("scanner-9", "robot-9"), &m).unwrap_or_else(|e| panic!("{e}"));
    let timed = cell.client().command_repeat("scanner-9", "Status", &json!({}), 20).expect("20 commands");
    let replies = timed["replies"].as_array().expect("replies");
    assert_eq!(replies.len(), 20);
    assert!(replies.iter().all(|r| r["ok"] == true), "{timed}");
    let lat = &timed["latency_ms"];
    let (min, median, max) = (lat["min"].as_f64(), lat["median"].as_f64(), lat["max"].as_f64());
    assert!(matches!((min, median, max), (Some(a), Some(b), Some(c)) if 0.0 < a && a <= b && b <= c), "{lat}");
    // fake_cell.py's robot publishes at 50 Hz (a sleep loop: a little under).
    let counted = cell.client().summary(&["robot-9/state"], Duration::from_secs(2)).expect("summary");
    let rate = counted["topics"]["robot-9/state"]["rate_hz"].as_f64().expect("a rate");
    assert!((30.0..=52.0).contains(&rate), "{counted}");
}
