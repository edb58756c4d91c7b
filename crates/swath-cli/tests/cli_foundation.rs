//! End-to-end tests of the foundation commands through the built `swath` binary.

mod common;
use common::{json, swath};

#[test]
fn kuka_to_matrix_matches_hand_computed_rotation() {
    // Rz(90°)·Ry(0)·Rx(−90°), multiplied out by hand.
    let (ok, stdout, stderr) =
        swath(&["pose", "convert", "--from", "kuka", "--to", "matrix", "100", "200", "300", "90", "0", "-90", "--json"]);
    assert!(ok, "{stderr}");
    let m = json(&stdout)["matrix"].clone();
    let expect = [[0.0, 0.0, -1.0, 100.0], [1.0, 0.0, 0.0, 200.0], [0.0, -1.0, 0.0, 300.0], [0.0, 0.0, 0.0, 1.0]];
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
    for (g, e) in pose.iter().zip(expect) {
        assert!((g - e).abs() < 1e-9, "{pose:?}");
    }
}

#[test]
fn wrong_value_count_and_unknown_convention_fail_cleanly() {
    let (ok, _, stderr) = swath(&["pose", "convert", "--from", "kuka", "--to", "matrix", "1", "2", "3"]);
    assert!(!ok);
    assert!(stderr.contains("6") && stderr.contains("3"), "{stderr}");
    let (ok, _, stderr) = swath(&["pose", "convert", "--from", "yaskawa", "--to", "matrix", "1", "2", "3", "4", "5", "6"]);
    assert!(!ok);
    assert!(stderr.contains("yaskawa"), "{stderr}");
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
    assert!(attributes.contains(&"normal"), "{attributes:?}");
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
    assert!(json(&stdout)["error"].as_str().is_some_and(|e| e.contains("line 2")));
}

#[test]
fn unknown_extension_is_an_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    let f = dir.path().join("cloud.weird");
    std::fs::write(&f, "1 2 3\n").expect("write");
    let (ok, _, stderr) = swath(&["info", f.to_str().expect("utf8")]);
    assert!(!ok);
    assert!(stderr.contains("weird"), "{stderr}");
}
