//! `swath modbus serve` driven by an independent Modbus client, pymodbus 3.x
//! (tests/modbus/pymodbus_client.py, run through swath-testdata): every register read and
//! decoded by pymodbus's own conversions and compared with the measurement file's values (the
//! rim with the script's own arc-length resampling), the new-part handshake over successive
//! measurements, every exception path, and malformed files. The server runs as a child of the
//! built binary on a free port; every wait has a timeout.
#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

mod common;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use serde_json::{json, Value};
use swath_testdata::background::Background;
use swath_testdata::pymodbus;

use common::{s, write_belt};

/// One rounding step of the map's micrometre counts, plus float slack.
const HALF_COUNT_MM: f64 = 0.0005 + 1e-9;

/// A part as `swath measure part --json` prints it: a three-lobed ellipse of `n` border points,
/// clockwise seen from above (x right, y up), about `centre`.
fn part_json(centre: [f64; 2], n: usize, rim_height: f64) -> Value {
    let border: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let a = -(i as f64) * std::f64::consts::TAU / n as f64 + 0.3;
            let r = 1.0 + 0.04 * (3.0 * a).cos();
            [centre[0] + 120.2513 * r * a.cos(), centre[1] + 80.4977 * r * a.sin()]
        })
        .collect();
    let d: Vec<f64> = border.iter().map(|p| (p[0] - centre[0]).hypot(p[1] - centre[1])).collect();
    json!({
        "center": centre,
        "border_distances_mm": d,
        "min_distance_mm": d.iter().cloned().fold(f64::INFINITY, f64::min),
        "max_distance_mm": d.iter().cloned().fold(0.0, f64::max),
        "border_height_mm": rim_height,
        "border": border,
        "area_mm2": 30_400.5,
        "cells": 7_600,
        "top_height_mm": rim_height + 2.375,
    })
}

/// Writes `value` to `path` through a rename, as a measuring process should.
fn write_atomically(path: &Path, value: &Value) {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, value.to_string()).unwrap();
    std::fs::rename(&tmp, path).unwrap();
}

