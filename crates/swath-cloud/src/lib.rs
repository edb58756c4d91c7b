//! # swath-cloud — profiles and point clouds
//!
//! * [`Profile`] — one laser line: a sensor time stamp, a sequence number and N samples in the
//!   sensor's X–Z plane (mm). Invalid samples are NaN and stay in place, so a scan of many
//!   profiles keeps its organised grid.
//! * [`PointCloud`] — structure of arrays: f32 positions (mm) plus optional normals, reflected
//!   intensity, reflection width, scan id, row/column, the sensor's position when the point was
//!   measured, and named custom scalars. Organised when [`PointCloud::grid`] is set
//!   (rows = profiles, columns = samples, invalid points NaN), unorganised otherwise.
//! * [`mapping`] — profile → world through
//!   `world_from_base · base_from_flange · flange_from_sensor (· sensor_from_beam)`,
//!   in parallel, with no allocation per point.

pub mod cloud;
pub mod error;
pub mod mapping;
pub mod pad;
pub mod profile;

pub use cloud::{Bounds, Grid, PointCloud, Scalar};
pub use error::{Error, Result};
pub use mapping::{chain, map_profiles, MapOptions, MappedRows, RowPose};
pub use pad::pad_to_common_width;
pub use profile::Profile;
