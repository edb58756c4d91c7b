//! TSDF fusion along the known sensor rays: every sweep into one surface.
//!
//! * [`volume`] — the sparse volume: a hash map of 8³ blocks of samples (weighted signed
//!   distance and weight), only where rays came.
//! * [`integrate`] (crate-private) — each point updates the samples within ± the truncation
//!   distance along its ray from its sensor position (signed distance on the point's normal
//!   when the cloud has normals, else along the ray), rays binned by block and applied in
//!   parallel.
//! * [`extract`] (crate-private) — marching tetrahedra: welded, edge-manifold, consistently
//!   oriented (outward = toward the sensors), open only where no ray came; small fragments
//!   dropped ([`fragments`]).
//! * [`fuse_tsdf`] with [`TsdfOptions`] ties them together.
//!
//! Frames: the clouds and the mesh share one frame (the clouds' own, e.g. the robot base), mm.

mod extract;
pub mod fragments;
mod fuse;
mod integrate;
pub mod options;
pub mod volume;

pub use extract::MAX_SLOPE;
pub use fragments::drop_small_fragments;
pub use fuse::{fuse_tsdf, TsdfMesh};
pub use options::TsdfOptions;
pub use volume::SparseVolume;
