//! Reading the values of a script word: a number, a comma-separated list of numbers, a pose in
//! the script's convention or a position (`X,Y,Z` in the convention's length unit). Every
//! error names the line and the column of the offending number.

use swath_geom::pose::{iso_from_values, Convention};
use swath_geom::{Iso3, Point3};

use super::lex::Word;
use crate::error::{Error, Result};

/// A pose word (all the convention's values) or a position word (three values).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PoseOrPosition {
    /// A full pose, `base_from_tcp` (mm).
    Pose(Iso3),
    /// A position only, mm.
    Position(Point3),
}

/// Millimetres per unit of a convention's lengths: 1000 for `ur` and `urdf` (metres), else 1.
pub fn mm_per_length_unit(convention: Convention) -> f64 {
    match convention {
        Convention::Ur | Convention::Urdf => 1000.0,
        _ => 1.0,
    }
}

/// One finite number; `what` names it in the message (e.g. `speed (mm/s)`).
pub fn number(word: &Word, line: usize, what: &str) -> Result<f64> {
    parse_one(word.text, line, word.column, what)
}

/// A positive, finite number.
pub fn positive(word: &Word, line: usize, what: &str) -> Result<f64> {
    let v = number(word, line, what)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(Error::script(line, word.column, format!("{what} must be > 0, got {v}")))
    }
}

/// A whole number ≥ `min`.
pub fn count(word: &Word, line: usize, what: &str, min: u64) -> Result<u64> {
    match word.text.parse::<u64>() {
        Ok(n) if n >= min => Ok(n),
        Ok(n) => Err(Error::script(line, word.column, format!("{what} must be at least {min}, got {n}"))),
        Err(_) => Err(Error::script(line, word.column, format!("{what}: expected a whole number, got '{}'", word.text))),
    }
}

/// The comma-separated numbers of `word`.
pub fn numbers(word: &Word, line: usize, what: &str) -> Result<Vec<f64>> {
    let mut column = word.column;
    let mut out = Vec::new();
    for part in word.text.split(',') {
        out.push(parse_one(part, line, column, what)?);
        column += part.chars().count() + 1;
    }
    Ok(out)
}

/// A pose in `convention` (its values comma-separated, no spaces), as `base_from_tcp` (mm).
pub fn pose(word: &Word, line: usize, convention: Convention) -> Result<Iso3> {
    match pose_or_position(word, line, convention)? {
        PoseOrPosition::Pose(p) => Ok(p),
        PoseOrPosition::Position(_) => {
            Err(Error::script(line, word.column, format!("expected a full pose here, {}", pose_shape(convention))))
        }
    }
}

/// A position `X,Y,Z` in `convention`'s length unit, in mm.
pub fn position(word: &Word, line: usize, convention: Convention) -> Result<Point3> {
    let values = numbers(word, line, "position")?;
    if values.len() != 3 {
        let unit = if mm_per_length_unit(convention) == 1.0 { "mm" } else { "m" };
        return Err(Error::script(line, word.column, format!("expected a position X,Y,Z ({unit}), got {} values", values.len())));
    }
    Ok(Point3::new(values[0], values[1], values[2]) * mm_per_length_unit(convention))
}

/// A full pose or a position, told apart by how many values the word holds.
pub fn pose_or_position(word: &Word, line: usize, convention: Convention) -> Result<PoseOrPosition> {
    let values = numbers(word, line, "pose")?;
    if values.len() == 3 && convention.value_count() != 3 {
        return Ok(PoseOrPosition::Position(Point3::new(values[0], values[1], values[2]) * mm_per_length_unit(convention)));
    }
    if values.len() != convention.value_count() {
        return Err(Error::script(line, word.column, format!("{}, got {} values", pose_shape(convention), values.len())));
    }
    iso_from_values(convention, &values)
        .map(PoseOrPosition::Pose)
        .map_err(|e| Error::script(line, word.column, format!("not a {convention} pose: {e}")))
}

/// "expected a kuka pose X,Y,Z,A,B,C (mm, mm, mm, deg, deg, deg)".
fn pose_shape(convention: Convention) -> String {
    let names = convention.value_names().join(",");
    let units: Vec<&str> = convention.value_units().iter().map(|u| if u.is_empty() { "-" } else { u }).collect();
    format!("expected a {convention} pose {names} ({})", units.join(", "))
}

fn parse_one(text: &str, line: usize, column: usize, what: &str) -> Result<f64> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(Error::script(line, column, format!("{what}: '{text}' is not a finite number"))),
    }
}
