//! # swath-mesh — triangle meshes and the queries on them
//!
//! [`TriMesh`]: vertices (f32, mm) and triangles as vertex-index triples, counter-clockwise
//! seen from outside (so the right-hand normal points out). Readers, writers, the twin's
//! scenes and later reconstruction all share this one type.
//!
//! [`Raycaster`] is our own exact f64 BVH over a mesh ([`bvh`]; parry3d's f32 ray test leaves
//! holes on shared edges): watertight ray casting and occlusion ([`raycast`]), closest points
//! ([`closest`]), the triangles near a box ([`overlap`], a collision check's broad phase), signed distances by angle-weighted pseudo-normals ([`signed`]) and parallel point-to-surface distances with their statistics ([`distance`]).
//! [`topology`] counts boundary, non-manifold and misoriented edges (manifold / orientation checks).
//! [`creases`] finds the crease and boundary edges and measures the distance of points to them.
//! Registration to CAD, deviation, analysis, planning and the twin's simulated sensors query
//! meshes through it. Every coordinate is in the mesh's own frame, mm.

pub mod bvh;
pub mod closest;
pub mod creases;
pub mod distance;
pub mod error;
pub mod overlap;
mod primitives;
pub use primitives::closest_on_triangle;
pub mod raycast;
pub mod signed;
mod split_clip;
#[cfg(test)]
mod test_meshes;
pub mod topology;
mod trimesh;

pub use bvh::Raycaster;
pub use closest::Closest;
pub use creases::{crease_edges, Creases};
pub use distance::{distances_to_mesh, distances_to_surface, stats, DistanceStats};
pub use error::{Error, Result};
pub use raycast::Hit;
pub use signed::{signed_distances_to_mesh, SignedClosest, SignedMesh};
pub use topology::{topology, Topology};
pub use trimesh::{BadTriangle, TriMesh};
