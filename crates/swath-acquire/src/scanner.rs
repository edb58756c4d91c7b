//! One driver interface for every profile source: recorded sessions now, real sensors (the
//! device service) later, and the twin's simulated sensors through their own adapter.
//!
//! A [`Scanner`] hands out the profiles it measured, one per call, each stamped by the
//! device's clock (ns) with its samples in the sensor frame (X along the line, Z the measuring
//! direction, mm). It never takes the robot's pose: a real sensor cannot know it, and the pose
//! stream reaches acquisition separately. (The twin's simulated sensors do need the true pose
//! to ray cast; they take it through `swath_twin::scanner`, on the simulated side.)

use swath_cloud::Profile;

/// How a scanner measures distance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScannerKind {
    /// Laser triangulation (a line profiler: laser fan plus an offset camera).
    Triangulation,
    /// Time of flight (a 2D LiDAR).
    TimeOfFlight,
}

/// What a scanner is: the facts a pipeline needs before the first profile arrives.
#[derive(Debug, Clone, PartialEq)]
pub struct ScannerInfo {
    /// Model name, e.g. "Keyence LJ-X8400 (simulated)".
    pub model: String,
    /// Measuring principle.
    pub kind: ScannerKind,
    /// Samples in every profile (valid or not).
    pub samples_per_profile: usize,
    /// Highest profile (scan) rate, Hz.
    pub max_rate_hz: f64,
    /// Nearest measurable distance along Z (profiler) or the beam (LiDAR), mm.
    pub min_range_mm: f64,
    /// Farthest measurable distance along Z (profiler) or the beam (LiDAR), mm.
    pub max_range_mm: f64,
}

/// A source of profiles (sensor frame, mm; stamps in ns of the device's clock).
pub trait Scanner {
    /// What can go wrong reading the next profile (a recording never fails: `Infallible`).
    type Error: std::error::Error + Send + Sync + 'static;
    /// Model, kind, samples per profile, rate and range limits.
    fn info(&self) -> ScannerInfo;
    /// The next profile, or `None` once the source has ended (a recording's last profile
    /// was handed out).
    fn next_profile(&mut self) -> Result<Option<Profile>, Self::Error>;
}
