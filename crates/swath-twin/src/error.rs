//! Errors of the twin crate: bad meshes, unknown scenes, bad scene parameters.

/// Everything that can go wrong while building or querying the digital twin.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A mesh the ray caster cannot be built over (empty, bad index, non-finite vertex).
    #[error(transparent)]
    Mesh(#[from] swath_mesh::Error),
    /// Inconsistent simulated scans or poses when mapping them into a cloud.
    #[error(transparent)]
    Cloud(#[from] swath_cloud::Error),
    /// A scene name that is not built in.
    #[error("unknown scene '{name}'; known scenes: {known}")]
    UnknownScene {
        /// The requested name.
        name: String,
        /// Comma-separated list of the built-in scene names.
        known: String,
    },
    /// A geometric parameter outside its valid range.
    #[error("invalid {what}: {value} ({why})")]
    BadParameter {
        /// Which parameter, with its unit.
        what: String,
        /// Its value.
        value: f64,
        /// The rule it breaks.
        why: String,
    },
}

/// Result with the twin [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
