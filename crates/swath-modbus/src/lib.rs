//! # swath-modbus — Modbus TCP for the ceramic cell
//!
//! The robot is the Modbus client, Swath the server: the latest part measurement (`swath measure
//! part --json`: centre, the clockwise rim resampled to a fixed count, rim height) is published in
//! holding registers with a job counter, a sequence number, a ready flag and a "new part"
//! handshake the robot acknowledges by writing the job number back (docs/modbus.md).
//!
//! * [`measurement`] — the file, and which part of it is sent;
//! * [`resample`] — the rim resampled by arc length;
//! * [`map`] — the register map: addresses, types (i32 µm, u32 high word first);
//! * [`registers`] — the register image and the handshake;
//! * [`service`] — the tokio-modbus service: functions 3, 6, 16; exceptions for the rest;
//! * [`server`] — the TCP server and the file watcher.
//!
//! Lengths are millimetres in the measurement's own frame (x, y on the conveyor, z height), sent
//! as micrometres.

pub mod error;
pub mod map;
pub mod measurement;
pub mod registers;
pub mod resample;
pub mod server;
pub mod service;

pub use error::{Error, Result};
pub use measurement::{parse_measurement, Measurement};
pub use registers::Registers;
pub use server::{serve, Event, ServeOptions};
