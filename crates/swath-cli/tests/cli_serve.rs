//! `swath serve` and `swath robot-sim` beyond the acceptance checks (those are in
//! cli_cell_acceptance.rs, security in cli_cell_security.rs, the 4 GB cap in cli_cell_disk_cap.rs,
//! eight cells in cli_cell_eight.rs): an unreachable broker, bounded memory at 16 kHz with capture
//! off, a capture spilling to disk under a small cap, a recorded session served in place of the
//! simulator. Both processes run as children of the built binary on serve's embedded broker,
//! driven by the independent paho client (swath-testdata); every wait has a timeout.
#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

mod common;

use std::time::{Duration, Instant};

use serde_json::json;

use common::cell::{code, f, home, ok_result, rss_mb, serve_alone, shifted, start_cell, wait_pose_stream, Broker};
use common::{s, swath};

#[test]
fn an_unreachable_broker_stops_the_process_with_its_url() {
    // A port nothing listens on: bind one, learn it, close it.
    let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
    let url = format!("mqtt://127.0.0.1:{port}");
    let started = Instant::now();
    let (ok, _, stderr) = swath(&["robot-sim", "--broker", &url]);
    assert!(!ok);
    assert!(stderr.contains(&url), "{stderr}");
    assert!(started.elapsed() < Duration::from_secs(15));
    let (ok, _, stderr) = swath(&["serve", "--broker", &url]);
    assert!(!ok && stderr.contains(&url), "{stderr}");
}

/// 16 kHz × 3200-sample synthetic profiles with capture off: memory stays flat for `secs`.
fn memory_stays_bounded_with_capture_off(secs: u64) {
    let args = ["--robot-id", "robot-mem", "--scene", "synthetic", "--profile-rate", "16000", "--samples", "3200"];
    let (serve, paho) = serve_alone("scan-mem", &args);
    let pid = serve.id().expect("serve runs");
    std::thread::sleep(Duration::from_secs(3));
    let start_mb = rss_mb(pid);
    let mut peak = start_mb;
    let began = Instant::now();
    while began.elapsed() < Duration::from_secs(secs) {
        std::thread::sleep(Duration::from_millis(500));
        peak = peak.max(rss_mb(pid));
    }
    // The retained state is the newest: the rate the device reports now.
    let state = paho.state("scan-mem").unwrap_or_else(|e| panic!("{e}\n{}", serve.log()));
    let rate = f(&state["profile_rate_hz"]);
    eprintln!(
        "capture off, 16 kHz x 3200 for {secs} s: RSS {start_mb:.0} MB after 3 s, peak {peak:.0} MB; state: {rate:.0} profiles/s, {} dropped",
        state["dropped_profiles"]
    );
    assert!(peak - start_mb < 64.0 && peak < 400.0, "memory grew: {start_mb:.0} → {peak:.0} MB");
    assert!(rate > 1000.0, "{state}");
}

#[test]
fn memory_stays_bounded_at_16_khz_with_capture_off_10_s() {
    memory_stays_bounded_with_capture_off(10);
}

#[test]
#[ignore = "60 s: cargo test --release -p swath-cli --test cli_serve -- --ignored memory_stays_bounded_at_16_khz_with_capture_off_60_s"]
fn memory_stays_bounded_at_16_khz_with_capture_off_60_s() {
    memory_stays_bounded_with_capture_off(60);
}

