//! What the robot device needs of a motion engine: the seam between the device's command logic
//! and swath-simcell's `RobotEngine` (implemented for it in `engine.rs`; the unit tests use a
//! constant-speed engine).

use swath_geom::Iso3;

/// Why a motion was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MotionRefused {
    /// The robot is moving.
    #[error("{0}")]
    Busy(String),
    /// A target or speed is out of range (non-finite, outside the workspace, speed ≤ 0 or too fast).
    #[error("{0}")]
    Invalid(String),
}

/// A motion that started.
#[derive(Debug, Clone, PartialEq)]
pub struct Started {
    /// When it ends, Unix epoch ns.
    pub end_nanos: i64,
    /// Path length, mm.
    pub length_mm: f64,
    /// The robot's true motion plan as JSON, retained on `<robot>/sim/motion`.
    pub plan_json: Vec<u8>,
}

/// A robot motion engine.
pub trait Motion {
    /// Starts a straight move of the TCP to `target` (`base_from_tcp`, mm) at `speed_mm_s`.
    fn move_linear(&mut self, target: Iso3, speed_mm_s: f64, now: i64) -> Result<Started, MotionRefused>;
    /// Starts a path through `targets` at `speed_mm_s`.
    fn run_path(&mut self, targets: &[Iso3], speed_mm_s: f64, now: i64) -> Result<Started, MotionRefused>;
    /// The true TCP pose at `t` (ns).
    fn pose_at(&self, t: i64) -> Iso3;
    /// The current plan as JSON (the standstill plan before any motion).
    fn plan_json(&self) -> Vec<u8>;
}
