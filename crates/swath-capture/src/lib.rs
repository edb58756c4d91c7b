//! # swath-capture — the capture store of the networked cell (no networking)
//!
//! A [`Capture`] takes profiles ([`swath_cloud::Profile`], stamped at exposure, Unix-epoch ns)
//! and robot states ([`PoseSample`]: `base_from_tcp` mm, optional source time and seq, arrival
//! time) as they arrive, in any order:
//!
//! * **Poses** are placed by pose time — the source time when present (and
//!   [`PoseTime::Source`]), else arrival − latency ([`DEFAULT_LATENCY_NANOS`] = 8 ms unless
//!   configured) — so late, out-of-order batches after a reconnect simply fill their holes.
//!   Sequence-number gaps are counted over what is held: a hole filled later is no gap.
//!   NaN poses are refused with [`CaptureError::BadPose`].
//! * **Profiles** are kept raw and compact (one fixed-size record each, layout in [`store`])
//!   in memory up to [`CaptureConfig::memory_limit_bytes`], then appended to one spill file in
//!   [`CaptureConfig::spill_dir`] under [`CaptureConfig::disk_cap_bytes`]; reaching the cap
//!   gives [`CaptureError::DiskCapReached`], stops the capture and keeps what it holds.
//! * **Export** ([`Capture::export`]) poses the profiles in the world frame with swath-acquire's
//!   robot mode and exactly the settings `swath build` uses ([`build_config`]), chunk by chunk,
//!   into `cloud.ply` (binary LE, sensor positions), `cloud.pcd`, `cloud.txt` and `mesh.stl`
//!   (swath-reconstruct's grid mesh). Unposed profiles stay NaN rows, listed in the
//!   [`ExportReport`]. An empty capture's export is the error [`CaptureError::Empty`].
//! * **Posed cloud** ([`Capture::posed_cloud`], chunk by chunk [`Capture::for_each_posed_chunk`]):
//!   the same mapping in memory, for analysis (the device's `DetectEdge`).
//! * **Record** ([`Capture::record`]) writes the capture as an MCAP session that `swath build`
//!   rebuilds bit for bit into the exported cloud.
//! * [`Capture::stats`]: counts, rates, pose age, interpolation gaps, latency mean/σ, bytes.
//!
//! ```
//! use swath_capture::{Capture, CaptureConfig, ExportFormat, PoseSample, PoseTime};
//! use swath_cloud::Profile;
//! use swath_geom::Iso3;
//! let mut capture = Capture::new(CaptureConfig { time: PoseTime::Arrival { latency_ns: 0 }, ..CaptureConfig::default() }).unwrap();
//! for (k, x) in [(0, 0.0), (1, 10.0)] {
//!     let pose = Iso3::translation(x, 0.0, 500.0);
//!     capture.push_pose(PoseSample { base_from_tcp: pose, source_nanos: None, seq: Some(k), arrival_nanos: k as i64 * 100_000_000 }).unwrap();
//! }
//! capture.push_profile(&Profile::new(50_000_000, 0, vec![-1.0, 1.0], vec![200.0, 200.0]).unwrap()).unwrap();
//! let dir = tempfile::tempdir().unwrap();
//! let report = capture.export(dir.path(), &[ExportFormat::Ply]).unwrap();
//! assert_eq!((report.profiles, report.unposed_profiles, report.points), (1, 0, 2));
//! ```

pub mod capture;
pub mod config;
pub mod error;
pub mod export;
pub mod posed;
pub mod poses;
pub mod record;
pub mod single_line;
pub mod stats;
pub mod store;
mod writers;

pub use capture::{build_config, Capture};
pub use config::{CaptureConfig, PoseTime, DEFAULT_DISK_CAP_BYTES, DEFAULT_LATENCY_NANOS, DEFAULT_MEMORY_LIMIT_BYTES};
pub use error::{CaptureError, Result};
pub use export::{ExportFormat, ExportReport};
pub use posed::Posed;
pub use poses::PoseSample;
pub use stats::CaptureStats;
