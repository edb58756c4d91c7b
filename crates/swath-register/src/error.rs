//! Errors of registration: clouds without what a method needs, bad parameters, and starts too
//! far off or overlaps too small to give a trustworthy pose.

/// Why a registration could not be computed, or was refused as untrustworthy.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A cloud has no finite point.
    #[error("the {which} cloud has no finite point")]
    EmptyCloud {
        /// Which cloud ("source", "target", "scan 3", …).
        which: String,
    },
    /// A parameter is outside its range.
    #[error("{what} = {value}: {why}")]
    BadParameter {
        /// Which parameter.
        what: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range.
        why: String,
    },
    /// Normals or features of a cloud could not be computed.
    #[error(transparent)]
    Filter(#[from] swath_filter::Error),
}

/// Result with the registration [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
