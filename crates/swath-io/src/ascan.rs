//! Ultrasonic A-scan CSV (real data).
//!
//! A header `t_us,el01,el02,…` then one row per time sample: the time in microseconds and one
//! amplitude per trace (arbitrary units). Commas separate the fields; blank lines are skipped.
//! Every row must have as many fields as the header, and every field must be a finite number
//! (a hole in a trace would shift the time base, so it is an error, not a silent gap).

use std::path::Path;

use crate::error::{Error, Location, Result};

/// A set of A-scans sharing one time base.
#[derive(Debug, Clone, PartialEq)]
pub struct AScans {
    /// Sample times, microseconds, one per row.
    pub time_us: Vec<f64>,
    /// Trace names from the header (e.g. `el01`), one per trace.
    pub names: Vec<String>,
    /// `traces[k][i]` is the amplitude of trace `k` at `time_us[i]` (arbitrary units).
    pub traces: Vec<Vec<f32>>,
}

/// Parses an A-scan CSV (see the module doc). `source_name` names the input in errors.
pub fn parse_ascan_csv(bytes: &[u8], source_name: &str) -> Result<AScans> {
    let text = std::str::from_utf8(bytes)
        .map_err(|e| Error::malformed(source_name, Location::Byte(e.valid_up_to() as u64), "UTF-8 text", "invalid UTF-8"))?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text); // a byte-order mark is not data
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = lines.next() else {
        return Err(Error::malformed(source_name, Location::Header, "a header 't_us,<trace names…>'", "an empty input"));
    };
    let names = parse_header(header, source_name)?;
    let mut scans = AScans { time_us: Vec::new(), names, traces: Vec::new() };
    scans.traces = vec![Vec::new(); scans.names.len()];
    for (index, line) in lines {
        push_row(&mut scans, line, index + 1, source_name)?;
    }
    if scans.time_us.is_empty() {
        return Err(Error::malformed(source_name, Location::Whole, "at least one data row after the header", "none"));
    }
    Ok(scans)
}

/// Reads and parses an A-scan CSV file (see [`parse_ascan_csv`]).
pub fn read_ascan_csv_file(path: &Path) -> Result<AScans> {
    let bytes = std::fs::read(path).map_err(|e| Error::io("read", path, e))?;
    parse_ascan_csv(&bytes, &path.display().to_string())
}

/// Trace names of the header; the first column must be the time in microseconds.
fn parse_header(header: &str, source_name: &str) -> Result<Vec<String>> {
    let fields: Vec<&str> = header.split(',').map(str::trim).collect();
    let first = fields.first().copied().unwrap_or("");
    if !first.eq_ignore_ascii_case("t_us") {
        return Err(Error::malformed(source_name, Location::Line(1), "first header column 't_us'", format!("'{first}'")));
    }
    if fields.len() < 2 {
        return Err(Error::malformed(source_name, Location::Line(1), "at least one trace column after 't_us'", "none"));
    }
    Ok(fields[1..].iter().map(|s| s.to_string()).collect())
}

/// Parses one data row (1-based `line`) and appends it.
fn push_row(scans: &mut AScans, line: &str, line_number: usize, source_name: &str) -> Result<()> {
    let at = Location::Line(line_number);
    let expected = scans.names.len() + 1;
    let count = line.split(',').count();
    if count != expected {
        return Err(Error::malformed(
            source_name,
            at,
            format!("{expected} comma-separated fields like the header"),
            format!("{count} fields"),
        ));
    }
    for (column, field) in line.split(',').enumerate() {
        let field = field.trim();
        let value =
            field.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                Error::malformed(source_name, at, format!("a finite number in column {}", column + 1), format!("'{field}'"))
            })?;
        match column {
            0 => scans.time_us.push(value),
            k => scans.traces[k - 1].push(value as f32),
        }
    }
    Ok(())
}
