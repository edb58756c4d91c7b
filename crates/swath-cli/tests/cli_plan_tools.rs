//! `swath plan weld` and `swath plan polish` end to end: a seams file built from a known square
//! corner, a synthetic belt measured by `swath measure part` and polished, both exported as robot
//! programs, and bad input refused by name.

mod common;

use std::path::Path;

use common::{failure, json, run_json, s, swath, write_belt};

/// The seams file of a straight fillet along x at y = 0, z = 0: flange normal +z, wall +y;
/// 11 points 2 mm apart, the last two extrapolated.
fn write_seams(path: &Path) {
    let n = 11;
    let points: Vec<[f64; 3]> = (0..n).map(|k| [2.0 * f64::from(k), 0.0, 0.0]).collect();
    let value = serde_json::json!({
        "seams": [{
            "kind": "concave", "points": points, "length_mm": 20.0, "closed": false,
            "tangents": vec![[1.0, 0.0, 0.0]; 11],
            "normals": vec![[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]; 11],
            "extrapolated": (0..n).map(|k| k >= 9).collect::<Vec<_>>(),
        }],
        "stats": {}
    });
    std::fs::write(path, value.to_string()).expect("write seams");
}

/// Where the robot stands for the fixtures at the plan's origin: 800 mm behind, 300 mm below.
const BASE: &str = "-800,0,-300,0,0,0";

fn xyz(t: &serde_json::Value) -> [f64; 3] {
    let row = |r: usize| t["pose"][r][3].as_f64().expect("translation");
    [row(0), row(1), row(2)]
}

#[test]
fn weld_plan_of_a_square_corner_and_its_program() {
    let dir = tempfile::tempdir().expect("tempdir");
    let seams = dir.path().join("seams.json");
    write_seams(&seams);
    // The seam runs along the plan's x axis from its origin: the robot stands 800 mm behind,
    // 300 mm below (every target reachable there).
    let plan = run_json(&[
        "plan",
        "weld",
        s(&seams),
        "--work-angle",
        "10",
        "--travel-angle",
        "-5",
        "--approach",
        "30",
        "--speed",
        "6",
        "--base-from-robot",
        BASE,
    ]);
    assert_eq!(plan["unreachable"], serde_json::json!([]));
    let targets = plan["targets"].as_array().expect("targets");
    assert_eq!(targets.len(), 13, "approach, 11 points, retreat");
    assert_eq!(targets[0]["role"], "approach");
    assert_eq!(targets[12]["role"], "retreat");
    assert_eq!(targets[10]["extrapolated"], true);
    assert_eq!(targets[3]["extrapolated"], false);
    assert_eq!(targets[3]["speed_mm_s"], 6.0);
    // Torch axis (third column): drag 5° along −x; across the seam 55° from the flange.
    let z: Vec<f64> = (0..3).map(|r| targets[3]["pose"][r][2].as_f64().expect("z")).collect();
    assert!((z[0] - (-5f64).to_radians().sin()).abs() < 1e-12, "{z:?}");
    assert!((z[2].abs() / z[1].hypot(z[2]) - 55f64.to_radians().sin()).abs() < 1e-12, "55° to the flange across the seam");
    let a = xyz(&targets[0]);
    let p = xyz(&targets[1]);
    let back: Vec<f64> = (0..3).map(|k| a[k] - p[k]).collect();
    let z1: Vec<f64> = (0..3).map(|r| targets[1]["pose"][r][2].as_f64().expect("z")).collect();
    assert!((0..3).all(|k| (back[k] + 30.0 * z1[k]).abs() < 1e-9), "approach 30 mm back on the torch axis");
    let out = dir.path().join("ur");
    let plan_file = dir.path().join("plan.json");
    std::fs::write(&plan_file, plan.to_string()).expect("write plan");
    let (ok, _, stderr) = swath(&["plan", "export", s(&plan_file), "--to", "urscript", "--out", s(&out)]);
    assert!(ok, "{stderr}");
    let script = std::fs::read_to_string(out.join("swath_plan.script")).expect("script");
    assert_eq!(script.matches("movel(").count(), 13);
    let one = run_json(&["plan", "weld", s(&seams), "--seam", "1", "--approach", "0", "--base-from-robot", BASE]);
    assert_eq!(one["targets"].as_array().expect("targets").len(), 11, "no approach, no retreat");
    let (ok, table, _) = swath(&["plan", "weld", s(&seams), "--base-from-robot", BASE]);
    assert!(ok && table.starts_with("seam"), "{table}");
}

