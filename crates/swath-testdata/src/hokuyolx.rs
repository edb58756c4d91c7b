//! The independent SCIP 2.0 client: `tests/hokuyo/hokuyolx_client.py` (hokuyolx from PyPI, no
//! Swath code), run by the Python named by `SWATH_PYTHON`, its one line of JSON parsed.

use std::path::PathBuf;

use serde_json::Value;

use crate::python_client::PythonClient;
use crate::SupportError;

/// The pip command that installs the client's dependency.
pub const PIP_HINT: &str = "$SWATH_PYTHON -m pip install hokuyolx==0.9.0 (./scripts/test installs it)";

/// `tests/hokuyo/hokuyolx_client.py` in the workspace.
pub fn script() -> PathBuf {
    crate::workspace_root().join("tests/hokuyo/hokuyolx_client.py")
}

/// Runs the script with `args`; Ok(its JSON) when it exited 0.
///
/// # Errors
/// `SWATH_PYTHON` unset, hokuyolx missing, a non-zero exit (with what it printed) or output that
/// is not one line of JSON.
pub fn run(args: &[&str]) -> Result<Value, SupportError> {
    let script = script();
    let client = PythonClient {
        script: &script,
        module: "hokuyolx",
        pip_hint: PIP_HINT,
        purpose: "the Hokuyo tests read the fake with hokuyolx, an independent SCIP 2.0 client",
    };
    client.run(args)
}
