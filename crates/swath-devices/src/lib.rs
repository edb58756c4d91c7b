//! # swath-devices — real sensors on their own wire
//!
//! One module per device family. Each protocol is **sans-IO**: codecs that turn bytes into
//! typed messages and back, with no sockets inside, so the same code serves the host-side
//! client, the fake device of `swath-fake` and the fuzz tests. Sockets live at the edge, in
//! each family's `client` module.
//!
//! * [`hokuyo`] — Hokuyo SCIP 2.0 (URG / UST / UHG laser range finders), over TCP or a serial
//!   line: checksums and the 6-bit character encoding, request and reply frames, sensor
//!   parameters, scan data, and a blocking client that yields [`swath_cloud::Profile`]s.
//! * [`clock`] — mapping a device's wrapping millisecond clock to host time.
//!
//! Lengths are millimetres, angles radians; device clocks are milliseconds as the devices
//! count them, host time nanoseconds since the Unix epoch.

pub mod clock;
pub mod error;
pub mod hokuyo;

pub use error::{Error, Result};
