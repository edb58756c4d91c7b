//! The measurement file: what `swath measure part --json` prints — one part object, or
//! `{"parts": [...]}` with `--all` (and with `--fit-plane`, whose first part is the board) — read
//! into the one part the robot is sent.
//!
//! Which part: `--part N` picks the N-th of the list (from 1); without it, the first part that is
//! not the support board (`"role": "board"`). `swath measure part --all` lists the largest first,
//! so by default the robot gets the largest part.

use serde_json::Value;

use crate::error::{Error, Result};

/// One part as the robot gets it, in the measurement's frame (mm; x, y on the conveyor, z height).
#[derive(Debug, Clone, PartialEq)]
pub struct Measurement {
    /// Centre of the part's projection, mm.
    pub center: [f64; 2],
    /// The border, clockwise seen from above, as measured (before resampling), mm.
    pub border: Vec<[f64; 2]>,
    /// Height of the part next to its border (the rim height), mm.
    pub border_height_mm: f64,
    /// Height of the part's top, mm.
    pub top_height_mm: f64,
}

/// Parses the measurement file's text and picks the part (`part`: 1-based, `None` = the rule
/// above).
///
/// # Errors
/// Not JSON, no part, a missing or non-finite field (named by its JSON path), fewer than three
/// border points, or a `part` beyond the list.
pub fn parse_measurement(text: &str, part: Option<usize>) -> Result<Measurement> {
    let root: Value = serde_json::from_str(text).map_err(|e| Error::Json(e.to_string()))?;
    let (value, path) = choose_part(&root, part)?;
    part_from_json(value, &path)
}

/// The chosen part's object and its JSON path.
fn choose_part(root: &Value, part: Option<usize>) -> Result<(&Value, String)> {
    let Some(parts) = root.get("parts") else {
        if !root.is_object() {
            return Err(field("", "the measurement must be a JSON object (one part, or {\"parts\": [...]})"));
        }
        return match part {
            None | Some(1) => Ok((root, String::new())),
            Some(asked) => Err(Error::NoSuchPart { asked, available: 1 }),
        };
    };
    let list = parts.as_array().ok_or_else(|| field("parts", "must be an array of parts"))?;
    let index = match part {
        Some(asked) if asked == 0 || asked > list.len() => return Err(Error::NoSuchPart { asked, available: list.len() }),
        Some(asked) => asked - 1,
        None => list
            .iter()
            .position(|p| p.get("role").and_then(Value::as_str) != Some("board"))
            .ok_or_else(|| field("parts", "holds no part (an empty list, or only the board)"))?,
    };
    Ok((&list[index], format!("parts[{index}]")))
}

fn part_from_json(value: &Value, path: &str) -> Result<Measurement> {
    let name = |key: &str| if path.is_empty() { key.to_string() } else { format!("{path}.{key}") };
    let center = pair(value.get("center"), &name("center"))?;
    let border_path = name("border");
    let list = value
        .get("border")
        .ok_or_else(|| field(&border_path, "missing"))?
        .as_array()
        .ok_or_else(|| field(&border_path, "must be an array of [x, y] points"))?;
    let border = list.iter().enumerate().map(|(k, p)| pair(Some(p), &format!("{border_path}[{k}]"))).collect::<Result<Vec<_>>>()?;
    if border.len() < 3 {
        return Err(field(&border_path, &format!("holds {} point(s); a rim needs at least 3", border.len())));
    }
    Ok(Measurement {
        center,
        border,
        border_height_mm: number(value.get("border_height_mm"), &name("border_height_mm"))?,
        top_height_mm: number(value.get("top_height_mm"), &name("top_height_mm"))?,
    })
}

fn pair(value: Option<&Value>, path: &str) -> Result<[f64; 2]> {
    let list = value.ok_or_else(|| field(path, "missing"))?.as_array().ok_or_else(|| field(path, "must be [x, y]"))?;
    if list.len() != 2 {
        return Err(field(path, &format!("must be [x, y], got {} number(s)", list.len())));
    }
    Ok([number(list.first(), &format!("{path}[0]"))?, number(list.get(1), &format!("{path}[1]"))?])
}

fn number(value: Option<&Value>, path: &str) -> Result<f64> {
    let value = value.ok_or_else(|| field(path, "missing"))?;
    match value.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        _ => Err(field(path, &format!("must be a finite number, got {value}"))),
    }
}

fn field(path: &str, problem: &str) -> Error {
    Error::Field { field: if path.is_empty() { "(top level)".into() } else { path.into() }, problem: problem.into() }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ONE: &str = r#"{"center": [1.5, -2.0], "border": [[0,0],[0,1],[1,1],[1,0]], "border_height_mm": 10.25, "top_height_mm": 12.0}"#;

    #[test]
    fn one_part_object() {
        let m = parse_measurement(ONE, None).expect("parses");
        assert_eq!(m.center, [1.5, -2.0]);
        assert_eq!(m.border.len(), 4);
        assert_eq!(m.border_height_mm, 10.25);
    }

    #[test]
    fn parts_list_skips_the_board_and_honours_part() {
        let text =
            format!(r#"{{"parts": [{}, {}]}}"#, ONE.replace("\"center\"", "\"role\": \"board\", \"center\""), ONE.replace("1.5", "7.0"));
        assert_eq!(parse_measurement(&text, None).expect("parses").center, [7.0, -2.0]);
        assert_eq!(parse_measurement(&text, Some(1)).expect("parses").center, [1.5, -2.0]);
        let err = parse_measurement(&text, Some(3)).expect_err("no third part").to_string();
        assert!(err.contains("holds 2 part(s)"), "{err}");
    }

    #[test]
    fn bad_fields_are_named() {
        let err = parse_measurement(&ONE.replace("[1,1]", "[1,\"x\"]"), None).expect_err("bad").to_string();
        assert!(err.contains("border[2][1]"), "{err}");
        let err = parse_measurement(&ONE.replace("\"border_height_mm\"", "\"b\""), None).expect_err("missing").to_string();
        assert!(err.contains("border_height_mm") && err.contains("missing"), "{err}");
        let err = parse_measurement("{\"parts\": [", None).expect_err("not json").to_string();
        assert!(err.contains("not JSON"), "{err}");
    }
}
