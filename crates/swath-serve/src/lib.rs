//! swath-serve: the devices of the networked cell (issue 9) — the scanner device (`swath serve`)
//! and the simulated robot (`swath robot-sim`) on an MQTT broker.
//!
//! The devices' logic is pure state machines ([`scanner::ScannerDevice`], [`robot::RobotDevice`]):
//! commands, robot states, profiles and clock ticks in, replies and states out, every input
//! stamped by its caller (Unix epoch ns). The processes around them (the link, the profiler
//! thread, the clock) are thin loops that feed them.

pub mod cell_json;
pub mod kuka;
pub mod process;
pub mod rate;
pub mod robot;
pub mod scanner;
pub mod wire;
