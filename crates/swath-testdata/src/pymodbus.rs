//! The independent Modbus client: `tests/modbus/pymodbus_client.py` (pymodbus 3.x, no Swath
//! code), run by the Python named by `SWATH_PYTHON`, its one line of JSON parsed.
//!
//! ```no_run
//! let header = swath_testdata::pymodbus::run(&["read", "--port", "5020"]).expect("registers");
//! assert_eq!(header["version"], 1);
//! ```

use std::path::PathBuf;
use std::process::Command;

use serde_json::Value;

use crate::SupportError;

/// The pip command that installs the client's one dependency.
pub const PIP_HINT: &str = "$SWATH_PYTHON -m pip install pymodbus==3.16.1 (./scripts/test installs it)";

/// `tests/modbus/pymodbus_client.py` in the workspace.
pub fn script() -> PathBuf {
    crate::workspace_root().join("tests/modbus/pymodbus_client.py")
}

/// Runs the script with `args`; Ok(its JSON) when it exited 0.
///
/// # Errors
/// `SWATH_PYTHON` unset, pymodbus missing, a non-zero exit (with what it printed) or output that
/// is not one line of JSON.
pub fn run(args: &[&str]) -> Result<Value, SupportError> {
    let python = match std::env::var("SWATH_PYTHON") {
        Ok(p) if !p.is_empty() => p,
        _ => {
            return Err(SupportError::new(format!(
                "SWATH_PYTHON is not set: the Modbus tests read Swath's registers with pymodbus, an independent client; run \
                 ./scripts/test or set SWATH_PYTHON to a python with pymodbus 3.x ({PIP_HINT})"
            )))
        }
    };
    let out =
        Command::new(&python).arg(script()).args(args).output().map_err(|e| SupportError::new(format!("cannot run {python}: {e}")))?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    if stderr.contains("No module named 'pymodbus'") {
        return Err(SupportError::new(format!("pymodbus is not installed in {python}: {PIP_HINT}")));
    }
    if !out.status.success() {
        return Err(SupportError::new(format!(
            "pymodbus_client.py {} failed ({}): stdout: {stdout}; stderr: {stderr}",
            args.join(" "),
            out.status
        )));
    }
    serde_json::from_str(stdout.trim()).map_err(|e| {
        SupportError::new(format!("pymodbus_client.py {} printed no JSON ({e}); stdout: {stdout}; stderr: {stderr}", args.join(" ")))
    })
}
