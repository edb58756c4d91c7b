//! `swath plan raster` end to end: a plane, a cylinder and a mesh with a hole as PLAN.json (with
//! `skipped`), written as a URScript program read back by a small parser of our own, driving
//! `swath thickness map --plan` over the twin's NDE plate, and bad arguments refused clearly.

mod common;

use common::{failure, run_json, s};

/// A 120 × 120 mm sheet at z = 0 in 3 × 3 cells with the middle cell (−12.5 … 12.5) missing,
/// as ASCII STL.
fn sheet_with_hole_stl() -> String {
    let b = [-60.0, -12.5, 12.5, 60.0];
    let mut out = String::from("solid sheet\n");
    for j in 0..3 {
        for i in 0..3 {
            if (i, j) == (1, 1) {
                continue;
            }
            let v = |di: usize, dj: usize| format!("   vertex {} {} 0\n", b[i + di], b[j + dj]);
            for tri in [[(0, 0), (1, 0), (1, 1)], [(0, 0), (1, 1), (0, 1)]] {
                out.push_str(" facet normal 0 0 1\n  outer loop\n");
                for (di, dj) in tri {
                    out.push_str(&v(di, dj));
                }
                out.push_str("  endloop\n endfacet\n");
            }
        }
    }
    out + "endsolid sheet\n"
}

fn pose(target: &serde_json::Value) -> Vec<Vec<f64>> {
    let rows = target["pose"].as_array().expect("pose rows");
    rows.iter().map(|r| r.as_array().expect("a row").iter().map(|v| v.as_f64().expect("a number")).collect()).collect()
}

#[test]
fn plane_raster_is_plan_json() {
    // 2z − 20 = 0 is the plane z = 10; the centre projects to (800, 5, 10). The robot stands at
    // the plan's origin (from the cell's place, −600 mm, the tool pointing down here is within
    // the wrist margin).
    let plan = run_json(&[
        "plan",
        "raster",
        "--base-from-robot",
        "0,0,0,0,0,0",
        "--plane",
        "0,0,2,-20",
        "--center",
        "800,5,99",
        "--size",
        "40,20",
        "--spacing",
        "10",
        "--standoff",
        "5",
    ]);
    let targets = plan["targets"].as_array().unwrap();
    assert_eq!((targets.len(), plan["skipped"].as_u64()), (15, Some(0)));
    // First line at tool y = −base y offset 10 mm: (780, 15, 15); x = base x, z = −base z.
    let expected = [[1.0, 0.0, 0.0, 780.0], [0.0, -1.0, 0.0, 15.0], [0.0, 0.0, -1.0, 15.0], [0.0, 0.0, 0.0, 1.0]];
    let first = pose(&targets[0]);
    for (r, row) in expected.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            assert!((first[r][c] - v).abs() < 1e-9, "pose[{r}][{c}] = {}", first[r][c]);
        }
    }
    // Serpentine: the sixth target starts line 1 at the far end, travelling back (x = −base x).
    let sixth = pose(&targets[5]);
    assert!((sixth[0][3] - 820.0).abs() < 1e-9 && (sixth[1][3] - 5.0).abs() < 1e-9 && (sixth[0][0] + 1.0).abs() < 1e-9);
}

#[test]
fn cylinder_raster_counts_and_radius() {
    // Rastered all round, a cylinder has a far side no single robot place reaches (a 6-axis
    // arm on one side: 141–185 of the 798 targets fail for the places tried); this test is
    // about the raster's geometry, so the check is skipped explicitly.
    let plan = run_json(&[
        "plan",
        "raster",
        "--cylinder",
        "0,0,0,0,0,1,60",
        "--length",
        "200",
        "--spacing",
        "10",
        "--standoff",
        "12",
        "--no-check",
    ]);
    let targets = plan["targets"].as_array().unwrap();
    assert_eq!(targets.len(), 38 * 21); // ceil(2π·60 / 10) lines of 200 / 10 + 1 points
    for t in targets {
        let p = pose(t);
        let radius = p[0][3].hypot(p[1][3]);
        assert!((radius - 72.0).abs() < 0.05, "{radius}");
    }
}

#[test]
fn mesh_hole_is_skipped_and_reported() {
    let dir = tempfile::tempdir().expect("tempdir");
    let stl = dir.path().join("sheet.stl");
    std::fs::write(&stl, sheet_with_hole_stl()).unwrap();
    // The sheet lies at the plan's origin: the robot stands 800 mm behind it, 300 mm below.
    let plan = run_json(&[
        "plan",
        "raster",
        "--mesh",
        s(&stl),
        "--center",
        "0,0,0",
        "--size",
        "100,100",
        "--spacing",
        "5",
        "--base-from-robot",
        "-800,0,-300,0,0,0",
    ]);
    assert_eq!(plan["targets"].as_array().unwrap().len(), 441 - 25);
    assert_eq!(plan["skipped"].as_u64(), Some(25));
    let segments = plan["skipped_segments"].as_array().unwrap();
    assert_eq!(segments.len(), 5);
    assert!(segments.iter().all(|s| s["points"].as_u64() == Some(5)));
}