#[test]
fn a_capture_spills_to_disk_and_stops_at_the_cap_keeping_what_it_holds() {
    let spill = tempfile::tempdir().unwrap();
    let args =
        ["--scene", "synthetic", "--profile-rate", "2000", "--samples", "3200", "--spill-dir", s(spill.path()), "--disk-cap-gb", "0.5"];
    let tc = start_cell(Broker::Embedded, "scan-cap", "robot-cap", &args);
    let cell = &tc.cell;
    let pid = cell.serve.id().expect("serve runs");
    cell.scanner_ok("CapturePointCloud", &json!({"action": "start"})).unwrap_or_else(|e| panic!("{e}"));
    let began = Instant::now();
    let mut peak = 0.0_f64;
    let capped = loop {
        peak = peak.max(rss_mb(pid));
        let state = cell.scanner_state().unwrap_or_else(|e| panic!("{e}"));
        if state["mode"] == "error" {
            break state;
        }
        assert!(began.elapsed() < Duration::from_secs(60), "the disk cap did not stop the capture within 60 s: {state}");
        std::thread::sleep(Duration::from_millis(200));
    };
    eprintln!(
        "capture on, 2 kHz x 3200, cap 0.5 GB (memory 256 MiB, then spilled): stopped after {:.1} s, RSS {peak:.0} MB: {capped}",
        began.elapsed().as_secs_f64()
    );
    assert!(capped["last_error"].as_str().unwrap().contains("disk cap"), "{capped}");
    assert!(f(&capped["spill_bytes"]) > 2e8, "{capped}");
    assert!(peak < 700.0, "RSS {peak:.0} MB");
    let r = cell.scanner("CapturePointCloud", &json!({"action": "stop"})).unwrap();
    assert_eq!(code(&r), "wrong_state");
    assert!(r["error"]["message"].as_str().unwrap().contains("disk cap"), "{r}");
    let held = cell.scanner_ok("Status", &json!({})).unwrap();
    assert!(held["state"]["profiles"].as_u64().unwrap() > 5000, "{held}");
    cell.scanner_ok("ClearPointCloud", &json!({})).unwrap();
    let deadline = Instant::now() + Duration::from_secs(20);
    loop {
        let state = cell.scanner_state().unwrap();
        if state["mode"] == "idle" {
            assert_eq!(state["spill_bytes"], 0, "{state}");
            break;
        }
        assert!(Instant::now() < deadline, "not idle 20 s after clear: {state}");
        std::thread::sleep(Duration::from_millis(200));
    }
}

#[test]
fn a_recorded_session_is_served_in_place_of_the_simulated_profiler() {
    let out = tempfile::tempdir().unwrap();
    let session = out.path().join("sweep.mcap");
    let (ok_sim, _, stderr) = swath(&["simulate", "--out", s(&session), "--sweeps", "0", "--samples", "200", "--spacing-mm", "2"]);
    assert!(ok_sim, "{stderr}");
    let tc = start_cell(Broker::Embedded, "scan-replay", "robot-replay", &["--replay", s(&session)]);
    let cell = &tc.cell;
    let status = cell.scanner_ok("Status", &json!({})).unwrap();
    assert_eq!(status["source"]["kind"], "replay", "{status}");
    wait_pose_stream(cell);
    let paho = cell.client();
    // The capture window lies between the two commands' publishes and replies (each paho call
    // is a Python process, so the times are bracketed, not exact).
    let t0 = Instant::now();
    ok_result(paho.command("scan-replay", "CapturePointCloud", &json!({"action": "start"})));
    let started = t0.elapsed().as_secs_f64();
    std::thread::sleep(Duration::from_millis(1500));
    let stopping = t0.elapsed().as_secs_f64();
    let stopped = ok_result(paho.command("scan-replay", "CapturePointCloud", &json!({"action": "stop"})));
    let ended = t0.elapsed().as_secs_f64();
    let held = f(&stopped["profiles"]);
    // The session's profiles come at their recorded pace (100 mm/s, 2 mm apart: 50 a second).
    let (least, most) = (50.0 * (stopping - started) * 0.9 - 2.0, 50.0 * ended * 1.1 + 2.0);
    eprintln!("replay: {held} profiles in a window of {:.2}–{ended:.2} s (expected {least:.0}–{most:.0})", stopping - started);
    assert!(held >= least && held <= most, "{stopped}");
    assert_eq!(stopped["unposed_profiles"], 0, "{stopped}");
}

