//! `swath mesh grid` and `swath smooth taubin` end to end: an organised sweep and the same
//! sweep without its grid (row/col) mesh alike, PLY and STL out, the summary and `--json`,
//! and clear refusals of clouds without a grid, all-NaN sweeps, non-meshes and λ/μ out of range.

mod common;

use common::{json, s, swath};

/// A 3 × 4 sweep on the plane z = 1 at 1 mm pitch, sensor 400 mm above: `header` is put
/// before `element vertex`; `with_row_col` adds row/col properties.
fn sweep_ply(header: &str, with_row_col: bool, nan: bool) -> String {
    let rc = if with_row_col { "property uint row\nproperty uint col\n" } else { "" };
    let mut text = format!(
        "ply\nformat ascii 1.0\n{header}element vertex 12\nproperty float x\nproperty float y\nproperty float z\n{rc}\
         property float sensor_x\nproperty float sensor_y\nproperty float sensor_z\nend_header\n"
    );
    for r in 0..3 {
        for c in 0..4 {
            let z = if nan { "nan".to_string() } else { "1".to_string() };
            let rc = if with_row_col { format!(" {r} {c}") } else { String::new() };
            text.push_str(&format!("{c} {r} {z}{rc} {c} {r} 400\n"));
        }
    }
    text
}

#[test]
fn organised_and_row_col_sweeps_mesh_alike_and_smooth() {
    let dir = tempfile::tempdir().expect("tempdir");
    let organised = dir.path().join("organised.ply");
    let loose = dir.path().join("loose.ply");
    std::fs::write(&organised, sweep_ply("obj_info organised 3 4\n", false, false)).expect("write");
    std::fs::write(&loose, sweep_ply("", true, false)).expect("write");
    for (input, out) in [(&organised, "a.ply"), (&loose, "b.stl")] {
        let out = dir.path().join(out);
        let (ok, stdout, stderr) = swath(&["mesh", "grid", s(input), "--out", s(&out), "--json"]);
        assert!(ok, "{stderr}");
        let j = json(&stdout);
        assert_eq!(j["vertices"], 12);
        assert_eq!(j["triangles"], 2 * 2 * 3);
        assert_eq!(j["view_angle_checked"], true);
        assert!(j["seconds"].as_f64().expect("seconds") >= 0.0);
        assert!((j["max_edge_mm"].as_f64().expect("edge") - 4.0).abs() < 1e-6);
    }
    // The PLY keeps shared vertices: 12, not 3 per triangle.
    let (ok, stdout, stderr) = swath(&["info", s(&dir.path().join("a.ply")), "--json"]);
    assert!(ok, "{stderr}");
    let info = json(&stdout);
    assert_eq!((info["points"].as_u64(), info["triangles"].as_u64()), (Some(12), Some(12)));
    // STL holds no loose points: a sample no triangle uses is left out of it, kept in PLY.
    let lonely = dir.path().join("lonely.ply");
    let mut text = sweep_ply("obj_info organised 3 4\n", false, false);
    text = text.replace("3 2 1 3 2 400", "3 2 9 3 2 400"); // the last sample 8 mm off the plane
    std::fs::write(&lonely, text).expect("write");
    for (out, vertices) in [("lonely.stl", 11), ("lonely_mesh.ply", 12)] {
        let out = dir.path().join(out);
        let (ok, _, stderr) = swath(&["mesh", "grid", s(&lonely), "--out", s(&out)]);
        assert!(ok, "{stderr}");
        let (ok, stdout, stderr) = swath(&["info", s(&out), "--json"]);
        assert!(ok, "{stderr}");
        assert_eq!(json(&stdout)["points"], vertices, "{out:?}");
    }
    // An edge limit below the 1 mm pitch leaves nothing but the vertices.
    let (ok, stdout, _) = swath(&["mesh", "grid", s(&organised), "--out", s(&dir.path().join("c.ply")), "--max-edge", "0.5", "--json"]);
    assert!(ok);
    assert_eq!(json(&stdout)["triangles"], 0);
    // Human summary.
    let (ok, stdout, stderr) = swath(&["mesh", "grid", s(&organised), "--out", s(&dir.path().join("d.ply"))]);
    assert!(ok, "{stderr}");
    assert!(stdout.contains("triangles") && stdout.contains("3 × 4"), "{stdout}");

    let smoothed = dir.path().join("smooth.ply");
    let a = dir.path().join("a.ply");
    let (ok, stdout, stderr) = swath(&["smooth", "taubin", s(&a), "--out", s(&smoothed), "--iterations", "3", "--json"]);
    assert!(ok, "{stderr}");
    let j = json(&stdout);
    assert_eq!((j["vertices"].as_u64(), j["triangles"].as_u64(), j["iterations"].as_u64()), (Some(12), Some(12), Some(3)));
    let (ok, stdout, _) = swath(&["smooth", "taubin", s(&a), "--out", s(&smoothed)]);
    assert!(ok && stdout.contains("iterations"), "{stdout}");
}

#[test]
fn bad_input_gets_clear_messages() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out.ply");
    let no_grid = dir.path().join("no_grid.ply");
    std::fs::write(&no_grid, sweep_ply("", false, false)).expect("write");
    let (ok, _, stderr) = swath(&["mesh", "grid", s(&no_grid), "--out", s(&out)]);
    assert!(!ok && stderr.contains("row/col"), "{stderr}");
    let all_nan = dir.path().join("nan.ply");
    std::fs::write(&all_nan, sweep_ply("obj_info organised 3 4\n", false, true)).expect("write");
    let (ok, _, stderr) = swath(&["mesh", "grid", s(&all_nan), "--out", s(&out)]);
    assert!(!ok && stderr.contains("none of the cloud's 12 points is finite"), "{stderr}");
    let organised = dir.path().join("organised.ply");
    std::fs::write(&organised, sweep_ply("obj_info organised 3 4\n", false, false)).expect("write");
    let (ok, _, stderr) = swath(&["mesh", "grid", s(&organised), "--out", s(&out), "--max-angle-deg", "120"]);
    assert!(!ok && stderr.contains("maximum view angle"), "{stderr}");
    let (ok, _, stderr) = swath(&["mesh", "grid", s(&organised), "--out", s(&out), "--max-edge", "-1"]);
    assert!(!ok && stderr.contains("maximum edge"), "{stderr}");
    // Smoothing needs triangles, and μ < −λ.
    let (ok, _, stderr) = swath(&["smooth", "taubin", s(&organised), "--out", s(&out)]);
    assert!(!ok && stderr.contains("holds no triangles"), "{stderr}");
    let (ok, stdout, stderr) = swath(&["smooth", "taubin", s(&organised), "--out", s(&out), "--mu", "-0.4", "--json"]);
    assert!(!ok && stderr.contains("μ (mu) = -0.4"), "{stderr}");
    assert!(json(&stdout)["error"].as_str().expect("error").contains("μ"));
    let (ok, _, stderr) = swath(&["smooth", "taubin", s(&organised), "--out", s(&out), "--iterations", "0"]);
    assert!(!ok && stderr.contains("iterations"), "{stderr}");
}
