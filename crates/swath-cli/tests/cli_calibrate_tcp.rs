//! `swath simulate --plan tcp-marker` → `swath calibrate tcp`: the TCP found from six touches
//! of the twin's reflective marker, checked against the twin's truth. The default cell mounts
//! the sensor 100 mm out along the flange Z without rotation, so the true TCP (the laser line
//! middle at the 380 mm reference distance, `flange_from_sensor · (0, 0, 380)`) is
//! (0, 0, 480) mm in the flange; the marker top centre of the built-in `tcp-marker` is
//! (800, 0, 5.05) mm in base.

mod common;
use common::{json, swath};

const TRUE_TCP_MM: [f64; 3] = [0.0, 0.0, 480.0];

fn assert_tcp_within(result: &serde_json::Value, tol_mm: f64) {
    let m = &result["flange_from_tcp"];
    let error: f64 = (0..3).map(|r| (m[r][3].as_f64().expect("number") - TRUE_TCP_MM[r]).powi(2)).sum::<f64>().sqrt();
    assert!(error <= tol_mm, "TCP {:?} is {error} mm from the truth {TRUE_TCP_MM:?}", [&m[0][3], &m[1][3], &m[2][3]]);
    for r in 0..3 {
        let t = result["tcp_in_flange_mm"][r].as_f64().expect("number");
        assert_eq!(t, m[r][3].as_f64().expect("number"), "tcp_in_flange_mm is the frame's translation");
    }
}

#[test]
fn six_marker_touches_give_the_twins_tcp_within_three_tenths_of_a_mm() {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = |name: &str| dir.path().join(name).display().to_string();
    let (ok, stdout, stderr) = swath(&["simulate", "--plan", "tcp-marker", "--samples", "400", "--out", &p("m.mcap"), "--json"]);
    assert!(ok, "{stderr}");
    assert_eq!(json(&stdout)["passes"], 6);

    let (ok, stdout, stderr) = swath(&["calibrate", "tcp", &p("m.mcap"), "--out", &p("tcp.toml"), "--json"]);
    assert!(ok, "{stderr}");
    let result = json(&stdout);
    assert_tcp_within(&result, 0.3);
    // Pinned near the measured 0.0349 mm: within 3 × the seed-to-seed σ of the TCP error
    // (0.016 mm over five seeds, swath-calib's twin_tcp test).
    let m = &result["flange_from_tcp"];
    let error: f64 = (0..3).map(|r| (m[r][3].as_f64().expect("number") - TRUE_TCP_MM[r]).powi(2)).sum::<f64>().sqrt();
    assert!((error - 0.0349).abs() <= 3.0 * 0.016, "TCP error {error} mm, measured 0.0349 mm");
    assert_eq!(result["verdict"]["plausible"], true);
    assert_eq!(result["passes"], 6);
    assert_eq!(result["residuals_mm"].as_array().expect("residuals").len(), 6);
    assert_eq!(result["marker_estimated"], true);
    let marker: Vec<f64> = (0..3).map(|k| result["marker_in_base_mm"][k].as_f64().expect("number")).collect();
    let marker_error = ((marker[0] - 800.0).powi(2) + marker[1].powi(2) + (marker[2] - 5.05).powi(2)).sqrt();
    assert!(marker_error <= 0.3, "marker {marker:?}");
    assert!((0..3).all(|k| result["sigma_mm"][k].as_f64().is_some_and(|s| s > 0.0 && s < 0.3)), "σ {}", result["sigma_mm"]);
    // The cell file written carries the TCP found as its flange_from_tcp.
    let (ok, stdout, stderr) = swath(&["cell", "show", "--cell", &p("tcp.toml"), "--toml"]);
    assert!(ok, "{stderr}");
    assert!(stdout.contains("flange_from_tcp"), "{stdout}");

    // The marker position given fixes the point; the TCP agrees.
    let (ok, stdout, stderr) = swath(&["calibrate", "tcp", &p("m.mcap"), "--marker", "800,0,5.05", "--json"]);
    assert!(ok, "{stderr}");
    let known = json(&stdout);
    assert_eq!(known["marker_estimated"], false);
    assert_tcp_within(&known, 0.3);

    // The human-readable report names the TCP and the per-pass deviations.
    let (ok, stdout, stderr) = swath(&["calibrate", "tcp", &p("m.mcap")]);
    assert!(ok, "{stderr}");
    assert!(stdout.contains("TCP mm") && stdout.contains("residual mm") && stdout.contains("flange_from_tcp"), "{stdout}");
}

#[test]
fn a_session_without_marker_crossings_is_an_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    let s = dir.path().join("node.mcap").display().to_string();
    let (ok, _, stderr) = swath(&["simulate", "--out", &s, "--sweeps", "0", "--spacing-mm", "5", "--samples", "100"]);
    assert!(ok, "{stderr}");
    let (ok, _, stderr) = swath(&["calibrate", "tcp", &s]);
    assert!(!ok);
    assert!(stderr.contains("never crossed a reflective marker"), "{stderr}");
    let (ok, _, stderr) = swath(&["calibrate", "tcp", &s, "--marker", "1,2"]);
    assert!(!ok);
    assert!(stderr.contains("--marker"), "{stderr}");
}
