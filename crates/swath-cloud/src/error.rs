//! Errors of the cloud crate.

/// Inconsistent cloud or profile data.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An attribute column has a different length than the positions.
    #[error("attribute '{attribute}' has {got} values but the cloud has {expected} points")]
    AttributeLength {
        /// Attribute name.
        attribute: String,
        /// Number of points.
        expected: usize,
        /// Number of values in the column.
        got: usize,
    },
    /// An organised grid does not match the number of points.
    #[error("organised grid {rows}×{cols} does not match {points} points")]
    GridMismatch {
        /// Rows.
        rows: usize,
        /// Columns.
        cols: usize,
        /// Points held.
        points: usize,
    },
    /// A profile's columns have different lengths.
    #[error("profile {seq}: {what}")]
    BadProfile {
        /// Sequence number of the profile.
        seq: u64,
        /// What is wrong.
        what: String,
    },
    /// Profiles of different widths cannot form one organised cloud.
    #[error("profile {seq} has {got} samples, expected {expected} like the first profile")]
    RaggedProfiles {
        /// Sequence number of the offending profile.
        seq: u64,
        /// Samples expected.
        expected: usize,
        /// Samples found.
        got: usize,
    },
}

/// Result with the cloud [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
