//! Errors of the jobs: the stage that failed and its own error.

/// A job's stage failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The digital twin (scene, sensor or motion) refused.
    #[error("simulation: {0}")]
    Twin(#[from] swath_twin::Error),
    /// Acquisition (pose sync, mapping) refused.
    #[error("acquisition: {0}")]
    Acquire(#[from] swath_acquire::Error),
    /// A calibration refused its input or did not converge.
    #[error("calibration: {0}")]
    Calib(#[from] swath_calib::Error),
    /// Filtering (voxel downsampling, normals) refused its input.
    #[error("filter: {0}")]
    Filter(#[from] swath_filter::Error),
    /// Registration refused its input.
    #[error("registration: {0}")]
    Register(#[from] swath_register::Error),
    /// Surface reconstruction (fusion, smoothing) refused its input.
    #[error("meshing: {0}")]
    Reconstruct(#[from] swath_reconstruct::Error),
    /// The deviation from a reference refused its input.
    #[error("deviation: {0}")]
    Deviation(#[from] swath_deviation::Error),
    /// Seam detection refused its input or options.
    #[error(transparent)]
    Seams(#[from] swath_seams::Error),
    /// A mesh query (the reference's signed distances) refused its mesh.
    #[error("mesh: {0}")]
    Mesh(#[from] swath_mesh::Error),
    /// Reading or writing a file failed.
    #[error(transparent)]
    Io(#[from] swath_io::Error),
    /// Reading or writing a file outside the formats of swath-io (e.g. joining PLY files).
    #[error("cannot {action} {path}: {reason}")]
    File {
        /// What was being done ("read", "write", "create").
        action: &'static str,
        /// The file.
        path: String,
        /// The operating system's error (shown once, in the message; not a `source`, so
        /// error chains do not print it twice).
        reason: std::io::Error,
    },
    /// A job parameter is out of range.
    #[error("{0}")]
    BadJob(String),
}

/// Result with the jobs' [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
