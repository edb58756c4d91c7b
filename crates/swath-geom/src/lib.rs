//! # swath-geom — frames, poses and time
//!
//! The one `math` vocabulary every other Swath crate speaks.
//!
//! ## Frames
//! ```text
//!   world ──world_from_base──▶ base ──base_from_flange──▶ flange ──flange_from_sensor──▶ sensor
//!                                                        └─flange_from_tcp──▶ tcp
//! ```
//! * `world` — the cell; equal to `base` unless the cell configuration says otherwise.
//! * `base` — the robot base (or conveyor / stage frame).
//! * `flange` — the robot's mounting flange.
//! * `tcp` — the active tool centre point.
//! * `sensor` — the profiler: X along the laser line, Z along the measuring direction,
//!   Y = Z × X (the laser plane is the sensor's X–Z plane).
//!
//! A transform named `a_from_b` maps coordinates in frame `b` into frame `a`; they compose
//! right to left: `base_from_sensor = base_from_flange * flange_from_sensor`.
//!
//! ## Units
//! Lengths in millimetres, angles in radians, time stamps in nanoseconds (`i64`).
//! Degrees and metres appear only in the robot-convention functions of [`pose`], which say so.
//! Poses and calibration are `f64`; bulk point storage (other crates) is `f32`.

pub mod error;
pub mod finite;
pub mod interpolate;
pub mod pose;
pub mod pose_buffer;

pub use error::{Error, Result};
pub use finite::pose_is_finite;
pub use pose::Convention;
pub use pose_buffer::{PoseBuffer, PoseBufferConfig, Segment};

/// A rigid transform (rotation then translation), translation in millimetres.
pub type Iso3 = nalgebra::Isometry3<f64>;
/// A point, millimetres.
pub type Point3 = nalgebra::Point3<f64>;
/// A free vector, millimetres.
pub type Vector3 = nalgebra::Vector3<f64>;
/// A unit quaternion (rotation).
pub type UnitQuat = nalgebra::UnitQuaternion<f64>;
/// A 4×4 homogeneous matrix, translation column in millimetres.
pub type Matrix4 = nalgebra::Matrix4<f64>;

/// A time stamp in nanoseconds on some clock (sensor or robot); the clock is named by the
/// variable that holds it (`stamp_sensor_nanos`, `stamp_robot_nanos`).
pub type StampNanos = i64;

/// Rows of a 4×4 homogeneous matrix as nested arrays — the JSON shape every Swath command prints.
pub fn matrix_rows(iso: &Iso3) -> [[f64; 4]; 4] {
    let m = iso.to_homogeneous();
    let mut rows = [[0.0; 4]; 4];
    for (r, row) in rows.iter_mut().enumerate() {
        for (c, v) in row.iter_mut().enumerate() {
            *v = m[(r, c)];
        }
    }
    rows
}
