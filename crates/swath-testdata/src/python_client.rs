//! Independent clients written in Python (a PyPI library each, no Swath code), run by the
//! Python named by `SWATH_PYTHON`; each prints one line of JSON.

use std::path::Path;
use std::process::Command;

use serde_json::Value;

use crate::SupportError;

/// One independent client: its script, the module it imports, and how to install it.
pub struct PythonClient<'a> {
    /// The script.
    pub script: &'a Path,
    /// The module the script imports (named in the error when it is missing).
    pub module: &'a str,
    /// The pip command that installs it.
    pub pip_hint: &'a str,
    /// What the tests use the client for (in the error when `SWATH_PYTHON` is unset).
    pub purpose: &'a str,
}

impl PythonClient<'_> {
    /// Runs the script with `args`; Ok(its JSON) when it exited 0.
    ///
    /// # Errors
    /// `SWATH_PYTHON` unset, the module missing, a non-zero exit (with what it printed) or output
    /// that is not one line of JSON.
    pub fn run(&self, args: &[&str]) -> Result<Value, SupportError> {
        let name = self.script.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let python = match std::env::var("SWATH_PYTHON") {
            Ok(p) if !p.is_empty() => p,
            _ => {
                return Err(SupportError::new(format!(
                    "SWATH_PYTHON is not set: {}; run ./scripts/test or set SWATH_PYTHON to a python with {} ({})",
                    self.purpose, self.module, self.pip_hint
                )))
            }
        };
        let out = Command::new(&python)
            .arg(self.script)
            .args(args)
            .output()
            .map_err(|e| SupportError::new(format!("cannot run {python}: {e}")))?;
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        if stderr.contains(&format!("No module named '{}'", self.module)) {
            return Err(SupportError::new(format!("{} is not installed in {python}: {}", self.module, self.pip_hint)));
        }
        if !out.status.success() {
            return Err(SupportError::new(format!(
                "{name} {} failed ({}): stdout: {stdout}; stderr: {stderr}",
                args.join(" "),
                out.status
            )));
        }
        serde_json::from_str(stdout.trim())
            .map_err(|e| SupportError::new(format!("{name} {} printed no JSON ({e}); stdout: {stdout}; stderr: {stderr}", args.join(" "))))
    }
}
