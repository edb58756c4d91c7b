//! # swath-solve — the shared least-squares tools
//!
//! What calibration, registration and analysis all need, without depending on each other:
//!
//! * [`lm`] — a dense Levenberg–Marquardt solver with robust losses (Huber, Cauchy) over any
//!   [`lm::LeastSquares`] problem, with its own retraction (e.g. small rotations);
//! * [`covariance`] — the Jacobian covariance `(JᵀJ)⁻¹ s²` and the jackknife covariance of
//!   leave-one-out estimates;
//! * [`circle`], [`sphere`], [`plane`] — small primitive fits (mm): a robust circle in a plane,
//!   a sphere centre of known radius, a total-least-squares plane.
//!
//! Lengths in mm, points as `swath_geom::Vector3` (f64).

pub mod circle;
pub mod covariance;
pub mod error;
pub mod lm;
pub mod plane;
pub mod sphere;

pub use circle::{fit_circle, Circle, CircleOptions};
pub use error::{Error, Result};
pub use lm::{minimize, LeastSquares, LmOptions, LmOutcome, Loss};
