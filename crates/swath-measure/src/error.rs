//! Errors of part measurement.

/// What can go wrong measuring a part.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum Error {
    /// The cloud cannot be measured (empty, all NaN, too few points …).
    #[error("bad cloud: {0}")]
    BadCloud(String),
    /// A parameter is out of range.
    #[error("bad parameter: {0}")]
    BadParameter(String),
    /// No part rises above the threshold.
    #[error("no part: {0}")]
    NoPart(String),
}

/// Result with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
