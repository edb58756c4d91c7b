//! swath-measure: part measurement on a conveyor (or any cloud whose z is height above the
//! surface the part lies on).
//!
//! | module | idea |
//! |---|---|
//! | [`heightmap`] | mean height per cell of a uniform grid; empty cells NaN |
//! | [`components`] | cells at or above the threshold, split into 4-connected parts |
//! | [`border`] | threshold crossings row by row, interpolated to a fraction of a cell |
//! | [`part`] | centre, clockwise border, distances to the centre, border height |
//!
//! Lengths in mm, in the input cloud's frame; x, y on the grid, z the height.

pub mod border;
pub mod components;
pub mod error;
pub mod heightmap;
pub mod part;

pub use error::{Error, Result};
pub use heightmap::HeightMap;
pub use part::{measure_parts, MeasureOptions, PartMeasurement};
