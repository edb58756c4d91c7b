//! The scanner's device state, published retained on `<scanner>/state` every second and on
//! every mode change.

use serde::Serialize;

use super::latency::SyncQuality;

/// What the scanner is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeName {
    /// Not capturing (a stopped capture may be held).
    Idle,
    /// Taking every profile into the capture.
    Capturing,
    /// Capture stopped; waiting (bounded) for the robot states that pose its last profiles.
    Stopping,
}

/// Counters the device does not own: the profiler thread's and the link's.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct ExternalCounters {
    /// Profiles the simulated profiler dropped because it fell behind or the device was full.
    pub profiler_dropped: u64,
    /// True while the link to the broker is up.
    pub link_connected: bool,
    /// Reconnects of the link since start.
    pub link_reconnects: u64,
}

/// The `<scanner>/state` payload (JSON).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DeviceState {
    /// The scanner id (topic prefix).
    pub scanner_id: String,
    /// The robot whose `<robot>/state` poses the profiles.
    pub robot_id: String,
    /// Current mode.
    pub mode: ModeName,
    /// When this state was made, Unix epoch ns.
    pub t: i64,
    /// Profiles held by the capture.
    pub profiles_held: u64,
    /// Valid points held by the capture.
    pub points_held: u64,
    /// Robot states held by the capture.
    pub poses_held: u64,
    /// Profiles received per second (last whole second), captured or not.
    pub profile_rate_hz: f64,
    /// Robot states received per second (last whole second).
    pub pose_rate_hz: f64,
    /// Time since the last robot state arrived, ms (`null` before the first).
    pub pose_age_ms: Option<f64>,
    /// Profiles of the capture in a gap of the pose stream.
    pub interpolation_gaps: u64,
    /// Robot states of the capture missing by `seq`.
    pub seq_gaps: u64,
    /// Profiles of the capture without a pose.
    pub unposed_profiles: u64,
    /// Profiles dropped by the profiler (fell behind), never silently.
    pub profiler_dropped: u64,
    /// Robot states refused (malformed, non-finite), with the last reason in `last_error`.
    pub bad_robot_states: u64,
    /// Raw profile bytes in memory / spilled to disk.
    pub bytes_in_memory: u64,
    /// Raw profile bytes spilled to disk.
    pub bytes_on_disk: u64,
    /// Sync quality: arrival − source latency of recent robot states (`null` without source stamps).
    pub sync: Option<SyncQuality>,
    /// How poses are timed: `"source"` (the state's `t`, else arrival − latency) and the latency used.
    pub latency_ms: f64,
    /// True while the link to the broker is up.
    pub link_connected: bool,
    /// Reconnects of the link since start.
    pub link_reconnects: u64,
    /// The last error the device met (a refused robot state, the disk cap, a failed export).
    pub last_error: Option<String>,
}
