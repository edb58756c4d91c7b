//! Errors of the cell-configuration crate. Messages carry the offending key, value and unit;
//! paths go last.

/// Everything that can go wrong reading, checking or writing a cell configuration or a
/// calibration file.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The text is not valid TOML, or does not match the schema (unknown or mistyped key).
    #[error("{message} (in {source_name})")]
    Parse {
        /// What the TOML parser said, with line and column.
        message: String,
        /// File path or other name of the input.
        source_name: String,
    },
    /// The file is of the other kind (a cell configuration where a calibration file is
    /// expected, or the reverse).
    #[error("{source_name} is {}, not {}", .found.describe(), .expected.describe())]
    WrongKind {
        /// The kind expected.
        expected: crate::kind::FileKind,
        /// The kind the file is.
        found: crate::kind::FileKind,
        /// File path or other name of the input.
        source_name: String,
    },
    /// A transform table is not one of the accepted forms, or is not rigid.
    #[error("transform '{key}': {reason}")]
    BadTransform {
        /// The key holding the transform, e.g. `flange_from_sensor`.
        key: String,
        /// What is wrong, with the measured value.
        reason: String,
    },
    /// A scalar value is out of its valid range.
    #[error("'{key}' = {value}: {reason}")]
    BadValue {
        /// The key.
        key: String,
        /// The value as written.
        value: String,
        /// What the value must be.
        reason: String,
    },
    /// The configuration could not be written as TOML.
    #[error("cannot write TOML: {0}")]
    Serialize(String),
    /// The operating system refused.
    #[error("cannot {action} {path}: {source}")]
    Io {
        /// "read" or "write".
        action: &'static str,
        /// The path.
        path: String,
        /// The OS error.
        source: std::io::Error,
    },
}

impl Error {
    /// A [`Error::BadValue`] from its parts.
    pub fn bad_value(key: &str, value: impl std::fmt::Display, reason: impl Into<String>) -> Self {
        Error::BadValue { key: key.to_string(), value: value.to_string(), reason: reason.into() }
    }

    /// A [`Error::BadTransform`] from its parts.
    pub fn bad_transform(key: &str, reason: impl Into<String>) -> Self {
        Error::BadTransform { key: key.to_string(), reason: reason.into() }
    }
}

/// Result with the cell [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
