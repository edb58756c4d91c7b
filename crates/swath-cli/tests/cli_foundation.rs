//! End-to-end tests of the foundation commands through the built `swath` binary.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::{decode_png, json, s, swath};

#[test]
fn kuka_to_matrix_matches_hand_computed_rotation() {
    // Rz(90°)·Ry(0)·Rx(−90°), multiplied out by hand.
    let (ok, stdout, stderr) =
        swath(&["pose", "convert", "--from", "kuka", "--to", "matrix", "100", "200", "300", "90", "0", "-90", "--json"]);
    assert!(ok, "{stderr}");
    let m = json(&stdout)["matrix"].clone();
    let expect = [[0.0, 0.0, -1.0, 100.0], [1.0, 0.0, 0.0, 200.0], [0.0, -1.0, 0.0, 300.0], [0.0, 0.0, 0.0, 1.0]];
    assert_eq!(m.as_array().map(Vec::len), Some(4), "{m}");
    assert!(m.as_array().is_some_and(|rows| rows.iter().all(|r| r.as_array().map(Vec::len) == Some(4))), "{m}");
    for (r, row) in expect.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            let got = m[r][c].as_f64().expect("number");
            assert!((got - v).abs() < 1e-12, "row {r} col {c}: {got} vs {v}");
        }
    }
}

#[test]
fn matrix_back_to_fanuc_gives_the_same_rotation_in_canonical_range() {
    let m = ["0", "0", "-1", "100", "1", "0", "0", "200", "0", "-1", "0", "300", "0", "0", "0", "1"];
    let mut args = vec!["pose", "convert", "--from", "matrix", "--to", "fanuc", "--json"];
    args.extend(m);
    let (ok, stdout, stderr) = swath(&args);
    assert!(ok, "{stderr}");
    let pose: Vec<f64> = json(&stdout)["pose"].as_array().expect("pose").iter().map(|v| v.as_f64().expect("num")).collect();
    // FANUC W P R = KUKA C B A for the same matrix: W = −90, P = 0, R = 90.
    let expect = [100.0, 200.0, 300.0, -90.0, 0.0, 90.0];
    assert_eq!(pose.len(), expect.len(), "{pose:?}");
    for (g, e) in pose.iter().zip(expect) {
        assert!((g - e).abs() < 1e-9, "{pose:?}");
    }
}

#[test]
fn ur_pose_is_metres_and_rotation_vector() {
    // 90° about Z as a rotation vector; 0.1 m = 100 mm.
    let (ok, stdout, stderr) =
        swath(&["pose", "convert", "--from", "ur", "--to", "kuka", "0.1", "-0.2", "0.3", "0", "0", "1.5707963267948966", "--json"]);
    assert!(ok, "{stderr}");
    let pose: Vec<f64> = json(&stdout)["pose"].as_array().expect("pose").iter().map(|v| v.as_f64().expect("num")).collect();
    let expect = [100.0, -200.0, 300.0, 90.0, 0.0, 0.0];
    assert_eq!(pose.len(), expect.len(), "{pose:?}");
    for (g, e) in pose.iter().zip(expect) {
        assert!((g - e).abs() < 1e-9, "{pose:?}");
    }
}

#[test]
fn wrong_value_count_and_unknown_convention_fail_cleanly() {
    let (ok, _, stderr) = swath(&["pose", "convert", "--from", "kuka", "--to", "matrix", "1", "2", "3"]);
    assert!(!ok);
    assert!(stderr.contains("kuka pose takes 6 values, got 3"), "{stderr}");
    let (ok, _, stderr) = swath(&["pose", "convert", "--from", "yaskawa", "--to", "matrix", "1", "2", "3", "4", "5", "6"]);
    assert!(!ok);
    let expect = format!("unknown pose convention 'yaskawa' (expected one of {})", swath_geom::pose::Convention::list());
    assert!(stderr.contains(&expect), "{stderr}");
}

/// A rotation of 90° about Z as NumPy prints it: tiny round-off terms in scientific notation.
const NUMPY_MATRIX: [&str; 16] = [
    "-8.3e-17", "-1.0", "0.0", "1.5e2", "1.0", "-8.3e-17", "-1e-13", "2E2", "1e-16", "-1.5e-9", "1.0", "-2.5e1", "0.0", "0.0", "0.0", "1.0",
];

