//! # swath-cell — the cell configuration and the calibration file
//!
//! A [`CellConfig`] names every frame of a measuring cell and gives it a default; it is read
//! from and written to TOML ([`CellConfig::from_toml_str`], [`CellConfig::load`],
//! [`CellConfig::to_toml_string`]). A [`Calibration`] is what a calibration run produced
//! (`flange_from_sensor`, clock offset, uncertainties, residuals), stored as its own TOML
//! file and applied with [`CellConfig::with_calibration`].
//!
//! ## Frames
//! ```text
//!   world ──world_from_base──▶ base ──base_from_tcp (robot stream)──▶ tcp
//!                               │                                     ▲ flange_from_tcp
//!                               ├──base_from_part──▶ part            flange ──flange_from_sensor──▶ sensor
//! ```
//! The robot reports `base_from_tcp`; `base_from_flange = base_from_tcp · tcp_from_flange`,
//! and the sensor sits at `base_from_sensor = base_from_flange · flange_from_sensor`.
//!
//! ```
//! use swath_cell::CellConfig;
//! let cell = CellConfig::from_toml_str(
//!     "time_offset_ms = 4.5\nflange_from_sensor = { xyz_mm = [0, -42, 118], rpy_deg = [0, 0, 90] }",
//!     "cell.toml",
//! ).unwrap();
//! assert_eq!(cell.time_offset_nanos(), 4_500_000);
//! assert_eq!(cell.flange_from_tcp, CellConfig::default().flange_from_tcp); // missing keys: defaults
//! assert!(CellConfig::from_toml_str("time_ofset_ms = 1", "typo.toml").is_err()); // unknown keys: errors
//! ```
//!
//! ## Units
//! Lengths in mm; in TOML angles are degrees (`rpy_deg`, `kuka`), inside radians; the time
//! offset in ms (`time_offset_ms`), stamps elsewhere in ns. See `docs/cell.md`.

pub mod calibration;
pub mod collision_bodies;
pub mod config;
pub mod error;
mod file;
mod frames;
pub mod kind;
pub mod sensor_model;
pub mod transform;

pub use calibration::{Calibration, CalibrationSigma, ResidualStats};
pub use collision_bodies::{BodyFrame, CarriedBody, CollisionBodies, ObstacleShape, StaticObstacle};
pub use config::{CellConfig, Part};
pub use error::{Error, Result};
pub use frames::base_from_flange;
pub use kind::FileKind;
pub use sensor_model::SensorModel;
pub use transform::TransformToml;
