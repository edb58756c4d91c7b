//! Filters and per-point features of point clouds (mm, the cloud's own frame).
//!
//! One idea per module:
//! - [`crop`]: keep the points inside an oriented box;
//! - [`voxel`]: voxel downsampling (grid anchored half a voxel below the cloud's minimum
//!   corner, exactly as Open3D does);
//! - [`statistical`] and [`radius`]: outlier removal;
//! - [`normals`]: PCA normals from k nearest or hybrid radius neighbourhoods, oriented toward
//!   each point's recorded sensor position, with covariance eigenvalues and surface variation;
//! - [`neighbours`]: the neighbourhood choice and the k-d tree (kiddo) they share;
//! - [`grid`]: a voxel-hash grid for searches bounded by a distance (hybrid normals, ICP's
//!   correspondences), faster there than the tree;
//! - [`keep`]: how a filter drops points (organised clouds keep their grid);
//! - inside: `voxel_group` (per-chunk hash numbering of voxel keys, a stable counting sort),
//!   `voxel_stream` (the voxel sums in two streaming passes), `eigen3` (closed-form symmetric
//!   3 × 3 eigen-solution for the normals).
//!
//! NaN policy, everywhere: points with a non-finite coordinate are **skipped** (an organised
//! cloud marks invalid samples with NaN); they never enter a tree or an average. A cloud with
//! no finite point is an [`Error::EmptyCloud`].

pub mod crop;
mod eigen3;
pub mod error;
pub mod grid;
pub mod keep;
mod key_hash;
pub mod neighbours;
pub mod normals;
pub mod radius;
pub mod statistical;
pub mod voxel;
mod voxel_group;
mod voxel_stream;

pub use crop::{crop, crop_mask, OrientedBox};
pub use error::{Error, Result};
pub use grid::CellGrid;
pub use keep::keep_mask;
pub use neighbours::{Neighbourhood, PointTree};
pub use normals::{estimate_normals, Features, NormalOptions, Orientation};
pub use radius::{radius_outlier_mask, remove_radius_outliers, RadiusOptions};
pub use statistical::{remove_statistical_outliers, statistical_outlier_mask, StatisticalOptions};
pub use voxel::voxel_downsample;