/// DetectEdge end to end: the 60 mm sweep from home over the steel node and four tilted
/// passes, then the seams of the capture, judged against the node's true junctions (swath-twin's
/// `seam_truth`; the cell file puts the part where the twin builds it) where the exported cloud
/// saw both surfaces.
#[test]
fn detect_edge_finds_the_seams_a_sweep_over_the_node_saw() {
    let out = tempfile::tempdir().unwrap();
    let test_cell = start_cell(Broker::Embedded, "scan-seams", "robot-seams", &[]);
    let cell = &test_cell.cell;
    let long = cell.client().clone().timeout(Duration::from_secs(90));
    let (scanner, robot) = (cell.scanner_id().to_string(), cell.robot_id().to_string());
    let home = home(cell);
    wait_pose_stream(cell);
    assert_eq!(code(&cell.scanner("DetectEdge", &json!({})).unwrap()), "wrong_state", "nothing captured yet");
    assert_eq!(code(&cell.scanner("DetectEdge", &json!({"voxel": "fine"})).unwrap()), "bad_args");

    cell.scanner_ok("CapturePointCloud", &json!({"action": "start"})).unwrap();
    ok_result(long.command(&robot, "MoveLinear", &json!({"target": shifted(&home, 60.0), "speed_mm_s": 60.0})));
    // Then four tilted passes, so the walls facing ±x and ±y are seen too: the home pose turned
    // 25° about base Y and about base X through the point the laser aims at (380 mm below the
    // sensor, 100 mm below the flange: the flange top at home), each swept 60 mm in +X.
    let home_iso = swath_geom::pose::iso_from_kuka(["X", "Y", "Z", "A", "B", "C"].map(|k| f(&home[k])));
    let aim = home_iso * swath_geom::Point3::new(0.0, 0.0, 480.0);
    let kuka = |pose: &swath_geom::Iso3| {
        let v = swath_geom::pose::kuka_from_iso(pose);
        json!({"X": v[0], "Y": v[1], "Z": v[2], "A": v[3], "B": v[4], "C": v[5]})
    };
    let mut targets = Vec::new();
    for (axis, degrees) in [
        (swath_geom::Vector3::y(), 25.0),
        (swath_geom::Vector3::y(), -25.0),
        (swath_geom::Vector3::x(), 25.0),
        (swath_geom::Vector3::x(), -25.0),
    ] {
        let turn = swath_geom::Iso3::translation(aim.x, aim.y, aim.z)
            * swath_geom::Iso3::rotation(axis * f64::to_radians(degrees))
            * swath_geom::Iso3::translation(-aim.x, -aim.y, -aim.z);
        let start = turn * home_iso;
        targets.push(kuka(&start));
        targets.push(kuka(&(swath_geom::Iso3::translation(60.0, 0.0, 0.0) * start)));
    }
    ok_result(long.command(&robot, "RunPath", &json!({"targets": targets, "speed_mm_s": 60.0})));
    ok_result(long.command(&scanner, "CapturePointCloud", &json!({"action": "stop"})));
    let dir = out.path().join("seams");
    let started = Instant::now();
    let found = ok_result(long.command(&scanner, "DetectEdge", &json!({"voxel": 0.5, "dir": dir})));
    let detect_s = started.elapsed().as_secs_f64();
    ok_result(long.command(&scanner, "ExportPointCloud", &json!({"dir": out.path(), "formats": ["ply"]})));

    // The reply is `swath seams --json`'s shape; seams.json holds the same seams.
    let seams = found["seams"].as_array().expect("seams");
    let written: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.join("seams.json")).unwrap()).unwrap();
    assert_eq!(written["seams"], found["seams"]);
    assert!(dir.join("seams.ply").is_file());
    let points: Vec<Vec<[f64; 3]>> = seams.iter().map(|s| serde_json::from_value(s["points"].clone()).expect("points")).collect();
    let paths: Vec<swath_twin::seam_truth::ReportedPath> = seams
        .iter()
        .zip(&points)
        .map(|(s, p)| swath_twin::seam_truth::ReportedPath { points: p, closed: s["closed"].as_bool().expect("closed") })
        .collect();
    let cloud = swath_io::read_cloud_file(&out.path().join("cloud.ply")).unwrap();
    let voxelled = swath_filter::voxel_downsample(&cloud, 0.5).unwrap();
    let score = swath_twin::seam_truth::score_seams(&voxelled.positions, &paths, &swath_twin::scenes::steel_node::weld_junctions());
    eprintln!(
        "DetectEdge: {} seams, {:.1} mm, {} voxelled points, {detect_s:.2} s (reply), {score:?}",
        seams.len(),
        score.reported_mm,
        found["points"]
    );
    // Measured over three runs (the profiler runs in real time, so runs differ a little): SHS foot
    // 92.6–94.3 % of 70 mm seen, RO foot 96.3–97.9 % of 144 mm, 95.1–96.6 % over both, false
    // 0 mm, 140 k voxelled points, the reply 0.6–0.9 s after the command (debug build).
    let shs = score.of("shs outer").expect("shs");
    let ro = score.of("ro outer").expect("ro");
    assert!(shs.seen_mm > 50.0 && ro.seen_mm > 120.0, "seen {} / {} mm of the two welds", shs.seen_mm, ro.seen_mm);
    assert!(shs.recall >= 0.85 && ro.recall >= 0.92, "recall SHS {}, RO {}", shs.recall, ro.recall);
    assert!(score.overall_recall >= 0.92, "recall {} where both surfaces were seen (target ≥ 0.90): {score:?}", score.overall_recall);
    assert!(score.false_mm <= 3.0, "false seams {} mm (target ≤ 20)", score.false_mm);
    assert!(seams.iter().all(|s| s["kind"] == "concave"));
}

