//! # swath-register — bringing scans into one frame
//!
//! Every result names its frames: [`Registration::target_from_source`] maps source coordinates
//! (mm) into the target's frame. Positions are f32 mm as the clouds hold them; transforms,
//! residuals and information matrices are f64.
//!
//! Pairwise: [`icp`] (point-to-point, point-to-plane, [`gicp`]; robust [`Kernel`]s; failures
//! refused with their figures), [`PreparedTarget`] + [`icp_prepared`] to reuse a target, and
//! [`information_matrix`] for pose graphs.

pub mod cad;
pub mod cad_error;
pub mod degenerate;
pub mod error;
pub mod gicp;
pub mod icp;
pub mod information;
pub mod kernel;
pub mod multiway;
mod multiway_unmatched;
pub mod pose_graph;
pub mod pose_graph_optimize;
pub mod registration;
pub mod step;
pub mod target;
pub mod transform;

pub use cad::{fit_to_cad, pose_error, CadFit, CadFitOptions, PARAMETER_NAMES};
pub use cad_error::{CadError, CadResult};
pub use degenerate::{constrained_step, WeakDirections};
pub use error::{Error, Result};
pub use icp::{icp, icp_prepared, Convergence, IcpOptions, InformationFrom, Method};
pub use information::{information_matrix, information_matrix_prepared};
pub use kernel::Kernel;
pub use multiway::{multiway, Multiway, MultiwayEdge, MultiwayOptions};
pub use pose_graph::{EdgeKind, PoseGraph, PoseGraphEdge};
pub use pose_graph_optimize::{optimize_pose_graph, PoseGraphOptions, PoseGraphSolution};
pub use registration::Registration;
pub use step::{isometry_from_twist, NormalEquations};
pub use target::PreparedTarget;
pub use transform::transformed;
