//! # swath — the facade
//!
//! Re-exports the stages of the data path (acquire → calibrate → cloud → register → mesh →
//! analyse → plan) under one roof, and holds the jobs that run whole tasks, kiss-icp style:
//! [`jobs::steel_node_scan`] reads like the method section of the steel-node paper, and
//! [`jobs`] lists the others (captures, calibration on the twin, streamed scans).
//!
//! Most users want the `swath` command (crate `swath-cli`); programs embed this crate.

pub mod error;
pub mod jobs;
pub mod render;
pub mod replay;

pub use error::{Error, Result};
pub use swath_acquire as acquire;
pub use swath_calib as calib;
pub use swath_cell as cell;
pub use swath_cloud as cloud;
pub use swath_geom as geom;
pub use swath_io as io;
pub use swath_mesh as mesh;
pub use swath_plan as plan;
pub use swath_twin as twin;
