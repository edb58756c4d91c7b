//! OpenCV FileStorage YAML scan lines (real data).
//!
//! One laser profile per file, as written by OpenCV's `cv::FileStorage`:
//!
//! ```text
//! %YAML:1.0
//! ---
//! scan_line: [ 1.63199997e+01, 0., -1.16626301e+01, 1.63500004e+01, 0.,
//!     -1.15686703e+01, .Nan, .Nan, .Nan, … ]
//! ```
//!
//! The sequence holds `x0, y0, z0, x1, y1, z1, …` in millimetres in the sensor frame. The laser
//! plane is the sensor's X–Z plane, so every finite `y` must be 0 (within [`Y_TOLERANCE_MM`]).
//! Samples with any non-finite coordinate (`.Nan`, `.Inf`) are kept as invalid samples (NaN) at
//! their index — never dropped.
//!
//! The first key holding a flow sequence is read, whatever its name; a key holding an
//! `!!opencv-matrix` (`rows`, `cols`, `dt`, `data: [ … ]`) is accepted too, and its element
//! count is checked against `rows × cols × channels`.

use std::path::Path;

use swath_cloud::Profile;

use crate::error::{Error, Location, Result};

/// Largest |y| (mm) accepted for a sample that should lie in the laser plane (y = 0).
pub const Y_TOLERANCE_MM: f64 = 1e-3;

/// One number of the sequence and the 1-based line it was on.
struct Token {
    value: f64,
    line: usize,
}

/// Parses one OpenCV YAML scan line into a [`Profile`] (x, z in mm, sensor frame; stamp and
/// sequence number 0). `source_name` names the input in errors.
pub fn parse_scan_line_yaml(bytes: &[u8], source_name: &str) -> Result<Profile> {
    let text = std::str::from_utf8(bytes)
        .map_err(|e| Error::malformed(source_name, Location::Byte(e.valid_up_to() as u64), "UTF-8 text", "invalid UTF-8"))?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text); // a byte-order mark is not data
    let lines: Vec<&str> = text.lines().collect();
    let (key_line, key, rest) = find_sequence_key(&lines, source_name)?;
    let tokens = if rest.trim_start().starts_with("!!opencv-matrix") {
        read_opencv_matrix(&lines, key_line, key, source_name)?
    } else {
        read_flow_sequence(&lines, key_line, rest, source_name)?.0
    };
    profile_from_triplets(&tokens, key_line, source_name)
}

/// Reads and parses an OpenCV YAML scan line file (see [`parse_scan_line_yaml`]).
pub fn read_scan_line_yaml_file(path: &Path) -> Result<Profile> {
    let bytes = std::fs::read(path).map_err(|e| Error::io("read", path, e))?;
    parse_scan_line_yaml(&bytes, &path.display().to_string())
}

/// Finds the first top-level `key: [` or `key: !!opencv-matrix`; returns its 0-based line
/// index, the key and the text after the colon.
fn find_sequence_key<'a>(lines: &[&'a str], source_name: &str) -> Result<(usize, &'a str, &'a str)> {
    for (i, line) in lines.iter().enumerate() {
        let trimmed = line.trim();
        if trimmed.is_empty() || trimmed.starts_with('%') || trimmed.starts_with('#') || trimmed == "---" {
            continue;
        }
        if let Some((key, rest)) = line.split_once(':') {
            let value = rest.trim_start();
            if value.starts_with('[') || value.starts_with("!!opencv-matrix") {
                return Ok((i, key.trim(), rest));
            }
        }
    }
    let found = if lines.iter().all(|l| l.trim().is_empty()) { "an empty input" } else { "no key holding a sequence" };
    Err(Error::malformed(source_name, Location::Whole, "a key holding a sequence `[ x0, y0, z0, … ]`", found))
}

