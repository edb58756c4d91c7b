//! `swath seams` end to end on a constructed cloud — a 20 × 20 × 10 mm box on a 60 × 60 mm plate,
//! every 0.25 mm, with the sensor position of each point — whose true seam is the box's foot
//! (80 mm around, z = 0); outputs in CSV / PLY; clear errors on bad input.

mod common;

use std::path::{Path, PathBuf};

use common::{failure, run_json, s, swath};

/// Writes the box on the plate as an ASCII PLY with `sensor_x/y/z`, every `nan_every`-th
/// point NaN (0: none).
fn box_ply(dir: &Path, nan_every: usize) -> PathBuf {
    let mut rows = Vec::new();
    let mut add = |p: [f32; 3], out: [f32; 3]| {
        let n = (out[0] * out[0] + out[1] * out[1] + (out[2] + 1.0) * (out[2] + 1.0)).sqrt();
        let q = [p[0] + 300.0 * out[0] / n, p[1] + 300.0 * out[1] / n, p[2] + 300.0 * (out[2] + 1.0) / n];
        rows.push((p, q));
    };
    let st = 0.25f32;
    for i in 0..=240 {
        for j in 0..=240 {
            let (x, y) = (-30.0 + st * i as f32, -30.0 + st * j as f32);
            let z = if x.abs() < 10.0 && y.abs() < 10.0 { 10.0 } else { 0.0 };
            add([x, y, z], [0.0, 0.0, 0.0]);
        }
    }
    for a in 0..80 {
        for h in 1..40 {
            let (t, z) = (-10.0 + st * a as f32, st * h as f32);
            add([10.0, t, z], [1.0, 0.0, 0.0]);
            add([-10.0, t, z], [-1.0, 0.0, 0.0]);
            add([t, 10.0, z], [0.0, 1.0, 0.0]);
            add([t, -10.0, z], [0.0, -1.0, 0.0]);
        }
    }
    let mut text = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
         property float sensor_x\nproperty float sensor_y\nproperty float sensor_z\nend_header\n",
        rows.len()
    );
    for (k, (p, q)) in rows.iter().enumerate() {
        if nan_every > 0 && k % nan_every == 0 {
            text.push_str(&format!("nan nan nan {} {} {}\n", q[0], q[1], q[2]));
        } else {
            text.push_str(&format!("{} {} {} {} {} {}\n", p[0], p[1], p[2], q[0], q[1], q[2]));
        }
    }
    let path = dir.join(format!("box{nan_every}.ply"));
    std::fs::write(&path, text).expect("write ply");
    path
}

#[test]
fn the_box_foot_is_reported_as_one_seam_in_json_csv_and_ply() {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = box_ply(dir.path(), 0);
    let csv = dir.path().join("seams.csv");
    let v = run_json(&["seams", s(&input), "--voxel", "0.5", "--out", s(&csv)]);
    let seams = v["seams"].as_array().expect("seams");
    assert_eq!(seams.len(), 1, "{v}");
    let length = seams[0]["length_mm"].as_f64().expect("length");
    assert!((74.0..81.0).contains(&length), "{length}");
    let points = seams[0]["points"].as_array().expect("points");
    for p in points {
        let p: Vec<f64> = p.as_array().expect("xyz").iter().map(|c| c.as_f64().expect("number")).collect();
        let (ax, ay) = (p[0].abs(), p[1].abs());
        // On the foot: z = 0 and on the square |x| = 10 or |y| = 10 (corners rounded off).
        assert!(p[2].abs() < 0.2 && ((ax - 10.0).abs() < 1.5 || (ay - 10.0).abs() < 1.5), "{p:?}");
    }
    assert!(v.get("edges").is_none());
    assert_eq!(std::fs::read_to_string(&csv).expect("csv").lines().count(), points.len() + 1);
    let ply = dir.path().join("seams.ply");
    let v = run_json(&["seams", s(&input), "--all-edges", "--out", s(&ply)]);
    assert!(!v["edges"].as_array().expect("edges").is_empty(), "{v}");
    assert!(std::fs::metadata(&ply).expect("ply").len() > 0);
    // The table: one seam row, then the stage counts.
    let (ok, stdout, stderr) = swath(&["seams", s(&input)]);
    assert!(ok, "{stderr}");
    assert!(stdout.contains("seam") && stdout.contains("edge candidates"), "{stdout}");
}

#[test]
fn nan_points_are_skipped() {
    let dir = tempfile::tempdir().expect("tempdir");
    let v = run_json(&["seams", s(&box_ply(dir.path(), 5))]);
    assert_eq!(v["seams"].as_array().expect("seams").len(), 1, "{v}");
}

#[test]
fn bad_input_gets_a_clear_message() {
    let dir = tempfile::tempdir().expect("tempdir");
    let empty = dir.path().join("empty.ply");
    std::fs::write(&empty, "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n")
        .expect("write");
    assert!(failure(&["seams", s(&empty)]).contains("finite points"));
    let tiny = dir.path().join("tiny.ply");
    std::fs::write(
        &tiny,
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n",
    )
    .expect("write");
    assert!(failure(&["seams", s(&tiny)]).contains("at least 20"));
    let nan = dir.path().join("nan.ply");
    std::fs::write(
        &nan,
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\nnan 0 0\n0 nan 0\n",
    )
    .expect("write");
    assert!(failure(&["seams", s(&nan)]).contains("0 finite points"));
    let input = box_ply(dir.path(), 0);
    assert!(failure(&["seams", s(&input), "--voxel", "0"]).contains("voxel_mm"));
    assert!(failure(&["seams", s(&input), "--viewpoint", "1,2"]).contains("--viewpoint"));
    assert!(failure(&["seams", s(&input), "--threshold", "0.9"]).contains("variation_threshold"));
    assert!(failure(&["seams", s(&dir.path().join("missing.ply"))]).to_lowercase().contains("missing.ply"));
}