/// `swath --json modbus serve --port 0 …` in the background and the port it printed.
fn start(measurement: &Path, extra: &[&str]) -> (Background, String) {
    let mut argv = vec![env!("CARGO_BIN_EXE_swath"), "--json", "modbus", "serve", "--port", "0", "--measurement", s(measurement)];
    argv.extend_from_slice(extra);
    let mut server = Background::spawn("swath modbus serve", &argv).unwrap();
    let began = Instant::now();
    loop {
        let log = server.log();
        if let Some(line) = log.lines().find(|l| l.contains("\"listening\"")) {
            let v: Value = serde_json::from_str(line).unwrap();
            return (server, v["port"].to_string());
        }
        assert!(server.exited().is_none() && began.elapsed() < Duration::from_secs(20), "no listening line:\n{}", server.report());
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn client(args: &[&str], server: &mut Background) -> Value {
    pymodbus::run(args).unwrap_or_else(|e| panic!("{e}\n{}", server.report()))
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// Largest |a − b| over two equally long lists of [x, y].
fn max_point_error(a: &Value, b: &Value) -> f64 {
    let (a, b) = (a.as_array().unwrap(), b.as_array().unwrap());
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).flat_map(|(p, q)| [f(&p[0]) - f(&q[0]), f(&p[1]) - f(&q[1])]).map(f64::abs).fold(0.0, f64::max)
}

/// The registers hold `part` (a part object of the file): centre and heights against the file's
/// numbers, the rim against the script's resampling of the file's border.
fn assert_holds(read: &Value, part: &Value, file: &Path, rim_points: usize, extra: &[&str]) {
    for k in 0..2 {
        let (got, want) = (f(&read["center"][k]), f(&part["center"][k]));
        assert!((got - want).abs() <= HALF_COUNT_MM, "centre[{k}]: {got} vs {want}");
    }
    for (got, want) in [("rim_height_mm", "border_height_mm"), ("top_height_mm", "top_height_mm")] {
        let (got, want) = (f(&read[got]), f(&part[want]));
        assert!((got - want).abs() <= HALF_COUNT_MM, "{got} vs {want}");
    }
    let n = rim_points.to_string();
    let mut args = vec!["expect", "--file", s(file), "--rim-points", &n];
    args.extend_from_slice(extra);
    let expect = pymodbus::run(&args).unwrap();
    let err = max_point_error(&read["rim"], &expect["rim"]);
    eprintln!("rim of {rim_points} points: largest |decoded − file's resampled| = {err:.6} mm");
    assert!(err <= HALF_COUNT_MM, "rim off by {err} mm");
}

fn temp() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("measurement.json");
    (dir, path)
}

#[test]
fn every_register_decodes_to_the_measurement_file() {
    let (_dir, file) = temp();
    let part = part_json([412.3456, -87.6543], 149, 10.4321);
    write_atomically(&file, &part);
    let (mut server, port) = start(&file, &["--rim-points", "50"]);
    let read = client(&["read", "--port", &port], &mut server);
    assert_eq!(
        (&read["version"], &read["ready"], &read["job"], &read["sequence"], &read["pending"], &read["rim_count"]),
        (&json!(1), &json!(1), &json!(1), &json!(1), &json!(0), &json!(50)),
        "{read}"
    );
    assert_eq!((&read["registers"], &read["reserved_nonzero"], &read["consistent"]), (&json!(300), &json!(0), &json!(true)));
    assert_holds(&read, &part, &file, 50, &[]);
    // The first rim point is the border's first point, exactly (to the count).
    assert!(max_point_error(&json!([read["rim"][0]]), &json!([part["border"][0]])) <= HALF_COUNT_MM);
    server.kill();

    // The default count: 72 points, 388 registers.
    let (mut server, port) = start(&file, &[]);
    let read = client(&["read", "--port", &port], &mut server);
    assert_eq!((&read["rim_count"], &read["registers"]), (&json!(72), &json!(388)));
    assert_holds(&read, &part, &file, 72, &[]);
}

#[test]
fn parts_lists_send_the_first_non_board_part_or_the_one_asked_for() {
    let (_dir, file) = temp();
    let mut board = part_json([0.0, 0.0], 40, 3.0);
    board["role"] = json!("board");
    let list = json!({"parts": [board, part_json([-55.125, 10.75], 60, 12.5), part_json([300.0, 200.0], 80, 8.25)]});
    write_atomically(&file, &list);
    let (mut server, port) = start(&file, &["--rim-points", "30"]);
    let read = client(&["read", "--port", &port], &mut server);
    assert_holds(&read, &list["parts"][1], &file, 30, &[]);
    server.kill();
    let (mut server, port) = start(&file, &["--rim-points", "30", "--part", "3"]);
    let read = client(&["read", "--port", &port], &mut server);
    assert_holds(&read, &list["parts"][2], &file, 30, &["--part", "3"]);
}

/// Reads until `done(read)` holds (10 s at most).
fn read_until(port: &str, server: &mut Background, done: impl Fn(&Value) -> bool) -> Value {
    let began = Instant::now();
    loop {
        let read = client(&["read", "--port", port], server);
        if done(&read) {
            return read;
        }
        assert!(began.elapsed() < Duration::from_secs(10), "timed out; last read {read}\n{}", server.report());
        std::thread::sleep(Duration::from_millis(50));
    }
}

#[test]
fn the_handshake_holds_each_job_until_the_robot_acknowledges_it() {
    let (_dir, file) = temp();
    let (one, two, three, four) = (
        part_json([100.0, 50.0], 90, 9.0),
        part_json([-20.5, 33.25], 70, 11.0),
        part_json([5.0, 5.0], 50, 7.0),
        part_json([250.125, -4.5], 110, 13.5),
    );
    write_atomically(&file, &one);
    let (mut server, port) = start(&file, &["--rim-points", "40", "--watch-ms", "50"]);
    let read = client(&["read", "--port", &port], &mut server);
    assert_eq!((&read["job"], &read["ready"]), (&json!(1), &json!(1)));
    assert_holds(&read, &one, &file, 40, &[]);

    // A second measurement while job 1 is unacknowledged: counted, pending, the registers unchanged.
    write_atomically(&file, &two);
    let read = read_until(&port, &mut server, |r| r["sequence"] == 2);
    assert_eq!((&read["job"], &read["ready"], &read["pending"]), (&json!(1), &json!(1), &json!(1)), "{read}");
    assert!((f(&read["center"][0]) - 100.0).abs() <= HALF_COUNT_MM, "job 1's registers changed: {read}");

    // The robot acknowledges job 1 (function 16): job 2 is published at once.
    let ack = client(&["ack", "--port", &port, "--job", "1"], &mut server);
    assert_eq!(
        (&ack["error"], &ack["after"]["job"], &ack["after"]["ready"], &ack["after"]["pending"]),
        (&json!(false), &json!(2), &json!(1), &json!(0)),
        "{ack}"
    );
    let read = client(&["read", "--port", &port], &mut server);
    assert_holds(&read, &two, &file, 40, &[]);

    // A wrong job number acknowledges nothing.
    let ack = client(&["ack", "--port", &port, "--job", "7"], &mut server);
    assert_eq!((&ack["after"]["job"], &ack["after"]["ready"], &ack["after"]["ack"]), (&json!(2), &json!(1), &json!(7)), "{ack}");

    // Two more while job 2 waits: the newest replaces the older (sequence 4, one pending).
    write_atomically(&file, &three);
    read_until(&port, &mut server, |r| r["sequence"] == 3);
    write_atomically(&file, &four);
    let read = read_until(&port, &mut server, |r| r["sequence"] == 4);
    assert_eq!((&read["job"], &read["pending"]), (&json!(2), &json!(1)));

    // A malformed file while serving: rejected, the registers keep the last good state.
    std::fs::write(&file, "{\"center\": [1, 2], \"border\": ").unwrap();
    std::thread::sleep(Duration::from_millis(400));
    assert!(server.log().contains("\"rejected\""), "{}", server.report());
    let read = client(&["read", "--port", &port], &mut server);
    assert_eq!((&read["job"], &read["sequence"], &read["pending"]), (&json!(2), &json!(4), &json!(1)));

    // Acknowledged with function 6 on the low word: job 3 carries the newest (the fourth).
    let ack = client(&["ack", "--port", &port, "--job", "2", "--single"], &mut server);
    assert_eq!((&ack["after"]["job"], &ack["after"]["ready"], &ack["after"]["pending"]), (&json!(3), &json!(1), &json!(0)), "{ack}");
    write_atomically(&file, &four); // the file back to the fourth: nothing new
    let read = client(&["read", "--port", &port], &mut server);
    assert_holds(&read, &four, &file, 40, &[]);
    let ack = client(&["ack", "--port", &port, "--job", "3"], &mut server);
    assert_eq!((&ack["after"]["job"], &ack["after"]["ready"]), (&json!(3), &json!(0)), "{ack}");

    // Ready again with the next measurement.
    write_atomically(&file, &one);
    let header = client(&["wait-job", "--port", &port, "--job", "4"], &mut server);
    assert_eq!((&header["sequence"], &header["pending"]), (&json!(5), &json!(0)), "{header}");
    assert!(server.exited().is_none(), "{}", server.report());
}

#[test]
fn bad_requests_get_modbus_exception_codes() {
    let (_dir, file) = temp();
    write_atomically(&file, &part_json([1.0, 2.0], 30, 5.0));
    let (mut server, port) = start(&file, &["--rim-points", "10"]);
    let got = client(&["exceptions", "--port", &port], &mut server);
    // Modbus exception codes: 1 illegal function, 2 illegal data address, 3 illegal data value.
    let want = json!({
        "map_registers": 140, "read_last": 0, "read_past_end": 2, "read_far": 2,
        "write_ready": 2, "write_job": 2, "write_straddling_ack": 2, "write_rim": 2, "write_past_end": 2,
        "fc1_read_coils": 1, "fc2_read_discrete_inputs": 1, "fc4_read_input_registers": 1, "fc5_write_coil": 1,
        "fc22_mask_write": 1, "fc23_read_write": 1, "fc43_device_information": 1,
        "read_quantity_0": 3, "read_quantity_126": 3, "fc65_custom": 1,
        "garbage_closed": true, "still_serving": true,
    });
    assert_eq!(got, want, "{}", server.report());
    // The undecodable frame's connection is reported, and the server goes on.
    assert!(server.log().contains("\"event\":\"connection_error\""), "{}", server.report());
    // Nothing the refused writes asked for happened.
    let read = client(&["read", "--port", &port], &mut server);
    assert_eq!((&read["ready"], &read["job"], &read["ack"]), (&json!(1), &json!(1), &json!(0)), "{read}");
    assert!(server.exited().is_none(), "{}", server.report());
}

/// Runs `swath modbus serve` on a bad file: it must end by itself with exit 1 (10 s at most).
fn fails(file: &Path, extra: &[&str]) -> String {
    fails_on(file, "0", extra)
}

/// As [`fails`], on `port`.
fn fails_on(file: &Path, port: &str, extra: &[&str]) -> String {
    let mut argv = vec![env!("CARGO_BIN_EXE_swath"), "modbus", "serve", "--port", port, "--measurement", s(file)];
    argv.extend_from_slice(extra);
    let mut server = Background::spawn("swath modbus serve", &argv).unwrap();
    let began = Instant::now();
    let status = loop {
        if let Some(status) = server.exited() {
            break status;
        }
        assert!(began.elapsed() < Duration::from_secs(10), "still running:\n{}", server.report());
        std::thread::sleep(Duration::from_millis(20));
    };
    let log = server.log();
    assert_eq!(status.code(), Some(1), "{log}");
    assert!(!log.contains("listening"), "{log}");
    log
}

#[test]
fn a_malformed_measurement_is_a_clear_error_and_exit_1() {
    let (_dir, file) = temp();
    let good = part_json([1.0, 2.0], 30, 5.0);
    let mut bad_point = good.clone();
    bad_point["border"][0] = json!([0, 0, 0]);
    let cases: Vec<(String, &[&str], &str)> = vec![
        ("{\"center\": [1, 2], \"border\": [".into(), &[], "not JSON"),
        ("[1, 2, 3]".into(), &[], "must be a JSON object"),
        (good.to_string().replace("\"border_height_mm\"", "\"rim\""), &[], "`border_height_mm`: missing"),
        (
            json!({"center": [1, 2], "border": [[0, 0], [1, 1]], "border_height_mm": 1, "top_height_mm": 2}).to_string(),
            &[],
            "holds 2 point(s)",
        ),
        (
            json!({"center": [1, "x"], "border": [], "border_height_mm": 1, "top_height_mm": 2}).to_string(),
            &[],
            "`center[1]`: must be a finite number",
        ),
        (json!({"parts": [bad_point]}).to_string(), &[], "`parts[0].border[0]`: must be [x, y], got 3 number(s)"),
        (json!({"parts": []}).to_string(), &[], "holds no part"),
        (good.to_string(), &["--part", "2"], "--part 2: the measurement holds 1 part(s)"),
        (good.to_string(), &["--rim-points", "0"], "rim points 0"),
    ];
    for (text, extra, message) in cases {
        std::fs::write(&file, &text).unwrap();
        let log = fails(&file, extra);
        assert!(log.contains(message), "{text} {extra:?}: expected «{message}» in:\n{log}");
    }
    let missing = file.with_file_name("no-such.json");
    assert!(fails(&missing, &[]).contains("cannot read the measurement"));
    // A port already taken: the address named.
    std::fs::write(&file, good.to_string()).unwrap();
    let taken = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = taken.local_addr().unwrap().port().to_string();
    let log = fails_on(&file, &port, &[]);
    assert!(log.contains(&format!("Modbus server on 127.0.0.1:{port}")), "{log}");
    // With --json the error is also a JSON object on stdout.
    std::fs::write(&file, "nope").unwrap();
    let log = fails(&file, &["--json"]);
    assert!(log.contains("\"kind\":\"failure\""), "{log}");
}

/// Twice the signed area of a polygon (negative: clockwise with x right, y up).
fn twice_signed_area(rim: &[Value]) -> f64 {
    (0..rim.len())
        .map(|i| {
            let (p, q) = (&rim[i], &rim[(i + 1) % rim.len()]);
            f(&p[0]) * f(&q[1]) - f(&q[0]) * f(&p[1])
        })
        .sum()
}

#[test]
fn swath_measure_parts_output_reaches_the_robot_against_the_true_shapes() {
    let dir = tempfile::tempdir().unwrap();
    let (cloud, file) = (dir.path().join("belt.xyz"), dir.path().join("parts.json"));
    write_belt(&cloud, None);
    let (ok, stdout, stderr) = common::swath(&["measure", "part", s(&cloud), "--threshold", "9", "--all", "--json"]);
    assert!(ok, "{stderr}");
    std::fs::write(&file, &stdout).unwrap();
    let list: Value = serde_json::from_str(&stdout).unwrap();

    // Default: the first part, the disc (the largest). Its rim on the true circle r = 30 mm.
    let (mut server, port) = start(&file, &["--rim-points", "36"]);
    let read = client(&["read", "--port", &port], &mut server);
    assert_holds(&read, &list["parts"][0], &file, 36, &[]);
    assert!(f(&read["center"][0]).hypot(f(&read["center"][1])) < 0.05, "{read}");
    assert!((f(&read["rim_height_mm"]) - 20.0).abs() < 1e-3);
    let rim = read["rim"].as_array().unwrap();
    let radial = rim.iter().map(|p| (f(&p[0]).hypot(f(&p[1])) - 30.0).abs()).fold(0.0, f64::max);
    eprintln!("disc: largest |r − 30| over 36 rim points = {radial:.4} mm");
    assert!(radial < 0.15, "{radial}"); // measured 0.107: half a 0.25 mm sample and the chords
    assert!(twice_signed_area(rim) < 0.0, "the rim is not clockwise");
    server.kill();

    // --part 2: the block; every rim point on the true 20 × 40 rectangle's outline.
    let (mut server, port) = start(&file, &["--rim-points", "24", "--part", "2"]);
    let read = client(&["read", "--port", &port], &mut server);
    assert_holds(&read, &list["parts"][1], &file, 24, &["--part", "2"]);
    assert!((f(&read["rim_height_mm"]) - 12.0).abs() < 1e-3);
    let outline = |p: &Value| {
        let (dx, dy) = ((f(&p[0]) - 80.0).abs(), f(&p[1]).abs());
        (dx - 10.0).max(dy - 20.0).abs() // distance to the outline for points near it
    };
    let worst = read["rim"].as_array().unwrap().iter().map(outline).fold(0.0, f64::max);
    eprintln!("block: largest distance of 24 rim points to the true outline = {worst:.4} mm");
    assert!(worst < 0.15, "{worst}"); // measured 0.125: half a sample
}
