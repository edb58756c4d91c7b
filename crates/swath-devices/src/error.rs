//! Errors of the device protocols: every malformed telegram names what was expected.

/// What went wrong talking to a device.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A telegram that does not follow the protocol: which part, and what was wrong with it.
    #[error("malformed {what}: {why}")]
    Malformed {
        /// The part of the telegram (e.g. "SCIP reply status line").
        what: String,
        /// What was expected and what came.
        why: String,
    },
    /// A checksum that does not match the bytes it covers.
    #[error("checksum mismatch in {what}: computed '{computed}', received '{received}'")]
    Checksum {
        /// The line whose checksum failed.
        what: String,
        /// The checksum of the received bytes.
        computed: char,
        /// The checksum character received.
        received: char,
    },
    /// The device answered with a status other than success.
    #[error("the device refused '{command}': status {status} ({meaning})")]
    Status {
        /// The command's echo.
        command: String,
        /// The two-character status code.
        status: String,
        /// What the status means.
        meaning: String,
    },
    /// The device did not answer in time.
    #[error("no answer from the device within {seconds} s ({what})")]
    Timeout {
        /// Seconds waited.
        seconds: f64,
        /// What was awaited.
        what: String,
    },
    /// A socket or serial-line error.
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

impl Error {
    /// A [`Error::Malformed`] from its two parts.
    pub fn malformed(what: impl Into<String>, why: impl Into<String>) -> Self {
        Self::Malformed { what: what.into(), why: why.into() }
    }
}
