//! Errors of the twin crate: bad meshes, unknown scenes, bad scene parameters.

/// Everything that can go wrong while building or querying the digital twin.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A mesh has no triangles, so nothing can be ray cast or measured against it.
    #[error("mesh '{name}' has no triangles ({vertices} vertices)")]
    EmptyMesh {
        /// Name of the mesh or scene.
        name: String,
        /// Number of vertices it has.
        vertices: usize,
    },
    /// A triangle refers to a vertex past the end of the vertex list.
    #[error(transparent)]
    BadTriangle(#[from] swath_mesh::BadTriangle),
    /// A vertex coordinate is NaN or infinite.
    #[error("vertex {vertex} has a non-finite coordinate {coordinate:?} mm")]
    NonFiniteVertex {
        /// Index of the vertex.
        vertex: usize,
        /// Its coordinates, mm.
        coordinate: [f32; 3],
    },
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
    /// A recorded scanner has handed out every profile it holds.
    #[error("the recording '{name}' has no more profiles (it held {profiles})")]
    Exhausted {
        /// Name of the recording.
        name: String,
        /// How many profiles it held.
        profiles: usize,
    },
}

/// Result with the twin [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
