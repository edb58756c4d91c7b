//! `<scanner>/state`: what the scanner device is doing (retained; every 1 s and on every mode change).

use super::json_object;
use crate::error::PayloadError;
use serde::{Deserialize, Serialize};

/// What the scanner is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum DeviceMode {
    /// Running, not capturing (the profiler may still stream for the preview and the state).
    #[default]
    Idle,
    /// Capturing: every profile is kept.
    Capturing,
    /// Writing an export (`ExportPointCloud` on the device's worker).
    Exporting,
    /// Detecting weld seams (`DetectEdge` on the device's worker).
    Detecting,
    /// Stopped by an error (see `last_error`); a new command may clear it.
    Error,
}

/// Which clock poses the profiles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SyncSource {
    /// The robot's own source stamps `t` (robot and profiler share the system clock).
    RobotTime,
    /// Arrival stamps minus the configured latency (the robot sends no `t`).
    #[default]
    Arrival,
}

/// Synchronisation quality.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(default)]
pub struct SyncState {
    /// Which clock poses the profiles.
    pub source: SyncSource,
    /// Latency of the pose stream, ms: the measured mean of arrival − source time with
    /// `robot_time`, the configured latency with `arrival`.
    pub latency_ms: f64,
    /// Standard deviation of arrival − source time, ms (`None` without source stamps).
    pub sigma_ms: Option<f64>,
}

/// The scanner device's state, filled by `swath serve`. Rates are 0 when unknown; counters count
/// since the last `ClearPointCloud` (or start). A key missing when parsed takes its default (0,
/// `idle`, `null`), so clients read states of older or newer devices.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default)]
pub struct DeviceState {
    /// When this state was taken, Unix-epoch ns.
    pub t_nanos: i64,
    /// What the device is doing.
    pub mode: DeviceMode,
    /// Profiles held by the capture.
    pub profiles: u64,
    /// Valid points held by the capture.
    pub points: u64,
    /// Profiles arriving from the profiler, per second (last ~1 s).
    pub profile_rate_hz: f64,
    /// Robot states arriving, per second (last ~1 s).
    pub pose_rate_hz: f64,
    /// Age of the newest robot state at `t_nanos`, ms (`None` before the first one).
    pub pose_age_ms: Option<f64>,
    /// Profiles whose time fell in a gap of the pose stream wider than the interpolation allows.
    pub interpolation_gaps: u64,
    /// Robot states missing by `seq` (0 when nothing was lost).
    pub seq_gaps: u64,
    /// Profiles held without a pose (kept and flagged, never dropped or invented).
    pub unposed_profiles: u64,
    /// Profiles the profiler dropped because the device fell behind.
    pub dropped_profiles: u64,
    /// Synchronisation of profiles and poses.
    pub sync: SyncState,
    /// Capture bytes held in memory.
    pub memory_bytes: u64,
    /// Capture bytes spilled to disk.
    pub spill_bytes: u64,
    /// Reconnections to the broker since start.
    pub reconnects: u64,
    /// The last error, as a sentence (`None` when there has been none).
    pub last_error: Option<String>,
}

impl DeviceState {
    /// The JSON payload; non-finite rates and times are written as 0 / `null`.
    pub fn to_json(&self) -> Vec<u8> {
        let finite = |v: f64| if v.is_finite() { v } else { 0.0 };
        let clean = DeviceState {
            profile_rate_hz: finite(self.profile_rate_hz),
            pose_rate_hz: finite(self.pose_rate_hz),
            pose_age_ms: self.pose_age_ms.filter(|v| v.is_finite()),
            sync: SyncState {
                latency_ms: finite(self.sync.latency_ms),
                sigma_ms: self.sync.sigma_ms.filter(|v| v.is_finite()),
                ..self.sync
            },
            ..self.clone()
        };
        serde_json::to_vec(&clean).unwrap_or_default()
    }

    /// Reads a state payload (for clients).
    ///
    /// # Errors
    /// [`PayloadError`] for an empty, oversized or malformed payload, or one that is not a device state.
    pub fn parse(payload: &[u8]) -> Result<DeviceState, PayloadError> {
        let map = json_object(payload)?;
        serde_path_to_error::deserialize(serde_json::Value::Object(map))
            .map_err(|e| PayloadError::Json(format!("{}: {}", e.path(), e.inner())))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::{json, Value};

    #[test]
    fn round_trips_and_uses_the_documented_names() {
        let s = DeviceState {
            t_nanos: 1,
            mode: DeviceMode::Capturing,
            profiles: 10,
            points: 7000,
            profile_rate_hz: 200.0,
            pose_rate_hz: 50.0,
            pose_age_ms: Some(8.5),
            sync: SyncState { source: SyncSource::RobotTime, latency_ms: 8.1, sigma_ms: Some(1.1) },
            last_error: Some("disk cap reached".into()),
            ..DeviceState::default()
        };
        assert_eq!(DeviceState::parse(&s.to_json()).unwrap(), s);
        let v: Value = serde_json::from_slice(&s.to_json()).unwrap();
        assert_eq!(v["mode"], json!("capturing"));
        assert_eq!(v["sync"]["source"], json!("robot_time"));
        assert_eq!(v["seq_gaps"], json!(0));
    }

    #[test]
    fn non_finite_values_do_not_break_the_payload() {
        let s = DeviceState { profile_rate_hz: f64::NAN, pose_age_ms: Some(f64::INFINITY), ..DeviceState::default() };
        let back = DeviceState::parse(&s.to_json()).unwrap();
        assert_eq!((back.profile_rate_hz, back.pose_age_ms), (0.0, None));
    }

    #[test]
    fn refuses_what_is_not_a_state() {
        assert_eq!(DeviceState::parse(b""), Err(PayloadError::Empty));
        assert!(matches!(DeviceState::parse(b"[]"), Err(PayloadError::NotObject(_))));
        let e = DeviceState::parse(br#"{"t_nanos":1,"mode":"flying"}"#).unwrap_err();
        assert!(e.to_string().contains("mode"), "{e}");
    }
}
