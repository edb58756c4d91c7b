//! `swath register icp` end to end: the transform of a known offset, `--init`, `--out` files
//! with every attribute, and failures that exit non-zero with the figure.

mod common;

use std::path::{Path, PathBuf};

use common::{json, run_json, s, swath};

/// Writes an ASCII PLY of the three faces of a 20 mm box corner (0.5 mm apart), moved by `d`,
/// with a `scan_id` of `id`.
fn corner(dir: &Path, name: &str, d: [f32; 3], id: u16) -> PathBuf {
    let mut points = Vec::new();
    for i in 0..40 {
        for j in 0..40 {
            let (a, b) = (i as f32 * 0.5, j as f32 * 0.5);
            points.extend([[a, b, 0.0], [0.0, a, b], [b, 0.0, a]]);
        }
    }
    let mut text = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty ushort scan_id\nend_header\n",
        points.len()
    );
    for p in &points {
        text.push_str(&format!("{} {} {} {id}\n", p[0] + d[0], p[1] + d[1], p[2] + d[2]));
    }
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write ply");
    path
}

fn translation(r: &serde_json::Value) -> [f64; 3] {
    [0, 1, 2].map(|i| r["transform"][i][3].as_f64().expect("number"))
}

#[test]
fn icp_undoes_a_known_offset_and_writes_aligned_and_merged_clouds() {
    let dir = tempfile::tempdir().expect("tempdir");
    let target = corner(dir.path(), "t.ply", [0.0; 3], 0);
    let source = corner(dir.path(), "s.ply", [0.2, -0.1, 0.15], 1);
    let out = dir.path().join("out");
    for method in ["point-to-plane", "gicp", "point-to-point"] {
        let r = run_json(&[
            "register",
            "icp",
            s(&source),
            s(&target),
            "--max-dist",
            "1.0",
            "--method",
            method,
            "--kernel",
            "none",
            "--max-iterations",
            "100",
            "--out",
            s(&out),
        ]);
        let t = translation(&r);
        assert!((t[0] + 0.2).abs() < 1e-4 && (t[1] - 0.1).abs() < 1e-4 && (t[2] + 0.15).abs() < 1e-4, "{method}: {t:?}");
        assert!(r["rms_mm"].as_f64().expect("rms") < 1e-4, "{r}");
        assert!(r["inlier_share"].as_f64().expect("share") > 0.99);
        assert_eq!(r["information"].as_array().map(Vec::len), Some(6));
        assert!(r["iterations"].as_u64().expect("iterations") >= 1);
    }
    let aligned = run_json(&["info", s(&out.join("aligned.ply"))]);
    let merged = run_json(&["info", s(&out.join("merged.ply"))]);
    let text = format!("{aligned}{merged}");
    assert!(text.contains("scan_id"), "{text}");
    assert!(text.contains("4800") && text.contains("9600"), "{text}");
}

#[test]
fn init_reads_an_earlier_result_and_a_plain_matrix() {
    let dir = tempfile::tempdir().expect("tempdir");
    let target = corner(dir.path(), "t.ply", [0.0; 3], 0);
    // 3 mm off: too far for a 1 mm distance without a start; fine from the right one.
    let source = corner(dir.path(), "s.ply", [3.0, 0.0, 0.0], 1);
    let init = dir.path().join("init.json");
    std::fs::write(&init, "[[1,0,0,-2.9],[0,1,0,0],[0,0,1,0],[0,0,0,1]]").expect("write");
    let r = run_json(&["register", "icp", s(&source), s(&target), "--init", s(&init), "--kernel", "none"]);
    assert!((translation(&r)[0] + 3.0).abs() < 1e-4, "{r}");
    let again = dir.path().join("again.json");
    std::fs::write(&again, r.to_string()).expect("write");
    let r2 = run_json(&["register", "icp", s(&source), s(&target), "--init", s(&again)]);
    assert!((translation(&r2)[0] + 3.0).abs() < 1e-4, "{r2}");
    std::fs::write(&init, "[[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]").expect("write");
    let (ok, _, stderr) = swath(&["register", "icp", s(&source), s(&target), "--init", s(&init)]);
    assert!(!ok && stderr.contains("not a rigid transform"), "{stderr}");
}

#[test]
fn failures_exit_non_zero_with_the_figure() {
    let dir = tempfile::tempdir().expect("tempdir");
    let target = corner(dir.path(), "t.ply", [0.0; 3], 0);
    let far = corner(dir.path(), "far.ply", [500.0, 0.0, 0.0], 1);
    let (ok, stdout, stderr) = swath(&["register", "icp", s(&far), s(&target), "--json"]);
    assert!(!ok && stderr.contains("too little overlap: 0.0 %"), "{stderr}");
    assert!(json(&stdout)["error"].as_str().expect("error").contains("0.0 %"), "{stdout}");
    for bad in [["--max-dist", "0"], ["--kernel", "huber:-1"], ["--kernel", "cauchy:1"], ["--method", "ndt"]] {
        let (ok, _, stderr) = swath(&["register", "icp", s(&far), s(&target), bad[0], bad[1]]);
        assert!(!ok && !stderr.is_empty(), "{bad:?}");
    }
    let missing = dir.path().join("none.ply");
    let (ok, _, _) = swath(&["register", "icp", s(&missing), s(&target)]);
    assert!(!ok);
}
