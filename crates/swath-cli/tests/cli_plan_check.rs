//! `swath plan check` end to end: a PLAN.json whose flange poses come from the independent
//! forward kinematics (swath-plan's tests/fk_reference.py, run with $SWATH_PYTHON) is reachable
//! and the joints printed put the flange back there by that same independent script; an
//! out-of-reach target is listed with its reason and exit code 3; bad options are refused.

mod common;

use std::io::Write;
use std::process::{Command, Stdio};

use common::{json, s, swath_code};
use serde_json::{json, Value};

const FK: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../swath-plan/tests/fk_reference.py");

fn python_fk(robot: &str, joints_rad: &[[f64; 6]]) -> Vec<[[f64; 4]; 4]> {
    let python = std::env::var("SWATH_PYTHON").expect("SWATH_PYTHON must name a python with numpy (./scripts/test sets it)");
    let mut child = Command::new(python).arg(FK).stdin(Stdio::piped()).stdout(Stdio::piped()).spawn().expect("python runs");
    let request = json!({ "robot": robot, "joints": joints_rad });
    child.stdin.take().expect("stdin").write_all(request.to_string().as_bytes()).expect("write");
    let out = child.wait_with_output().expect("python ends");
    assert!(out.status.success(), "fk_reference.py failed");
    serde_json::from_slice(&out.stdout).expect("json")
}

fn plan(poses: &[[[f64; 4]; 4]]) -> Value {
    json!({ "targets": poses.iter().map(|p| json!({ "pose": p, "profiles": 0 })).collect::<Vec<_>>() })
}

fn joints_of(report: &Value, i: usize) -> [f64; 6] {
    let q = report["targets"][i]["joints_deg"].as_array().expect("joints");
    std::array::from_fn(|j| q[j].as_f64().expect("number").to_radians())
}

#[test]
fn a_reachable_plan_exits_0_and_its_joints_reproduce_every_pose() {
    let dir = tempfile::tempdir().expect("tmp");
    for (robot, joints_deg) in [
        ("kr30-3", [[0.0, -90.0, 90.0, 0.0, 45.0, 0.0], [20.0, -70.0, 100.0, 30.0, 60.0, -40.0], [-30.0, -50.0, 80.0, -60.0, -50.0, 90.0]]),
        ("irb2400-10", [[0.0, 0.0, 0.0, 0.0, 45.0, 0.0], [30.0, 20.0, -10.0, 40.0, 70.0, 10.0], [-40.0, 10.0, 30.0, -20.0, -60.0, 50.0]]),
        (
            "ur5e",
            [[0.0, -90.0, 90.0, -90.0, -90.0, 0.0], [30.0, -100.0, 80.0, -70.0, -80.0, 20.0], [60.0, -80.0, 100.0, -100.0, -60.0, 40.0]],
        ),
    ] {
        let q: Vec<[f64; 6]> = joints_deg.iter().map(|q| q.map(f64::to_radians)).collect();
        let poses = python_fk(robot, &q);
        let file = dir.path().join(format!("{robot}.json"));
        std::fs::write(&file, plan(&poses).to_string()).expect("write plan");
        let (code, stdout, stderr) =
            swath_code(&["plan", "check", s(&file), "--robot", robot, "--base-from-robot", "0,0,0,0,0,0", "--json"]);
        assert_eq!(code, Some(0), "{robot}: {stderr}");
        let report = json(&stdout);
        assert_eq!(report["all_reachable"], true);
        let chosen: Vec<[f64; 6]> = (0..poses.len()).map(|i| joints_of(&report, i)).collect();
        let back = python_fk(robot, &chosen);
        for (want, got) in poses.iter().zip(&back) {
            let worst = (0..3).map(|r| (want[r][3] - got[r][3]).abs()).fold(0.0, f64::max);
            let worst_rot =
                (0..3).flat_map(|r| (0..3).map(move |c| (r, c))).map(|(r, c)| (want[r][c] - got[r][c]).abs()).fold(0.0, f64::max);
            assert!(worst < 1e-6 && worst_rot < 1e-9, "{robot}: {worst} mm, {worst_rot}");
        }
    }
}

#[test]
fn unreachable_targets_are_listed_with_the_reason_and_exit_3() {
    let dir = tempfile::tempdir().expect("tmp");
    let home = python_fk("kr30-3", &[[0.0, -90f64.to_radians(), 90f64.to_radians(), 0.0, 45f64.to_radians(), 0.0]])[0];
    let mut far = home;
    far[0][3] = 3000.0; // 3 m out: past the 2033 mm reach
    let file = dir.path().join("plan.json");
    std::fs::write(&file, plan(&[home, far, home]).to_string()).expect("write plan");
    // The poses are in the robot's own frame: the robot stands at the plan's origin.
    let (code, stdout, stderr) = swath_code(&["plan", "check", s(&file), "--base-from-robot", "0,0,0,0,0,0", "--json"]);
    assert_eq!(code, Some(3), "{stderr}");
    let report = json(&stdout);
    assert_eq!(report["all_reachable"], false);
    assert_eq!(report["unreachable"], json!([{ "index": 1, "reason": "out of reach", "detail": { "kind": "out_of_reach" } }]));
    assert!(stderr.contains("1 of 3 targets unreachable"), "{stderr}");
    // Standing the robot at x = 1500 in the plan's frame puts the 3 m target 1.5 m in front of
    // it and the two others 160 mm behind its axis, 1810 mm up (wrist centre 1205 mm from the
    // shoulder, within the arm's 1683 mm): all reachable.
    let (code, stdout, stderr) = swath_code(&["plan", "check", s(&file), "--base-from-robot", "1500,0,0,0,0,0", "--json"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert_eq!(json(&stdout)["all_reachable"], true);
    let (code, stdout, _) = swath_code(&["plan", "check", s(&file)]);
    assert_eq!(code, Some(3));
    assert!(stdout.contains("out of reach"), "{stdout}");
}

#[test]
fn bad_options_are_refused_with_their_name() {
    let dir = tempfile::tempdir().expect("tmp");
    let file = dir.path().join("plan.json");
    std::fs::write(&file, r#"{"targets": [{"pose": [[1,0,0,1000],[0,1,0,0],[0,0,1,1000],[0,0,0,1]]}]}"#).expect("write");
    let (code, _, stderr) = swath_code(&["plan", "check", s(&file), "--base-from-robot", "1,2,x,0,0,0"]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains("--base-from-robot") && stderr.contains("value 3"), "{stderr}");
    let (code, _, stderr) = swath_code(&["plan", "check", s(&file), "--robot", "kr999"]);
    assert_eq!(code, Some(2), "a usage error: {stderr}");
    assert!(stderr.contains("kr30-3"), "clap lists the robots: {stderr}");
    let (code, _, stderr) = swath_code(&["plan", "check", s(&file), "--wrist-margin-deg", "nan"]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains("--wrist-margin-deg"), "{stderr}");
}
