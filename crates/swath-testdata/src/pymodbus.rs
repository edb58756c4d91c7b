//! The independent Modbus client: `tests/modbus/pymodbus_client.py` (pymodbus 3.x, no Swath
//! code), run by the Python named by `SWATH_PYTHON`, its one line of JSON parsed.
//!
//! ```no_run
//! let header = swath_testdata::pymodbus::run(&["read", "--port", "5020"]).expect("registers");
//! assert_eq!(header["version"], 1);
//! ```

use std::path::PathBuf;

use serde_json::Value;

use crate::python_client::PythonClient;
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
    let script = script();
    let client = PythonClient {
        script: &script,
        module: "pymodbus",
        pip_hint: PIP_HINT,
        purpose: "the Modbus tests read Swath's registers with pymodbus, an independent client",
    };
    client.run(args)
}
