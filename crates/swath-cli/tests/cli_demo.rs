//! `swath demo` end to end: scaled down (coarser profile spacing, fewer samples) so it runs in
//! the test profile, and the full-size run of the real binary (ignored in the test profile; run
//! `cargo test --release -p swath-cli --test cli_demo -- --ignored`, as CI does).
//!
//! Seed-to-seed spread of the scaled-down demo (seeds 1–6, `swath demo --spacing-mm 3
//! --samples 320 --seed N --json`): RMS to the true surface 0.070, 0.035, 0.032, 0.017, 0.054,
//! 0.019 mm (σ ≈ 0.02 mm, nearly all of it the calibration's mount error, 0.012–0.104 mm); the
//! nominal cell's RMS 1.2707–1.2715 mm.

mod common;
use common::swath;

use std::path::Path;

fn info(path: &Path) -> serde_json::Value {
    let (ok, stdout, stderr) = swath(&["info", path.to_str().expect("utf8"), "--json"]);
    assert!(ok, "{stderr}");
    serde_json::from_str(&stdout).expect("json")
}

#[test]
fn demo_writes_scene_sweeps_cloud_and_an_accurate_summary() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out");
    let (ok, _, stderr) = swath(&["demo", "--out", out.to_str().expect("utf8"), "--spacing-mm", "3", "--samples", "320", "--json"]);
    assert!(ok, "{stderr}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary")).expect("json");
    assert_eq!(summary["sweeps"].as_array().expect("sweeps").len(), 6);
    let scene = info(&out.join("scene.stl"));
    assert!(scene["triangles"].as_u64().expect("triangles") > 100);
    check_files(&out, &summary);
    for i in 0..6 {
        let points = summary["sweeps"][i]["valid_points"].as_u64().expect("valid");
        assert!(points > 1000, "sweep {i} saw the part: {points} points");
    }
    assert!(std::fs::metadata(out.join("cloud.png")).expect("cloud.png").len() > 1000);
    check_calibration(&summary);
    // Measured (seed 1): 0.0553 mm; the calibration's mount error (0.1 mm, seen differently by
    // each sweep) is most of it. At 3 mm between profiles the voxelled sweeps are too sparse for
    // ICP, and registration refuses with its figures (the full-size run registers).
    check_reconstruction(&out, &summary, (0.04, 0.07));
    let registration = &summary["registration"];
    assert_eq!(registration["status"], "refused", "{registration}");
    assert!(registration["reason"].as_str().expect("reason").contains("too far off"), "{registration}");
    // The nominal (uncalibrated) cell: 1.2707–1.2715 mm across seeds (module doc).
    check_accuracy(&summary, (1.26, 1.28));
    assert!(summary["nominal_accuracy"]["points"].as_u64().expect("points") > 5000);
    assert_eq!(summary["sweeps"][0]["unposed_profiles"], 0);
    // Seams at 3 mm between profiles: one 34.6 mm stretch of the RO foot, 34 of its 36 points
    // bridged between nodes 3 mm apart (flagged); measured recall 20.0 % of 177 mm seen, 0 mm
    // false. Far below the issue's ≥ 90 % (the full-size demo reaches it): pinned as a regression.
    check_seams(&out, &summary, &[("ro outer", 150.0, 0.15)], 5.0);
    check_weld_program(&out, &summary, SMALL_WELD_FIGURES);
}

