//! `swath thickness ascan` end to end on the real 40 mm aluminium A-scans, and bad input.

mod common;

use common::{decode_png, failure, run_json, s};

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
    let (out, picture) = (dir.path().join("map.ply"), dir.path().join("map.png"));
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
        "--nominal",
        "10",
        "--tolerance",
        "1",
        "--out",
        s(&out),
        "--picture",
        s(&picture),
    ]);
    assert!(out.exists());
    assert_eq!(map["readings"].as_u64(), Some(61 * 11));
    let (lo, hi) = (map["min_thickness_mm"].as_f64().expect("min"), map["max_thickness_mm"].as_f64().expect("max"));
    assert!((lo - 8.0).abs() < 0.08 && (hi - 10.0).abs() < 0.08, "{lo} {hi}");
    // The slot (x 700–900, y −10…10, 8 mm) under the 4 mm raster: x 700…900 → 51 readings a
    // line (edges at a reading: either side), y −8…8 → 5 lines; 2 mm off 10 mm is abnormal.
    let abnormal = map["abnormal_readings"].as_u64().expect("abnormal");
    assert!((5 * 49..=5 * 51).contains(&abnormal), "{abnormal} abnormal readings");
    assert_eq!(map["nominal_mm"].as_f64(), Some(10.0));
    let mean = map["mean_thickness_mm"].as_f64().expect("mean");
    let expected_mean = 10.0 - 2.0 * abnormal as f64 / (61.0 * 11.0);
    assert!((mean - expected_mean).abs() < 0.02, "mean {mean} vs {expected_mean}");
    // Colours: sound plate blue, the slot red; the PLY holds exactly the reported colours.
    let points = map["points"].as_array().expect("points");
    let colour = |p: &serde_json::Value| -> [u8; 3] { [0, 1, 2].map(|k| p["colour"][k].as_u64().expect("rgb") as u8) };
    for p in points {
        let (d, c) = (p["thickness_mm"].as_f64().expect("d"), colour(p));
        if (d - 10.0).abs() < 0.08 {
            assert!(c[0] == 0 && c[1] <= 20 && c[2] == 255, "{d} mm: {c:?} is not blue");
        } else if (d - 8.0).abs() < 0.08 {
            assert_eq!(c, [255, 0, 0], "{d} mm");
        }
    }
    let loaded = swath_io::read_any_file(&out).expect("the map reads back");
    let colours = swath_io::vertex_colours(&loaded.cloud).expect("vertex colours in the PLY");
    assert_eq!(colours, points.iter().map(colour).collect::<Vec<_>>());
    assert_eq!(loaded.mesh.expect("triangles").triangle_count() as u64, map["triangles"].as_u64().expect("triangles"));
    // The picture: seen from above, red over the slot and blue around it in about the ratio of
    // their areas (4000 : 5600 mm² = 0.71; the colours interpolate across the triangles that
    // straddle the slot's long edges, between raster lines 4 mm apart, so more of them is red:
    // measured 0.89).
    let (width, height, rgb) = decode_png(&picture);
    assert!(width == 1200 && height >= 180, "{width} × {height}");
    let (mut red, mut blue) = (0usize, 0usize);
    for px in rgb.chunks(3).take(width * height) {
        let [r, g, b] = [px[0], px[1], px[2]].map(i32::from);
        if r > g + 80 && r > b + 80 {
            red += 1;
        } else if b > r + 80 && b > g + 80 {
            blue += 1;
        }
    }
    let ratio = red as f64 / blue as f64;
    println!("red {red} / blue {blue} pixels = {ratio:.3}");
    assert!((0.8..0.98).contains(&ratio), "red {red} / blue {blue} pixels = {ratio:.2} (areas: 0.71, measured 0.89)");
    let err = failure(&["thickness", "map", "--scene", "nde-plate", "--x", "680", "--y=-20,20"]);
    assert!(err.contains("--x X0,X1"), "{err}");
    let err = failure(&["thickness", "map", "--scene", "nde-plate", "--x", "680,920", "--y=-20,20", "--step", "0"]);
    assert!(err.contains("steps > 0"), "{err}");
    let err = failure(&["thickness", "map", "--scene", "nde-plate", "--x", "5000,5100", "--y=-20,20"]);
    assert!(err.contains("fewer than 3"), "{err}");
    let err = failure(&["thickness", "map", "--scene", "nde-plate", "--x", "680,920", "--y=-20,20", "--tolerance", "0"]);
    assert!(err.contains("tolerance > 0"), "{err}");
    let err = failure(&["thickness", "map", "--scene", "nde-plate", "--x", "680,920", "--y=-20,20", "--nominal", "NaN"]);
    assert!(err.contains("finite thickness"), "{err}");
    let gif = dir.path().join("map.gif");
    let err = failure(&["thickness", "map", "--scene", "nde-plate", "--x", "680,920", "--y=-20,20", "--picture", s(&gif)]);
    assert!(err.contains(".png, .jpg or .jpeg"), "{err}");
}
