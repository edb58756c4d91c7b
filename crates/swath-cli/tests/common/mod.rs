//! Helpers shared by the end-to-end tests: run the built `swath` binary, read its JSON.
#![allow(dead_code)] // each test file uses its own subset

use std::path::Path;
use std::process::Command;

/// Runs `swath ARGS…`: (succeeded, stdout, stderr).
pub fn swath(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_swath")).args(args).output().expect("run swath");
    (out.status.success(), String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned())
}

/// Parses JSON output, failing the test with the text when it is not JSON.
pub fn json(text: &str) -> serde_json::Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

/// A path as `&str` for the command line.
pub fn s(path: &Path) -> &str {
    path.to_str().expect("utf8 path")
}

/// Runs `swath ARGS… --json`, failing the test with stderr unless it succeeds; its JSON.
pub fn run_json(args: &[&str]) -> serde_json::Value {
    let mut all = args.to_vec();
    all.push("--json");
    let (ok, stdout, stderr) = swath(&all);
    assert!(ok, "{args:?}: {stderr}");
    json(&stdout)
}

/// Runs `swath ARGS…`, failing the test unless it fails; its stderr.
pub fn failure(args: &[&str]) -> String {
    let (ok, _, stderr) = swath(args);
    assert!(!ok, "{args:?} should fail");
    stderr
}

/// Runs `swath ARGS…`: (exit code, stdout, stderr).
pub fn swath_code(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_swath")).args(args).output().expect("run swath");
    (out.status.code(), String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned())
}

/// Decodes a PNG: (width, height, RGB bytes).
pub fn decode_png(path: &Path) -> (usize, usize, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).expect("open")));
    let mut reader = decoder.read_info().expect("png header");
    let mut rgb = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut rgb).expect("png data");
    rgb.truncate(info.buffer_size());
    (info.width as usize, info.height as usize, rgb)
}
/// The networked cell under test (paho-driven, on Mosquitto or the embedded broker).
pub mod cell;

/// Writes a belt z = 0 sampled every 0.25 mm as XYZ text (mm): a disc r = 30 mm, 20 mm high at
/// (0, 0) and a 20 × 40 mm block 12 mm high centred at (80, 0); with `nan_every` = Some(n)
/// every n-th point is NaN.
pub fn write_belt(path: &Path, nan_every: Option<usize>) {
    let mut text = String::new();
    let mut k = 0;
    for i in 0..600 {
        for j in 0..320 {
            let (x, y) = (-40.0 + 0.125 + 0.25 * f64::from(i), -40.0 + 0.125 + 0.25 * f64::from(j));
            let z = if x.hypot(y) < 30.0 {
                20.0
            } else if (x - 80.0).abs() < 10.0 && y.abs() < 20.0 {
                12.0
            } else {
                0.0
            };
            k += 1;
            if nan_every.is_some_and(|n| k % n == 0) {
                text += "nan nan nan\n";
            } else {
                text += &format!("{x} {y} {z}\n");
            }
        }
    }
    std::fs::write(path, text).expect("write the belt cloud");
}

/// An axis-aligned box from `lo` to `hi` (mm) as ASCII STL, 12 facets wound outward.
pub fn box_stl(lo: [f64; 3], hi: [f64; 3]) -> String {
    let v =
        |i: usize| [if i & 1 == 0 { lo[0] } else { hi[0] }, if i & 2 == 0 { lo[1] } else { hi[1] }, if i & 4 == 0 { lo[2] } else { hi[2] }];
    let faces = [
        [0, 2, 1],
        [1, 2, 3],
        [4, 5, 6],
        [5, 7, 6],
        [0, 1, 4],
        [1, 5, 4],
        [2, 6, 3],
        [3, 6, 7],
        [0, 4, 2],
        [2, 4, 6],
        [1, 3, 5],
        [3, 7, 5],
    ];
    let mut out = String::from("solid box\n");
    for f in faces {
        out.push_str(" facet normal 0 0 0\n  outer loop\n");
        for k in f {
            let p = v(k);
            out.push_str(&format!("   vertex {} {} {}\n", p[0], p[1], p[2]));
        }
        out.push_str("  endloop\n endfacet\n");
    }
    out + "endsolid box\n"
}
