//! Errors of the filters: bad parameters, empty clouds, missing attributes.

/// Result with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// Why a filter or feature could not be computed.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The cloud has no point with finite coordinates.
    #[error("{stage}: the cloud has no finite points ({total} points, all NaN or none)")]
    EmptyCloud {
        /// The operation that needed points.
        stage: &'static str,
        /// Number of points in the cloud, valid or not.
        total: usize,
    },
    /// A parameter outside its allowed range.
    #[error("{name} = {value}: {rule}")]
    InvalidParameter {
        /// Parameter name as the caller knows it (e.g. `voxel size`).
        name: &'static str,
        /// The value given, as text.
        value: String,
        /// What it must be.
        rule: &'static str,
    },
    /// The cloud lacks an attribute the operation needs.
    #[error("{stage}: the cloud has no {attribute}; {hint}")]
    MissingAttribute {
        /// The operation.
        stage: &'static str,
        /// The missing attribute.
        attribute: &'static str,
        /// What the caller can do.
        hint: &'static str,
    },
    /// The voxel grid would have more cells than a 64-bit key can number.
    #[error("voxel size {size} mm is too small for a cloud {extent_mm:?} mm across: the grid would need more than 2^64 cells")]
    GridTooLarge {
        /// Voxel edge, mm.
        size: f64,
        /// Extent of the finite points along x, y, z, mm.
        extent_mm: [f64; 3],
    },
    /// The cloud's columns disagree in length (from `PointCloud::validate`).
    #[error(transparent)]
    Cloud(#[from] swath_cloud::Error),
    /// The k-d tree could not be built.
    #[error("k-d tree: {0}")]
    Tree(String),
}

/// Checks a strictly positive, finite parameter.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter { name, value: value.to_string(), rule: "must be a finite number > 0" })
    }
}
