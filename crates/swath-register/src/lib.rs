//! # swath-register — bringing scans into one frame
//!
//! Every result names its frames: [`Registration::target_from_source`] maps source coordinates
//! (mm) into the target's frame. Positions are f32 mm as the clouds hold them; transforms,
//! residuals and information matrices are f64.

pub mod error;
pub mod pose_graph;
pub mod pose_graph_optimize;
pub mod registration;
pub mod step;

pub use error::{Error, Result};
pub use pose_graph::{EdgeKind, PoseGraph, PoseGraphEdge};
pub use pose_graph_optimize::{optimize_pose_graph, PoseGraphOptions, PoseGraphSolution};
pub use registration::Registration;
pub use step::{isometry_from_twist, NormalEquations};
