//! # swath-reconstruct — surfaces from point clouds
//!
//! * [`grid_mesh`] — the fast method for one profiler sweep: triangles between neighbours in
//!   profile order (rows = profiles, columns = samples), the shorter diagonal of each 2 × 2
//!   cell, with an edge-length and a view-angle limit so depth jumps are not bridged. Welded
//!   vertices, oriented toward the sensor. An unorganised sweep is regridded from its
//!   `row` / `col` columns first ([`regrid`]).
//! * [`tsdf`] — all sweeps fused into one surface: a sparse TSDF along each point's sensor ray,
//!   marching tetrahedra (welded, edge-manifold, oriented toward the sensors).
//! * [`delaunay`] — 2.5D Delaunay (spade) of a height field seen from its sensor direction,
//!   with an edge-length limit so gaps are not bridged.
//! * [`taubin`] — λ/μ smoothing without shrinkage (and plain Laplacian smoothing to compare).
//!
//! Positions are f32 mm in the cloud's own frame; the mesh is in that same frame.

pub mod delaunay;
pub mod error;
pub mod grid_mesh;
mod neighbours;
pub mod regrid;
pub mod spacing;
pub mod taubin;
pub mod tsdf;

pub use delaunay::{mesh_delaunay, DelaunayMesh, DelaunayOptions};
pub use error::{Error, Result};
pub use grid_mesh::{mesh_grid, GridMesh, GridMeshOptions};
pub use regrid::{organised, Organised};
pub use spacing::{median_spacing, Spacing};
pub use taubin::{laplacian_smooth, taubin_smooth, TaubinOptions};
pub use tsdf::{fuse_tsdf, TsdfMesh, TsdfOptions};
