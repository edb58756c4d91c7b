//! `swath simulate`, `swath build` and `swath cell show` end to end.

mod common;
use common::{json, s, swath};

#[test]
fn a_simulated_session_replays_to_the_same_cloud_bit_for_bit() {
    let dir = tempfile::tempdir().expect("tempdir");
    let session = dir.path().join("s.mcap");
    let direct = dir.path().join("direct.ply");
    let replay = dir.path().join("replay.ply");
    let (ok, _, stderr) = swath(&[
        "simulate",
        "--out",
        s(&session),
        "--sweeps",
        "0,3",
        "--spacing-mm",
        "4",
        "--samples",
        "300",
        "--cloud-out",
        s(&direct),
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let (ok, stdout, stderr) = swath(&["build", s(&session), "--out", s(&replay), "--json"]);
    assert!(ok, "{stderr}");
    let report = json(&stdout);
    assert!(report["valid_points"].as_u64().expect("points") > 1000);
    assert_eq!(report["unposed"].as_array().map(Vec::len), Some(0));
    assert_eq!(std::fs::read(&direct).expect("direct"), std::fs::read(&replay).expect("replay"), "replay differs from the simulation");
}

#[test]
fn an_uncorrected_latency_ruins_the_cloud_and_the_offset_repairs_it() {
    let dir = tempfile::tempdir().expect("tempdir");
    let session = dir.path().join("late.mcap");
    // 20 ms latency recorded as an uncalibrated cell (offset 0) at 250 mm/s: a 5 mm shift.
    let (ok, _, stderr) = swath(&[
        "simulate",
        "--out",
        s(&session),
        "--sweeps",
        "1",
        "--spacing-mm",
        "4",
        "--samples",
        "300",
        "--speed-mm-s",
        "250",
        "--latency-ms",
        "20",
        "--record-offset-ms",
        "0",
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let out = dir.path().join("c.ply");
    let (ok, stdout, stderr) = swath(&["build", s(&session), "--out", s(&out), "--json"]);
    assert!(ok, "{stderr}");
    let uncorrected = json(&stdout)["accuracy"]["rms_mm"].as_f64().expect("rms");
    let (ok, stdout, stderr) = swath(&["build", s(&session), "--out", s(&out), "--time-offset-ms", "20", "--json"]);
    assert!(ok, "{stderr}");
    let corrected = json(&stdout)["accuracy"]["rms_mm"].as_f64().expect("rms");
    assert!(corrected < 0.05, "with the offset the points sit on the surface: {corrected} mm");
    assert!(uncorrected > 10.0 * corrected, "a 5 mm shift must show: {uncorrected} vs {corrected} mm");
}

#[test]
fn a_plain_text_recording_builds_where_the_maths_says() {
    let dir = tempfile::tempdir().expect("tempdir");
    // The sensor looks straight down (KUKA C = 180°: sensor Z = base −Z) from z = 500 mm while
    // moving along base X from 0 to 100 mm in one second; each profile sees the floor at 380 mm.
    let profiles = dir.path().join("profiles.csv");
    let poses = dir.path().join("poses.csv");
    std::fs::write(&profiles, "t_ns,seq,x0,z0,x1,z1,x2,z2\n250000000,0,-10,380,0,380,10,380\n500000000,1,-10,380,NaN,NaN,10,380\n")
        .expect("write");
    std::fs::write(&poses, "t_ns,X,Y,Z,A,B,C\n0,0,0,500,0,0,180\n1000000000,100,0,500,0,0,180\n").expect("write");
    let out = dir.path().join("cloud.xyz");
    let (ok, stdout, stderr) = swath(&[
        "build",
        "--profiles",
        s(&profiles),
        "--poses",
        s(&poses),
        "--pose-format",
        "kuka",
        "--max-gap-ms",
        "1500",
        "--out",
        s(&out),
        "--json",
    ]);
    assert!(ok, "{stderr}");
    assert_eq!(json(&stdout)["valid_points"], 5);
    let text = std::fs::read_to_string(&out).expect("read cloud");
    let rows: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| !l.starts_with('#') && l.chars().next().is_some_and(|c| c.is_ascii_digit() || c == '-'))
        .map(|l| {
            l.split(|c: char| c == ',' || c.is_whitespace()).filter(|s| !s.is_empty()).take(3).map(|v| v.parse().expect("number")).collect()
        })
        .collect();
    assert_eq!(rows.len(), 5);
    // Default cell: the sensor is 100 mm out along the flange Z (docs/cell.md), which points
    // down here, so the floor is at 500 − 100 − 380 = 20 mm; x = 25 + sample x (sensor X = base X).
    let expect = [[15.0, 0.0, 20.0], [25.0, 0.0, 20.0], [35.0, 0.0, 20.0], [40.0, 0.0, 20.0], [60.0, 0.0, 20.0]];
    for (row, e) in rows.iter().zip(expect) {
        for k in 0..3 {
            assert!((row[k] - e[k]).abs() < 1e-4, "{row:?} vs {e:?}");
        }
    }
}

#[test]
fn a_malformed_pose_csv_is_reported_with_its_line() {
    let dir = tempfile::tempdir().expect("tempdir");
    let profiles = dir.path().join("profiles.csv");
    let poses = dir.path().join("poses.csv");
    std::fs::write(&profiles, "t_ns,seq,x0,z0\n0,0,1,380\n").expect("write");
    std::fs::write(&poses, "t_ns,X,Y,Z,A,B,C\n0,0,0,500,0,0,180\n5,0,0,oops,0,0,180\n").expect("write");
    let out = dir.path().join("cloud.ply");
    let (ok, _, stderr) = swath(&["build", "--profiles", s(&profiles), "--poses", s(&poses), "--pose-format", "kuka", "--out", s(&out)]);
    assert!(!ok);
    assert!(stderr.contains("line 3") && stderr.contains("poses.csv"), "{stderr}");
}

#[test]
fn cell_show_prints_every_frame_as_nested_rows() {
    let (ok, stdout, stderr) = swath(&["cell", "show", "--json"]);
    assert!(ok, "{stderr}");
    let cell = json(&stdout);
    let mount = &cell["transforms"]["flange_from_sensor"];
    assert_eq!(mount.as_array().map(Vec::len), Some(4));
    assert_eq!(mount[3], serde_json::json!([0.0, 0.0, 0.0, 1.0]));
    let (ok, toml, _) = swath(&["cell", "show", "--toml"]);
    assert!(ok);
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("cell.toml");
    std::fs::write(&file, toml.replace("time_offset_ms = 0.0", "time_offset_ms = 7.5")).expect("write");
    let (ok, stdout, stderr) = swath(&["cell", "show", "--cell", s(&file), "--json"]);
    assert!(ok, "{stderr}");
    assert_eq!(json(&stdout)["time_offset_ms"], 7.5);
    std::fs::write(&file, "no_such_key = 1\n").expect("write");
    let (ok, _, stderr) = swath(&["cell", "show", "--cell", s(&file)]);
    assert!(!ok);
    assert!(stderr.contains("no_such_key"), "{stderr}");
}

/// The README's latency example, its three commands exactly as printed there: the figures the
/// README quotes (RMS to truth 0.5408 mm uncorrected, 0.0151 mm with the 20 ms offset) are
/// pinned near their measured values (the capture is seeded, so they repeat to 1e-4 mm).
#[test]
#[ignore = "a full-size sweep simulated and built twice (139 s debug under load, the README's figures need that size): cargo test --release -p swath-cli --test cli_sessions -- --ignored"]
fn the_readme_latency_example_prints_the_figures_the_readme_quotes() {
    let dir = tempfile::tempdir().expect("tempdir");
    let late = dir.path().join("late.mcap");
    let args = ["simulate", "--out", s(&late), "--sweeps", "1", "--latency-ms", "20", "--record-offset-ms", "0", "--json"];
    let (ok, _, stderr) = swath(&args);
    assert!(ok, "{stderr}");
    let rms_of = |extra: &[&str]| {
        let out = dir.path().join("cloud.ply");
        let mut args = vec!["build", s(&late), "--out", s(&out), "--json"];
        args.extend_from_slice(extra);
        let (ok, stdout, stderr) = swath(&args);
        assert!(ok, "{stderr}");
        json(&stdout)["accuracy"]["rms_mm"].as_f64().expect("rms_mm")
    };
    let uncorrected = rms_of(&[]);
    let corrected = rms_of(&["--time-offset-ms", "20"]);
    assert!((uncorrected - 0.5408).abs() < 0.002, "uncorrected RMS {uncorrected} mm, README says 0.5408");
    assert!((corrected - 0.0151).abs() < 0.0005, "corrected RMS {corrected} mm, README says 0.0151");
    // Target: the offset brings the cloud to the profiler's noise level.
    assert!(corrected < 0.03 && uncorrected > 10.0 * corrected);
}
