//! The crate's errors: a measurement file that cannot be used (naming the field), a server that
//! cannot start.

use std::path::PathBuf;

/// Why a measurement could not be published or the server could not run.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The measurement file could not be read.
    #[error("cannot read the measurement {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// The file is not JSON.
    #[error("the measurement is not JSON: {0}")]
    Json(String),
    /// A field is missing or has the wrong type or value (`field` is its JSON path).
    #[error("measurement field `{field}`: {problem}")]
    Field {
        /// JSON path of the field, e.g. `parts[0].border[3][1]`.
        field: String,
        /// What is wrong with it.
        problem: String,
    },
    /// `--part N` names a part the file does not hold.
    #[error("--part {asked}: the measurement holds {available} part(s) (numbered from 1)")]
    NoSuchPart {
        /// The 1-based part asked for.
        asked: usize,
        /// How many parts the file holds.
        available: usize,
    },
    /// The rim point count cannot be mapped.
    #[error("rim points {0}: must be 1 to {max}", max = crate::map::MAX_RIM_POINTS)]
    RimPoints(usize),
    /// The server's socket could not be bound or served.
    #[error("Modbus server on {addr}: {source}")]
    Serve {
        /// The address it was to listen on.
        addr: String,
        /// What the system said.
        source: std::io::Error,
    },
}

/// Results of this crate.
pub type Result<T> = std::result::Result<T, Error>;
