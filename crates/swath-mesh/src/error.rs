//! Errors of the mesh queries: a mesh the BVH cannot be built over.

use crate::BadTriangle;

/// Why a [`crate::Raycaster`] could not be built over a mesh.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A mesh has no triangles, so nothing can be ray cast or measured against it.
    #[error("mesh '{name}' has no triangles ({vertices} vertices)")]
    EmptyMesh {
        /// Name of the mesh (or of the scene it belongs to).
        name: String,
        /// Number of vertices it has.
        vertices: usize,
    },
    /// A triangle refers to a vertex past the end of the vertex list.
    #[error(transparent)]
    BadTriangle(#[from] BadTriangle),
    /// A vertex coordinate is NaN or infinite.
    #[error("vertex {vertex} has a non-finite coordinate {coordinate:?} mm")]
    NonFiniteVertex {
        /// Index of the vertex.
        vertex: usize,
        /// Its coordinates, mm.
        coordinate: [f32; 3],
    },
}

/// Result with the mesh [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