/// Parses the flow sequence that starts with `[` in `first_rest` (on line `start`) and may run
/// over following lines. Returns the numbers and the 0-based index of the line holding `]`.
fn read_flow_sequence(lines: &[&str], start: usize, first_rest: &str, source_name: &str) -> Result<(Vec<Token>, usize)> {
    let mut tokens = Vec::new();
    let Some(open) = first_rest.find('[') else {
        return Err(Error::malformed(source_name, Location::Line(start + 1), "'['", first_rest.trim()));
    };
    let mut segment = &first_rest[open + 1..];
    let mut index = start;
    loop {
        let (body, closed) = match segment.find(']') {
            Some(close) => (&segment[..close], Some(&segment[close + 1..])),
            None => (segment, None),
        };
        parse_numbers(body, index + 1, source_name, &mut tokens)?;
        if let Some(after) = closed {
            let after = after.trim();
            if !after.is_empty() && !after.starts_with('#') {
                return Err(Error::malformed(source_name, Location::Line(index + 1), "end of line after ']'", after));
            }
            return Ok((tokens, index));
        }
        index += 1;
        match lines.get(index) {
            Some(next) => segment = next,
            None => {
                return Err(Error::malformed(
                    source_name,
                    Location::Line(lines.len()),
                    format!("']' closing the sequence opened on line {}", start + 1),
                    "end of input",
                ))
            }
        }
    }
}

/// Splits `body` on commas and whitespace and parses every piece as a YAML float.
fn parse_numbers(body: &str, line: usize, source_name: &str, out: &mut Vec<Token>) -> Result<()> {
    for piece in body.split(|c: char| c == ',' || c.is_whitespace()).filter(|p| !p.is_empty()) {
        let value = parse_yaml_float(piece)
            .ok_or_else(|| Error::malformed(source_name, Location::Line(line), "a number (or .Nan / .Inf)", format!("'{piece}'")))?;
        out.push(Token { value, line });
    }
    Ok(())
}

/// A YAML 1.1 float as OpenCV writes it: plain decimal, `.Nan`, `.Inf`, `-.Inf`.
fn parse_yaml_float(piece: &str) -> Option<f64> {
    match piece.to_ascii_lowercase().as_str() {
        ".nan" => Some(f64::NAN),
        ".inf" | "+.inf" => Some(f64::INFINITY),
        "-.inf" => Some(f64::NEG_INFINITY),
        _ => piece.parse::<f64>().ok(),
    }
}

/// Reads an `!!opencv-matrix` block under `key` (line `key_line`): its `rows`, `cols`, `dt`
/// and `data` entries; checks the element count.
fn read_opencv_matrix(lines: &[&str], key_line: usize, key: &str, source_name: &str) -> Result<Vec<Token>> {
    let mut rows = None;
    let mut cols = None;
    let mut channels = 1usize;
    let mut index = key_line + 1;
    while let Some(line) = lines.get(index) {
        let Some((field, value)) = line.split_once(':') else {
            index += 1;
            continue;
        };
        let at = Location::Line(index + 1);
        match field.trim() {
            "rows" => rows = Some(parse_count(value, at, "rows", source_name)?),
            "cols" => cols = Some(parse_count(value, at, "cols", source_name)?),
            "dt" => channels = channels_of(value.trim()),
            "data" => {
                let (tokens, _) = read_flow_sequence(lines, index, value, source_name)?;
                let (Some(rows), Some(cols)) = (rows, cols) else {
                    return Err(Error::malformed(
                        source_name,
                        at,
                        format!("'rows' and 'cols' before 'data' in matrix '{key}'"),
                        "'data' first",
                    ));
                };
                let expected = rows * cols * channels;
                if tokens.len() != expected {
                    return Err(Error::malformed(
                        source_name,
                        at,
                        format!("{expected} values ({rows} rows × {cols} cols × {channels} channels)"),
                        format!("{} values", tokens.len()),
                    ));
                }
                return Ok(tokens);
            }
            _ => {}
        }
        index += 1;
    }
    Err(Error::malformed(source_name, Location::Line(key_line + 1), format!("a 'data: [ … ]' entry in matrix '{key}'"), "end of input"))
}

