//! Errors of seam detection: bad options, clouds too small or without finite points.

/// Result with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// Why seams could not be detected.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An option outside its allowed range.
    #[error("seams: {name} = {value}: {rule}")]
    InvalidOption {
        /// Option name as the caller knows it (e.g. `voxel_mm`).
        name: &'static str,
        /// The value given, as text.
        value: String,
        /// What it must be.
        rule: &'static str,
    },
    /// Too few finite points to estimate surface variation.
    #[error("seams: the cloud has {finite} finite points of {total}; at least {needed} are needed")]
    TooFewPoints {
        /// Points with finite coordinates.
        finite: usize,
        /// All points.
        total: usize,
        /// The least this needs (the neighbourhood size).
        needed: usize,
    },
    /// Voxelling or per-point features failed.
    #[error(transparent)]
    Filter(#[from] swath_filter::Error),
}