/// The `movel(p[…])` poses of a URScript program: (x, y, z) in m and the rotation vector.
fn movels(script: &str) -> Vec<[f64; 6]> {
    script
        .lines()
        .filter_map(|l| l.trim().strip_prefix("movel(p["))
        .map(|rest| {
            let inside = &rest[..rest.find(']').expect("movel's closing ]")];
            let v: Vec<f64> = inside.split(',').map(|x| x.trim().parse().expect("a number")).collect();
            [v[0], v[1], v[2], v[3], v[4], v[5]]
        })
        .collect()
}

#[test]
fn raster_exports_as_urscript() {
    let dir = tempfile::tempdir().expect("tempdir");
    let args = ["plan", "raster", "--plane", "0,0,1,-10", "--center", "800,0,10", "--size", "40,20", "--spacing", "10", "--standoff", "5"];
    let tool = ["--speed", "50", "--tool", "probe", "--tool-frame", "0,0,100,0,0,0"];
    let plan = run_json(&[&args[..], &tool[..]].concat());
    let path = dir.path().join("raster.json");
    std::fs::write(&path, plan.to_string()).unwrap();
    let out = dir.path().join("ur");
    run_json(&["plan", "export", s(&path), "--to", "urscript", "--out", s(&out)]);
    let file = std::fs::read_dir(&out).unwrap().next().unwrap().unwrap().path();
    let moves = movels(&std::fs::read_to_string(file).unwrap());
    assert_eq!(moves.len(), 15);
    // The first target: (780, 10, 15) mm; R = diag(1, −1, −1), a half turn about x: rv = (±π, 0, 0).
    let m = moves[0];
    assert!((m[0] - 0.78).abs() < 1e-5 && (m[1] - 0.01).abs() < 1e-5 && (m[2] - 0.015).abs() < 1e-5, "{m:?}");
    assert!((m[3].abs() - std::f64::consts::PI).abs() < 1e-5 && m[4].abs() < 1e-5 && m[5].abs() < 1e-5, "{m:?}");
}

#[test]
fn thickness_map_reads_at_the_raster() {
    let dir = tempfile::tempdir().expect("tempdir");
    // Over the NDE plate's slot: x 661 … 941 (71 points 4 mm apart), y −28 … 28 (15 lines),
    // stand-off 20 mm; no reading on the slot's edges (x = 700, 900; y = ±10).
    // The NDE plate's robot stands at the scene's origin.
    let plan = run_json(&[
        "plan",
        "raster",
        "--base-from-robot",
        "0,0,0,0,0,0",
        "--mesh",
        "nde-plate",
        "--center",
        "801,0,10",
        "--size",
        "280,56",
        "--spacing",
        "4",
        "--standoff",
        "20",
    ]);
    assert_eq!((plan["targets"].as_array().unwrap().len(), plan["skipped"].as_u64()), (71 * 15, Some(0)));
    let path = dir.path().join("raster.json");
    std::fs::write(&path, plan.to_string()).unwrap();
    let map = run_json(&["thickness", "map", "--scene", "nde-plate", "--plan", s(&path), "--nominal", "10", "--tolerance", "0.5"]);
    assert_eq!(map["readings"].as_u64(), Some(71 * 15));
    // Over the slot (700 < x < 900, |y| < 10): x = 701 … 897 (50 points) on y = −8 … 8 (5 lines),
    // 8 mm of wall left; everywhere else the full 10 mm.
    assert_eq!(map["abnormal_readings"].as_u64(), Some(250));
    assert!((map["min_thickness_mm"].as_f64().unwrap() - 8.0).abs() < 0.05);
    assert!((map["max_thickness_mm"].as_f64().unwrap() - 10.0).abs() < 0.05);
}

#[test]
fn bad_arguments_are_refused_clearly() {
    let base = ["plan", "raster", "--spacing", "5"];
    let with = |extra: &[&str]| failure(&[&base[..], extra].concat());
    assert!(with(&[]).contains("--plane"));
    assert!(with(&["--plane", "0,0,1"]).contains("expected 4 numbers"));
    assert!(with(&["--plane", "0,0,1,x", "--center", "0,0,0", "--size", "1,1"]).contains("number 4 ('x')"));
    assert!(with(&["--plane", "0,0,1,0", "--size", "1,1"]).contains("--plane needs --center"));
    assert!(with(&["--cylinder", "0,0,0,0,0,1,5", "--length", "10", "--direction", "1,0,0"]).contains("axial or around"));
    assert!(with(&["--cylinder", "0,0,0,0,0,1,5", "--length", "10", "--size", "1,1"]).contains("--size is not used with --cylinder"));
    assert!(with(&["--plane", "0,0,1,0", "--center", "0,0,0", "--size", "10,10", "--standoff", "-1"]).contains("raster standoff"));
    assert!(with(&["--mesh", "/nonexistent.stl"]).contains("--mesh /nonexistent.stl"));
    let zero = failure(&["plan", "raster", "--spacing", "0", "--plane", "0,0,1,0", "--center", "0,0,0", "--size", "1,1"]);
    assert!(zero.contains("raster spacing"), "{zero}");
}