/// An export runs off the device's loop: a 2 kHz × 3200 capture of 1.5 s (≈ 10 M samples, a
/// PLY of ≈ 250 MB) takes seconds to write, and meanwhile the published state says `exporting`,
/// Status answers (mode `exporting`, profiles still arriving) and ClearPointCloud is refused; the
/// file is byte for byte the one an export made when idle writes.
#[test]
fn status_answers_during_an_export_and_clear_is_refused() {
    let out = tempfile::tempdir().unwrap();
    let serve_args = ["--scene", "synthetic", "--profile-rate", "2000", "--samples", "3200", "--spill-dir", s(out.path())];
    let test_cell = start_cell(Broker::Embedded, "scan-busy", "robot-busy", &serve_args);
    let cell = &test_cell.cell;
    let long = cell.client().clone().timeout(Duration::from_secs(120));
    let scanner = cell.scanner_id().to_string();
    wait_pose_stream(cell);
    cell.scanner_ok("CapturePointCloud", &json!({"action": "start"})).unwrap();
    std::thread::sleep(Duration::from_millis(1500));
    let stopped = cell.scanner_ok("CapturePointCloud", &json!({"action": "stop"})).unwrap();
    let profiles = stopped["profiles"].as_u64().unwrap();
    assert!(profiles > 1500, "{stopped}");

    let (busy, idle) = (out.path().join("busy"), out.path().join("idle"));
    let started = Instant::now();
    let (exported, status, cleared, seen_exporting_s, status_s) = std::thread::scope(|scope| {
        let export = scope.spawn(|| ok_result(long.command(&scanner, "ExportPointCloud", &json!({"dir": busy, "formats": ["ply"]}))));
        // The published state turns to `exporting` while the export runs.
        let deadline = Instant::now() + Duration::from_secs(60);
        while cell.scanner_state().unwrap()["mode"] != "exporting" {
            assert!(!export.is_finished() && Instant::now() < deadline, "the published state never said exporting");
            std::thread::sleep(Duration::from_millis(20));
        }
        let seen_exporting_s = started.elapsed().as_secs_f64();
        let status = cell.scanner_ok("Status", &json!({})).unwrap();
        let status_s = started.elapsed().as_secs_f64();
        let cleared = cell.scanner("ClearPointCloud", &json!({})).unwrap();
        (export.join().unwrap(), status, cleared, seen_exporting_s, status_s)
    });
    let export_s = started.elapsed().as_secs_f64();
    eprintln!(
        "export of {profiles} profiles × 3200: {export_s:.2} s; state exporting at {seen_exporting_s:.2} s, Status answered at {status_s:.2} s: {}",
        status["state"]
    );
    assert_eq!(status["mode"], "exporting", "{status}");
    assert_eq!(status["state"]["mode"], "exporting");
    assert!(status["job"]["command_id"].is_string(), "{status}");
    assert!(f(&status["state"]["profile_rate_hz"]) > 1000.0, "profiles keep arriving: {}", status["state"]);
    assert!(status_s < export_s, "Status answered before the export finished");
    assert_eq!(code(&cleared), "wrong_state");
    let message = cleared["error"]["message"].as_str().unwrap();
    assert!(message.contains(status["job"]["command_id"].as_str().unwrap()) && message.contains("is running"), "{cleared}");
    assert_eq!(exported["profiles"], profiles);

    ok_result(long.command(&scanner, "ExportPointCloud", &json!({"dir": idle, "formats": ["ply"]})));
    let (a, b) = (std::fs::read(busy.join("cloud.ply")).unwrap(), std::fs::read(idle.join("cloud.ply")).unwrap());
    assert!(a.len() > 100_000_000 && a == b, "busy export {} bytes, idle export {} bytes", a.len(), b.len());
}
