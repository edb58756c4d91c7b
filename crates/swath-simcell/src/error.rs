//! Errors of the simulated devices, each of a [`ErrorKind`] a device maps to a reply code.

/// What kind of mistake an error is, for a device to map onto its reply codes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// The request itself is wrong (a speed out of range, a NaN target, …): `bad_args`.
    BadArgs,
    /// The request is fine but the device cannot take it now (a motion while moving): `wrong_state`.
    WrongState,
    /// Something inside failed (a scene that does not build, a bad configuration): `internal`.
    Internal,
}

/// An error of the simulated robot or profiler.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A speed outside `(0, max]`, mm/s.
    #[error("speed {speed_mm_s} mm/s is out of range: it must be > 0 and ≤ {max_mm_s} mm/s")]
    BadSpeed {
        /// The speed asked for, mm/s.
        speed_mm_s: f64,
        /// The engine's highest speed, mm/s.
        max_mm_s: f64,
    },
    /// A pose with a NaN or infinite component.
    #[error("{what} is not finite")]
    NotFinite {
        /// Which pose, e.g. "target 3".
        what: String,
    },
    /// A target outside the engine's workspace.
    #[error("{what} at ({x:.1}, {y:.1}, {z:.1}) mm is outside the workspace: {why}")]
    OutsideWorkspace {
        /// Which pose, e.g. "target".
        what: String,
        /// Position, base frame, mm.
        x: f64,
        /// Position, base frame, mm.
        y: f64,
        /// Position, base frame, mm.
        z: f64,
        /// The limit it breaks.
        why: String,
    },
    /// A path without targets.
    #[error("the path has no targets")]
    EmptyPath,
    /// A motion asked for while the robot still moves.
    #[error("the robot is moving until {until_nanos} ns (Unix epoch); wait for the motion to end")]
    Busy {
        /// When the current motion ends, Unix-epoch ns.
        until_nanos: i64,
    },
    /// A motion plan that does not parse or does not make sense.
    #[error("bad motion plan: {0}")]
    BadPlan(String),
    /// A configuration value out of range.
    #[error("bad {what}: {value} ({why})")]
    BadConfig {
        /// The parameter, with its unit.
        what: String,
        /// Its value.
        value: f64,
        /// The rule it breaks.
        why: String,
    },
    /// A scene or sensor model error from the twin.
    #[error(transparent)]
    Twin(#[from] swath_twin::Error),
    /// A cell configuration error.
    #[error(transparent)]
    Cell(#[from] swath_cell::Error),
}

impl Error {
    /// The kind of the error (what reply code a device answers with).
    pub fn kind(&self) -> ErrorKind {
        match self {
            Error::BadSpeed { .. } | Error::NotFinite { .. } | Error::OutsideWorkspace { .. } | Error::EmptyPath | Error::BadPlan(_) => {
                ErrorKind::BadArgs
            }
            Error::Busy { .. } => ErrorKind::WrongState,
            Error::BadConfig { .. } | Error::Twin(_) | Error::Cell(_) => ErrorKind::Internal,
        }
    }

    pub(crate) fn bad_config(what: &str, value: f64, why: &str) -> Self {
        Error::BadConfig { what: what.into(), value, why: why.into() }
    }
}

/// Result with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
