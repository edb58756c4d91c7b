//! The capture as an MCAP session that `swath build` rebuilds into the exported cloud.

use std::path::Path;

use swath_acquire::session::{write_session, Session, SessionMeta};

use crate::capture::Capture;
use crate::error::{CaptureError, Result};

impl Capture {
    /// The capture as a session: its cell TOML (frames and δ), every profile in arrival order
    /// with its own stamp and seq, and the pose stream at pose time (source time, or arrival −
    /// latency) as `swath build` consumes it. Building it (`swath build S.mcap --organised`)
    /// gives the cloud [`Capture::export`] writes, bit for bit. Loads every profile (a spilled
    /// capture too) into memory.
    ///
    /// # Errors
    /// [`CaptureError::Empty`]; reading the spill file.
    pub fn to_session(&self, name: &str) -> Result<Session> {
        if self.is_empty() {
            return Err(CaptureError::Empty);
        }
        Ok(Session {
            cell_toml: self.cell_toml.clone(),
            profiles: self.store.read(0, self.len())?,
            poses: self.poses.poses.clone(),
            pose_values: Vec::new(),
            truth: None,
            meta: SessionMeta {
                name: name.to_string(),
                created: String::new(),
                robot_convention: None,
                notes: format!("recorded by swath-capture: pose time {:?}", self.config.time),
            },
        })
    }

    /// Writes [`Capture::to_session`] to `path` (MCAP).
    ///
    /// # Errors
    /// As `to_session`; writing the file.
    pub fn record(&self, path: &Path) -> Result<()> {
        let name = path.file_stem().map_or_else(|| "capture".to_string(), |s| s.to_string_lossy().into_owned());
        write_session(path, &self.to_session(&name)?)?;
        Ok(())
    }
}
