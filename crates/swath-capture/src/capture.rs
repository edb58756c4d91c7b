//! The capture: profiles and pose samples pushed as they arrive.

use std::borrow::Borrow;
use std::collections::VecDeque;
use std::path::PathBuf;

use swath_acquire::AcquireConfig;
use swath_cell::CellConfig;
use swath_cloud::Profile;
use swath_geom::PoseBufferConfig;

use crate::config::CaptureConfig;
use crate::error::{CaptureError, Result};
use crate::poses::{trim, PoseSample, PoseStore};
use crate::store::ProfileStore;

/// A capture of the networked cell (see the crate docs): raw profiles (memory, then a spill
/// file) and the robot's pose samples (sorted by pose time), posed only at export.
#[derive(Debug)]
pub struct Capture {
    pub(crate) config: CaptureConfig,
    pub(crate) cell_toml: String,
    pub(crate) acquire: AcquireConfig,
    pub(crate) store: ProfileStore,
    pub(crate) poses: PoseStore,
    /// Stamp of every profile held, arrival order, ns.
    pub(crate) stamps: Vec<i64>,
    pub(crate) valid_points: u64,
    pub(crate) profile_seq_gaps: usize,
    last_seq: Option<u64>,
    pub(crate) refused: u64,
    pub(crate) recent_profiles: VecDeque<i64>,
}

/// The acquisition settings `swath build` derives from a session's cell TOML (no overrides):
/// the cell's frames and δ, the default pose-buffer limits, sensor positions on. The capture
/// poses its export with exactly these, so the export and the rebuilt session agree bit for bit.
pub fn build_config(cell_toml: &str) -> Result<AcquireConfig> {
    let cell = if cell_toml.trim().is_empty() { CellConfig::default() } else { CellConfig::from_toml_str(cell_toml, "capture cell")? };
    Ok(AcquireConfig { pose_buffer: PoseBufferConfig::default(), with_sensor_position: true, ..AcquireConfig::from_cell(&cell) })
}

impl Capture {
    /// An empty capture. The cell is kept as TOML (what a recorded session holds) and posing
    /// uses the cell read back from it.
    ///
    /// # Errors
    /// A cell that cannot be written as TOML or read back.
    pub fn new(config: CaptureConfig) -> Result<Self> {
        let cell_toml = config.cell.to_toml_string()?;
        let acquire = build_config(&cell_toml)?;
        let store = ProfileStore::new(config.spill_dir.clone(), config.memory_limit_bytes, config.disk_cap_bytes);
        Ok(Self {
            config,
            cell_toml,
            acquire,
            store,
            poses: PoseStore::default(),
            stamps: Vec::new(),
            valid_points: 0,
            profile_seq_gaps: 0,
            last_seq: None,
            refused: 0,
            recent_profiles: VecDeque::new(),
        })
    }

    /// The configuration in force.
    pub fn config(&self) -> &CaptureConfig {
        &self.config
    }

    /// The cell configuration as TOML (what [`Capture::record`] stores).
    pub fn cell_toml(&self) -> &str {
        &self.cell_toml
    }

    /// The acquisition settings the export poses with (see [`build_config`]).
    pub fn acquire_config(&self) -> &AcquireConfig {
        &self.acquire
    }

    /// Adds a robot state. Samples may arrive late and out of order (after a reconnect): each
    /// goes to its place by pose time (source time, or arrival − latency, per
    /// [`PoseTime`](crate::PoseTime)); repeats (same seq or same pose time) are counted and
    /// ignored.
    ///
    /// # Errors
    /// [`CaptureError::BadPose`] for a NaN or infinite pose (not added).
    pub fn push_pose(&mut self, sample: PoseSample) -> Result<()> {
        self.poses.insert(&sample, self.config.time, self.config.fallback_latency_ns, self.config.rate_window_nanos)
    }

    /// Adds a raw profile (stamp = exposure, Unix-epoch ns), by value or by reference. Cheap:
    /// its samples are copied into the store's buffer, no allocation per sample.
    ///
    /// # Errors
    /// [`CaptureError::BadProfile`] when it does not match the capture's first profile;
    /// [`CaptureError::DiskCapReached`] once spilling would exceed the disk cap (from then on
    /// every push is refused and counted as dropped; what was captured stays exportable);
    /// [`CaptureError::Spill`] when the spill file cannot be written (the capture stops too).
    pub fn push_profile(&mut self, profile: impl Borrow<Profile>) -> Result<()> {
        let profile = profile.borrow();
        if let Err(e) = self.store.push(profile) {
            if !matches!(e, CaptureError::BadProfile(_)) {
                self.refused += 1;
            }
            return Err(e);
        }
        self.stamps.push(profile.stamp_nanos);
        self.valid_points += profile.valid_count() as u64;
        if self.last_seq.is_some_and(|s| s.checked_add(1) != Some(profile.seq)) {
            self.profile_seq_gaps += 1;
        }
        self.last_seq = Some(profile.seq);
        self.recent_profiles.push_back(profile.stamp_nanos);
        trim(&mut self.recent_profiles, self.config.rate_window_nanos);
        Ok(())
    }

    /// Profiles held.
    pub fn len(&self) -> usize {
        self.store.len()
    }

    /// True when no profile is held.
    pub fn is_empty(&self) -> bool {
        self.store.len() == 0
    }

    /// Pose samples held (duplicates not counted).
    pub fn pose_count(&self) -> usize {
        self.poses.poses.len()
    }

    /// True once the disk cap (or a failed spill write) stopped the capture.
    pub fn stopped(&self) -> bool {
        self.store.stopped()
    }

    /// The spill file, once the capture has spilled.
    pub fn spill_path(&self) -> Option<PathBuf> {
        self.store.spill_path()
    }

    /// Profiles `start..end` (arrival order), from memory and the spill file.
    ///
    /// # Errors
    /// Reading the spill file failed.
    pub fn profiles(&self, start: usize, end: usize) -> Result<Vec<Profile>> {
        self.store.read(start, end)
    }

    /// The pose stream held: `(pose time ns, base_from_tcp)`, sorted by time.
    pub fn poses(&self) -> &[(i64, swath_geom::Iso3)] {
        &self.poses.poses
    }

    /// Forgets everything captured (the spill file is deleted); the configuration stays.
    pub fn clear(&mut self) {
        let config = self.config.clone();
        self.store = ProfileStore::new(config.spill_dir.clone(), config.memory_limit_bytes, config.disk_cap_bytes);
        self.poses = PoseStore::default();
        self.stamps = Vec::new();
        self.valid_points = 0;
        self.profile_seq_gaps = 0;
        self.last_seq = None;
        self.refused = 0;
        self.recent_profiles.clear();
    }
}