/// The demo's weld program: `weld/swath_plan.src` + `.dat` read by the test's own KRL reader
/// (not the writer's code) hold every target of `weld/weld_plan.json`, in order, to 0.01 mm and
/// 0.001°; the summary's reachability figures on the KR 30-3.
fn check_weld_program(out: &Path, summary: &serde_json::Value, figures: (usize, usize, usize)) {
    let section = &summary["weld_program"];
    let plan: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("weld/weld_plan.json")).expect("weld_plan.json")).expect("JSON");
    let targets = plan["targets"].as_array().expect("targets");
    let src = std::fs::read_to_string(out.join("weld/swath_plan.src")).expect("swath_plan.src");
    let dat = std::fs::read_to_string(out.join("weld/swath_plan.dat")).expect("swath_plan.dat");
    let lins: Vec<String> =
        src.lines().filter_map(|l| l.trim().strip_prefix("LIN ")).map(|l| l.split(';').next().unwrap_or("").trim().to_string()).collect();
    assert_eq!(lins.len(), targets.len(), "{src}");
    let frames = krl_frames(&dat);
    let (mut worst_mm, mut worst_deg): (f64, f64) = (0.0, 0.0);
    for (i, (name, target)) in lins.iter().zip(targets).enumerate() {
        assert_eq!(name, &format!("XP{}", i + 1));
        let (position, rotation) = frames.iter().find(|(n, _)| n == name).unwrap_or_else(|| panic!("no {name} in the .dat")).1;
        let rows: Vec<Vec<f64>> = serde_json::from_value(target["pose"].clone()).expect("pose rows");
        let dp = (0..3).map(|r| (position[r] - rows[r][3]).powi(2)).sum::<f64>().sqrt();
        let dr = (0..3).flat_map(|r| (0..3).map(move |c| (r, c))).map(|(r, c)| (rotation[r][c] - rows[r][c]).powi(2)).sum::<f64>().sqrt();
        worst_mm = worst_mm.max(dp);
        worst_deg = worst_deg.max((dr / std::f64::consts::SQRT_2).to_degrees());
        // ‖R₁ − R₂‖_F ≈ √2 θ
    }
    assert!(worst_mm <= 0.01 && worst_deg <= 0.001, "KRL vs plan: {worst_mm} mm, {worst_deg}°");
    let torch = frames.iter().find(|(n, _)| n == "TOOL_1").expect("TOOL_1").1;
    assert!((torch.0[2] - 400.0).abs() < 1e-3 && torch.0[0].abs() < 1e-3 && torch.0[1].abs() < 1e-3, "{torch:?}");
    // $BASE: the cell's base in the robot's root frame, the inverse of base_from_robot (a pure
    // translation in the default cell: −600 mm in x).
    let base = frames.iter().find(|(n, _)| n == "BASE_PLAN").expect("BASE_PLAN").1;
    let robot: Vec<f64> = serde_json::from_value(section["base_from_robot_kuka"].clone()).expect("base_from_robot_kuka");
    assert_eq!(robot, [-600.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert!((0..3).all(|k| (base.0[k] + robot[k]).abs() < 1e-3), "{base:?}");
    assert_eq!(section["targets"].as_u64(), Some(targets.len() as u64), "{section}");
    assert_eq!(section["robot"], "kr30-3");
    let unreachable = section["unreachable"].as_array().expect("unreachable");
    assert_eq!(section["reachable"].as_u64(), Some((targets.len() - unreachable.len()) as u64));
    assert_eq!((targets.len(), unreachable.len(), section["flips"].as_array().expect("flips").len()), figures, "{section}");
}

/// Targets, unreachable targets and flips of the small demo's weld program on the KR 30-3 at
/// the default cell's `base_from_robot` (measured, seed 1: one seam, 36 points + approach and
/// retreat; at the base origin 11 of the 38 were past j2 / j3 limits, docs/cell.md).
const SMALL_WELD_FIGURES: (usize, usize, usize) = (38, 0, 0);

/// A KRL frame as the test reads it: position (mm) and rotation matrix.
type Frame = ([f64; 3], [[f64; 3]; 3]);

/// Every `DECL FRAME NAME={X …,Y …,Z …,A …,B …,C …}` of a KRL .dat: the name, the position (mm)
/// and the rotation Rz(A)·Ry(B)·Rx(C) (degrees in the file), computed here.
fn krl_frames(dat: &str) -> Vec<(String, Frame)> {
    let mut out = Vec::new();
    for line in dat.lines() {
        let Some(rest) = line.trim().strip_prefix("DECL FRAME ") else { continue };
        let (name, body) = rest.split_once('=').expect("NAME={…}");
        let inner = body.trim().trim_start_matches('{').split('}').next().expect("{…}");
        let mut v = std::collections::HashMap::new();
        for item in inner.split(',') {
            let (key, value) = item.trim().split_once(' ').expect("KEY VALUE");
            v.insert(key.to_string(), value.trim().parse::<f64>().expect("a number"));
        }
        let g = |k: &str| *v.get(k).unwrap_or_else(|| panic!("{name}: no {k}"));
        let (a, b, c) = (g("A").to_radians(), g("B").to_radians(), g("C").to_radians());
        let rz = [[a.cos(), -a.sin(), 0.0], [a.sin(), a.cos(), 0.0], [0.0, 0.0, 1.0]];
        let ry = [[b.cos(), 0.0, b.sin()], [0.0, 1.0, 0.0], [-b.sin(), 0.0, b.cos()]];
        let rx = [[1.0, 0.0, 0.0], [0.0, c.cos(), -c.sin()], [0.0, c.sin(), c.cos()]];
        out.push((name.trim().to_string(), ([g("X"), g("Y"), g("Z")], mul(&mul(&rz, &ry), &rx))));
    }
    out
}

fn mul(p: &[[f64; 3]; 3], q: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = (0..3).map(|k| p[i][k] * q[k][j]).sum();
        }
    }
    r
}

