//! Hokuyo SCIP 2.0 — the protocol of Hokuyo's URG, UST and UHG laser range finders, over TCP
//! (Ethernet models, port 10940) or a USB serial line.
//!
//! Sans-IO pieces, each usable by a host or by a device:
//! * [`encoding`] — the 6-bit characters and the line checksum;
//! * [`frame`] — reply frames and an incremental reader; request line splitting;
//! * [`request`] — the commands (`%ST`, `TM`, `PP`, `BM`, `QT`, `GD`/`GE`, `MD`/`ME`, …);
//! * [`status`] — the status codes;
//! * [`params`] — the sensor parameters of `PP` and the key–value lines;
//! * [`scan`] — scan data and the profile frame.
//!
//! [`client`] is the socket edge: a blocking client over any byte stream.

pub mod client;
pub mod encoding;
pub mod frame;
pub mod params;
pub mod request;
pub mod scan;
pub mod status;

pub use client::{Client, StampedScan};
pub use params::SensorParameters;
pub use request::{Request, StepRange};
pub use scan::Scan;
pub use status::Status;

/// The TCP port of Hokuyo's Ethernet sensors.
pub const DEFAULT_PORT: u16 = 10940;
