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

use common::cell::{code, f, ok_result, rss_mb, serve_alone, start_cell, wait_pose_stream, Broker};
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
