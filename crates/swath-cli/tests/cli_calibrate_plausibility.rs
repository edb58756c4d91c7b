//! Implausible fits fail (issue 7, point 2): `swath calibrate` prints the result, names the
//! failed check with its figures and the likely cause, writes no calibration file and exits
//! non-zero unless `--accept-poor-fit`. The real sphere capture read in the right convention
//! still passes.

mod common;
use common::{json, s, swath};

use std::path::PathBuf;

/// The real capture beside the project (a missing one fails under CI, see swath-testdata).
fn real_sphere_dir() -> PathBuf {
    swath_testdata::real_data("sphere-r40-15poses")
}

/// `swath calibrate <kind> …` on the real sphere capture with `extra` arguments.
fn calibrate_real(dir: &std::path::Path, kind: &str, extra: &[&str]) -> (bool, String, String) {
    let lines = format!("{}/line_*.yml", dir.display());
    let poses = dir.join("poses_xyzwpr.txt");
    let mut args = vec!["calibrate", kind, "--lines", &lines, "--poses", s(&poses)];
    args.extend_from_slice(extra);
    swath(&args)
}

/// The first JSON document of `stdout` (a failed run adds the `{"error": …}` line after it).
fn first_json(stdout: &str) -> serde_json::Value {
    let mut docs = serde_json::Deserializer::from_str(stdout).into_iter::<serde_json::Value>();
    docs.next().and_then(Result::ok).unwrap_or_else(|| panic!("no JSON in {stdout}"))
}

/// The number after `prefix` in `text`.
fn figure_after(text: &str, prefix: &str) -> f64 {
    let start = text.find(prefix).unwrap_or_else(|| panic!("{prefix:?} not in {text}")) + prefix.len();
    let digits: String = text[start..].chars().take_while(|c| c.is_ascii_digit() || *c == '.').collect();
    digits.parse().unwrap_or_else(|_| panic!("no number after {prefix:?} in {text}"))
}

#[test]
#[ignore = "a calibration of the real capture in the wrong convention (60–80 s debug under load): cargo test --release -p swath-cli --test cli_calibrate_plausibility -- --ignored"]
fn the_real_sphere_read_as_kuka_fails_on_its_rms_and_blames_the_pose_convention() {
    let dir = real_sphere_dir();
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("calib.toml");
    let (ok, stdout, stderr) = calibrate_real(&dir, "sphere", &["--pose-format", "kuka", "--radius", "40", "--out", s(&out)]);
    assert!(!ok, "an RMS of 56.8 mm must fail: {stdout}");
    assert!(stderr.contains("implausible fit"), "{stderr}");
    let rms = figure_after(&stderr, "RMS ");
    assert!((rms - 56.78).abs() < 0.05, "RMS {rms} mm (measured 56.78)");
    assert!(stderr.contains("exceeds the limit 1.000 mm"), "{stderr}");
    let causes = &stderr[stderr.find("likely cause").expect("a likely cause")..];
    assert!(causes.starts_with("likely cause: wrong pose convention"), "{causes}");
    assert!(stderr.contains(&format!("{} was not written", out.display())) && !out.exists(), "{stderr}");
    // The table was printed before the verdict, with the verdict as its first note.
    assert!(stdout.contains("RMS point-to-sphere mm") && stdout.contains("• implausible fit"), "{stdout}");
}

/// The same fit kept with --accept-poor-fit (its own test: each calibration of the real
/// capture takes tens of seconds in debug, and two tests run side by side).
#[test]
#[ignore = "a calibration of the real capture in the wrong convention (60–80 s debug under load): cargo test --release -p swath-cli --test cli_calibrate_plausibility -- --ignored"]
fn the_real_sphere_read_as_kuka_is_kept_with_accept_poor_fit_and_its_verdict() {
    let dir = real_sphere_dir();
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("calib.toml");
    // --accept-poor-fit keeps it: exit 0, the file written, the verdict still in the JSON.
    let (ok, stdout, stderr) =
        calibrate_real(&dir, "sphere", &["--pose-format", "kuka", "--radius", "40", "--out", s(&out), "--accept-poor-fit", "--json"]);
    assert!(ok, "{stderr}");
    assert!(out.exists());
    let verdict = &json(&stdout)["verdict"];
    assert_eq!(verdict["plausible"], false);
    assert_eq!(verdict["failed"][0]["check"], "Rms");
    assert_eq!(verdict["likely_causes"][0], "PoseConvention");
}

