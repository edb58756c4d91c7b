//! # swath-acquire — profiles + motion → organised point clouds
//!
//! Pairs every time-stamped [`Profile`](swath_cloud::Profile) with the pose of the sensor at
//! that instant and maps it into one organised [`PointCloud`](swath_cloud::PointCloud)
//! (rows = profiles, columns = samples, NaN where invalid or unposed), in three modes:
//!
//! | mode | motion input | function |
//! |---|---|---|
//! | robot | `(stamp_nanos, base_from_tcp)` stream | [`build_cloud`], streaming: [`StreamingAcquirer`] |
//! | conveyor | one wrapping encoder count per profile | [`build_cloud_encoder`] |
//! | rotary stage | `(stamp_nanos, angle_rad)` stream | [`build_cloud_rotary`] |
//! | standstill | one `base_from_tcp` per profile, no timing | [`build_cloud_standstill`] |
//!
//! Poses are interpolated (linear + SLERP), never taken from the nearest sample; the clock
//! offset δ says that the profile stamped t takes the pose stamped t + δ. Every profile stays a
//! row: one that cannot be posed is NaN and listed with its reason in the [`AcquireReport`].
//!
//! [`session`] records a whole capture (profiles, poses, cell, ground truth) to MCAP so that
//! Foxglove shows it and replay is bit-exact.
//!
//! [`Scanner`] is the one driver interface for profile sources (real sensors in the device
//! service, [`RecordedScanner`] for sessions, the twin's simulated sensors through an adapter);
//! it hands out stamped profiles and never takes the robot's pose.
//!
//! ```
//! use swath_acquire::{build_cloud, AcquireConfig};
//! use swath_cloud::Profile;
//! use swath_geom::Iso3;
//! // The robot moves 10 mm along base X in 100 ms; one profile halfway, seeing z = 200 mm.
//! let poses = [(0, Iso3::translation(0.0, 0.0, 500.0)), (100_000_000, Iso3::translation(10.0, 0.0, 500.0))];
//! let profile = Profile::new(50_000_000, 0, vec![-1.0, 1.0], vec![200.0, 200.0]).unwrap();
//! let (cloud, report) = build_cloud(&[profile], &poses, &AcquireConfig::default()).unwrap();
//! assert_eq!(report.posed, 1);
//! assert_eq!(cloud.positions[1], [6.0, 0.0, 700.0]); // x = 5 (interpolated) + 1, z = 500 + 200
//! ```
//!
//! ## Frames and units
//! `world_from_sensor = world_from_base · base_from_tcp(t + δ) · tcp_from_flange · flange_from_sensor`;
//! mm, radians, ns; points f32, poses f64.

pub mod encoder;
pub mod error;
pub mod recorded;
pub mod rotary;
pub mod scanner;
pub mod session;
pub mod standstill;
pub mod stream;
pub mod sync;

pub use encoder::{build_cloud_encoder, unwrap_counts, EncoderConfig};
pub use error::{Error, Result};
pub use recorded::RecordedScanner;
pub use rotary::{build_cloud_rotary, RotaryConfig};
pub use scanner::{Scanner, ScannerInfo, ScannerKind};
pub use standstill::build_cloud_standstill;
pub use stream::{cloud_from_rows, PosedRow, StreamingAcquirer};
pub use sync::{build_cloud, AcquireConfig, AcquireReport, UnposedRow};
