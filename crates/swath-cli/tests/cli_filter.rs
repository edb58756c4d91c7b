//! `swath filter voxel|sor|radius|crop` and `swath normals` end to end: counts from
//! independent arithmetic, attributes kept, binary little-endian PLY by default, normals toward
//! the recorded sensor, clear errors on bad input.

mod common;

use std::path::{Path, PathBuf};

use common::{failure, json, run_json, s, swath};

/// Writes an ASCII PLY of points with `sensor_x/y/z` and `scan_id`.
fn write_ply(path: &Path, points: &[([f32; 3], [f32; 3], u16)]) {
    let mut text = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
         property float sensor_x\nproperty float sensor_y\nproperty float sensor_z\nproperty ushort scan_id\nend_header\n",
        points.len()
    );
    for (p, q, id) in points {
        text.push_str(&format!("{} {} {} {} {} {} {id}\n", p[0], p[1], p[2], q[0], q[1], q[2]));
    }
    std::fs::write(path, text).expect("write ply");
}

/// A 20 × 20 grid in z = 0, spacing 0.1 mm, seen from 300 mm above; plus `extra` points.
fn grid_with(dir: &Path, extra: &[[f32; 3]]) -> PathBuf {
    let mut points: Vec<_> = (0..400).map(|i| ([(i % 20) as f32 * 0.1, (i / 20) as f32 * 0.1, 0.0], [1.0, 1.0, 300.0], 0)).collect();
    points.extend(extra.iter().map(|p| (*p, [1.0, 1.0, 300.0], 1)));
    let path = dir.join("grid.ply");
    write_ply(&path, &points);
    path
}

fn is_binary_le(path: &Path) -> bool {
    let bytes = std::fs::read(path).expect("read");
    bytes.starts_with(b"ply\nformat binary_little_endian 1.0\n")
}

#[test]
fn voxel_counts_cells_and_keeps_every_attribute_in_binary_ply() {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = grid_with(dir.path(), &[]);
    let out = dir.path().join("v.ply");
    // The grid spans 0 … 1.9 mm; 0.5 mm voxels from 0.25 mm below the minimum (Open3D's
    // origin): cells start at −0.25, 0.25, 0.75, 1.25, 1.75 → 5 × 5.
    let r = run_json(&["filter", "voxel", s(&input), "--size", "0.5", "--out", s(&out)]);
    assert_eq!((r["points_in"].as_u64(), r["points_out"].as_u64()), (Some(400), Some(25)));
    assert!(r["seconds"].as_f64().is_some());
    assert!(is_binary_le(&out));
    let (ok, info, _) = swath(&["info", s(&out), "--json"]);
    assert!(ok);
    assert_eq!(json(&info)["attributes"], serde_json::json!(["scan_id", "sensor_position"]));
    let (ok, table, _) = swath(&["filter", "voxel", s(&input), "--size", "0.5", "--out", s(&out)]);
    assert!(ok && table.contains("points out") && table.contains("25"), "{table}");
}

#[test]
fn sor_and_radius_drop_the_injected_outliers_only() {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = grid_with(dir.path(), &[[1.0, 1.0, 5.0], [-4.0, 0.5, 0.0]]);
    let out = dir.path().join("f.ply");
    let r = run_json(&["filter", "sor", s(&input), "--nb", "20", "--std", "2.0", "--out", s(&out)]);
    assert_eq!((r["points_in"].as_u64(), r["points_out"].as_u64()), (Some(402), Some(400)));
    let r = run_json(&["filter", "radius", s(&input), "--radius", "0.25", "--min-points", "5", "--out", s(&out)]);
    assert_eq!((r["points_in"].as_u64(), r["points_out"].as_u64()), (Some(402), Some(400)));
}

#[test]
fn crop_keeps_the_inside_of_a_rotated_box() {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = grid_with(dir.path(), &[]);
    let out = dir.path().join("c.ply");
    // A box of half extents 0.47 × 0.23 × 1 mm (no grid point on a face) at (1, 1, 0) turned 30° about z; the points
    // inside counted here by rotating each grid point into the box's frame by hand.
    let (c, sn) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let inside = (0..400)
        .filter(|i| {
            let (dx, dy) = (f64::from(i % 20) * 0.1 - 1.0, f64::from(i / 20) * 0.1 - 1.0);
            (c * dx + sn * dy).abs() <= 0.47 && (-sn * dx + c * dy).abs() <= 0.23
        })
        .count();
    let unrotated = 9 * 5; // x in [0.53, 1.47], y in [0.77, 1.23]
    assert!(inside != unrotated && inside > 20, "{inside}");
    let r = run_json(&[
        "filter",
        "crop",
        s(&input),
        "--center",
        "1,1,0",
        "--half-extents",
        "0.47,0.23,1",
        "--rpy-deg",
        "0,0,30",
        "--out",
        s(&out),
    ]);
    assert_eq!(r["points_out"].as_u64(), Some(inside as u64), "{r}");
    let r = run_json(&["filter", "crop", s(&input), "--center", "1,1,0", "--half-extents", "0.47,0.23,1", "--out", s(&out)]);
    assert_eq!(r["points_out"].as_u64(), Some(unrotated as u64), "{r}");
}

