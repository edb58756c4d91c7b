//! What the scanner device needs of a capture store: the seam between the device's command
//! logic and swath-capture's `Capture` (implemented for it in `capture_store.rs`; the unit
//! tests use a plain in-memory store).

use std::path::{Path, PathBuf};

use serde::Serialize;
use swath_cloud::{PointCloud, Profile};
use swath_geom::Iso3;

/// One robot state as it reached the device, and a file format of `ExportPointCloud`: the
/// capture store's own types.
pub use swath_capture::{ExportFormat, PoseSample};

/// What an export wrote.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExportSummary {
    /// The files written.
    pub files: Vec<PathBuf>,
    /// Profiles in the cloud (rows), posed or not.
    pub profiles: u64,
    /// Profiles without a robot pose at their time (kept, flagged, no points).
    pub unposed_profiles: u64,
    /// Robot states missing by their `seq` numbers.
    pub seq_gaps: u64,
    /// Valid points in the cloud.
    pub points: u64,
}

/// The store's counters, for the device state.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct StoreStats {
    /// Profiles held.
    pub profiles: u64,
    /// Valid points held.
    pub points: u64,
    /// Robot states held.
    pub poses: u64,
    /// Profiles whose time falls in a gap of the pose stream (too long to interpolate across).
    pub interpolation_gaps: u64,
    /// Robot states missing by their `seq` numbers.
    pub seq_gaps: u64,
    /// Profiles without a robot pose at their time.
    pub unposed_profiles: u64,
    /// Bytes of raw profiles in memory.
    pub bytes_in_memory: u64,
    /// Bytes of raw profiles spilled to disk.
    pub bytes_on_disk: u64,
}

/// Why the store refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StoreError {
    /// The spill directory reached its cap; the capture stops, what it holds is kept.
    #[error("disk cap reached: {0}")]
    DiskCap(String),
    /// Anything else (writing files, the spill directory).
    #[error("{0}")]
    Failed(String),
}

/// A capture store as the scanner device drives it.
pub trait Store {
    /// Adds a robot state (out-of-order arrivals are placed by time).
    fn push_pose(&mut self, pose: &PoseSample) -> Result<(), StoreError>;
    /// Adds a profile of the capture.
    fn push_profile(&mut self, profile: Profile) -> Result<(), StoreError>;
    /// The counters.
    fn stats(&self) -> StoreStats;
    /// Writes the capture's cloud (world frame, mm) in the given formats into `dir`.
    fn export(&mut self, dir: &Path, formats: &[ExportFormat]) -> Result<ExportSummary, StoreError>;
    /// Writes the capture as an MCAP session that `swath build` rebuilds into the export.
    fn record(&mut self, path: &Path) -> Result<(), StoreError>;
    /// Forgets the capture.
    fn clear(&mut self);
    /// One profile mapped with one pose (`base_from_tcp`) into world points (mm).
    fn single_line(&self, profile: &Profile, base_from_tcp: &Iso3) -> Result<Vec<[f32; 3]>, StoreError>;
    /// The capture posed in the world frame (mm) exactly as `export` poses it, with each
    /// point's sensor position, reduced chunk by chunk to `voxel_mm` voxels (centroids, mean
    /// sensor positions) so a large capture is never held whole: what `DetectEdge` analyses.
    fn voxelled_cloud(&self, voxel_mm: f64) -> Result<PointCloud, StoreError>;
}
