//! Errors of the obstacle pipeline.

/// What can go wrong when finding obstacles.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A parameter out of its range.
    #[error("bad parameter {name} = {value}: {rule}")]
    BadParameter {
        /// Parameter name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must satisfy.
        rule: &'static str,
    },
    /// The enclosing planes were not found.
    #[error("no block frame: {0}")]
    NoBlockFrame(String),
    /// Plane detection failed.
    #[error("planes: {0}")]
    Shapes(#[from] swath_shapes::Error),
}

/// Result with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
