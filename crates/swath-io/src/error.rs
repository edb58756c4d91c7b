//! Errors of the file-format crate. Every malformed-input error names the source (usually a
//! path), where in it (line or byte offset) and what was expected.

use std::fmt;

/// Where in an input a problem was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Location {
    /// 1-based line number of a text input.
    Line(usize),
    /// 0-based byte offset into a binary input.
    Byte(u64),
    /// The header of a file.
    Header,
    /// The input as a whole (e.g. it ended too early).
    Whole,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Line(l) => write!(f, "line {l}"),
            Location::Byte(b) => write!(f, "byte {b}"),
            Location::Header => write!(f, "header"),
            Location::Whole => write!(f, "input"),
        }
    }
}

/// Everything that can go wrong reading or writing a file.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The operating system refused. The OS error is the [`source`](std::error::Error::source)
    /// and is not repeated in the message (error reporters such as anyhow print it after it).
    #[error("cannot {action} {path}")]
    Io {
        /// "read", "write", "create" …
        action: &'static str,
        /// The path.
        path: String,
        /// The OS error.
        source: std::io::Error,
    },
    /// The input is not what its format requires.
    #[error("{at}: expected {expected}, found {found} (in {source_name})")]
    Malformed {
        /// File path or other name of the input.
        source_name: String,
        /// Where.
        at: Location,
        /// What the format requires there.
        expected: String,
        /// What was there.
        found: String,
    },
    /// A file extension Swath does not know.
    #[error("unknown file format '{extension}' (known: {known}) for {path}")]
    UnknownFormat {
        /// The extension seen.
        extension: String,
        /// The extensions Swath knows.
        known: &'static str,
        /// The path.
        path: String,
    },
    /// A valid file using a feature Swath does not support.
    #[error("unsupported: {what} (in {source_name})")]
    Unsupported {
        /// What is not supported.
        what: String,
        /// File path or other name of the input.
        source_name: String,
    },
    /// Writing in the format asked for would lose data (attributes, triangles, the grid …).
    #[error("{path}: {format} cannot hold {lost}")]
    WouldLose {
        /// The path being written.
        path: String,
        /// The format's name.
        format: &'static str,
        /// What would be lost, as one phrase.
        lost: String,
    },
    /// Data handed to a writer is inconsistent.
    #[error(transparent)]
    Cloud(#[from] swath_cloud::Error),
    /// A mesh with a bad triangle index.
    #[error(transparent)]
    Mesh(#[from] swath_mesh::BadTriangle),
}

impl Error {
    /// A [`Error::Malformed`] with the pieces given.
    pub fn malformed(source_name: &str, at: Location, expected: impl Into<String>, found: impl Into<String>) -> Self {
        Error::Malformed { source_name: source_name.to_string(), at, expected: expected.into(), found: found.into() }
    }

    /// An [`Error::Io`] for `path`.
    pub fn io(action: &'static str, path: &std::path::Path, source: std::io::Error) -> Self {
        Error::Io { action, path: path.display().to_string(), source }
    }
}

/// Result with the I/O [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
