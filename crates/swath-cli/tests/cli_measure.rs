//! `swath measure part` end to end on a synthetic belt with a disc and a rectangle whose
//! geometry is known, and bad input.

mod common;

use common::{failure, run_json, s, write_belt};

#[test]
fn the_largest_part_and_all_parts_are_reported() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let cloud = dir.path().join("belt.xyz");
    write_belt(&cloud, Some(50));
    let one = run_json(&["measure", "part", s(&cloud), "--threshold", "9"]);
    let c = one["center"].as_array().expect("a centre");
    let (x, y) = (c[0].as_f64().expect("x"), c[1].as_f64().expect("y"));
    assert!(x.hypot(y) < 0.05, "disc centre ({x}, {y})");
    let (min, max) = (one["min_distance_mm"].as_f64().expect("min"), one["max_distance_mm"].as_f64().expect("max"));
    // a dropped sample on the border moves it by up to one spacing: the 0.3 mm
    assert!((min - 30.0).abs() < 0.3 && (max - 30.0).abs() < 0.3, "{min} {max}");
    assert!((one["border_height_mm"].as_f64().expect("height") - 20.0).abs() < 1e-3);
    let n = one["border_distances_mm"].as_array().expect("distances").len();
    assert!(n > 400, "{n} border points");
    let all = run_json(&["measure", "part", s(&cloud), "--threshold", "9", "--all"]);
    let parts = all["parts"].as_array().expect("parts");
    assert_eq!(parts.len(), 2);
    let block = &parts[1];
    let c = block["center"].as_array().expect("a centre");
    assert!((c[0].as_f64().expect("x") - 80.0).abs() < 0.05 && c[1].as_f64().expect("y").abs() < 0.05);
    assert!((block["min_distance_mm"].as_f64().expect("min") - 10.0).abs() < 0.3);
    assert!((block["max_distance_mm"].as_f64().expect("max") - 500f64.sqrt()).abs() < 0.3);
    assert!((block["border_height_mm"].as_f64().expect("height") - 12.0).abs() < 1e-3);
    // a threshold above the block leaves only the disc
    let high = run_json(&["measure", "part", s(&cloud), "--threshold", "15", "--all"]);
    assert_eq!(high["parts"].as_array().expect("parts").len(), 1);
}

#[test]
fn bad_input_gets_a_clear_message() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let flat = dir.path().join("flat.xyz");
    let rows: String = (0..400).map(|i| format!("{} {} 0\n", i % 20, i / 20)).collect();
    std::fs::write(&flat, rows).expect("write");
    let err = failure(&["measure", "part", s(&flat), "--threshold", "9"]);
    assert!(err.contains("nothing rises 9 mm"), "{err}");
    let nan = dir.path().join("nan.xyz");
    std::fs::write(&nan, "nan nan nan\nnan nan nan\n").expect("write");
    let err = failure(&["measure", "part", s(&nan)]);
    assert!(err.contains("finite points"), "{err}");
    let empty = dir.path().join("empty.xyz");
    std::fs::write(&empty, "").expect("write");
    failure(&["measure", "part", s(&empty)]);
    let err = failure(&["measure", "part", s(&flat), "--cell", "0"]);
    assert!(err.contains("cell must be > 0"), "{err}");
    let err = failure(&["measure", "part", s(&flat), "--threshold", "nan"]);
    assert!(err.contains("threshold"), "{err}");
}
