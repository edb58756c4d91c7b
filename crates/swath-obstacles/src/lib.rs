//! # swath-obstacles — obstacles in an enclosed space (a ship's double hull)
//!
//! A 360° LiDAR cloud → RANSAC planes (swath-shapes) for floor, ceiling and walls → the block
//! frame (origin at a corner, axes along the walls) → longitudinal stiffeners found in the
//! data (spacing and height as hints) and excluded → voxel connected components → boxes,
//! axis-aligned in the block frame and oriented → boxes with fewer than K points dropped →
//! JSON (via serde) and XML.
//!
//! * [`block`] — the block frame from the planes;
//! * [`stiffeners`] — stiffeners found and excluded;
//! * [`components`] — voxel connected components;
//! * [`boxes`] — the boxes of a component;
//! * [`shadow`] — pieces whose tops another piece hides joined to it (seen from the sensor);
//! * [`merge`] — fragments cut by occlusion joined again;
//! * [`detect`] — the pipeline ([`detect_obstacles`]);
//! * [`xml`] — XML export.
//!
//! Lengths in mm; boxes in the block frame.

pub mod block;
pub mod boxes;
pub mod components;
pub mod detect;
pub mod error;
pub mod merge;
pub mod shadow;
pub mod stiffeners;
pub mod xml;

pub use boxes::{Obstacle, OrientedBox};
pub use detect::{detect_obstacles, ObstacleOptions, ObstacleReport};
pub use error::{Error, Result};
pub use stiffeners::{Side, Stiffener};