#[test]
fn the_real_sphere_fitted_as_a_plane_fails_on_its_jackknife_and_blames_the_target_type() {
    let dir = real_sphere_dir();
    let (ok, stdout, stderr) = calibrate_real(&dir, "plane", &["--pose-format", "fanuc", "--json"]);
    assert!(!ok, "a plane fit of a sphere must fail");
    let result = first_json(&stdout);
    let rms = result["rms_mm"].as_f64().expect("rms_mm");
    // Measured 4.5726 mm point-to-plane; the profiles' own line fits leave 7.089 mm (the
    // figure the issue quotes): both far from a plate's.
    assert!((rms - 4.573).abs() < 0.01, "RMS {rms} mm (measured 4.5726)");
    let own_fit = result["uncertainty"]["budget"]["sensor_mm"].as_f64().expect("sensor_mm");
    assert!((own_fit - 7.089).abs() < 0.01, "own line fits {own_fit} mm (measured 7.089)");
    let shift = figure_after(&stderr, "leaving one out moves the mount by ");
    assert!((shift - 368.1).abs() < 1.0, "jackknife shift {shift} mm (measured 368.12)");
    assert!(stderr.contains("more than 5.0 mm") && stderr.contains("more than 2.0°"), "{stderr}");
    assert!(stderr.contains("likely cause: wrong target type"), "{stderr}");
    assert_eq!(result["verdict"]["plausible"], false);
}

#[test]
fn the_real_sphere_in_its_own_convention_passes_every_check() {
    let dir = real_sphere_dir();
    let (ok, stdout, stderr) = calibrate_real(&dir, "sphere", &["--pose-format", "fanuc", "--radius", "40", "--json"]);
    assert!(ok, "{stderr}");
    let v = &json(&stdout)["verdict"];
    assert_eq!(v["plausible"], true, "{v}");
    assert_eq!(v["failed"].as_array().map(Vec::len), Some(0));
    // Measured: jackknife 0.947 mm / 0.431°, RMS 0.1216 mm, well inside 5 mm / 2° / 1 mm.
    let t = v["jackknife_translation_mm"].as_f64().expect("translation");
    let r = v["jackknife_rotation_deg"].as_f64().expect("rotation");
    assert!((t - 0.947).abs() < 0.005 && (r - 0.431).abs() < 0.005, "jackknife {t} mm / {r}°");
    assert_eq!(v["rms_limit_mm"], 1.0);
}

#[test]
fn a_tcp_against_a_marker_given_45_mm_off_fails_on_its_rms() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let session = tmp.path().join("m.mcap");
    let (ok, _, stderr) = swath(&["simulate", "--plan", "tcp-marker", "--samples", "400", "--out", s(&session)]);
    assert!(ok, "{stderr}");
    let out = tmp.path().join("tcp.toml");
    let (ok, stdout, stderr) = swath(&["calibrate", "tcp", s(&session), "--marker", "800,0,50", "--out", s(&out), "--json"]);
    assert!(!ok, "{stdout}");
    assert!(stderr.contains("implausible fit: RMS") && stderr.contains("exceeds the limit 1.000 mm"), "{stderr}");
    assert!(!out.exists());
    assert_eq!(first_json(&stdout)["verdict"]["plausible"], false);
    // The honest touches pass.
    let (ok, stdout, stderr) = swath(&["calibrate", "tcp", s(&session), "--json"]);
    assert!(ok, "{stderr}");
    assert_eq!(json(&stdout)["verdict"]["plausible"], true);
}
