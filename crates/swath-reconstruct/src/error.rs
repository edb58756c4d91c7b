//! Errors of surface reconstruction: clouds without what the method needs, bad parameters.

/// Why a surface could not be built or smoothed.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// The cloud has no points at all.
    #[error("the cloud is empty")]
    EmptyCloud,
    /// Every point is NaN / infinite.
    #[error("none of the cloud's {points} points is finite")]
    NoValidPoints {
        /// Points in the cloud.
        points: usize,
    },
    /// An unorganised cloud without `row` / `col` columns cannot be meshed in profile order.
    #[error(
        "the cloud is not organised and has no row/col attributes, so its profile order is unknown \
         (grid meshing needs one sweep as the profiler wrote it, or its points with row and col)"
    )]
    NoGrid,
    /// Two points claim the same grid cell (e.g. several sweeps merged into one file).
    #[error("points {first} and {second} both sit at row {row}, col {col}: mesh one sweep at a time")]
    DuplicateCell {
        /// Row of the cell.
        row: u32,
        /// Column of the cell.
        col: u32,
        /// Index of the first point there.
        first: usize,
        /// Index of the second point there.
        second: usize,
    },
    /// A cloud has no sensor positions, so its rays are unknown.
    #[error(
        "cloud {cloud} has no sensor positions (sensor_x/y/z), so its rays are unknown: \
         give a viewpoint (X,Y,Z mm) for its points, or use the sweep as the profiler wrote it"
    )]
    NoSensorPositions {
        /// Index of the cloud among the inputs.
        cloud: usize,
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
    /// The cloud's columns are inconsistent.
    #[error(transparent)]
    Cloud(#[from] swath_cloud::Error),
    /// The mesh refers to vertices it does not have.
    #[error(transparent)]
    Mesh(#[from] swath_mesh::BadTriangle),
}

/// Result with the reconstruction [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
