//! Errors of deviation analysis.

/// Why a deviation could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The tolerance is not a positive finite number of millimetres.
    #[error("tolerance = {tolerance_mm} mm: must be finite and > 0")]
    BadTolerance {
        /// The value given, mm.
        tolerance_mm: f64,
    },
    /// No point had a finite distance to the reference.
    #[error("no finite point to measure ({points} points in all)")]
    NoPoints {
        /// Points given, finite or not.
        points: usize,
    },
    /// A distance list and a cloud differ in length.
    #[error("{distances} distances for {points} points")]
    LengthMismatch {
        /// Distances given.
        distances: usize,
        /// Points in the cloud.
        points: usize,
    },
}

/// Result with the deviation [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
