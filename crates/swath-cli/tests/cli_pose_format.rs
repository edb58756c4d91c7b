//! One rule for every command that reads plain-text poses: the convention comes from
//! `--pose-format` or from a cell file the user names; with neither the poses are refused
//! (the README's real-sphere lines without `--pose-format` once built a cloud 235 mm across).

mod common;

use std::path::PathBuf;

use common::{json, s, swath};
use swath_geom::pose::Convention;

fn sphere() -> (String, PathBuf) {
    let dir = swath_testdata::real_data("sphere-r40-15poses");
    (format!("{}/line_*.yml", dir.display()), dir.join("poses_xyzwpr.txt"))
}

fn refused_for_want_of_a_convention(stderr: &str) {
    let list = Convention::list();
    assert!(stderr.contains("--pose-format") && stderr.contains("--cell"), "{stderr}");
    assert!(stderr.contains(&format!("(one of {list})")), "the message lists every convention: {stderr}");
}

#[test]
fn build_needs_the_pose_format_or_a_cell_that_states_it() {
    let (lines, poses) = sphere();
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("sphere.ply");
    let base = ["build", "--lines", &lines, "--poses", s(&poses), "--out", s(&out)];
    let (ok, _, stderr) = swath(&base);
    assert!(!ok, "no convention: refused");
    refused_for_want_of_a_convention(&stderr);
    assert!(!out.exists(), "nothing written");

    let (ok, stdout, stderr) = swath(&[&base[..], &["--pose-format", "fanuc", "--json"]].concat());
    assert!(ok, "{stderr}");
    let fanuc_points = json(&stdout)["valid_points"].as_u64().expect("count");
    assert!(fanuc_points > 1000, "{stdout}");
    let fanuc_cloud = std::fs::read(&out).expect("cloud");

    let cell = tmp.path().join("fanuc-cell.toml");
    std::fs::write(&cell, "robot_convention = \"fanuc\"\n").expect("write");
    let (ok, stdout, stderr) = swath(&[&base[..], &["--cell", s(&cell), "--json"]].concat());
    assert!(ok, "{stderr}");
    assert_eq!(json(&stdout)["valid_points"].as_u64(), Some(fanuc_points));
    assert_eq!(std::fs::read(&out).expect("cloud"), fanuc_cloud, "the cell's fanuc is the flag's fanuc");

    // A cell file that does not state the convention must not lend the built-in default.
    let silent = tmp.path().join("silent-cell.toml");
    std::fs::write(&silent, "name = \"lab\"\n").expect("write");
    let (ok, _, stderr) = swath(&[&base[..], &["--cell", s(&silent)]].concat());
    assert!(!ok);
    assert!(stderr.contains("silent-cell.toml does not state robot_convention"), "{stderr}");
}

#[test]
fn calibrate_needs_the_pose_format_or_a_cell_that_states_it() {
    let (lines, poses) = sphere();
    let tmp = tempfile::tempdir().expect("tempdir");
    let base = ["calibrate", "sphere", "--lines", &lines, "--poses", s(&poses), "--radius", "40", "--no-jackknife", "--json"];
    let (ok, _, stderr) = swath(&base);
    assert!(!ok, "no convention: refused");
    refused_for_want_of_a_convention(&stderr);

    let (ok, stdout, stderr) = swath(&[&base[..], &["--pose-format", "fanuc"]].concat());
    assert!(ok, "{stderr}");
    let rms = json(&stdout)["rms_mm"].as_f64().expect("rms");
    assert!(rms < 0.2, "the real sphere fits to ≈ 0.12 mm: {rms}");

    let cell = tmp.path().join("cell.toml");
    std::fs::write(&cell, "robot_convention = \"FANUC\"\n").expect("write");
    let (ok, stdout, stderr) = swath(&[&base[..], &["--cell", s(&cell)]].concat());
    assert!(ok, "{stderr}");
    let again = json(&stdout)["rms_mm"].as_f64().expect("rms");
    assert!((again - rms).abs() < 1e-9, "same convention, same fit: {again} vs {rms}");

    let (ok, _, stderr) = swath(&[&base[..], &["--pose-format", "staubli"]].concat());
    assert!(!ok);
    assert!(stderr.contains("unknown pose convention 'staubli'") && stderr.contains(&Convention::list()), "{stderr}");
}
