//! What can go wrong in a capture.

use std::path::PathBuf;

/// Errors of the capture store. None of them loses what was already captured.
#[derive(Debug, thiserror::Error)]
pub enum CaptureError {
    /// A pose sample with a NaN or infinite value (or a non-unit rotation); it was not added.
    #[error("bad pose sample: {0}")]
    BadPose(String),
    /// A profile that does not fit the capture (sample count or columns differ from the first
    /// profile, lengths disagree, no samples); it was not added.
    #[error("bad profile: {0}")]
    BadProfile(String),
    /// Spilling would exceed the disk cap: the capture has stopped taking profiles; everything
    /// held (`held` profiles) stays exportable. `cap` in bytes.
    #[error("disk cap of {cap} bytes reached: the capture stopped, {held} profiles are held and can be exported")]
    DiskCapReached {
        /// The configured cap, bytes.
        cap: u64,
        /// Profiles held (in memory and on disk).
        held: usize,
    },
    /// Reading or writing the spill file failed (writing stops the capture, like the cap).
    #[error("spill file {path}: {source}")]
    Spill {
        /// The spill file or directory.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// Nothing to export or record: the capture holds no profiles.
    #[error("the capture is empty: nothing to export (capture some profiles first)")]
    Empty,
    /// The export directory cannot be created or written.
    #[error("export directory {dir}: {source}")]
    ExportDir {
        /// The directory given.
        dir: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// An unknown export format name.
    #[error("unknown export format {0:?} (known: txt, pcd, ply, stl)")]
    UnknownFormat(String),
    /// The cell configuration cannot be used (it must survive a TOML round trip).
    #[error("cell configuration: {0}")]
    Cell(#[from] swath_cell::Error),
    /// Posing the profiles failed.
    #[error("posing profiles: {0}")]
    Acquire(#[from] swath_acquire::Error),
    /// Mapping profiles into the cloud failed.
    #[error("mapping profiles: {0}")]
    Cloud(#[from] swath_cloud::Error),
    /// Writing an export file failed.
    #[error("writing: {0}")]
    Write(#[from] swath_io::Error),
    /// Meshing the capture failed.
    #[error("meshing: {0}")]
    Mesh(#[from] swath_reconstruct::Error),
}

/// Result of the capture store.
pub type Result<T, E = CaptureError> = std::result::Result<T, E>;
