//! The 4 GB disk cap (issue 9, item 5): `swath serve --scene synthetic --profile-rate 2000
//! --samples 3200` captures at 2 kHz × 3200 samples (≈ 77 MB/s of raw profiles: 256 MiB in
//! memory, then spilled) under the default 4 GB cap until the cap stops it. The stop is a clear
//! error in the device state and in the reply to a late `stop`; what was captured is kept: the
//! export reads every held profile back from memory and the spill file, and its count is the
//! state's. Memory stays bounded the whole time (RSS sampled every 0.5 s).
//!
//! No robot runs, so every profile is unposed (kept, flagged): the export is then `mesh.stl`
//! without a triangle, which reads and poses all ~110 k profiles (4 GB) without writing 350 M
//! NaN points. Release only, about 80 s, 4.3 GB in the temp dir (removed at the end):
//! `cargo test --release -p swath-cli --test cli_cell_disk_cap -- --ignored`.

mod common;

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use serde_json::{json, Value};
use swath_testdata::background::Background;
use swath_testdata::Paho;

use common::cell::{code, f, ok_result, rss_mb, serve_alone};
use common::s;

/// Bytes free on the file system holding `dir` (`df`).
fn free_bytes(dir: &Path) -> u64 {
    let out = Command::new("df").args(["-B1", "--output=avail"]).arg(dir).output().expect("run df");
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines().nth(1).and_then(|l| l.trim().parse().ok()).unwrap_or_else(|| panic!("df said: {text}"))
}

/// The scanner's state (retained), failing the test with serve's log.
fn state(paho: &Paho, serve: &Background) -> Value {
    paho.state("scan-cap4").unwrap_or_else(|e| panic!("{e}\n{}", serve.log()))
}

#[test]
#[ignore = "release, ~80 s, 4.3 GB of temp disk: cargo test --release -p swath-cli --test cli_cell_disk_cap -- --ignored"]
fn a_capture_at_2_khz_stops_at_the_4_gb_cap_and_keeps_what_it_holds() {
    if cfg!(debug_assertions) {
        panic!("run in release: a debug serve cannot keep 2 kHz × 3200 (the command is in the #[ignore] reason)");
    }
    let spill = tempfile::Builder::new().prefix("swath-cap4-").tempdir().expect("tempdir");
    let free = free_bytes(spill.path());
    assert!(
        free >= 6_000_000_000,
        "{:.1} GB free in {}: this test spills 4.3 GB there and needs 6 GB",
        free as f64 / 1e9,
        spill.path().display()
    );

    let args =
        ["--robot-id", "robot-cap4", "--scene", "synthetic", "--profile-rate", "2000", "--samples", "3200", "--spill-dir", s(spill.path())];
    let (mut serve, paho) = serve_alone("scan-cap4", &args);
    let pid = serve.id().expect("serve runs");
    let paho = paho.timeout(Duration::from_secs(20));
    let idle_mb = rss_mb(pid);

    ok_result(paho.command("scan-cap4", "CapturePointCloud", &json!({"action": "start"})));
    let began = Instant::now();
    let (mut peak_mb, mut rss_log) = (idle_mb, Vec::new());
    let capped = loop {
        std::thread::sleep(Duration::from_millis(500));
        let mb = rss_mb(pid);
        peak_mb = peak_mb.max(mb);
        rss_log.push((began.elapsed().as_secs_f64(), mb));
        let st = state(&paho, &serve);
        if st["mode"] == "error" {
            break st;
        }
        assert!(began.elapsed() < Duration::from_secs(120), "no disk-cap stop within 120 s: {st}\n{}", serve.log());
    };
    let capture_s = began.elapsed().as_secs_f64();
    let samples: Vec<String> = rss_log.iter().step_by(10).map(|(t, mb)| format!("{t:.0} s {mb:.0} MB")).collect();
    eprintln!("RSS: idle {idle_mb:.0} MB; {}; peak {peak_mb:.0} MB", samples.join(", "));
    eprintln!("capped after {capture_s:.1} s: {capped}");

    // A clear error, in the state and in the reply to the stop that comes too late.
    let error = capped["last_error"].as_str().unwrap_or("");
    assert!(error.contains("disk cap"), "{capped}");
    // The store spills its 256 MiB of memory at a time and stops when the next block would pass
    // the cap (4e9 bytes, memory included): 14 blocks on disk, one in memory.
    let (spilled, in_memory) = (f(&capped["spill_bytes"]), f(&capped["memory_bytes"]));
    assert!(spilled > 3.5e9 && spilled + in_memory <= 4e9 + 2.7e8, "{capped}");
    let r = paho.command("scan-cap4", "CapturePointCloud", &json!({"action": "stop"})).expect("reply");
    assert_eq!(code(&r), "wrong_state", "{r}");
    assert!(r["error"]["message"].as_str().unwrap_or("").contains("disk cap"), "{r}");
    // Memory: the 256 MiB in memory plus the process; measured peak 307 MB, flat at ~270 MB.
    assert!(peak_mb < 400.0, "RSS peaked at {peak_mb:.0} MB");

    // What was captured is kept: every held profile exported, its count the state's.
    let status = ok_result(paho.command("scan-cap4", "Status", &json!({})));
    let held = status["state"]["profiles"].as_u64().expect("profiles");
    let rate = held as f64 / capture_s;
    eprintln!("held {held} profiles ({rate:.0}/s over the capture), {} dropped by the profiler", status["state"]["dropped_profiles"]);
    // ≈ 4.0 GB of 38.4 kB profiles ≈ 105 k.
    assert!(held > 100_000, "{status}");
    let out = tempfile::Builder::new().prefix("swath-cap4-export-").tempdir().expect("tempdir");
    let t0 = Instant::now();
    let slow = paho.clone().timeout(Duration::from_secs(120));
    let e = ok_result(slow.command("scan-cap4", "ExportPointCloud", &json!({"dir": out.path(), "formats": ["stl"]})));
    eprintln!("export of the capped capture in {:.1} s: {e}", t0.elapsed().as_secs_f64());
    assert_eq!(e["profiles"].as_u64(), Some(held), "{e}");
    assert_eq!(e["unposed_profiles"].as_u64(), Some(held), "no robot: every profile is kept unposed: {e}");
    assert_eq!(e["points"], 0, "{e}");
    // The export adds one chunk of posed points and the mesh's buffers to the 256 MiB block it
    // reads from memory: measured 402 MB at its end (CI, load ≈ 8), against 307 MB capturing.
    let export_mb = rss_mb(pid);
    eprintln!("RSS after the export: {export_mb:.0} MB");
    assert!(export_mb < 480.0, "RSS reached {export_mb:.0} MB during the export");

    // Clear: the spill file is deleted, the device idle again.
    ok_result(paho.command("scan-cap4", "ClearPointCloud", &json!({})));
    let deadline = Instant::now() + Duration::from_secs(10);
    loop {
        let st = state(&paho, &serve);
        if st["mode"] == "idle" && st["spill_bytes"] == 0 {
            break;
        }
        assert!(Instant::now() < deadline, "not idle with an empty spill 10 s after clear: {st}");
        std::thread::sleep(Duration::from_millis(200));
    }
    let left: Vec<_> = std::fs::read_dir(spill.path()).expect("spill dir").collect();
    assert!(left.is_empty(), "files left in the spill dir: {left:?}");
    serve.kill();
}
