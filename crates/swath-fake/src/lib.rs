//! # swath-fake — real sensors' protocols, spoken by the twin
//!
//! Each fake answers on loopback exactly what its device would: the protocol comes from
//! swath-devices' sans-IO codecs, the measurements from the digital twin (swath-twin), so a
//! capture through a fake is judged against the twin's truth.
//!
//! * [`hokuyo`] — a Hokuyo UHG-08LX-class range finder speaking SCIP 2.0 over TCP: the session
//!   state machine ([`hokuyo::session`], sans-IO), the twin's scans ([`hokuyo::source`]) and the
//!   TCP server ([`hokuyo::server`]).
//! * [`clock`] — the device's own 24-bit millisecond clock.

pub mod clock;
pub mod hokuyo;

/// What can go wrong starting a fake.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The twin could not build the scene or measure.
    #[error("the twin: {0}")]
    Twin(#[from] swath_twin::Error),
    /// A socket error.
    #[error("{context}: {source}")]
    Io {
        /// What was being done.
        context: String,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, Error>;
