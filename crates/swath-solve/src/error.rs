//! Errors of the primitive fits.

/// What can go wrong in a primitive fit.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// Fewer points than the fit needs.
    #[error("{got} points, at least {needed} needed")]
    TooFewPoints {
        /// Points given.
        got: usize,
        /// Points needed.
        needed: usize,
    },
    /// No circle fits the points (e.g. all collinear).
    #[error("no circle fits its {points} points ({reason})")]
    NoCircle {
        /// Points given.
        points: usize,
        /// Why.
        reason: String,
    },
}

/// Result with the fit [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
