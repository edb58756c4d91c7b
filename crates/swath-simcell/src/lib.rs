//! # swath-simcell — the simulated devices of the networked cell (no networking here)
//!
//! * [`MotionPlan`] — the robot's true motion as data (JSON: the `<robot>/sim/motion`
//!   payload): `pose_at(t)` is a pure function of the plan.
//! * [`RobotEngine`] — the simulated robot controller: home pose, `MoveLinear`, `RunPath`,
//!   busy / idle, typed validation errors ([`ErrorKind`] → reply codes).
//! * [`StateSampler`] — which robot state to publish when (50 Hz, latency, seeded jitter,
//!   `t` = true sample time, `seq` without gaps).
//! * [`steel_node_cell`] — the steel-node cell (`cells/steel-node.toml`, compiled in) and
//!   [`cell_scene`], the twin scene placed where that cell says the part is.
//! * [`RealTimeProfiler`] — a thread exposing profiles on a fixed real-time schedule, ray
//!   casting the twin scene at the TRUE pose of the current plan ([`SharedPlan`]); drops
//!   and counts what it cannot deliver in time.
//! * [`SyntheticProfiler`] — the same schedule without ray casting (a fixed pattern), for
//!   throughput and memory tests at 16 kHz × 3200.
//!
//! Frames and units: `base_from_tcp` (mm, f64), stamps Unix-epoch ns from the system clock,
//! profiles in the sensor frame (X along the line, Z the measuring direction, mm, f32).

pub mod engine;
pub mod error;
pub mod plan;
pub mod profiler;
pub mod sampler;
mod schedule;
pub mod steel_node_cell;
pub mod synthetic;

pub use engine::{EngineLimits, RobotEngine};
pub use error::{Error, ErrorKind, Result};
pub use plan::{MotionPlan, Segment};
pub use profiler::{ProfilerConfig, RealTimeProfiler, SharedPlan};
pub use sampler::{SampledState, SamplerConfig, StateSampler};
pub use steel_node_cell::{cell_scene, place_scene, steel_node_cell, steel_node_scene, STEEL_NODE_CELL_TOML};
pub use synthetic::{SyntheticConfig, SyntheticProfiler};

/// The system clock now, Unix-epoch ns (0 if the clock is before 1970).
pub fn now_nanos() -> i64 {
    std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos() as i64)
}
