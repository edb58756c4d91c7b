//! Errors of shape detection.

/// What can go wrong when detecting shapes.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A parameter out of its range.
    #[error("bad parameter {name} = {value}: {rule}")]
    BadParameter {
        /// Parameter name.
        name: &'static str,
        /// Its value as given.
        value: String,
        /// What it must satisfy.
        rule: &'static str,
    },
    /// Too few finite points to fit anything.
    #[error("the cloud has {finite} finite points; {model} needs at least {needed}")]
    TooFewPoints {
        /// Model asked for.
        model: &'static str,
        /// Finite points in the cloud.
        finite: usize,
        /// Points needed.
        needed: usize,
    },
    /// Normals could not be estimated.
    #[error("normals: {0}")]
    Normals(#[from] swath_filter::Error),
}

/// Result with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
