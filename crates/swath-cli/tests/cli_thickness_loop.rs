//! Issue 11, "closing the loop": a planned raster over the twin's NDE plate run on the networked
//! cell's simulated robot drives the thickness map. `swath plan raster` plans it, `swath thickness
//! map --plan … --broker … --robot-id …` sends it as one `RunPath`, fires the probe where the
//! robot's state stream reports it at each target, and maps those readings. Checked against the
//! plate's true thickness (the scene module's constants, not the code under test) and against the
//! in-process `--plan` map; a robot that falls silent mid-path ends the run with a clear error
//! within its timeout.
//!
//! Needs `SWATH_PYTHON` (paho-mqtt, the cell's readiness checks). About 45 s (the raster's
//! `RunPath` takes 39.7 s of robot time: it stops at each of the 55 targets and turns the probe
//! half a turn at every line's end).

mod common;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;
use swath_testdata::cell::{Cell, CellBroker, CellSpec};
use swath_testdata::mosquitto::free_port;
use swath_testdata::Paho;
use swath_twin::scenes::nde_plate::{SLOT_MM, THICKNESS_MM};

use common::{run_json, s};

/// The raster: over the slot's +x end (x 862 … 942, 11 points 8 mm apart; y −16 … 16, 5 lines),
/// 20 mm stand-off, a probe 100 mm out along the flange's z, 100 mm/s. No point within 2 mm of a
/// slot edge (x = 900, y = ±10), so a reading fired 0.5 mm off its target reads the same wall.
fn raster(dir: &Path) -> std::path::PathBuf {
    let plan = run_json(&[
        "plan",
        "raster",
        "--mesh",
        "nde-plate",
        "--center",
        "902,0,10",
        "--size",
        "80,32",
        "--spacing",
        "8",
        "--standoff",
        "20",
        "--speed",
        "100",
        "--tool",
        "probe",
        "--tool-frame",
        "0,0,100,0,0,0",
    ]);
    assert_eq!(plan["targets"].as_array().expect("targets").len(), 55, "{plan}");
    let path = dir.join("raster.json");
    std::fs::write(&path, plan.to_string()).expect("write the raster");
    path
}

/// The plate's true thickness under (x, y): 10 mm, 8 over the slot (700 < x < 900, |y| < 10).
fn true_thickness(x: f64, y: f64) -> f64 {
    let over_slot = (x - 800.0).abs() < 0.5 * SLOT_MM[0] && y.abs() < 0.5 * SLOT_MM[1];
    if over_slot {
        THICKNESS_MM - SLOT_MM[2]
    } else {
        THICKNESS_MM
    }
}

fn start(robot: &str) -> (Cell, String) {
    let port = free_port().unwrap_or_else(|e| panic!("{e}"));
    let spec = CellSpec::new(env!("CARGO_BIN_EXE_swath"), &format!("scan-{robot}"), robot);
    let cell = Cell::start(spec, CellBroker::Embedded { port }, Paho::new(port)).unwrap_or_else(|e| panic!("{e}"));
    (cell, format!("mqtt://127.0.0.1:{port}"))
}

fn points(map: &Value) -> Vec<(f64, f64, f64)> {
    let p = map["points"].as_array().expect("points");
    let n = |v: &Value| v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"));
    p.iter().map(|p| (n(&p["surface"][0]), n(&p["surface"][1]), n(&p["thickness_mm"]))).collect()
}