#[test]
fn polish_plan_from_a_measured_belt() {
    let dir = tempfile::tempdir().expect("tempdir");
    let cloud = dir.path().join("belt.xyz");
    write_belt(&cloud, None);
    let (ok, measured, stderr) = swath(&["measure", "part", s(&cloud), "--threshold", "9", "--all", "--json"]);
    assert!(ok, "{stderr}");
    let measurement = dir.path().join("m.json");
    std::fs::write(&measurement, &measured).expect("write measurement");
    let d = 30.0 - 0.5;
    for (part, rim, height) in [("1", 0, 20.0), ("2", 1, 12.0)] {
        let plan = run_json(&[
            "plan",
            "polish",
            s(&measurement),
            "--tool-radius",
            "30",
            "--contact-offset",
            "0.5",
            "--part",
            part,
            "--base-from-robot",
            BASE,
        ]);
        let contacts: Vec<[f64; 3]> =
            plan["targets"].as_array().expect("targets").iter().filter(|t| t["role"] == "polish").map(xyz).collect();
        let true_rim = |p: [f64; 3]| {
            if rim == 0 {
                p[0].hypot(p[1]) - 30.0
            } else {
                ((p[0] - 80.0).abs() - 10.0).max(0.0).hypot((p[1].abs() - 20.0).max(0.0))
            }
        };
        // The measured rim is the 0.25 mm grid's row crossings: within half a cell of the truth.
        let worst = contacts.iter().map(|p| (true_rim(*p) - d).abs()).fold(0.0, f64::max);
        assert!(worst < 0.15, "part {part}: centre distance error {worst} mm (measured 0.125)");
        assert!(contacts.iter().all(|p| (p[2] - height).abs() < 1e-3), "at the rim height");
        let centre = if rim == 0 { [0.0, 0.0] } else { [80.0, 0.0] };
        let turn: f64 = contacts
            .windows(2)
            .map(|w| {
                let a = |p: [f64; 3]| (p[1] - centre[1]).atan2(p[0] - centre[0]);
                (a(w[1]) - a(w[0]) + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
            })
            .sum();
        assert!((turn + std::f64::consts::TAU).abs() < 1e-9, "once round clockwise: {turn}");
    }
    let plan = dir.path().join("plan.json");
    let (ok, text, stderr) =
        swath(&["plan", "polish", s(&measurement), "--tool-radius", "30", "--tool-mass", "1.5", "--base-from-robot", BASE, "--json"]);
    assert!(ok, "{stderr}");
    std::fs::write(&plan, &text).expect("write plan");
    let out = dir.path().join("krl");
    let (ok, _, stderr) = swath(&["plan", "export", s(&plan), "--to", "rapid", "--out", s(&out)]);
    assert!(ok, "{stderr}");
    let n = json(&text)["targets"].as_array().expect("targets").len();
    let program = std::fs::read_to_string(out.join("swath_plan.mod")).expect("mod");
    assert_eq!(program.matches("MoveL ").count(), n);
}

#[test]
fn bad_inputs_are_refused_by_name() {
    let dir = tempfile::tempdir().expect("tempdir");
    let seams = dir.path().join("seams.json");
    write_seams(&seams);
    assert!(failure(&["plan", "weld", s(&seams), "--seam", "2"]).contains("--seam 2: "));
    assert!(failure(&["plan", "weld", s(&seams), "--travel-angle", "90"]).contains("travel angle"));
    assert!(failure(&["plan", "weld", "/nonexistent/seams.json"]).contains("cannot read /nonexistent/seams.json"));
    let bad = dir.path().join("bad.json");
    std::fs::write(
        &bad,
        r#"{"seams": [{"points": [[0,0,0]], "tangents": [[1,0,0]], "normals": [[[0,0,1],[0,0,-1]]], "extrapolated": [false]}]}"#,
    )
    .expect("write");
    let e = failure(&["plan", "weld", s(&bad)]);
    assert!(e.contains("seams[0].normals[0]") && e.contains("opposite"), "{e}");
    let m = dir.path().join("m.json");
    std::fs::write(&m, r#"{"center": [0.5, 0.5], "border": [[0,0],[1,0],[1,1],[0,1]], "border_height_mm": 3}"#).expect("write");
    assert!(failure(&["plan", "polish", s(&m), "--tool-radius", "10"]).contains("border: is not clockwise"));
    assert!(failure(&["plan", "polish", s(&m), "--tool-radius", "10", "--contact-offset", "10"]).contains("contact offset"));
    assert!(failure(&["plan", "polish", s(&m), "--tool-radius", "10", "--part", "2"]).contains("part 2 asked"));
    assert!(failure(&["plan", "polish", s(&m), "--tool-radius", "10", "--tool-frame", "1,2,3"]).contains("--tool-frame"));
}

/// On the twin: the seams `swath demo` detects on the steel node (a coarse run: 0.5 mm profile
/// spacing, 1600 samples) welded with a 10° work angle. The truth is the RO foot from the
/// twin's constants — the ellipse where the tube leaning 45° meets the flange, the wall's normal
/// (p − c) minus its part along the axis — so each target's torch, across the seam, should be
/// opening/2 + 10° from the flange and opening/2 − 10° from the wall; the detected normals set
/// how close (measured: median 2.1°, worst 3.1°; the seam points 0.11 mm median from the foot).
#[test]
fn weld_the_seams_the_demo_finds_on_the_twin() {
    use swath_twin::scenes::steel_node::{HEA200_MM, RO_FOOT_XY, RO_LEAN_RAD, RO_MM};
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("demo");
    let (ok, _, stderr) = swath(&["demo", "--out", s(&out), "--spacing-mm", "0.5", "--samples", "1600", "--json"]);
    assert!(ok, "{stderr}");
    let plan = run_json(&["plan", "weld", s(&out.join("seams.json")), "--work-angle", "10"]);
    let (r, lean) = (0.5 * RO_MM[0], RO_LEAN_RAD);
    let b = r / lean.cos();
    let axis = [0.0, lean.sin(), lean.cos()];
    let dot = |u: [f64; 3], v: [f64; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let unit = |u: [f64; 3]| {
        let n = dot(u, u).sqrt();
        [u[0] / n, u[1] / n, u[2] / n]
    };
    let (mut errors, mut offsets) = (Vec::new(), Vec::new());
    for t in plan["targets"].as_array().expect("targets").iter().filter(|t| t["role"] == "weld") {
        let p = xyz(t);
        let z: [f64; 3] = std::array::from_fn(|k| t["pose"][k][2].as_f64().expect("z"));
        let (dx, dy) = (p[0] - RO_FOOT_XY[0], p[1] - RO_FOOT_XY[1]);
        let (offset, a) = (0..7200)
            .map(|k| f64::from(k).to_radians() / 20.0)
            .map(|a| ((dx - r * a.cos()).hypot(dy - b * a.sin()), a))
            .fold((f64::INFINITY, 0.0), |best, x| if x.0 < best.0 { x } else { best });
        offsets.push(offset.hypot(p[2] - HEA200_MM[0]));
        let radial = [r * a.cos(), b * a.sin(), 0.0];
        let along = dot(radial, axis);
        let wall = unit([radial[0] - along * axis[0], radial[1] - along * axis[1], radial[2] - along * axis[2]]);
        let tangent = unit([-r * a.sin(), b * a.cos(), 0.0]);
        let opening = 180.0 - wall[2].acos().to_degrees();
        let zt = dot(z, tangent);
        let across = unit([z[0] - zt * tangent[0], z[1] - zt * tangent[1], z[2] - zt * tangent[2]]);
        errors.push((across[2].abs().asin().to_degrees() - (0.5 * opening + 10.0)).abs());
        errors.push((dot(across, wall).abs().asin().to_degrees() - (0.5 * opening - 10.0)).abs());
    }
    assert!(errors.len() > 200, "{} weld targets", errors.len() / 2);
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let worst = errors.iter().copied().fold(0.0, f64::max);
    assert!(median(&mut errors) < 2.5 && worst < 4.0, "torch angle errors: median {}°, worst {worst}°", median(&mut errors));
    assert!(median(&mut offsets) < 0.2, "seam points {} mm (median) from the true foot", median(&mut offsets));
}
