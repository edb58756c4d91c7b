//! Eight cells on one external broker (issue 9, "Scale"): eight `swath robot-sim` and eight
//! `swath serve` on one real Mosquitto, each pair capturing a 60 mm sweep of the steel node at the
//! same time, driven by the independent paho client; every export checked against the twin's
//! true surface. It also measures what BENCHMARKS.md reports under "Networked cell (issue 9)":
//! the message rate through the broker while all eight capture, and command latency.
//!
//! About 10 s in a debug build (16 processes; the profilers at 100 Hz × 400 samples); the figures:
//! `cargo test -p swath-cli --test cli_cell_eight -- --nocapture`.

mod common;

use std::path::Path;
use std::time::{Duration, Instant};

use serde_json::{json, Value};
use swath_testdata::cell::{Cell, CellSpec};
use swath_testdata::{Mosquitto, MosquittoConfig};

use common::cell::{f, truth_of};

const CELLS: usize = 8;
/// Per profile: lighter than the default 200 Hz × 800 so sixteen processes fit a CI machine.
const PROFILE_ARGS: [&str; 4] = ["--profile-rate", "100", "--samples", "400"];

/// What one cell's sweep gave.
#[derive(Debug)]
struct Sweep {
    profiles: u64,
    points: usize,
    rms_mm: f64,
    p99_mm: f64,
    move_ms: f64,
    dropped: u64,
}

/// The acceptance sweep (capture, MoveLinear +60 mm from home at 60 mm/s, stop, export PLY/PCD/TXT)
/// and its export against the truth.
fn sweep(cell: &Cell, dir: &Path) -> Sweep {
    let r = common::cell::sweep(cell, dir, &["ply", "pcd", "txt"]);
    let result = &r.exported;
    assert_eq!((result["unposed_profiles"].as_u64(), result["seq_gaps"].as_u64()), (Some(0), Some(0)), "{result}");
    let profiles = result["profiles"].as_u64().expect("profiles");
    // 1 s of motion at 100 Hz, plus the standstill around it: most of it, whatever was dropped.
    assert!(profiles > 60, "{}: {result}", cell.scanner_id());
    let dropped = cell.scanner_state().expect("state")["profiler_dropped"].as_u64().unwrap_or(0);
    let truth = truth_of(&dir.join("cloud.ply"));
    Sweep { profiles, points: truth.points, rms_mm: truth.rms_mm, p99_mm: truth.p99_mm, move_ms: r.move_ms, dropped }
}

#[test]
fn eight_robots_and_eight_scanners_capture_at_once_on_one_mosquitto() {
    let m = Mosquitto::start(MosquittoConfig::default()).unwrap_or_else(|e| panic!("{e}"));
    let started = Instant::now();
    let cells: Vec<Cell> = std::thread::scope(|scope| {
        let handles: Vec<_> = (1..=CELLS)
            .map(|i| {
                let m = &m;
                scope.spawn(move || {
                    let mut spec = CellSpec::new(env!("CARGO_BIN_EXE_swath"), &format!("scanner-{i}"), &format!("robot-{i}"));
                    spec.serve_args.extend(PROFILE_ARGS.map(String::from));
                    Cell::on_mosquitto(spec, m).unwrap_or_else(|e| panic!("{e}"))
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().expect("a cell failed to start")).collect()
    });
    let up_s = started.elapsed().as_secs_f64();
    let out = tempfile::tempdir().expect("tempdir");

    // All eight sweep at once; meanwhile a ninth client counts what goes through the broker.
    let (sweeps, traffic) = std::thread::scope(|scope| {
        let handles: Vec<_> = cells
            .iter()
            .enumerate()
            .map(|(i, cell)| {
                let dir = out.path().join(format!("cell-{}", i + 1));
                scope.spawn(move || sweep(cell, &dir))
            })
            .collect();
        let traffic = cells[0].client().clone().timeout(Duration::from_secs(20)).summary(&["#"], Duration::from_secs(3));
        let sweeps: Vec<Sweep> = handles.into_iter().map(|h| h.join().expect("a sweep panicked")).collect();
        (sweeps, traffic.expect("traffic summary"))
    });
    for (i, s) in sweeps.iter().enumerate() {
        eprintln!(
            "cell {}: {} profiles ({} dropped), {} points, RMS {:.4} mm, P99 {:.4} mm, MoveLinear reply {:.0} ms",
            i + 1,
            s.profiles,
            s.dropped,
            s.points,
            s.rms_mm,
            s.p99_mm,
            s.move_ms
        );
        assert!(s.points > 5_000, "cell {}: {s:?}", i + 1);
        assert!(s.rms_mm < 0.2 && s.p99_mm < 0.5, "cell {}: {s:?}", i + 1);
    }

    // Robot states: each robot ~50 Hz, all eight through the one broker.
    let topics = traffic["topics"].as_object().expect("topics");
    let robot_rates: Vec<f64> = (1..=CELLS).map(|i| topics.get(&format!("robot-{i}/state")).map_or(0.0, |t| f(&t["rate_hz"]))).collect();
    let (total_hz, seconds) = (f(&traffic["rate_hz"]), f(&traffic["seconds"]));
    let bytes: f64 = topics.values().map(|t| f(&t["bytes"])).sum();
    eprintln!(
        "broker: {total_hz:.0} messages/s, {:.1} kB/s over {seconds:.1} s; robot states {:.1}–{:.1} Hz each; cells up in {up_s:.1} s",
        bytes / seconds / 1e3,
        robot_rates.iter().copied().fold(f64::INFINITY, f64::min),
        robot_rates.iter().copied().fold(0.0, f64::max)
    );
    for (i, r) in robot_rates.iter().enumerate() {
        assert!((40.0..=60.0).contains(r), "robot-{}: {r:.1} Hz", i + 1);
    }

    // Command latency with all eight cells on the broker: 20 Status round trips per scanner, timed
    // by paho, all scanners at once.
    let latencies: Vec<Value> = std::thread::scope(|scope| {
        let handles: Vec<_> = cells
            .iter()
            .map(|cell| scope.spawn(move || cell.client().command_repeat(cell.scanner_id(), "Status", &json!({}), 20)))
            .collect();
        handles.into_iter().map(|h| h.join().expect("thread").expect("Status ×20")["latency_ms"].clone()).collect()
    });
    let medians: Vec<f64> = latencies.iter().map(|l| f(&l["median"])).collect();
    let p95: Vec<f64> = latencies.iter().map(|l| f(&l["p95"])).collect();
    let worst_median = medians.iter().copied().fold(0.0, f64::max);
    let worst_p95 = p95.iter().copied().fold(0.0, f64::max);
    eprintln!("Status round trip, 8 scanners at once: median ≤ {worst_median:.1} ms, p95 ≤ {worst_p95:.1} ms");
    // Measured 89 / 99 ms on a loaded two-core machine; the bound leaves room for a busier one.
    assert!(worst_median < 300.0 && worst_p95 < 600.0, "{latencies:?}");
}
