//! # swath-shapes — planes, cylinders and spheres in a cloud
//!
//! RANSAC (seeded, hypotheses scored in parallel) then least-squares refinement (swath-solve)
//! of one model, several shapes per cloud (inliers taken away, search repeated), each with its
//! inliers, RMS residual, a surface frame and its extent; listed by inlier count, largest first.
//!
//! * [`model`] — the models, their parameters and sign conventions;
//! * [`minimal`] — hypotheses from minimal samples;
//! * [`refine`] — least-squares refinement;
//! * [`ransac`] — one search;
//! * [`shape`] — the result with its frame and extent;
//! * [`detect`] — the repeated search over a cloud ([`detect_shapes`]).
//!
//! Lengths in mm, in the input cloud's frame.

pub mod detect;
pub mod error;
pub mod minimal;
pub mod model;
pub mod ransac;
pub mod refine;
pub mod shape;

pub use detect::{detect_shapes, ShapeOptions};
pub use error::{Error, Result};
pub use model::{Model, Params};
pub use shape::Shape;
