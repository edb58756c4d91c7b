//! A background process owned by a test (`swath serve`, `swath robot-sim`): its stdout and stderr
//! go to a log file the failure messages quote, and it is killed when dropped.

use std::ffi::OsString;
use std::fs;
use std::path::PathBuf;
use std::process::{Child, Command, ExitStatus, Stdio};

use crate::SupportError;

/// A child process killed (SIGKILL) on drop.
#[derive(Debug)]
pub struct Background {
    name: String,
    child: Option<Child>,
    log: PathBuf,
    _dir: tempfile::TempDir,
}

impl Background {
    /// Starts `argv[0] argv[1..]` with stdin closed and its output in a log file; `name` labels it
    /// in messages.
    ///
    /// # Errors
    /// An empty `argv`, or a program that cannot be started.
    pub fn spawn<S: Into<OsString> + Clone>(name: &str, argv: &[S]) -> Result<Background, SupportError> {
        let argv: Vec<OsString> = argv.iter().cloned().map(Into::into).collect();
        let (program, args) = argv.split_first().ok_or_else(|| SupportError::new(format!("{name}: no program to run")))?;
        let dir =
            tempfile::Builder::new().prefix("swath-bg-").tempdir().map_err(|e| SupportError::new(format!("{name}: no temp dir: {e}")))?;
        let log = dir.path().join(format!("{}.log", name.replace('/', "_")));
        let out = fs::File::create(&log).map_err(|e| SupportError::new(format!("{name}: cannot create its log: {e}")))?;
        let err = out.try_clone().map_err(|e| SupportError::new(format!("{name}: cannot share its log: {e}")))?;
        let child = Command::new(program)
            .args(args)
            .stdin(Stdio::null())
            .stdout(out)
            .stderr(err)
            .spawn()
            .map_err(|e| SupportError::new(format!("{name}: cannot start {}: {e}", PathBuf::from(program).display())))?;
        Ok(Background { name: name.to_string(), child: Some(child), log, _dir: dir })
    }

    /// The label given at spawn.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The process id, while it runs.
    pub fn id(&self) -> Option<u32> {
        self.child.as_ref().map(Child::id)
    }

    /// What it printed so far (stdout and stderr, interleaved).
    pub fn log(&self) -> String {
        fs::read_to_string(&self.log).unwrap_or_default()
    }

    /// `None` while it runs, else how it ended.
    pub fn exited(&mut self) -> Option<ExitStatus> {
        self.child.as_mut().and_then(|c| c.try_wait().ok().flatten())
    }

    /// Kills it (SIGKILL) and reaps it; the log stays readable.
    pub fn kill(&mut self) {
        if let Some(mut child) = self.child.take() {
            let _ = child.kill();
            let _ = child.wait();
        }
    }

    /// Its log headed by its name and state, for failure messages.
    pub fn report(&mut self) -> String {
        let state = match self.exited() {
            Some(status) => format!("exited: {status}"),
            None if self.child.is_some() => "running".to_string(),
            None => "killed".to_string(),
        };
        format!("--- {} ({state}) ---\n{}", self.name, self.log())
    }
}

impl Drop for Background {
    fn drop(&mut self) {
        self.kill();
    }
}
