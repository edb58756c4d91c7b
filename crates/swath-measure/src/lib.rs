//! swath-measure: part measurement on a conveyor (or any cloud whose z is height above the
//! surface the part lies on).
//!
//! | module | idea |
//! |---|---|
//! | [`heightmap`] | mean height per cell of a uniform grid; empty cells NaN |
//! | [`components`] | cells at or above the threshold, split into 4-connected parts |
//! | [`border`] | threshold crossings row by row, interpolated to a fraction of a cell |
//! | [`part`] | centre, clockwise border, distances to the centre, border height |
//! | [`median`] | heights of an organised scan replaced by their grid neighbourhood's median |
//! | [`surface`] | the support plane fitted by the data (RANSAC + least squares), its frame |
//! | [`scene`] | a board and the objects on it, heights above the fitted support |
//! | [`regular`] | a regular polygon with an along-y scale fitted to a border (encoder scale) |
//! | [`mounting`] | one scanner's footprints registered onto another's (reflection, yaw, rigid) |
//!
//! Lengths in mm, in the input cloud's frame; x, y on the grid, z the height.

pub mod border;
pub mod components;
pub mod error;
pub mod heightmap;
pub mod median;
pub mod mounting;
pub mod part;
pub mod regular;
pub mod scene;
pub mod surface;

pub use error::{Error, Result};
pub use heightmap::HeightMap;
pub use mounting::{register_footprints, Mounting};
pub use part::{measure_parts, MeasureOptions, PartMeasurement};
pub use regular::{fit_regular_polygon, RegularFit};
pub use scene::{measure_scene, SceneMeasurement, SceneOptions};
pub use surface::{fit_support, Surface, SurfaceOptions};
