//! Errors of the acquisition crate. Messages carry the values and units; paths go last.

/// Everything that can go wrong building a cloud or reading / writing a session.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// Inputs that do not fit together (lengths, non-finite values, zero vectors).
    #[error("bad input: {0}")]
    BadInput(String),
    /// Profile or cloud data is inconsistent.
    #[error(transparent)]
    Cloud(#[from] swath_cloud::Error),
    /// A pose could not be converted or queried.
    #[error(transparent)]
    Geom(#[from] swath_geom::Error),
    /// The MCAP container is damaged or truncated.
    #[error("MCAP session {source_name}: {message}")]
    Mcap {
        /// What the MCAP reader or writer said.
        message: String,
        /// File path or other name of the input.
        source_name: String,
    },
    /// A session message is missing or does not match its schema.
    #[error("session {source_name}: {message}")]
    Session {
        /// What is wrong, with the topic and index.
        message: String,
        /// File path or other name of the input.
        source_name: String,
    },
    /// The operating system refused.
    #[error("cannot {action} {path}: {source}")]
    Io {
        /// "read" or "write".
        action: &'static str,
        /// The path.
        path: String,
        /// The OS error.
        source: std::io::Error,
    },
}

/// Result with the acquisition [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
