//! A fake Hokuyo UHG-08LX-class range finder speaking SCIP 2.0 over TCP (docs/devices.md):
//! everything hokuyolx (PyPI) sends on connect and scan — `%ST`, `TM0`/`TM1`/`TM2`, `PP`,
//! `VV`, `II`, `BM`, `QT`, `RS`/`RT`, `%SL`, `GD`/`GE`, `MD`/`ME` — with exact echoes, status
//! lines and checksums, one 24-bit millisecond clock for time queries and scan stamps.

pub mod server;
pub mod session;
pub mod source;

pub use server::{bind, serve, FakeHokuyo};
pub use session::{Measured, Scans, Session, State};
pub use source::TwinScans;
