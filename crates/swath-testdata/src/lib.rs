//! # swath-testdata — test support only
//!
//! The real captures live beside the project root in `../shared/data/real/<name>/` (each with a
//! README of its format and provenance). Tests find them through [`real_data`]: when a folder is
//! missing, a test run on a developer's machine says so clearly and skips; under CI (env `CI`
//! set) a missing folder is a failure, so CI can never pass by skipping.

use std::path::PathBuf;

/// The workspace root (two levels above this crate).
fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `../shared/data/real/<name>` beside the project root, or `None` after printing
/// `SKIPPED: …` when it is missing.
///
/// # Panics
/// When the folder is missing and the environment variable `CI` is set.
pub fn real_data(name: &str) -> Option<PathBuf> {
    let dir = workspace_root().join("../shared/data/real").join(name);
    if dir.is_dir() {
        return Some(dir);
    }
    assert!(std::env::var_os("CI").is_none(), "shared real data {} is missing, and CI is set", dir.display());
    eprintln!("SKIPPED: shared real data {} is missing (expected ../shared beside the project root)", dir.display());
    None
}
