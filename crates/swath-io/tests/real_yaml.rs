//! OpenCV YAML scan lines: the 15 real profiles of the sphere capture, and malformed inputs.

#![allow(clippy::unwrap_used)] // a test reports failure by panicking

use swath_testdata::real_data;

use swath_io::scan_yaml::{parse_scan_line_yaml, read_scan_line_yaml_file};

fn parse_err(text: &str) -> String {
    parse_scan_line_yaml(text.as_bytes(), "mem.yml").unwrap_err().to_string()
}

#[test]
fn real_sphere_lines_parse_with_y_zero_and_plausible_geometry() {
    let dir = real_data("sphere-r40-15poses");
    for n in 1..=15 {
        let path = dir.join(format!("line_{n:02}.yml"));
        let profile = read_scan_line_yaml_file(&path).unwrap();
        // Independent count: the number of values in the file is the number of commas + 1.
        let text = std::fs::read_to_string(&path).unwrap();
        let values = text.split('[').nth(1).unwrap().split(']').next().unwrap().split(',').count();
        assert_eq!(profile.len() * 3, values, "{}", path.display());
        assert!(profile.valid_count() > 100, "{}", path.display());
        // A 40 mm sphere is cut by the laser in an arc no longer than its diameter.
        let xs: Vec<f32> = profile.x_mm.iter().copied().filter(|v| v.is_finite()).collect();
        let span = xs.iter().cloned().fold(f32::MIN, f32::max) - xs.iter().cloned().fold(f32::MAX, f32::min);
        assert!(span > 5.0 && span <= 80.5, "x span {span} mm in {}", path.display());
    }
}

#[test]
fn first_sample_of_line_01_matches_the_file_text() {
    let dir = real_data("sphere-r40-15poses");
    let profile = read_scan_line_yaml_file(&dir.join("line_01.yml")).unwrap();
    // The file opens with `scan_line: [ 1.63199997e+01, 0., -1.16626301e+01, …` and ends `93., 0., -7.65632010e+00 ]`.
    assert_eq!(profile.x_mm[0], 16.32);
    assert_eq!(profile.z_mm[0], -11.66263);
    assert_eq!(*profile.x_mm.last().unwrap(), 93.0);
    assert_eq!(*profile.z_mm.last().unwrap(), -7.65632);
}

#[test]
fn nan_samples_are_kept_as_invalid_not_dropped() {
    let p = parse_scan_line_yaml(b"%YAML:1.0\n---\nscan_line: [ .Nan, .Nan, .Nan, 1., 0., 2., .nan, 0., 3.,\n  -.Inf, 0., 1. ]\n", "m")
        .unwrap();
    assert_eq!(p.len(), 4);
    assert_eq!(p.valid_count(), 1);
    assert!(!p.is_valid(0) && p.is_valid(1) && !p.is_valid(2) && !p.is_valid(3));
}

#[test]
fn other_key_names_are_accepted() {
    let p = parse_scan_line_yaml(b"%YAML:1.0\n---\nprofile_points: [ 1., 0., 2. ]\n", "m").unwrap();
    assert_eq!((p.x_mm[0], p.z_mm[0]), (1.0, 2.0));
}

#[test]
fn missing_closing_bracket_is_reported() {
    let e = parse_err("%YAML:1.0\n---\nscan_line: [ 1., 0., 2.,\n  3., 0., 4.\n");
    assert!(e.contains("']' closing the sequence opened on line 3"), "{e}");
}

#[test]
fn bad_number_token_names_its_line() {
    let e = parse_err("%YAML:1.0\n---\nscan_line: [ 1., 0., 2.,\n  3., 0., 4.x5 ]\n");
    assert!(e.starts_with("line 4:") && e.contains("'4.x5'"), "{e}");
}

#[test]
fn count_not_multiple_of_three_is_reported() {
    let e = parse_err("%YAML:1.0\n---\nscan_line: [ 1., 0., 2., 3. ]\n");
    assert!(e.contains("multiple of 3") && e.contains("4 values"), "{e}");
}

#[test]
fn empty_inputs_are_reported() {
    assert!(parse_err("").contains("empty input"));
    assert!(parse_err("%YAML:1.0\n---\nscan_line: [ ]\n").contains("empty sequence"));
    assert!(parse_err("%YAML:1.0\n---\nname: 3\n").contains("no key holding a sequence"));
}

#[test]
fn nonzero_y_is_an_error_with_the_value() {
    let e = parse_err("%YAML:1.0\n---\nscan_line: [ 1., 0., 2.,\n 1., 0.5, 2. ]\n");
    assert!(e.starts_with("line 4:") && e.contains("y = 0.5 mm") && e.contains("sample 1"), "{e}");
}
