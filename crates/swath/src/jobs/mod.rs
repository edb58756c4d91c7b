//! Whole jobs on the digital twin, one per file, each named by what it does.
//!
//! - [`twin_cell`]: the simulated cell as installed — its true mount and pose-stream latency
//!   stay inside; jobs see the nominal (CAD) cell and score themselves against the truth only
//!   through [`twin_cell::TwinCell::truth`].
//! - [`twin_calibration_capture`]: the six cuboid passes of a time + mount calibration.
//! - [`twin_tcp_marker_capture`]: the six touches of the reflective TCP marker.
//! - [`session_sweeps`]: a recorded session cut back into its sweeps.
//! - [`capture_setup`]: the profiler, robot stream and empty session both captures start from.
//! - [`twin_calibration`]: the calibration capture → mount and clock offset, as
//!   `swath simulate --plan calibration` → `swath calibrate time` does it.
//! - [`steel_node_scan`]: the steel-node job — six sweeps, acquisition, accuracy per sweep.
//! - [`streamed_scan`]: the steel-node job streamed to disk, one sweep in memory at a time.
//! - [`steel_node_reconstruct`]: the voxelled sweeps → multiway registration → TSDF mesh →
//!   Taubin → deviation from the reference.
//! - [`steel_node_seams`]: the merged voxelled sweeps → weld seams, scored against the
//!   scene's true junctions.
//! - [`ply_concat`]: sweep PLY files joined into one without loading them.

pub mod capture_setup;
pub mod ply_concat;
pub mod session_sweeps;
pub mod steel_node_reconstruct;
pub mod steel_node_scan;
pub mod steel_node_seams;
pub mod streamed_scan;
pub mod twin_calibration;
pub mod twin_calibration_capture;
pub mod twin_cell;
pub mod twin_tcp_marker_capture;
