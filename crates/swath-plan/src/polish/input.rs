//! Reading a part measurement (`swath measure part --json`, one part or `{"parts": [...]}`):
//! its centre, clockwise border and border height, checked field by field. Which part: `part`
//! (from 1), else the first that is not the support board (`"role": "board"`).

use serde::Deserialize;
use serde_json::Value;

use crate::error::{Error, Result};

/// One measured part, in the measurement's frame (x, y mm on the support, z height, mm).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct PartRim {
    /// Centre of the part's projection, mm.
    pub center: [f64; 2],
    /// The border, clockwise seen from above, mm.
    pub border: Vec<[f64; 2]>,
    /// Height of the part next to its border (the rim height), mm.
    pub border_height_mm: f64,
}

/// The chosen part of a measurement's text and its number (from 1).
///
/// # Errors
/// [`Error::Input`] naming the field: not JSON, no such part, a missing field, fewer than three
/// border points.
pub fn read_part(text: &str, part: Option<usize>) -> Result<(usize, PartRim)> {
    let root: Value = serde_json::from_str(text).map_err(|e| bad("(file)", &e.to_string()))?;
    let (value, number, path) = match root.get("parts") {
        None => match part {
            None | Some(1) => (&root, 1, String::new()),
            Some(n) => return Err(bad("--part", &format!("part {n} asked, the file holds one part"))),
        },
        Some(list) => {
            let list = list.as_array().ok_or_else(|| bad("parts", "must be an array of parts"))?;
            let index = match part {
                Some(n) if n == 0 || n > list.len() => {
                    return Err(bad("--part", &format!("part {n} asked, the file holds {} (from 1)", list.len())))
                }
                Some(n) => n - 1,
                None => list
                    .iter()
                    .position(|p| p.get("role").and_then(Value::as_str) != Some("board"))
                    .ok_or_else(|| bad("parts", "holds no part (an empty list, or only the board)"))?,
            };
            (&list[index], index + 1, format!("parts[{index}]"))
        }
    };
    let rim: PartRim =
        serde_json::from_value(value.clone()).map_err(|e| bad(if path.is_empty() { "(part)" } else { &path }, &e.to_string()))?;
    if rim.border.len() < 3 {
        return Err(bad(&format!("{path}.border"), &format!("{} point(s); a rim needs at least 3", rim.border.len())));
    }
    Ok((number, rim))
}

fn bad(field: &str, message: &str) -> Error {
    Error::Input { input: "measurement", field: field.trim_start_matches('.').into(), message: message.into() }
}