/// A non-negative integer field of a matrix header.
fn parse_count(value: &str, at: Location, field: &str, source_name: &str) -> Result<usize> {
    value.trim().parse::<usize>().map_err(|_| Error::malformed(source_name, at, format!("an integer '{field}'"), value.trim()))
}

/// Channel count of an OpenCV `dt` string such as `f`, `d` or `3f`.
fn channels_of(dt: &str) -> usize {
    let digits: String = dt.trim_matches('"').chars().take_while(char::is_ascii_digit).collect();
    digits.parse().unwrap_or(1)
}

/// Groups the numbers into (x, y, z) samples; non-finite samples become invalid (NaN) and a
/// finite |y| above [`Y_TOLERANCE_MM`] is an error.
fn profile_from_triplets(tokens: &[Token], key_line: usize, source_name: &str) -> Result<Profile> {
    if tokens.is_empty() {
        return Err(Error::malformed(source_name, Location::Line(key_line + 1), "at least one (x, y, z) sample", "an empty sequence"));
    }
    if !tokens.len().is_multiple_of(3) {
        let last = tokens.last().map_or(key_line + 1, |t| t.line);
        return Err(Error::malformed(
            source_name,
            Location::Line(last),
            "a multiple of 3 values (x, y, z per sample)",
            format!("{} values", tokens.len()),
        ));
    }
    let samples = tokens.len() / 3;
    let mut x_mm = Vec::with_capacity(samples);
    let mut z_mm = Vec::with_capacity(samples);
    for (k, t) in tokens.chunks_exact(3).enumerate() {
        let (x, y, z) = (t[0].value, t[1].value, t[2].value);
        if !(x.is_finite() && y.is_finite() && z.is_finite()) {
            x_mm.push(f32::NAN);
            z_mm.push(f32::NAN);
            continue;
        }
        if y.abs() > Y_TOLERANCE_MM {
            return Err(Error::malformed(
                source_name,
                Location::Line(t[1].line),
                format!("y = 0 mm (within {Y_TOLERANCE_MM} mm) for sample {k}: the laser plane is the sensor's X–Z plane"),
                format!("y = {y} mm"),
            ));
        }
        x_mm.push(x as f32);
        z_mm.push(z as f32);
    }
    Ok(Profile::new(0, 0, x_mm, z_mm)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_samples_stay_in_place() {
        let text = "%YAML:1.0\n---\nscan_line: [ 1., 0., 2., .Nan, .Nan, .Nan,\n  3.5e+00, 0., -4. ]\n";
        let p = parse_scan_line_yaml(text.as_bytes(), "t").unwrap();
        assert_eq!(p.len(), 3);
        assert_eq!((p.x_mm[0], p.z_mm[0]), (1.0, 2.0));
        assert!(!p.is_valid(1));
        assert_eq!((p.x_mm[2], p.z_mm[2]), (3.5, -4.0));
    }

    #[test]
    fn opencv_matrix_is_read_and_counted() {
        let text = "%YAML:1.0\n---\npts: !!opencv-matrix\n   rows: 2\n   cols: 3\n   dt: d\n   data: [ 1., 0., 2.,\n     3., 0., 4. ]\n";
        let p = parse_scan_line_yaml(text.as_bytes(), "t").unwrap();
        assert_eq!(p.x_mm, vec![1.0, 3.0]);
        assert_eq!(p.z_mm, vec![2.0, 4.0]);
        let three_channel = "pts: !!opencv-matrix\n   rows: 1\n   cols: 2\n   dt: \"3f\"\n   data: [ 1., 0., 2., 3., 0., 4. ]\n";
        assert_eq!(parse_scan_line_yaml(three_channel.as_bytes(), "t").unwrap().x_mm, vec![1.0, 3.0]);
        let bad = text.replace("rows: 2", "rows: 3");
        let err = parse_scan_line_yaml(bad.as_bytes(), "t").unwrap_err().to_string();
        assert!(err.contains("9 values") && err.contains("found 6 values"), "{err}");
    }
}