/// The demo's weld seams: `seams.json` (as `swath seams --json`) and `seams.ply` hold the
/// summary's paths, every path is concave, and the score against the twin's true junctions is
/// there, with each of `welds`' recall (where both surfaces were seen: at least the given seen
/// length, mm) at least the given share, and the false length at most `max_false_mm`.
fn check_seams(out: &Path, summary: &serde_json::Value, welds: &[(&str, f64, f64)], max_false_mm: f64) {
    let section = summary["seams"].clone();
    let paths = section["paths"].as_array().unwrap_or_else(|| panic!("summary.json has no seams: {summary}"));
    let file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("seams.json")).expect("seams.json")).expect("seams.json is JSON");
    let seams = file["seams"].as_array().expect("seams.json: seams");
    assert_eq!(seams.len(), paths.len(), "{section}");
    let mut points = 0;
    for (seam, path) in seams.iter().zip(paths) {
        let n = seam["points"].as_array().expect("points").len();
        assert_eq!(n as u64, path["points"].as_u64().expect("points"), "{path}");
        assert_eq!(seam["extrapolated"].as_array().expect("extrapolated flags").len(), n);
        assert_eq!(seam["kind"], "concave");
        assert!((seam["length_mm"].as_f64().expect("length") - path["length_mm"].as_f64().expect("length")).abs() < 1e-9);
        points += n as u64;
    }
    assert_eq!(info(&out.join("seams.ply"))["points"].as_u64(), Some(points));
    let score = &section["score"];
    for &(weld, min_seen_mm, min_recall) in welds {
        let r = score["recall"].as_array().expect("recall").iter().find(|r| r["name"] == weld).unwrap_or_else(|| panic!("{weld}: {score}"));
        let seen = r["seen_mm"].as_f64().unwrap_or_else(|| panic!("{weld} seen: {r}"));
        assert!(seen >= min_seen_mm, "{weld} seen {seen} mm: {score}");
        let recall = r["recall"].as_f64().unwrap_or_else(|| panic!("{weld} recall: {r}"));
        assert!(recall >= min_recall, "{weld} recall {recall}: {score}");
    }
    let false_mm = score["false_mm"].as_f64().expect("false_mm");
    assert!(false_mm <= max_false_mm, "false seams {false_mm} mm: {score}");
}

/// The six sweep files (sensor positions and scan ids, the summary's valid points each) and
/// `cloud.ply` holding all of them, as `swath info` reads them; `summary.valid_points` is their sum.
fn check_files(out: &Path, summary: &serde_json::Value) {
    let mut total = 0;
    for i in 0..6 {
        let sweep = info(&out.join(format!("sweep_{i}.ply")));
        let attributes: Vec<&str> = sweep["attributes"].as_array().expect("attributes").iter().filter_map(|v| v.as_str()).collect();
        assert!(attributes.contains(&"sensor_position") && attributes.contains(&"scan_id"), "sweep {i}: {attributes:?}");
        let points = sweep["points"].as_u64().expect("points");
        assert_eq!(points, summary["sweeps"][i]["valid_points"].as_u64().expect("valid"), "sweep {i}");
        total += points;
    }
    assert_eq!(info(&out.join("cloud.ply"))["points"].as_u64(), Some(total));
    assert_eq!(summary["valid_points"].as_u64(), Some(total));
}

