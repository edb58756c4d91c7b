//! `swath thickness ascan` end to end on the real 40 mm aluminium A-scans, and bad input.

mod common;

use common::{failure, run_json, s};

fn real_csv() -> std::path::PathBuf {
    swath_testdata::real_data("ut-aluminium-40mm").join("ascans_pulse_echo.csv")
}

#[test]
fn nominal_speed_gives_every_trace_in_39_30_to_39_46_mm() {
    let csv = real_csv();
    let out = run_json(&["thickness", "ascan", s(&csv), "--velocity", "6320"]);
    let d: Vec<f64> = out["thickness_mm"].as_array().expect("a list").iter().filter_map(|v| v.as_f64()).collect();
    assert_eq!(d.len(), 64);
    assert!(d.iter().all(|x| (39.30..=39.46).contains(x)), "{d:?}");
    assert!(out["std_mm"].as_f64().expect("σ") <= 0.03);
    assert!(out.get("velocity_m_s").is_none());
}

#[test]
fn calibrated_on_trace_1_every_trace_is_within_0_06_mm_of_40() {
    let csv = real_csv();
    let out = run_json(&["thickness", "ascan", s(&csv), "--calibrate-thickness", "40", "--reference", "1"]);
    let d: Vec<f64> = out["thickness_mm"].as_array().expect("a list").iter().filter_map(|v| v.as_f64()).collect();
    assert!(d.iter().all(|x| (x - 40.0).abs() <= 0.06), "{d:?}");
    let c = out["velocity_m_s"].as_f64().expect("the calibrated speed");
    assert!((6400.0..6440.0).contains(&c), "{c}");
}

#[test]
fn bad_input_gets_a_clear_message() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let csv = real_csv();
    let err = failure(&["thickness", "ascan", s(&csv), "--velocity", "-1"]);
    assert!(err.contains("wave speed must be > 0"), "{err}");
    let err = failure(&["thickness", "ascan", s(&csv), "--calibrate-thickness", "40", "--reference", "65"]);
    assert!(err.contains("traces 1–64"), "{err}");
    let err = failure(&["thickness", "ascan", s(&csv)]);
    assert!(err.contains("--velocity"), "{err}");
    let empty = dir.path().join("empty.csv");
    std::fs::write(&empty, "").expect("write");
    let err = failure(&["thickness", "ascan", s(&empty), "--velocity", "6320"]);
    assert!(err.contains("empty"), "{err}");
    let tiny = dir.path().join("tiny.csv");
    std::fs::write(&tiny, "t_us,a\n0,0\n0.04,1\n").expect("write");
    let err = failure(&["thickness", "ascan", s(&tiny), "--velocity", "6320"]);
    assert!(err.contains("at least 16"), "{err}");
    let nan = dir.path().join("nan.csv");
    std::fs::write(&nan, "t_us,a\n0,0\n0.04,NaN\n").expect("write");
    let err = failure(&["thickness", "ascan", s(&nan), "--velocity", "6320"]);
    assert!(err.contains("finite"), "{err}");
    let flat = dir.path().join("flat.csv");
    let rows: String = (0..100).map(|i| format!("{},0\n", f64::from(i) * 0.04)).collect();
    std::fs::write(&flat, format!("t_us,quiet\n{rows}")).expect("write");
    let err = failure(&["thickness", "ascan", s(&flat), "--velocity", "6320"]);
    assert!(err.contains("quiet"), "{err}");
}

#[test]
fn a_simulated_map_over_the_nde_plate_shows_its_slot() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let out = dir.path().join("map.ply");
    let map = run_json(&[
        "thickness",
        "map",
        "--scene",
        "nde-plate",
        "--x",
        "680,920",
        "--y=-20,20",
        "--step",
        "4",
        "--line",
        "4",
        "--out",
        s(&out),
    ]);
    assert!(out.exists());
    assert_eq!(map["readings"].as_u64(), Some(61 * 11));
    let (lo, hi) = (map["min_thickness_mm"].as_f64().expect("min"), map["max_thickness_mm"].as_f64().expect("max"));
    assert!((lo - 8.0).abs() < 0.08 && (hi - 10.0).abs() < 0.08, "{lo} {hi}");
    let err = failure(&["thickness", "map", "--scene", "nde-plate", "--x", "680", "--y=-20,20"]);
    assert!(err.contains("--x X0,X1"), "{err}");
    let err = failure(&["thickness", "map", "--scene", "nde-plate", "--x", "680,920", "--y=-20,20", "--step", "0"]);
    assert!(err.contains("steps > 0"), "{err}");
    let err = failure(&["thickness", "map", "--scene", "nde-plate", "--x", "5000,5100", "--y=-20,20"]);
    assert!(err.contains("fewer than 3"), "{err}");
}
