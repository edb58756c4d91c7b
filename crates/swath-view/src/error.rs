//! Errors of the viewer: files that cannot be read or understood, and the server's own.

use std::path::PathBuf;

/// What went wrong, worded for the person who ran `swath view`.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A cloud or mesh file swath-io could not read.
    #[error("{0}")]
    Io(#[from] swath_io::Error),
    /// A file the viewer cannot show, and why.
    #[error("{path}: {reason}")]
    Unusable {
        /// The file.
        path: PathBuf,
        /// Why it cannot be shown.
        reason: String,
    },
    /// The level-of-detail cache could not be written or read.
    #[error("level-of-detail cache {path}: {source}")]
    Cache {
        /// The cache file or folder.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The server could not start (e.g. the port is taken).
    #[error("serving on {addr}: {source}")]
    Serve {
        /// The address asked for.
        addr: String,
        /// The I/O error.
        source: std::io::Error,
    },
}

impl Error {
    /// An [`Error::Unusable`] for `path`.
    pub fn unusable(path: &std::path::Path, reason: impl Into<String>) -> Self {
        Error::Unusable { path: path.to_path_buf(), reason: reason.into() }
    }
}

/// Result with the viewer's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
