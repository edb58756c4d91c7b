//! Reading and writing the TOML files, with the path in every error.

use std::path::Path;

use crate::error::{Error, Result};

/// The whole text of `path`.
pub(crate) fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|source| Error::Io { action: "read", path: path.display().to_string(), source })
}

/// Writes `text` to `path`, replacing it.
pub(crate) fn write_text(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|source| Error::Io { action: "write", path: path.display().to_string(), source })
}
