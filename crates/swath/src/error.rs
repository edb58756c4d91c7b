//! Errors of the pipelines: the stage that failed and its own error.

/// A pipeline stage failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The digital twin (scene, sensor or motion) refused.
    #[error("simulation: {0}")]
    Twin(#[from] swath_twin::Error),
    /// Acquisition (pose sync, mapping) refused.
    #[error("acquisition: {0}")]
    Acquire(#[from] swath_acquire::Error),
    /// Reading or writing a file failed.
    #[error(transparent)]
    Io(#[from] swath_io::Error),
    /// A job parameter is out of range.
    #[error("{0}")]
    BadJob(String),
}

/// Result with the pipeline [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