#[test]
fn a_raster_run_on_the_robot_maps_the_plates_true_thickness() {
    let dir = tempfile::tempdir().expect("tempdir");
    let plan = raster(dir.path());
    let (cell, url) = start("thk-robot");
    let map = run_json(&[
        "thickness",
        "map",
        "--scene",
        "nde-plate",
        "--plan",
        s(&plan),
        "--broker",
        &url,
        "--robot-id",
        "thk-robot",
        "--nominal",
        "10",
        "--tolerance",
        "0.5",
    ]);
    drop(cell);
    let robot = &map["robot"];
    println!("robot run: {robot}");
    assert_eq!(robot["targets"].as_u64(), Some(55), "{robot}");
    assert_eq!(robot["fired"].as_u64(), Some(55), "{robot}");
    // robot-sim stops at every target, so the nearest state is close: measured 0.049 mm, 0.003°.
    assert!(robot["max_offset_mm"].as_f64().unwrap() <= 0.1, "{robot}");
    assert!(robot["max_angle_deg"].as_f64().unwrap() <= 0.01, "{robot}");
    assert!(robot["missed"].as_array().is_some_and(Vec::is_empty), "{robot}");
    assert_eq!(map["readings"].as_u64(), Some(55));
    // Over the slot: x 862 … 894 (5 points) on y −8, 0, 8 (3 lines): 15 readings of 8 mm.
    assert_eq!(map["abnormal_readings"].as_u64(), Some(15));
    let robot_points = points(&map);
    let mut worst: f64 = 0.0;
    for &(x, y, d) in &robot_points {
        worst = worst.max((d - true_thickness(x, y)).abs());
    }
    println!("largest error against the true thickness: {worst:.4} mm");
    assert!(worst < 0.02, "largest error {worst} mm (measured 0.0110)");
    // The in-process map of the same plan: the same readings (same noise seeds), placed at the
    // plan's targets rather than at the reported poses.
    let local = run_json(&["thickness", "map", "--scene", "nde-plate", "--plan", s(&plan), "--nominal", "10", "--tolerance", "0.5"]);
    let local_points = points(&local);
    assert_eq!(local_points.len(), robot_points.len());
    let (mut placed, mut thick): (f64, f64) = (0.0, 0.0);
    for (a, b) in robot_points.iter().zip(&local_points) {
        placed = placed.max((a.0 - b.0).hypot(a.1 - b.1));
        thick = thick.max((a.2 - b.2).abs());
    }
    println!("robot vs in-process map: placement ≤ {placed:.4} mm, thickness ≤ {thick:.6} mm");
    assert!(placed <= 0.1 && thick < 1e-9, "{placed} {thick} (measured 0.0488 mm, 0)");
    assert_eq!(local["abnormal_readings"], map["abnormal_readings"]);
    assert_eq!(local["triangles"], map["triangles"]);
}

#[test]
fn a_robot_that_stops_streaming_mid_path_ends_the_map_with_a_clear_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    let plan = raster(dir.path());
    let (mut cell, url) = start("thk-silent");
    let child = Command::new(env!("CARGO_BIN_EXE_swath"))
        .args(["thickness", "map", "--scene", "nde-plate", "--plan", s(&plan), "--broker", &url, "--robot-id", "thk-silent"])
        .args(["--robot-timeout-s", "2"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start swath thickness map");
    std::thread::sleep(Duration::from_secs(3)); // the path (≈ 40 s) is under way
    cell.robot.kill();
    let killed = Instant::now();
    let out = child.wait_with_output().expect("wait for swath thickness map");
    let waited = killed.elapsed();
    let stderr = String::from_utf8_lossy(&out.stderr);
    println!("after {:.1} s: {stderr}", waited.as_secs_f64());
    assert!(!out.status.success(), "the map succeeded without its robot");
    assert!(stderr.contains("stopped streaming") && stderr.contains("thk-silent/state"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(waited < Duration::from_secs(10), "took {waited:?} to give up");
}

#[test]
fn bad_robot_arguments_are_refused_clearly() {
    let dir = tempfile::tempdir().expect("tempdir");
    let plan = raster(dir.path());
    let port = free_port().unwrap_or_else(|e| panic!("{e}"));
    let nobody = format!("mqtt://127.0.0.1:{port}");
    let map = ["thickness", "map", "--scene", "nde-plate"];
    let with = |extra: &[&str]| common::failure(&[&map[..], extra].concat());
    let no_plan = with(&["--x", "700,720", "--y", "0,10", "--broker", &nobody]);
    assert!(no_plan.contains("--plan"), "{no_plan}");
    let wide = with(&["--plan", s(&plan), "--broker", &nobody, "--at-target-mm", "5"]);
    assert!(wide.contains("only 8.000 mm apart"), "{wide}");
    let slow = with(&["--plan", s(&plan), "--broker", &nobody, "--robot-speed", "0"]);
    assert!(slow.contains("--robot-speed 0"), "{slow}");
    let unplanned = run_json(&["plan", "raster", "--mesh", "nde-plate", "--center", "902,0,10", "--size", "80,32", "--spacing", "8"]);
    let unplanned_path = dir.path().join("no-speed.json");
    std::fs::write(&unplanned_path, unplanned.to_string()).expect("write");
    let speedless = with(&["--plan", s(&unplanned_path), "--broker", &nobody]);
    assert!(speedless.contains("gives no speed"), "{speedless}");
    let started = Instant::now();
    let absent = with(&["--plan", s(&plan), "--broker", &nobody]);
    assert!(absent.contains(&format!("--broker {nobody}")) && absent.contains("not connected"), "{absent}");
    assert!(started.elapsed() < Duration::from_secs(15), "{:?}", started.elapsed());
}
