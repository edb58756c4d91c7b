//! Weld seams from a point cloud (mm, the cloud's frame).
//!
//! [`detect_seams`] finds the concave junctions of two surfaces — the inside corners a weld
//! fills, e.g. a tube wall meeting a flange — and returns each as an ordered, smoothed,
//! resampled path located at the intersection of the two fitted surfaces (not at the centre of
//! the edge band), with tangents and both surfaces' normals for the torch. Convex edges (rims,
//! outer corners) are edges, not seams, and are returned only with
//! [`SeamOptions::all_edges`].
//!
//! One idea per module:
//! - [`options`]: what to look for, defaults scaled from the voxel size;
//! - [`dbscan`]: density clusters of the edge candidates on a bounded-search grid;
//! - [`junction`]: the two surfaces at a node, fitted locally; concave vs convex;
//! - [`path`]: ordering, smoothing and resampling of the fitted junctions;
//! - [`extrapolate`]: open paths completed from the fitted surfaces where one was not seen;
//! - [`detect`]: the pipeline;
//! - [`seam`]: the result types;
//! - [`export`]: CSV text and a point cloud (for PLY) of the paths;
//! - [`json`]: the one JSON form (`swath seams --json`, the device's `DetectEdge`).

pub mod dbscan;
pub mod detect;
pub mod error;
pub mod export;
pub mod extrapolate;
pub mod json;
pub mod junction;
pub mod options;
pub mod path;
pub mod seam;

pub use detect::detect_seams;
pub use error::{Error, Result};
pub use export::{seams_cloud, seams_csv};
pub use json::{seam_json, seams_json};
pub use options::SeamOptions;
pub use seam::{EdgeKind, Seam, SeamPoint, SeamStats, Seams};
