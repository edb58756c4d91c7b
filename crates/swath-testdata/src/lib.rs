//! # swath-testdata — test support only
//!
//! What the tests need from outside the repository, and one rule for when it is missing: the
//! test **fails** with the reason and the way to fix it — never a quiet `ok`, on a developer's
//! machine as in CI. `./scripts/test` sets both up.
//!
//! * the real captures beside the project root, `../shared/data/real/<name>/` ([`real_data`]);
//! * a Python with Open3D 0.20, the independent reader of the file-format checks, named by
//!   `SWATH_PYTHON` ([`open3d_python`]).

use std::path::PathBuf;

/// The workspace root (two levels above this crate).
fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `../shared/data/real/<name>` beside the project root.
///
/// # Panics
/// When the folder is missing: the test cannot run, and says why.
pub fn real_data(name: &str) -> PathBuf {
    let dir = workspace_root().join("../shared/data/real").join(name);
    assert!(
        dir.is_dir(),
        "shared real data {} is missing: this test reads a real capture from ../shared beside the project root (./scripts/test checks it)",
        dir.display()
    );
    dir
}

/// The Python named by `SWATH_PYTHON` (one with `open3d==0.20.0`).
///
/// # Panics
/// When `SWATH_PYTHON` is unset or empty: the independent Open3D check cannot run, and says why.
pub fn open3d_python() -> String {
    match std::env::var("SWATH_PYTHON") {
        Ok(p) if !p.is_empty() => p,
        _ => panic!(
            "SWATH_PYTHON is not set: this test has Open3D 0.20 read what Swath writes; run ./scripts/test (it creates the venv) \
             or set SWATH_PYTHON to a python with open3d==0.20.0"
        ),
    }
}
