//! # swath-testdata — test support only
//!
//! What the tests need from outside the repository, and one rule for when it is missing: the
//! test **fails** with the reason and the way to fix it — never a quiet `ok`, on a developer's
//! machine as in CI. `./scripts/test` sets both up.
//!
//! * the real captures beside the project root, `../shared/data/real/<name>/` ([`real_data`]);
//! * a Python with Open3D 0.20, the independent reader of the file-format checks, named by
//!   `SWATH_PYTHON` ([`open3d_python`]);
//! * the networked cell's test infrastructure: a real Mosquitto broker per test ([`mosquitto`]:
//!   ACL, passwords, TLS with a throw-away CA from [`tls`], restart on the same port) and an
//!   independent MQTT client, paho-mqtt 2.x in the same Python ([`paho`]); a whole cell —
//!   `swath serve` + `swath robot-sim` in the background on one broker ([`cell`]); a TCP proxy a
//!   test can cut to drop one client's connection ([`proxy`]);
//! * the independent Modbus client, pymodbus 3.x in the same Python ([`pymodbus`]).

use std::path::PathBuf;

pub mod background;
pub mod cell;
pub mod hokuyolx;
pub mod mosquitto;
pub mod paho;
pub mod proxy;
pub mod pymodbus;
pub mod python_client;
pub mod tls;

pub use mosquitto::{Mosquitto, MosquittoConfig, MosquittoTls};
pub use paho::Paho;
pub use tls::TestCa;

/// Why test infrastructure could not be set up or used: a missing program (with the command that
/// installs it), a broker that would not start (with its log), a client that failed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SupportError(String);

impl SupportError {
    /// An error with this message.
    pub fn new(message: impl Into<String>) -> SupportError {
        SupportError(message.into())
    }

    /// The message.
    pub fn message(&self) -> &str {
        &self.0
    }
}

impl std::fmt::Display for SupportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SupportError {}

/// The workspace root (two levels above this crate).
pub fn workspace_root() -> PathBuf {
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
