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
