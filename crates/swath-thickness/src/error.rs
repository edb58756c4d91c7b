//! Errors of the thickness gauge.

/// What can go wrong measuring a thickness.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum Error {
    /// The record cannot be used (too short, non-uniform time base, empty traces …).
    #[error("bad A-scan record: {0}")]
    BadRecord(String),
    /// A parameter is out of range (non-positive speed, unknown reference trace …).
    #[error("bad parameter: {0}")]
    BadParameter(String),
    /// Fewer than two back-wall echoes were found in a trace.
    #[error("trace {trace}: {reason}")]
    NoEchoes {
        /// The trace's name.
        trace: String,
        /// What was missing.
        reason: String,
    },
}

/// Result with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
