//! Messages of `swath calibrate` (issue 7, point 6): errors name the profile file and count
//! from 1 as the files do, a cell file given for a calibration file (and the reverse) is named
//! as such, and `calibrate plane --help` names `--initial` once.

mod common;
use common::{s, swath};

#[test]
fn an_all_nan_profile_is_named_by_its_file_and_counted_from_one() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let good = "%YAML:1.0\n---\nscan_line: [ 1., 0., 380., 2., 0., 381., 3., 0., 380.5, 4., 0., 379. ]\n";
    for n in 1..=4 {
        let text = if n == 3 { "%YAML:1.0\n---\nscan_line: [ .Nan, 0., .Nan, .Nan, 0., .Nan ]\n" } else { good };
        std::fs::write(tmp.path().join(format!("line_{n:02}.yml")), text).expect("write");
    }
    let poses = tmp.path().join("poses.txt");
    std::fs::write(&poses, "0 0 500 180 0 0\n10 0 500 180 0 0\n0 10 500 180 0 0\n5 5 500 170 0 0\n").expect("write");
    let lines = format!("{}/line_*.yml", tmp.path().display());
    let (ok, _, stderr) =
        swath(&["calibrate", "sphere", "--lines", &lines, "--poses", s(&poses), "--pose-format", "fanuc", "--radius", "40"]);
    assert!(!ok);
    assert!(stderr.contains("line_03.yml") && stderr.contains("profile 3 has 0 valid samples"), "{stderr}");
}

#[test]
fn a_cell_file_for_a_calibration_file_and_the_reverse_are_named() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let cell = tmp.path().join("cell.toml");
    std::fs::write(&cell, "name = \"lab\"\npose_rate_hz = 250.0\n").expect("write");
    let calib = tmp.path().join("calib.toml");
    std::fs::write(&calib, "created = \"2026-12-12T11:00:00Z\"\ntime_offset_ms = 0.0\nsource = []\n").expect("write");
    // A calibration file where the cell is expected.
    let (ok, _, stderr) = swath(&["cell", "show", "--cell", s(&calib)]);
    assert!(!ok);
    assert!(stderr.contains("is a calibration file") && stderr.contains("not a cell configuration"), "{stderr}");
    assert!(!stderr.contains("unknown field"), "{stderr}");
    // A cell file where the calibration is expected.
    let e = swath_cell::Calibration::load(&cell).expect_err("a cell is not a calibration");
    let text = e.to_string();
    assert!(text.contains("is a cell configuration") && text.contains("not a calibration file"), "{text}");
}

#[test]
fn plane_help_names_initial_once() {
    let (ok, stdout, stderr) = swath(&["calibrate", "plane", "--help"]);
    assert!(ok, "{stderr}");
    assert_eq!(stdout.matches("<M>").count(), 1, "{stdout}");
    assert_eq!(stdout.matches("--initial").count(), 1, "{stdout}");
}
