//! The scanner's mode and the counters it reports but does not own. The `<scanner>/state`
//! payload itself is swath-mqtt's [`DeviceState`](swath_mqtt::protocol::DeviceState)
//! (docs/mqtt.md), published retained every second and on every mode change.

use serde::Serialize;

/// What the scanner is doing (finer than the published mode: `Stopping` is published as
/// `capturing`, the capture still finishing).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeName {
    /// Not capturing (a stopped capture may be held).
    Idle,
    /// Taking every profile into the capture.
    Capturing,
    /// Capture stopped; waiting (bounded) for the robot states that pose its last profiles.
    Stopping,
    /// `ExportPointCloud` running on the worker (published as `exporting`).
    Exporting,
    /// `DetectEdge` running on the worker (published as `detecting`).
    Detecting,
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
