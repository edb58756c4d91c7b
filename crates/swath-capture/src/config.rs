//! How a capture is set up: the cell, the pose clock, memory and disk limits.

use std::path::PathBuf;

use swath_cell::CellConfig;

/// Default transport latency of the robot's state messages, ns (8 ms: `swath robot-sim`'s
/// default), used as `arrival − latency` when a pose has no source time.
pub const DEFAULT_LATENCY_NANOS: i64 = 8_000_000;

/// Default memory limit for raw profiles: 256 MiB.
pub const DEFAULT_MEMORY_LIMIT_BYTES: usize = 256 << 20;

/// Default disk cap of the spill file: 4 GiB.
pub const DEFAULT_DISK_CAP_BYTES: u64 = 4 << 30;

/// Which clock a pose sample is placed on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PoseTime {
    /// The source time (`"t"` of the robot state) when the sample has one; otherwise
    /// arrival − [`CaptureConfig::fallback_latency_ns`].
    #[default]
    Source,
    /// Always arrival − `latency_ns` (the source time, if any, only feeds the latency estimate).
    Arrival {
        /// The assumed transport latency, ns.
        latency_ns: i64,
    },
}

/// Configuration of a [`Capture`](crate::Capture).
#[derive(Debug, Clone, PartialEq)]
pub struct CaptureConfig {
    /// The cell in force: frames (mm) and the clock offset δ (`time_offset_ms`) applied at
    /// export exactly as `swath build` applies them.
    pub cell: CellConfig,
    /// Which clock poses are placed on.
    pub time: PoseTime,
    /// Latency assumed for a pose without a source time in [`PoseTime::Source`] mode, ns
    /// (default [`DEFAULT_LATENCY_NANOS`]).
    pub fallback_latency_ns: i64,
    /// Directory of the spill file (one per capture, deleted with the capture).
    pub spill_dir: PathBuf,
    /// Raw profile bytes kept in memory before spilling (default 256 MiB). The store never holds
    /// more than this plus one profile.
    pub memory_limit_bytes: usize,
    /// Largest spill file, bytes (default 4 GiB); reaching it stops the capture.
    pub disk_cap_bytes: u64,
    /// Window of the profile and pose rates, ns (default 1 s).
    pub rate_window_nanos: i64,
    /// A posed profile whose bracketing poses are more than this many pose periods apart
    /// counts as an interpolation gap (default 3).
    pub interpolation_gap_factor: f64,
    /// Raw profile bytes posed and written per export chunk (default 32 MiB): bounds the
    /// memory an export of a spilled capture needs.
    pub export_chunk_bytes: usize,
}

impl Default for CaptureConfig {
    /// The default cell, source time, the system temp dir, the limits above.
    fn default() -> Self {
        Self {
            cell: CellConfig::default(),
            time: PoseTime::Source,
            fallback_latency_ns: DEFAULT_LATENCY_NANOS,
            spill_dir: std::env::temp_dir(),
            memory_limit_bytes: DEFAULT_MEMORY_LIMIT_BYTES,
            disk_cap_bytes: DEFAULT_DISK_CAP_BYTES,
            rate_window_nanos: 1_000_000_000,
            interpolation_gap_factor: 3.0,
            export_chunk_bytes: 32 << 20,
        }
    }
}
