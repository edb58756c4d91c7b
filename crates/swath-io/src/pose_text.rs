//! Pose text files (real data): one pose per row.
//!
//! ```text
//! # x y z w p r   (mm, deg — FANUC)
//! -683.432 1182.213 591.413 178.562 -0.060 177.524
//! -669.571,1182.217,591.370,178.563,-0.059,177.524
//! ```
//!
//! Fields are separated by whitespace and/or commas; `#` starts a comment (whole line or the
//! rest of a line); blank lines are skipped. Every row must have the column count of the
//! pose convention and only finite numbers; errors name the 1-based line.

use std::path::Path;

use swath_geom::pose::{iso_from_values, Convention};
use swath_geom::Iso3;

use crate::error::{Error, Location, Result};

/// The numbers of one pose row and the 1-based line it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseRow {
    /// 1-based line number in the input.
    pub line: usize,
    /// The values in file order (units as the convention speaks them).
    pub values: Vec<f64>,
}

/// Splits the input into pose rows of numbers (comments and blank lines skipped), checking that
/// every field is a finite number.
pub fn parse_pose_rows(bytes: &[u8], source_name: &str) -> Result<Vec<PoseRow>> {
    let text = std::str::from_utf8(bytes)
        .map_err(|e| Error::malformed(source_name, Location::Byte(e.valid_up_to() as u64), "UTF-8 text", "invalid UTF-8"))?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text); // a byte-order mark is not data
    let mut rows = Vec::new();
    for (index, raw) in text.lines().enumerate() {
        let content = raw.split('#').next().unwrap_or("");
        let fields: Vec<&str> = content.split(|c: char| c == ',' || c.is_whitespace()).filter(|f| !f.is_empty()).collect();
        if fields.is_empty() {
            continue;
        }
        let at = Location::Line(index + 1);
        let values = fields
            .iter()
            .map(|f| {
                f.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| Error::malformed(source_name, at, "a finite number", format!("'{f}'")))
            })
            .collect::<Result<Vec<f64>>>()?;
        rows.push(PoseRow { line: index + 1, values });
    }
    if rows.is_empty() {
        return Err(Error::malformed(source_name, Location::Whole, "at least one pose row", "no rows (empty or only comments)"));
    }
    Ok(rows)
}

/// Parses pose rows in a robot `convention` (see `swath_geom::pose`: FANUC `x y z w p r` mm/deg,
/// KUKA `x y z a b c`, ABB `x y z qw qx qy qz`, UR metres + rotation vector, URDF, a row-major
/// 4×4 `matrix`) into `base_from_flange` transforms (mm). Errors name the line: a wrong column
/// count for the convention, a bad number, or an invalid pose (e.g. a non-rigid matrix).
pub fn parse_pose_text(bytes: &[u8], source_name: &str, convention: Convention) -> Result<Vec<Iso3>> {
    parse_pose_text_with(bytes, source_name, convention.value_count(), |values| iso_from_values(convention, values))
}

/// Reads a pose text file in a robot `convention` (see [`parse_pose_text`]).
pub fn read_pose_text_file(path: &Path, convention: Convention) -> Result<Vec<Iso3>> {
    let bytes = std::fs::read(path).map_err(|e| Error::io("read", path, e))?;
    parse_pose_text(&bytes, &path.display().to_string(), convention)
}

/// Parses pose rows of exactly `columns` values each and converts them with `to_iso`
/// (e.g. a robot convention from `swath_geom::pose`). A wrong column count or a conversion
/// failure is an error naming the line.
pub fn parse_pose_text_with<F>(bytes: &[u8], source_name: &str, columns: usize, to_iso: F) -> Result<Vec<Iso3>>
where
    F: Fn(&[f64]) -> std::result::Result<Iso3, swath_geom::Error>,
{
    parse_pose_rows(bytes, source_name)?
        .iter()
        .map(|row| {
            let at = Location::Line(row.line);
            if row.values.len() != columns {
                return Err(Error::malformed(
                    source_name,
                    at,
                    format!("{columns} values per pose"),
                    format!("{} values", row.values.len()),
                ));
            }
            to_iso(&row.values).map_err(|e| Error::malformed(source_name, at, "a valid pose", e.to_string()))
        })
        .collect()
}

/// Reads a pose text file and converts its rows with `to_iso` (see [`parse_pose_text_with`]).
pub fn read_pose_text_file_with<F>(path: &Path, columns: usize, to_iso: F) -> Result<Vec<Iso3>>
where
    F: Fn(&[f64]) -> std::result::Result<Iso3, swath_geom::Error>,
{
    let bytes = std::fs::read(path).map_err(|e| Error::io("read", path, e))?;
    parse_pose_text_with(&bytes, &path.display().to_string(), columns, to_iso)
}
