//! Which of the two file kinds a TOML text is: a cell configuration or a calibration file, so
//! that one given where the other is expected fails with its kind named, not "unknown field".

use crate::error::Error;

/// The two TOML file kinds of this crate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// A cell configuration (`--cell`): robot, tool, sensor mount, parts.
    Cell,
    /// A calibration file (`swath calibrate --out`, `--calib`): mount, clock offset, σ.
    Calibration,
}

/// Keys only a cell configuration has.
const CELL_KEYS: [&str; 7] =
    ["world_from_base", "flange_from_tcp", "home_base_from_tcp", "parts", "robot_convention", "pose_rate_hz", "sensor_model"];
/// Keys only a calibration file has.
const CALIBRATION_KEYS: [&str; 4] = ["created", "sigma", "residuals", "source"];

impl FileKind {
    /// What the kind is called in messages.
    pub fn describe(self) -> &'static str {
        match self {
            Self::Cell => "a cell configuration (the file --cell takes)",
            Self::Calibration => "a calibration file (the file `swath calibrate --out` writes and --calib takes)",
        }
    }

    /// The kind `text` looks like from its top-level keys, when it is valid TOML with keys
    /// only one kind has (`None` otherwise).
    pub fn of_text(text: &str) -> Option<Self> {
        let table: toml::Table = toml::from_str(text).ok()?;
        let found = |keys: &[&str]| keys.iter().filter(|k| table.contains_key(**k)).count();
        match (found(&CELL_KEYS), found(&CALIBRATION_KEYS)) {
            (c, 0) if c > 0 => Some(Self::Cell),
            (0, k) if k > 0 => Some(Self::Calibration),
            _ => None,
        }
    }
}

/// The parse error for `text` read as `expected`: names the other kind when it is one.
pub(crate) fn parse_error(text: &str, expected: FileKind, message: String, source_name: &str) -> Error {
    match FileKind::of_text(text) {
        Some(found) if found != expected => Error::WrongKind { expected, found, source_name: source_name.to_string() },
        _ => Error::Parse { message, source_name: source_name.to_string() },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_are_told_apart_by_their_own_keys() {
        assert_eq!(FileKind::of_text("name = 'c'\npose_rate_hz = 250.0\n"), Some(FileKind::Cell));
        assert_eq!(FileKind::of_text("created = 'x'\ntime_offset_ms = 1.0\n"), Some(FileKind::Calibration));
        // Keys both kinds have, no keys, or broken TOML: unknown.
        assert_eq!(FileKind::of_text("time_offset_ms = 1.0\n"), None);
        assert_eq!(FileKind::of_text("created = 'x'\nparts = []\n"), None);
        assert_eq!(FileKind::of_text("= broken"), None);
    }
}