#[test]
fn numpy_matrices_in_scientific_notation_convert() {
    let mut args = vec!["pose", "convert", "--from", "matrix", "--to", "kuka", "--json"];
    args.extend(NUMPY_MATRIX);
    let (ok, stdout, stderr) = swath(&args);
    assert!(ok, "{stderr}");
    let pose: Vec<f64> = json(&stdout)["pose"].as_array().expect("pose").iter().map(|v| v.as_f64().expect("num")).collect();
    assert_eq!(pose.len(), 6, "{pose:?}");
    // X Y Z exactly as given; A = 90° (the Z rotation); B, C ≈ 0 (the round-off terms are far below 1e-6).
    for (got, want) in pose[..3].iter().zip([150.0, 200.0, -25.0]) {
        assert!((got - want).abs() < 1e-12, "{pose:?}");
    }
    assert!((pose[3] - 90.0).abs() < 1e-6 && pose[4].abs() < 1e-6 && pose[5].abs() < 1e-6, "{pose:?}");
    // The same values after --json, or with a negative exponent first, still parse.
    let (ok, _, stderr) = swath(&["pose", "convert", "--from", "kuka", "--to", "matrix", "-1e-13", "2E2", "-1.5e-3", "-8.3e-17", "0", "0"]);
    assert!(ok, "{stderr}");
}

