//! `swath simulate --plan calibration` → `swath calibrate time|scene` → `swath build --calib`:
//! the clock offset and the mount found from sessions, checked against the twin's truth.

mod common;
use common::{json, swath};

#[test]
fn a_20_ms_latency_is_found_and_the_calibrated_cloud_fits_the_truth() {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = |name: &str| dir.path().join(name).display().to_string();
    let (ok, _, stderr) = swath(&["simulate", "--plan", "calibration", "--latency-ms", "20", "--out", &p("cal.mcap"), "--json"]);
    assert!(ok, "{stderr}");
    let (ok, stdout, stderr) = swath(&["calibrate", "time", &p("cal.mcap"), "--out", &p("time.toml"), "--json"]);
    assert!(ok, "{stderr}");
    let result = json(&stdout);
    let delta = result["time_offset_ms"].as_f64().expect("offset");
    assert!((delta - 20.0).abs() < 0.5, "δ = {delta} ms (truth 20)");
    assert_eq!(result["sweeps"], 6);
    // The twin's true mount is the default cell's: 100 mm out along the flange Z, no rotation.
    let m = &result["flange_from_sensor"];
    let truth = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 100.0]];
    for (r, row) in truth.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            let tol = if c == 3 { 0.15 } else { 2e-4 }; // mm; rotation entries (≈ 0.01°)
            let got = m[r][c].as_f64().expect("number");
            assert!((got - v).abs() < tol, "mount ({r},{c}) = {got}, truth {v}");
        }
    }
    assert!(result["after"]["rms_mm"].as_f64().expect("after") < 0.1);
    assert_eq!(result["verdict"]["plausible"], true, "{}", result["verdict"]);

    let (ok, stdout, stderr) = swath(&["build", &p("cal.mcap"), "--out", &p("raw.ply"), "--json"]);
    assert!(ok, "{stderr}");
    let raw = json(&stdout)["accuracy"]["rms_mm"].as_f64().expect("rms");
    let (ok, stdout, stderr) = swath(&["build", &p("cal.mcap"), "--calib", &p("time.toml"), "--out", &p("fixed.ply"), "--json"]);
    assert!(ok, "{stderr}");
    let fixed = json(&stdout)["accuracy"]["rms_mm"].as_f64().expect("rms");
    assert!(fixed < 0.1 && raw > 10.0 * fixed, "RMS to the true surface: {raw} mm uncalibrated, {fixed} mm calibrated");

    // Scene consistency with the offset now known recovers the mount as well.
    let (ok, stdout, stderr) = swath(&["calibrate", "scene", &p("cal.mcap"), "--time-offset-ms", "20", "--json"]);
    assert!(ok, "{stderr}");
    let scene = json(&stdout);
    assert!(scene["after"]["rms_mm"].as_f64().expect("after") < 0.1);
    assert!((scene["flange_from_sensor"][2][3].as_f64().expect("tz") - 100.0).abs() < 0.15);
    assert_eq!(scene["verdict"]["plausible"], true, "{}", scene["verdict"]);

    // Held at a clock offset 80 ms from the truth, the scans cannot agree: an implausible fit
    // (measured Δrms 4.85 mm), no file written, the clock offset named first.
    let (ok, _, stderr) = swath(&["calibrate", "scene", &p("cal.mcap"), "--time-offset-ms", "-60", "--out", &p("bad.toml")]);
    assert!(!ok);
    let rms = stderr.split("implausible fit: RMS ").nth(1).and_then(|t| t.split(' ').next()).and_then(|v| v.parse::<f64>().ok());
    assert!(rms.is_some_and(|r| (r - 4.85).abs() < 0.3), "{stderr}");
    assert!(stderr.contains("likely cause: a starting mount or clock offset too far from the truth"), "{stderr}");
    assert!(!dir.path().join("bad.toml").exists());
}

#[test]
fn one_sweep_or_a_missing_session_is_an_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    let s = dir.path().join("one.mcap").display().to_string();
    let (ok, _, stderr) = swath(&["simulate", "--out", &s, "--sweeps", "0", "--spacing-mm", "5", "--samples", "100"]);
    assert!(ok, "{stderr}");
    let (ok, _, stderr) = swath(&["calibrate", "time", &s]);
    assert!(!ok);
    assert!(stderr.contains("1 sweep"), "{stderr}");
    let (ok, _, stderr) = swath(&["calibrate", "scene", "/no/such.mcap"]);
    assert!(!ok);
    assert!(stderr.contains("/no/such.mcap"), "{stderr}");
}
