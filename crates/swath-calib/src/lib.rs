//! # swath-calib — profiler mounting calibration with honest uncertainty
//!
//! Estimates the mount `flange_from_sensor` of a line profiler on a robot from profiles of a
//! known target taken at several robot poses (`base_from_flange`, mm):
//!
//! * [`sphere`] — a fixed sphere (radius known or estimated): per-profile circle fits, a
//!   closed-form hand-eye start, then robust least squares on every valid point;
//! * [`plane`] — a flat plate of unknown position, with degeneracy detection that names the
//!   unobservable directions and the poses to add;
//! * [`scene_consistency`] — any static scene scanned from several directions: the mount that
//!   makes the scans agree point-to-plane (kiddo k-d trees, PCA normals, robust LM);
//! * [`time_offset`] — the same with the clock offset δ between profiles and robot poses as a
//!   seventh unknown, from sweeps in opposite directions (both thin front ends of the
//!   [`consistency`] engine, over the sweeps and flange trajectories of [`sweep`]);
//! * [`tcp_marker`] — the TCP (laser-line middle at the reference distance) from touches of a
//!   reflective marker found by its intensity; [`mod@coverage`] checks reported σ against truth.
//!
//! Every result carries the per-pose residual table, Jacobian and leave-one-pose-out jackknife
//! σ per parameter (tx, ty, tz mm; rx, ry, rz degrees, about flange axes through the sensor
//! origin — see [`mount`]), the predicted point uncertainty budget ΔP = ΔM + ΔS + ΔC, and
//! notes in plain language; all serialise to JSON (the mount as 4×4 rows).
//!
//! ```text
//!   base ──base_from_flange (robot)──▶ flange ──flange_from_sensor (unknown)──▶ sensor
//!   p_in_base = base_from_flange · flange_from_sensor · (x, 0, z)
//! ```
//!
//! The solver and the primitive fits are swath-solve's ([`lm`], [`circle`], covariance, sphere
//! and plane fits). Files, one idea each:
//! [`mount`] (parametrisation and inputs), [`sphere`], [`plane`], [`observability`],
//! [`uncertainty`], [`report`] (table, outliers, SVG), [`notes`].

pub mod consistency;
pub mod coverage;
pub mod error;
pub mod mount;
pub mod mount_calibration;
pub mod notes;
pub mod observability;
pub mod plane;
pub mod plausibility;
pub mod report;
pub mod scene_consistency;
pub mod sphere;
pub mod sweep;
pub mod tcp_marker;
pub mod time_offset;
pub mod uncertainty;

pub use consistency::{ConsistencyOptions, ConsistencyStats};
pub use coverage::{coverage, Coverage};
pub use error::{Error, Result};
pub use lm::{LmOptions, Loss};
pub use mount_calibration::MountCalibration;
pub use observability::{Observability, UnobservableDirection};
pub use plane::{calibrate_plane, PlaneCalibration, PlaneOptions, PlaneProblem};
pub use plausibility::{FailedCheck, FitCheck, FitFigures, FitVerdict, LikelyCause, PlausibilityLimits};
pub use report::{residual_svg, residual_table, PoseResidual};
pub use scene_consistency::{calibrate_scene_consistency, SceneConsistencyCalibration};
pub use sphere::{calibrate_sphere, sphere_metric, CenterSide, RobustLoss, SphereCalibration, SphereMetric, SphereOptions, SphereProblem};
pub use swath_solve::circle;
pub use swath_solve::circle::{Circle, CircleOptions};
pub use swath_solve::lm;
pub use sweep::{FlangeTrajectory, SweepData};
pub use tcp_marker::{
    calibrate_tcp_from_marker, locate_marker_in_base, marker_chord, marker_crossing, MarkerChord, MarkerCrossing, MarkerOptions,
    MarkerPass, MarkerWeighting, TcpCalibration,
};
pub use time_offset::{calibrate_time_and_mount, TimeMountCalibration, TimeMountOptions};
pub use uncertainty::{LeaveOneOut, ParameterSigma, PointBudget, Uncertainty};