#[test]
fn usage_errors_honour_json_and_exit_2() {
    let out = Command::new(env!("CARGO_BIN_EXE_swath")).args(["pose", "convert", "--from", "kuka", "--json"]).output().expect("run");
    assert_eq!(out.status.code(), Some(2));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let error = json(&stdout);
    assert_eq!(error["kind"], "usage");
    let message = error["error"].as_str().expect("message");
    assert!(message.contains("required arguments were not provided") && message.contains("--to"), "{message}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("Usage: swath pose convert"), "the human message stays on stderr");
    // Without --json: no JSON, the same exit code; a failure after parsing is exit 1.
    let out = Command::new(env!("CARGO_BIN_EXE_swath")).args(["info", "--bogus"]).output().expect("run");
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let out = Command::new(env!("CARGO_BIN_EXE_swath")).args(["info", "/no/such/cloud.ply", "--json"]).output().expect("run");
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(json(&String::from_utf8_lossy(&out.stdout))["kind"], "failure");
}

#[test]
fn an_os_error_is_said_once() {
    let (ok, _, stderr) = swath(&["info", "/no/such/cloud.ply"]);
    assert!(!ok);
    assert!(stderr.contains("/no/such/cloud.ply"), "{stderr}");
    assert_eq!(stderr.matches("os error 2").count(), 1, "{stderr}");
    assert_eq!(stderr.matches("No such file or directory").count(), 1, "{stderr}");
}

#[test]
fn an_unwritable_out_is_refused_before_any_work() {
    let dir = tempfile::tempdir().expect("tempdir");
    // The input does not exist either: the output is checked first, so that is what is said.
    let (ok, _, stderr) = swath(&["convert", "/no/such/in.xyz", "/no/such/folder/out.ply"]);
    assert!(!ok);
    assert!(stderr.contains("OUTPUT /no/such/folder/out.ply: the folder /no/such/folder does not exist"), "{stderr}");
    let (ok, _, stderr) = swath(&["render", "/no/such/in.ply", "--out", s(dir.path())]);
    assert!(!ok);
    assert!(stderr.contains("is a folder"), "{stderr}");
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").expect("write");
    let (ok, _, stderr) = swath(&["demo", "--out", s(&file)]);
    assert!(!ok);
    assert!(stderr.contains("--out") && stderr.contains("is a file; a folder is expected"), "{stderr}");
    assert_eq!(std::fs::read_dir(dir.path()).expect("list").count(), 1, "nothing written");
}

/// A small cloud: a 40 × 40 mm bumpy patch, written as XYZ and converted to PLY.
fn patch(dir: &Path) -> PathBuf {
    let xyz = dir.join("patch.xyz");
    let mut text = String::new();
    for i in 0..80 {
        for j in 0..80 {
            let (x, y) = (i as f64 * 0.5, j as f64 * 0.5);
            text.push_str(&format!("{x} {y} {}\n", 3.0 * ((x / 6.0).sin() * (y / 6.0).cos())));
        }
    }
    std::fs::write(&xyz, text).expect("write");
    xyz
}

#[test]
fn render_writes_jpeg_for_jpg_and_refuses_other_extensions() {
    let dir = tempfile::tempdir().expect("tempdir");
    let cloud = patch(dir.path());
    for name in ["p.jpg", "p.JPEG"] {
        let out = dir.path().join(name);
        let (ok, _, stderr) = swath(&["render", s(&cloud), "--out", s(&out)]);
        assert!(ok, "{stderr}");
        let bytes = std::fs::read(&out).expect("read");
        assert_eq!(&bytes[..3], &[0xFF, 0xD8, 0xFF], "{name} is a JPEG");
    }
    let png = dir.path().join("p.png");
    let (ok, _, stderr) = swath(&["render", s(&cloud), "--out", s(&png)]);
    assert!(ok, "{stderr}");
    assert_eq!(&std::fs::read(&png).expect("read")[..8], b"\x89PNG\r\n\x1a\n");
    let gif = dir.path().join("p.gif");
    let (ok, _, stderr) = swath(&["render", s(&cloud), "--out", s(&gif)]);
    assert!(!ok);
    assert!(stderr.contains("a picture is written as .png, .jpg or .jpeg, not '.gif'"), "{stderr}");
    assert!(!gif.exists());
}

#[test]
fn render_of_a_mesh_fills_its_triangles_and_reports_the_colour_range() {
    let dir = tempfile::tempdir().expect("tempdir");
    let obj = dir.path().join("tent.obj");
    // A tent 100 mm along X, 60 mm wide, 30 mm high: two sloped faces, four triangles.
    std::fs::write(&obj, "v 0 0 0\nv 100 0 0\nv 0 30 30\nv 100 30 30\nv 0 60 0\nv 100 60 0\nf 1 2 4\nf 1 4 3\nf 3 4 6\nf 3 6 5\n")
        .expect("write");
    let png = dir.path().join("tent.png");
    let (ok, stdout, stderr) =
        swath(&["render", s(&obj), "--out", s(&png), "--pitch-deg", "90", "--yaw-deg", "0", "--width", "400", "--json"]);
    assert!(ok, "{stderr}");
    let report = json(&stdout);
    assert_eq!(report["triangles"], 4);
    let range: Vec<f64> = report["colour_range"].as_array().expect("range").iter().filter_map(|v| v.as_f64()).collect();
    assert!(range[0] < 1.0 && (29.0..=30.0).contains(&range[1]), "height 0…30 mm: {range:?}");
    let (width, height, rgb) = decode_png(&png);
    assert_eq!(width, 400);
    // Seen from above the tent is a 100 × 60 rectangle: filled, not six vertex dots.
    let plot = width - 140;
    let coloured =
        (0..height).flat_map(|y| (0..plot).map(move |x| 3 * (y * width + x))).filter(|&i| rgb[i..i + 3] != [255, 255, 255]).count();
    let scale = (plot - 13) as f64 / 100.0;
    let expect = 100.0 * 60.0 * scale * scale;
    assert!((coloured as f64 - expect).abs() < 0.1 * expect, "{coloured} coloured pixels, ≈ {expect:.0} expected");
}
#[test]
fn convert_xyz_to_ply_then_info_reports_points_and_attributes() {
    let dir = tempfile::tempdir().expect("tempdir");
    let xyz = dir.path().join("a.xyz");
    let ply = dir.path().join("b.ply");
    std::fs::write(&xyz, "x y z nx ny nz\n1 2 3 0 0 1\n4 5 6 0 1 0\n-7 8.5 9 1 0 0\n").expect("write");
    let (ok, _, stderr) = swath(&["convert", xyz.to_str().expect("utf8"), ply.to_str().expect("utf8")]);
    assert!(ok, "{stderr}");
    let (ok, stdout, stderr) = swath(&["info", ply.to_str().expect("utf8"), "--json"]);
    assert!(ok, "{stderr}");
    let info = json(&stdout);
    assert_eq!(info["points"], 3);
    let attributes: Vec<&str> = info["attributes"].as_array().expect("attributes").iter().filter_map(|v| v.as_str()).collect();
    assert_eq!(attributes, ["normal"], "{attributes:?}");
    assert_eq!(info["bounds_mm"]["min"][0].as_f64(), Some(-7.0));
    assert_eq!(info["bounds_mm"]["max"][2].as_f64(), Some(9.0));
}

#[test]
fn malformed_file_names_the_file_and_line_and_exits_non_zero() {
    let dir = tempfile::tempdir().expect("tempdir");
    let xyz = dir.path().join("bad.xyz");
    std::fs::write(&xyz, "1 2 3\n4 five 6\n").expect("write");
    let (ok, _, stderr) = swath(&["info", xyz.to_str().expect("utf8")]);
    assert!(!ok);
    assert!(stderr.contains("bad.xyz"), "{stderr}");
    assert!(stderr.contains("line 2"), "{stderr}");
    let (ok, stdout, _) = swath(&["info", xyz.to_str().expect("utf8"), "--json"]);
    assert!(!ok);
    let message = json(&stdout)["error"].as_str().map(str::to_string).unwrap_or_default();
    assert!(message.contains("bad.xyz") && message.contains("line 2") && message.contains("five"), "{message}");
}

#[test]
fn unknown_extension_is_an_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    let f = dir.path().join("cloud.weird");
    std::fs::write(&f, "1 2 3\n").expect("write");
    let (ok, _, stderr) = swath(&["info", f.to_str().expect("utf8")]);
    assert!(!ok);
    assert!(stderr.contains("cloud.weird") && stderr.contains("weird"), "{stderr}");
}
