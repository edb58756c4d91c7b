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