#[test]
fn normals_face_the_recorded_sensor_and_keep_the_sensor_positions() {
    let dir = tempfile::tempdir().expect("tempdir");
    // Two sides of a 3 mm plate, each seen from its own side, in one file.
    let mut points = Vec::new();
    for i in 0..400 {
        let (x, y) = ((i % 20) as f32 * 0.1, (i / 20) as f32 * 0.1);
        points.push(([x, y, 0.0], [x, y, 300.0], 0));
        points.push(([x, y, -3.0], [x, y, -300.0], 1));
    }
    let input = dir.path().join("plate.ply");
    write_ply(&input, &points);
    let out = dir.path().join("n.ply");
    let r = run_json(&["normals", s(&input), "--radius", "1.5", "--max-nn", "30", "--out", s(&out)]);
    assert_eq!((r["points_out"].as_u64(), r["without_normal"].as_u64()), (Some(800), Some(0)));
    assert!(is_binary_le(&out));
    assert_eq!(r["attributes"], serde_json::json!(["normal", "scan_id", "sensor_position"]));
    let ascii = dir.path().join("n_ascii.ply");
    let (ok, _, stderr) =
        swath(&["normals", s(&input), "--radius", "1.5", "--max-nn", "30", "--eigenvalues", "--ascii", "--out", s(&ascii)]);
    assert!(ok, "{stderr}");
    let text = std::fs::read_to_string(&ascii).expect("read");
    let header_end = text.find("end_header\n").expect("header") + "end_header\n".len();
    assert!(text[..header_end].contains("property float nx") && text[..header_end].contains("lambda0"));
    let header: Vec<&str> = text[..header_end].lines().filter(|l| l.starts_with("property")).collect();
    let nz = header.iter().position(|l| l.ends_with(" nz")).expect("nz");
    let z = header.iter().position(|l| l.ends_with(" z")).expect("z");
    for line in text[header_end..].lines() {
        let v: Vec<f32> = line.split_whitespace().map(|t| t.parse().expect("number")).collect();
        let expected = if v[z] == 0.0 { 1.0 } else { -1.0 };
        assert!((v[nz] - expected).abs() < 1e-5, "{line}");
    }
}

#[test]
fn bad_input_gets_a_clear_message() {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = grid_with(dir.path(), &[]);
    let out = dir.path().join("o.ply");
    assert!(failure(&["filter", "voxel", s(&input), "--size", "0", "--out", s(&out)]).contains("voxel size = 0"));
    assert!(failure(&["filter", "voxel", s(&input), "--size", "-1", "--out", s(&out)]).contains("> 0"));
    assert!(failure(&["normals", s(&input), "--max-nn", "2", "--out", s(&out)]).contains("at least 3"));
    assert!(failure(&["normals", s(&input), "--radius", "0", "--out", s(&out)]).contains("radius = 0"));
    assert!(failure(&["filter", "radius", s(&input), "--radius", "-2", "--min-points", "3", "--out", s(&out)]).contains("radius"));
    assert!(failure(&["filter", "crop", s(&input), "--center", "0,0,0", "--half-extents", "1,0,1", "--out", s(&out)]).contains("> 0"));
    // A cloud without sensor positions: normals need a viewpoint.
    let bare = dir.path().join("bare.xyz");
    std::fs::write(&bare, "0 0 0\n1 0 0\n0 1 0\n1 1 0\n").expect("write");
    let err = failure(&["normals", s(&bare), "--out", s(&out)]);
    assert!(err.contains("no sensor positions") && err.contains("--viewpoint"), "{err}");
    let r = run_json(&["normals", s(&bare), "--max-nn", "3", "--viewpoint", "0,0,-10", "--out", s(&out)]);
    assert_eq!(r["oriented_toward"], "viewpoint");
    // Empty cloud.
    let empty = dir.path().join("empty.xyz");
    std::fs::write(&empty, "").expect("write");
    let (ok, stdout, _) = swath(&["filter", "voxel", s(&empty), "--size", "0.5", "--out", s(&out), "--json"]);
    assert!(!ok);
    let message = json(&stdout)["error"].as_str().unwrap_or_default().to_string();
    assert!(message.contains("no finite points") || message.contains("empty") || message.contains("no points"), "{message}");
}
