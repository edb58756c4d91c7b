//! `swath register multiway` end to end on small synthetic scans: a wavy patch seen three times,
//! the later copies shifted by known amounts, so the poses to recover are exact; `--out` writes
//! every input aligned and their merge; a scan that overlaps nothing fails with the figures.

mod common;

use std::path::{Path, PathBuf};

use common::{json, s, swath};

/// Writes an ASCII PLY of a wavy 30 × 30 mm patch (0.15 mm spacing) seen from 100 mm above,
/// every point shifted by `shift` (mm), sensor positions shifted alike.
fn patch(dir: &Path, name: &str, shift: [f32; 3]) -> PathBuf {
    let n = 200;
    let mut text = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
         property float sensor_x\nproperty float sensor_y\nproperty float sensor_z\nend_header\n",
        n * n
    );
    for i in 0..n {
        for j in 0..n {
            let (x, y) = (i as f32 * 0.15, j as f32 * 0.15);
            let z = 2.0 * (x / 5.0).sin() * (y / 7.0).cos() + 0.5 * (x * y / 60.0).sin();
            text.push_str(&format!(
                "{} {} {} {} {} {}\n",
                x + shift[0],
                y + shift[1],
                z + shift[2],
                15.0 + shift[0],
                15.0 + shift[1],
                100.0 + shift[2]
            ));
        }
    }
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write ply");
    path
}

#[test]
fn three_shifted_patches_come_back_with_their_shifts() {
    let dir = tempfile::tempdir().expect("tempdir");
    let a = patch(dir.path(), "a.ply", [0.0; 3]);
    let b = patch(dir.path(), "b.ply", [0.2, -0.1, 0.05]);
    let c = patch(dir.path(), "c.ply", [-0.1, 0.15, -0.05]);
    let out = dir.path().join("out");
    let (ok, stdout, stderr) = swath(&["register", "multiway", s(&a), s(&b), s(&c), "--voxel", "0.3", "--out", s(&out), "--json"]);
    assert!(ok, "{stderr}");
    let value = json(&stdout);
    let poses = value["poses"].as_array().expect("poses");
    assert_eq!(poses.len(), 3);
    // Input i maps into input 0's frame by minus its shift.
    for (pose, shift) in poses.iter().zip([[0.0, 0.0, 0.0], [0.2, -0.1, 0.05], [-0.1, 0.15, -0.05]]) {
        for r in 0..3 {
            let t = pose[r][3].as_f64().expect("number");
            assert!((t + shift[r]).abs() < 0.01, "{pose} vs {shift:?}");
            for c in 0..3 {
                let expected = if r == c { 1.0 } else { 0.0 };
                assert!((pose[r][c].as_f64().expect("number") - expected).abs() < 1e-3, "{pose}");
            }
        }
    }
    assert!(value["rms_after_mm"].as_f64().expect("rms") < value["rms_before_mm"].as_f64().expect("rms"));
    assert_eq!(value["edges"].as_array().expect("edges").len(), 3);
    for name in ["aligned_0.ply", "aligned_1.ply", "aligned_2.ply", "merged.ply"] {
        assert!(out.join(name).exists(), "{name}");
    }
}

#[test]
fn a_scan_overlapping_nothing_fails_with_the_figures() {
    let dir = tempfile::tempdir().expect("tempdir");
    let a = patch(dir.path(), "a.ply", [0.0; 3]);
    let far = patch(dir.path(), "far.ply", [500.0, 0.0, 0.0]);
    let (ok, _, stderr) = swath(&["register", "multiway", s(&a), s(&far)]);
    assert!(!ok);
    assert!(stderr.contains("not connected") && stderr.contains('%'), "{stderr}");
    let (ok, _, stderr) = swath(&["register", "multiway", s(&a)]);
    assert!(!ok, "one scan is not enough: {stderr}");
    let (ok, _, stderr) = swath(&["register", "multiway", s(&a), s(&a), "--voxel", "0"]);
    assert!(!ok && stderr.contains("--voxel"), "{stderr}");
}
