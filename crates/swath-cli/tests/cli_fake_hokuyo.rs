//! `swath fake hokuyo` read by an independent SCIP 2.0 client, hokuyolx 0.9 from PyPI
//! (tests/hokuyo/hokuyolx_client.py): its connect sequence, single scans, a stream, and every
//! range against what the twin predicts for the fake's pose (swath-twin's LiDAR model ray cast
//! from the same pose — the truth, not the SCIP code). The fake runs as a child of the built
//! binary on a free port.
#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

mod common;

use std::time::{Duration, Instant};

use serde_json::Value;
use swath_testdata::background::Background;
use swath_testdata::hokuyolx;
use swath_twin::{builtin_scene, nominal_base_from_lidar, LidarModel, SimulatedSensor, Surface};

/// `swath --json fake hokuyo --port 0 …` in the background, and the port it printed.
fn start(extra: &[&str]) -> (Background, String, Duration) {
    let mut argv = vec![env!("CARGO_BIN_EXE_swath"), "--json", "fake", "hokuyo", "--port", "0"];
    argv.extend_from_slice(extra);
    let began = Instant::now();
    let mut fake = Background::spawn("swath fake hokuyo", &argv).unwrap();
    loop {
        if let Some(line) = fake.log().lines().find(|l| l.contains("\"listening\"")) {
            let v: Value = serde_json::from_str(line).unwrap();
            return (fake, v["port"].to_string(), began.elapsed());
        }
        assert!(fake.exited().is_none() && began.elapsed() < Duration::from_secs(20), "no listening line:\n{}", fake.report());
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The twin's noise-free range per beam of scan `index` from the fake's default pose, mm
/// rounded (None where the twin has no valid return).
fn twin_ranges(index: u64) -> Vec<Option<u32>> {
    let scene = builtin_scene("double-hull").unwrap();
    let raycaster = scene.raycaster().unwrap();
    let surface = Surface::from_scene(&raycaster, &scene).unwrap();
    let lidar = LidarModel { range_noise_mm: 0.0, ..LidarModel::hokuyo_uhg08lx().with_seed(1) };
    let p = lidar.measure(&surface, &nominal_base_from_lidar(), 0, index).unwrap();
    p.x_mm.iter().zip(&p.z_mm).map(|(&x, &z)| x.is_finite().then(|| (x as f64).hypot(z as f64).round() as u32)).collect()
}

fn u32s(v: &Value) -> Vec<u32> {
    v.as_array().unwrap().iter().map(|x| x.as_u64().unwrap() as u32).collect()
}

/// Scan number of a hokuyolx time stamp (UNIX ms = tzero + device ms; scan k at k × period).
fn scan_index(timestamp: &Value, out: &Value) -> u64 {
    let period = 60_000.0 / (out["params"]["scan_freq"].as_f64().unwrap() * 60.0);
    let device_ms = timestamp.as_f64().unwrap() - out["tzero"].as_f64().unwrap();
    (device_ms / period).round() as u64
}

#[test]
fn hokuyolx_reads_the_twins_ranges_exactly_without_noise() {
    let (mut fake, port, listening_after) = start(&["--noise-mm", "0"]);
    assert!(listening_after < Duration::from_secs(2), "listening after {listening_after:?}, the issue asks for 2 s");
    let out = hokuyolx::run(&["--port", &port, "--scans", "4"]).unwrap_or_else(|e| panic!("{e}\n{}", fake.report()));
    let p = &out["params"];
    assert_eq!(
        (p["model"].as_str().unwrap(), p["ares"].as_u64(), p["amin"].as_u64(), p["amax"].as_u64(), p["aforw"].as_u64()),
        ("UHG-08LX", Some(1000), Some(0), Some(750), Some(375))
    );
    assert_eq!((p["dmin"].as_u64(), p["dmax"].as_u64()), (Some(100), Some(8000)));
    let angles = out["angles"].as_array().unwrap();
    assert_eq!(angles.len(), 751);
    assert!(
        (angles[0].as_f64().unwrap() + 135f64.to_radians()).abs() < 1e-12
            && (angles[750].as_f64().unwrap() - 135f64.to_radians()).abs() < 1e-12
    );
    let stream = out["stream"].as_array().unwrap();
    assert_eq!(stream.iter().map(|s| s["pending"].as_u64().unwrap()).collect::<Vec<_>>(), vec![3, 2, 1, 0]);
    let mut compared = 0;
    for scan in stream.iter().chain([&out["single"], &out["single_intensity"]]) {
        let got = u32s(&scan["ranges"]);
        let want = twin_ranges(scan_index(&scan["timestamp"], &out));
        assert_eq!(got.len(), 751);
        for (i, (g, w)) in got.iter().zip(&want).enumerate() {
            match w {
                Some(w) => assert_eq!(g, w, "beam {i}"),
                None => assert!(*g < 100, "beam {i}: no return must be an error code below DMIN, got {g}"),
            }
        }
        compared += want.iter().filter(|w| w.is_some()).count();
    }
    assert!(compared > 6 * 700, "most beams hit inside the hull: {compared} of {}", 6 * 751);
    for scan in stream {
        let lag = scan["local_ms"].as_f64().unwrap() - scan["timestamp"].as_f64().unwrap();
        assert!((-5.0..150.0).contains(&lag), "a scan arrives after its exposure, within its period: {lag} ms");
    }
    assert_eq!(out["state_after"][0].as_u64(), Some(0), "standby after QT");
    fake.kill();
}

#[test]
fn hokuyolx_sees_the_models_range_noise_and_intensities() {
    let (mut fake, port, _) = start(&["--seed", "7"]);
    let out = hokuyolx::run(&["--port", &port, "--scans", "3", "--intensity"]).unwrap_or_else(|e| panic!("{e}\n{}", fake.report()));
    let (mut sum2, mut n) = (0.0, 0usize);
    for scan in out["stream"].as_array().unwrap() {
        let got = u32s(&scan["ranges"]);
        let intensity = u32s(&scan["intensity"]);
        for ((g, w), i) in got.iter().zip(twin_ranges(scan_index(&scan["timestamp"], &out))).zip(intensity) {
            if let (Some(w), true) = (w, *g >= 100) {
                sum2 += (*g as f64 - w as f64).powi(2);
                n += 1;
                assert!(i > 0, "a valid return has an intensity");
            }
        }
    }
    let rms = (sum2 / n as f64).sqrt();
    println!("range noise through SCIP: RMS {rms:.2} mm over {n} beams (model σ 10 mm)");
    assert!((9.3..10.7).contains(&rms), "RMS {rms} mm against the model's σ 10 mm");
    fake.kill();
}

#[test]
fn bad_fake_arguments_are_refused_clearly() {
    let err = common::failure(&["fake", "hokuyo", "--scene", "steel-node", "--port", "0"]);
    assert!(err.contains("no default sensor pose"), "{err}");
    let err = common::failure(&["fake", "hokuyo", "--noise-mm", "-1", "--port", "0"]);
    assert!(err.contains("--noise-mm"), "{err}");
    let err = common::failure(&["fake", "hokuyo", "--scene", "nowhere", "--port", "0"]);
    assert!(err.contains("nowhere"), "{err}");
}
