//! `swath register multiway` end to end on small synthetic scans: a wavy patch seen three times,
//! the later copies shifted by known amounts, so the poses to recover are exact; `--out` writes
//! every input aligned and their merge; a scan that overlaps nothing fails with the figures.

mod common;

use std::path::{Path, PathBuf};

use common::{json, run_json, s, swath, swath_code};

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
    for bad in ["-0.5", "nan", "inf", "half"] {
        let (code, stdout, stderr) = swath_code(&["register", "multiway", s(&a), s(&a), "--voxel", bad, "--json"]);
        assert_eq!(code, Some(2), "--voxel {bad} is a usage error: {stderr}");
        assert_eq!(json(&stdout)["kind"], "usage", "{stdout}");
        assert!(stderr.contains("--voxel") && stderr.contains("0 takes the scans as given"), "{stderr}");
    }
}

/// Sweeps voxelled by `swath filter voxel` are registered as given with `--voxel 0` (every
/// voxelled point used, `"voxel_mm": null`), voxelled again with `--voxel 0.3` (said so).
#[test]
fn voxel_0_takes_voxelled_scans_as_given() {
    let dir = tempfile::tempdir().expect("tempdir");
    let shift = [0.2, -0.1, 0.05];
    let raw = [patch(dir.path(), "a.ply", [0.0; 3]), patch(dir.path(), "b.ply", shift)];
    let mut given = Vec::new();
    for (i, path) in raw.iter().enumerate() {
        let out = dir.path().join(format!("v{i}.ply"));
        let value = run_json(&["filter", "voxel", s(path), "--size", "0.3", "--out", s(&out)]);
        given.push((out, value["points_out"].as_u64().expect("points_out")));
    }
    let (va, vb) = (s(&given[0].0), s(&given[1].0));
    let as_given = run_json(&["register", "multiway", va, vb, "--voxel", "0"]);
    assert!(as_given["voxel_mm"].is_null(), "{as_given}");
    let counts: Vec<u64> = as_given["voxelled_points"].as_array().expect("counts").iter().map(|c| c.as_u64().expect("count")).collect();
    assert_eq!(counts, vec![given[0].1, given[1].1], "every voxelled point is used");
    let t = &as_given["poses"][1];
    for r in 0..3 {
        assert!((t[r][3].as_f64().expect("number") + f64::from(shift[r])).abs() < 0.01, "{t}");
    }
    let again = run_json(&["register", "multiway", va, vb, "--voxel", "0.3"]);
    assert_eq!(again["voxel_mm"], 0.3);
    let (ok, stdout, stderr) = swath(&["register", "multiway", va, vb, "--voxel", "0"]);
    assert!(ok && stdout.contains("scans taken as given"), "{stdout}{stderr}");
}

/// Writes an ASCII PLY of a flat 30 × 30 mm face z = 0 (0.15 mm spacing) and, with `post`, a
/// face x = 15 rising 6 mm from it (normals +x), seen from (40, 15, 100); every point and the
/// sensor shifted by `shift` (mm).
fn face(dir: &Path, name: &str, shift: [f32; 3], post: bool) -> PathBuf {
    let mut points = Vec::new();
    for i in 0..200 {
        for j in 0..200 {
            points.push([i as f32 * 0.15, j as f32 * 0.15, 0.0]);
        }
    }
    if post {
        for k in 1..=40 {
            for j in 0..200 {
                points.push([15.0, j as f32 * 0.15, k as f32 * 0.15]);
            }
        }
    }
    let mut text = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
         property float sensor_x\nproperty float sensor_y\nproperty float sensor_z\nend_header\n",
        points.len()
    );
    for p in points {
        let [x, y, z] = [p[0] + shift[0], p[1] + shift[1], p[2] + shift[2]];
        text.push_str(&format!("{x} {y} {z} {} {} {}\n", 40.0 + shift[0], 15.0 + shift[1], 100.0 + shift[2]));
    }
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write ply");
    path
}

/// Two sweeps of one flat face: the second's translations within the face and its rotation about
/// the face's normal (z) are reported unmeasured, in the JSON and the table; the reference's none.
#[test]
fn a_flat_face_reports_what_it_cannot_measure() {
    let dir = tempfile::tempdir().expect("tempdir");
    let a = face(dir.path(), "a.ply", [0.0; 3], false);
    let b = face(dir.path(), "b.ply", [0.0, 0.0, 0.05], false);
    let (ok, stdout, stderr) = swath(&["register", "multiway", s(&a), s(&b), "--voxel", "0.3", "--json"]);
    assert!(ok, "{stderr}");
    let value = json(&stdout);
    let inputs = value["inputs"].as_array().expect("inputs");
    assert_eq!(inputs.len(), 2);
    assert_eq!(inputs[0]["unmeasured"].as_array().expect("array").len(), 0, "{}", inputs[0]);
    let unmeasured = inputs[1]["unmeasured"].as_array().expect("array");
    let of = |kind: &str| unmeasured.iter().filter(|d| d["kind"] == kind).collect::<Vec<_>>();
    let (translations, rotations) = (of("translation"), of("rotation"));
    assert_eq!((translations.len(), rotations.len()), (2, 1), "{}", inputs[1]);
    assert!(translations.iter().all(|d| d["axis"][2].as_f64().expect("z").abs() < 0.01), "{}", inputs[1]);
    assert!(rotations[0]["axis"][2].as_f64().expect("z").abs() > 0.999, "{}", inputs[1]);
    assert!(inputs[1]["sigma_mm"].as_f64().expect("σ") < 0.01, "{}", inputs[1]);
    // The offset along the normal is measured.
    assert!((value["poses"][1][2][3].as_f64().expect("tz") + 0.05).abs() < 0.005, "{}", value["poses"][1]);
    let (ok, stdout, stderr) = swath(&["register", "multiway", s(&a), s(&b), "--voxel", "0.3"]);
    assert!(ok, "{stderr}");
    assert!(stdout.contains("unmeasured") && stdout.contains("translation along") && stdout.contains("rotation about"), "{stdout}");
}

/// A face with a post, the second sweep slid 3 mm along x (beyond --max-dist 1): the face still
/// matches, the post matches nothing, so the slide is refused with the figures.
#[test]
fn a_post_that_matched_nothing_is_refused_with_the_figures() {
    let dir = tempfile::tempdir().expect("tempdir");
    let a = face(dir.path(), "a.ply", [0.0; 3], true);
    let b = face(dir.path(), "b.ply", [3.0, 0.0, 0.0], true);
    let (ok, _, stderr) = swath(&["register", "multiway", s(&a), s(&b), "--voxel", "0.3"]);
    assert!(!ok);
    assert!(stderr.contains("scan 1 cannot be registered: its own surfaces fix its"), "{stderr}");
    assert!(stderr.contains("matched nothing") && stderr.contains("scan 0 → 1 (sampled overlap") && stderr.contains('%'), "{stderr}");
}
