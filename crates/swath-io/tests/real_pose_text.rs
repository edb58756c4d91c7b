//! Pose text files: the real FANUC poses of the sphere capture, and malformed inputs.

#![allow(clippy::unwrap_used)] // a test reports failure by panicking

use swath_testdata::real_data;

use swath_geom::pose::Convention;
use swath_geom::Iso3;
use swath_io::pose_text::{parse_pose_rows, parse_pose_text, parse_pose_text_with, read_pose_text_file, read_pose_text_file_with};

/// Translation only: enough to check that rows reach the converter in order.
fn translation_only(v: &[f64]) -> Result<Iso3, swath_geom::Error> {
    Ok(Iso3::translation(v[0], v[1], v[2]))
}

#[test]
fn real_fanuc_file_has_15_rows_of_6() {
    let dir = real_data("sphere-r40-15poses");
    let poses = read_pose_text_file_with(&dir.join("poses_xyzwpr.txt"), 6, translation_only).unwrap();
    assert_eq!(poses.len(), 15);
    // Row 1 is "-683.432 1182.213 591.413 …", row 15 "-446.113 1157.804 591.257 …".
    assert_eq!(poses[0].translation.vector.x, -683.432);
    assert_eq!(poses[14].translation.vector.z, 591.257);
}

#[test]
fn comments_commas_and_blank_lines() {
    let rows = parse_pose_rows(b"# header\n1 2 3 4 5 6\n\n7,8, 9 ,10 11 12 # tail\n", "m").unwrap();
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[1].line, 4);
    assert_eq!(rows[1].values, vec![7.0, 8.0, 9.0, 10.0, 11.0, 12.0]);
}

#[test]
fn wrong_column_count_and_bad_numbers_name_the_line() {
    let e = parse_pose_text_with(b"1 2 3 4 5 6\n1 2 3 4 5\n", "m", 6, translation_only).unwrap_err().to_string();
    assert!(e.starts_with("line 2:") && e.contains("6 values per pose") && e.contains("5 values"), "{e}");
    let e = parse_pose_rows(b"1 2 3\n# c\n1 2 x3\n", "m").unwrap_err().to_string();
    assert!(e.starts_with("line 3:") && e.contains("'x3'"), "{e}");
    let e = parse_pose_rows(b"1 nan 3\n", "m").unwrap_err().to_string();
    assert!(e.starts_with("line 1:") && e.contains("'nan'"), "{e}");
    assert!(parse_pose_rows(b"# only\n\n", "m").is_err());
}

/// R = Rz(r)·Ry(p)·Rx(w) from elementary matrices (independent of swath-geom's pose code).
fn fanuc_rotation(w_deg: f64, p_deg: f64, r_deg: f64) -> nalgebra::Matrix3<f64> {
    let (w, p, r) = (w_deg.to_radians(), p_deg.to_radians(), r_deg.to_radians());
    let rx = nalgebra::Matrix3::new(1.0, 0.0, 0.0, 0.0, w.cos(), -w.sin(), 0.0, w.sin(), w.cos());
    let ry = nalgebra::Matrix3::new(p.cos(), 0.0, p.sin(), 0.0, 1.0, 0.0, -p.sin(), 0.0, p.cos());
    let rz = nalgebra::Matrix3::new(r.cos(), -r.sin(), 0.0, r.sin(), r.cos(), 0.0, 0.0, 0.0, 1.0);
    rz * ry * rx
}

#[test]
fn real_fanuc_poses_through_the_convention() {
    let dir = real_data("sphere-r40-15poses");
    let poses = read_pose_text_file(&dir.join("poses_xyzwpr.txt"), Convention::Fanuc).unwrap();
    assert_eq!(poses.len(), 15);
    // Row 13: -557.611 1172.025 591.355 178.563 -0.059 -172.843
    let expected = fanuc_rotation(178.563, -0.059, -172.843);
    let got = poses[12].rotation.to_rotation_matrix().into_inner();
    assert!((got - expected).norm() < 1e-12, "{got} vs {expected}");
    assert_eq!(poses[12].translation.vector.y, 1172.025);
}

#[test]
fn convention_column_counts_are_enforced_per_line() {
    let e = parse_pose_text(b"0 0 0 1 0 0 0\n0 0 0 1 0 0\n", "m", Convention::Abb).unwrap_err().to_string();
    assert!(e.starts_with("line 2:") && e.contains("7 values per pose"), "{e}");
    let e = parse_pose_text(b"1 0 0 0 0 2 0 0 0 0 1 0 0 0 0 1\n", "m", Convention::Matrix).unwrap_err().to_string();
    assert!(e.starts_with("line 1:") && e.contains("valid pose"), "{e}");
    let ok = parse_pose_text(b"1 0 0 5 0 1 0 6 0 0 1 7 0 0 0 1\n", "m", Convention::Matrix).unwrap();
    assert_eq!(ok[0].translation.vector, swath_geom::Vector3::new(5.0, 6.0, 7.0));
}
