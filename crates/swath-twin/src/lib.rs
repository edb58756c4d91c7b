//! # swath-twin — the digital twin of a scanning cell
//!
//! One job: produce realistic, reproducible scanner data WITH its ground truth, so every other
//! crate can be tested against independent truth and `swath demo` runs without hardware.
//!
//! ## Concepts
//! * [`scene::Scene`] — one triangle mesh in the robot base frame with per-triangle materials
//!   (reflectance) and named parts carrying their true dimensions; built-ins via
//!   [`scene::builtin_scene`] (steel node, ceramic plates on a belt, double-hull cell, NDE plate,
//!   sphere, flat plate, cuboid — see [`scenes`]), user meshes via [`scene::Scene::from_mesh`],
//!   closed outward building blocks in [`primitives`].
//! * [`Raycaster`] — swath-mesh's watertight f64 ray casting (no holes along mesh edges) and
//!   closest-point queries over its own BVH, re-exported; [`distance`] turns it into ground-truth
//!   accuracy against a scene (point-to-surface distances and their statistics), [`seam_truth`]
//!   the measure of detected weld seams against a scene's true junctions.
//! * Simulated sensors ([`profiler`], [`lidar`], behind [`scanner`]) ray cast the scene from a
//!   true sensor pose; robots, conveyors and rotary stages ([`robot`], [`conveyor`], [`rotary`],
//!   [`motion`], [`sweep`]) move them and report poses with latency and jitter ([`noise`]).
//! * [`seam_truth`] — the steel node's true weld junctions and the score of reported seam paths
//!   against them (recall, false length), for the seam tests, the device's `DetectEdge` test and
//!   the demo.
//!
//! ## Frames and units
//! Scenes live in `base` (the robot base, or conveyor / stage frame; = `world` unless a cell
//! says otherwise); each part has `base_from_part`; sensors are placed by `base_from_sensor`
//! (= `base_from_flange · flange_from_sensor`). Millimetres, radians, nanosecond stamps; scene
//! vertices are f32, all ray and distance maths f64. Every random draw comes from a fixed seed.

pub mod conveyor;
pub mod distance;
pub mod double_hull_capture;
pub mod error;
pub mod lidar;
pub mod motion;
pub mod noise;
pub mod plans;
pub mod primitives;
pub mod profiler;
pub mod robot;
pub mod rotary;
pub mod scanner;
pub mod scene;
pub mod scenes;
pub mod seam_truth;
pub mod sweep;

pub use conveyor::{simulate_conveyor, ConveyorModel, ConveyorRecording, ConveyorSweepConfig};
pub use distance::{distances_to_surface, stats, DistanceStats};
pub use double_hull_capture::{double_hull_cloud, nominal_base_from_lidar, DoubleHullCapture, ObstacleTruth, NOMINAL_LIDAR_MM};
pub use error::{Error, Result};
pub use lidar::LidarModel;
pub use motion::{spherical_sweeps, steel_node_sweeps, ArcOrientation, ArcPath, LinearPath, MotionProfile, Path, Trajectory};
pub use profiler::ProfilerModel;
pub use robot::{PoseSample, RobotStreamModel};
pub use rotary::{simulate_rotary, vertical_scan_mount, RotaryRecording, RotaryStage, RotarySweepConfig};
pub use scanner::{Simulated, SimulatedScanner, SimulatedSensor, Surface};
pub use scene::{builtin_scene, builtin_scene_names, Material, Part, Scene};
pub use seam_truth::{score_seams, ReportedPath, SeamScore, TrueJunction};
pub use swath_mesh::{Closest, Hit, Raycaster};
pub use sweep::{simulate_sweep, simulate_sweep_on, Stamping, SweepConfig, SweepRecording};