/// The fused mesh as `swath info` reads it (welded: one vertex per point of `mesh.ply`, the same
/// triangles in `mesh.stl`), the deviation picture, and the mesh's deviation from the true
/// scene away from creases: RMS within `rms_mm`, and the registration's figures.
fn check_reconstruction(out: &Path, summary: &serde_json::Value, rms_mm: (f64, f64)) {
    let mesh = &summary["mesh"];
    let ply = info(&out.join("mesh.ply"));
    assert_eq!(ply["points"], mesh["vertices"], "{ply}");
    assert_eq!(ply["triangles"], mesh["triangles"], "{ply}");
    assert!(mesh["triangles"].as_u64().expect("triangles") > mesh["vertices"].as_u64().expect("vertices"), "welded: {mesh}");
    assert_eq!(info(&out.join("mesh.stl"))["triangles"], mesh["triangles"]);
    assert!(std::fs::metadata(out.join("deviation.png")).expect("deviation.png").len() > 10_000);
    let away = &summary["deviation"]["away_from_creases"];
    let rms = away["rms_mm"].as_f64().expect("rms");
    assert!(rms > rms_mm.0 && rms < rms_mm.1, "mesh RMS to the true scene away from creases {rms} mm: {away}");
    let every = summary["deviation"]["rms_mm"].as_f64().expect("rms");
    assert!(every >= rms, "creases only add error: {every} vs {rms}");
    let registration = &summary["registration"];
    assert_eq!(registration["voxelled_points"].as_array().map(Vec::len), Some(6), "{registration}");
    if registration["status"] == "registered" {
        let poses = registration["poses"].as_array().expect("poses");
        assert_eq!(poses.len(), 6);
        assert_eq!(poses[0], serde_json::json!([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]));
        let (before, after) =
            (registration["rms_before_mm"].as_f64().expect("before"), registration["rms_after_mm"].as_f64().expect("after"));
        assert!(after < before, "registration lowers the scan-to-scan RMS: {before} → {after}");
    } else {
        assert_eq!(registration["status"], "refused", "{registration}");
        assert!(!registration["reason"].as_str().expect("reason").is_empty());
    }
}

/// The cloud's RMS to the true surface with the calibrated cell — seed 1 measured 0.0702 mm
/// (scaled down) and 0.0703 mm (full size), σ ≈ 0.02 mm across seeds; target ≤ 0.1 mm — and
/// with the nominal cell, within `nominal_mm`.
fn check_accuracy(summary: &serde_json::Value, nominal_mm: (f64, f64)) {
    let rms = summary["accuracy"]["rms_mm"].as_f64().expect("rms");
    assert!(rms > 0.045 && rms < 0.095, "RMS to the true surface {rms} mm");
    assert!(rms <= 0.1, "target: RMS to the true surface {rms} mm");
    let nominal = summary["nominal_accuracy"]["rms_mm"].as_f64().expect("nominal rms");
    assert!(nominal > nominal_mm.0 && nominal < nominal_mm.1, "nominal RMS {nominal} mm");
}

/// The calibration the demo reports, against the twin's truth (1.1 mm, 0.5°, 12 ms before it).
fn check_calibration(summary: &serde_json::Value) {
    let c = &summary["calibration"];
    let value = |k: &str| c[k].as_f64().unwrap_or_else(|| panic!("calibration.{k} in {c}"));
    // Seed 1 measured 0.0996 mm, 0.0046°, +0.0108 ms (seeds 1–6 in the module doc); target
    // ≤ 0.15 mm, 0.02°, 0.1 ms.
    assert!(value("mount_error_mm") > 0.06 && value("mount_error_mm") < 0.14, "{c}");
    assert!(value("mount_error_deg") > 0.002 && value("mount_error_deg") < 0.01, "{c}");
    assert!(value("time_offset_error_ms").abs() < 0.05 && value("time_offset_error_ms") != 0.0, "{c}");
    assert!((value("time_offset_ms") - 12.0).abs() < 0.05, "{c}");
    // The cell the scan used is the calibrated one, not the twin's truth handed over.
    // (The scan's offset is in whole nanoseconds.)
    assert!((summary["time_offset_ms"].as_f64().expect("offset") - value("time_offset_ms")).abs() < 1e-6, "{summary}");
    assert_eq!(summary["flange_from_sensor"], c["flange_from_sensor"]);
}

#[test]
fn demo_on_a_user_mesh_about_a_given_centre() {
    let dir = tempfile::tempdir().expect("tempdir");
    // A 100 mm cube at x = 800, top face at z = 50, as ASCII STL (12 triangles).
    let stl = common::box_stl([750.0, -50.0, -50.0], [850.0, 50.0, 50.0]);
    let part = dir.path().join("cube.stl");
    std::fs::write(&part, stl).expect("write stl");
    let out = dir.path().join("out");
    let (ok, _, stderr) = swath(&[
        "demo",
        "--scene",
        part.to_str().expect("utf8"),
        "--center",
        "800,0,50",
        "--out",
        out.to_str().expect("utf8"),
        "--spacing-mm",
        "5",
        "--samples",
        "200",
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary")).expect("json");
    assert_eq!(summary["center_mm"], serde_json::json!([800.0, 0.0, 50.0]));
    assert!(summary["valid_points"].as_u64().expect("points") > 1000);
    // Seed 1's mount error (0.1 mm) shows on the cube's faces, as on the steel node.
    let rms = summary["accuracy"]["rms_mm"].as_f64().expect("rms");
    assert!(rms < 0.15, "RMS {rms} mm");
    assert!(summary["nominal_accuracy"]["rms_mm"].as_f64().expect("nominal") > 10.0 * rms);
    // A user's mesh: its seams are detected and written, not scored (no true junctions).
    assert!(summary["seams"]["paths"].is_array() && summary["seams"]["score"].is_null(), "{}", summary["seams"]);
    assert!(out.join("seams.json").is_file() && out.join("seams.ply").is_file());
}

#[test]
fn demo_rejects_an_unknown_scene_and_a_bad_centre() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out");
    let (ok, _, stderr) = swath(&["demo", "--scene", "no-such-scene", "--out", out.to_str().expect("utf8")]);
    assert!(!ok);
    assert!(stderr.contains("steel-node"), "lists the built-in scenes: {stderr}");
    let (ok, _, stderr) = swath(&["demo", "--center", "1,2", "--out", out.to_str().expect("utf8")]);
    assert!(!ok);
    assert!(stderr.contains("X,Y,Z"), "{stderr}");
}

/// The real demo, full size: the figures README.md and BENCHMARKS.md quote, and the memory
/// budget of every later issue (≤ 1.2 GB peak resident).
#[test]
#[ignore = "full size (28.8 M samples, ~20–45 s in release): cargo test --release -p swath-cli --test cli_demo -- --ignored"]
fn full_size_demo_streams_within_the_memory_budget_and_keeps_its_figures() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out");
    let (ok, _, stderr) = swath(&["demo", "--out", out.to_str().expect("utf8"), "--json"]);
    assert!(ok, "{stderr}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary")).expect("json");
    // 6 sweeps × 1501 profiles × 3200 samples; the valid points depend on the true mount only
    // (identical across seeds).
    assert_eq!(summary["points"].as_u64(), Some(6 * 1501 * 3200));
    assert_eq!(summary["valid_points"].as_u64(), Some(18_738_619));
    check_files(&out, &summary);
    check_calibration(&summary);
    // Measured: calibrated 0.0703 mm (the scaled-down demo's 0.0702 at the same seed),
    // nominal 1.244 mm (every 10th profile).
    check_accuracy(&summary, (1.22, 1.27));
    // Registered (measured: scan-to-scan RMS 0.0670 → 0.0144 mm, 15 edges, none pruned); the
    // mesh then measured 0.0403 mm from the true scene away from creases (every vertex 0.0449 mm),
    // most of it the calibration's 0.1 mm mount error that sweep 0's frame keeps.
    let registration = &summary["registration"];
    assert_eq!(registration["status"], "registered", "{registration}");
    let after = registration["rms_after_mm"].as_f64().expect("rms after");
    assert!(after > 0.010 && after < 0.018, "scan-to-scan RMS after registration {after} mm");
    check_reconstruction(&out, &summary, (0.03, 0.05));
    // Peak resident memory, measured by the process itself (VmHWM): 490 MB; budget 1.2 GB.
    match summary["peak_memory_mb"].as_f64() {
        Some(mb) => assert!(mb > 300.0 && mb < 1200.0, "peak memory {mb} MB"),
        None if cfg!(target_os = "linux") => panic!("Linux reports VmHWM, the summary has no peak_memory_mb: {summary}"),
        None => eprintln!("peak memory not measured on this system (no /proc/self/status)"),
    }
    let png = std::fs::metadata(out.join("cloud.png")).expect("cloud.png").len();
    assert!(png > 10_000, "cloud.png is {png} bytes");
    // Weld seams (measured: one 135.8 mm seam along the RO foot, 6 points flagged, 0.6 s): the RO
    // weld 100 % of 195 mm seen within 0.5 mm (target ≥ 90 %), 0 mm false (target ≤ 20). The
    // demo's sweeps (y −88…+93) never show both surfaces at the SHS foot (y ≤ −80): its recall
    // is undefined, not scored.
    check_seams(&out, &summary, &[("ro outer", 180.0, 0.95)], 5.0);
    assert_eq!(summary["seams"]["score"]["recall"][0]["seen_mm"].as_f64(), Some(0.0), "{}", summary["seams"]);
    // Its weld program (measured): 137 seam points + approach and retreat, every one reachable on
    // the KR 30-3 at the cell's base_from_robot, no flips.
    check_weld_program(&out, &summary, (139, 0, 0));
}
