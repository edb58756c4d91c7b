//! XYZ / TXT / CSV: one point per line, values separated by spaces, tabs or commas.
//!
//! Lines starting with `#` are skipped (except Swath's own `# organised <rows> <cols>` note,
//! which restores an organised grid). The first other line is a header when any of its tokens
//! is not a number; it names the columns like PLY properties (`x y z nx ny nz intensity width
//! scan_id row col sensor_x sensor_y sensor_z`, others become scalars; names match built-ins
//! case-insensitively). Columns named intensity / width / scan_id / row / col become integer
//! columns when every value is a whole number in range, named scalars otherwise. A file
//! without a point line (empty, comments only, or a header only) is an error. Without a
//! header: 3 columns are x y z, 6 are x y z nx ny nz, other counts (≥ 3) x y z plus scalars
//! `s3`, `s4`, …. Positions in mm.

use std::io::Write;

use swath_cloud::{Grid, PointCloud};

use crate::columns::{self, canonical, CloudBuilder, OutCol};
use crate::error::{Error, Location, Result};
use crate::progress::Throttle;

/// Names that become integer columns when their values allow it.
const INTEGER_CANDIDATES: [&str; 5] = ["intensity", "width", "scan_id", "row", "col"];

/// Known column names, matched case-insensitively.
const BUILT_IN: [&str; 17] = [
    "x",
    "y",
    "z",
    "nx",
    "ny",
    "nz",
    "normal_x",
    "normal_y",
    "normal_z",
    "intensity",
    "width",
    "scan_id",
    "row",
    "col",
    "sensor_x",
    "sensor_y",
    "sensor_z",
];

/// Parses a whole XYZ / TXT / CSV file held in memory.
pub fn read_xyz(bytes: &[u8], source_name: &str) -> Result<PointCloud> {
    read_xyz_with_progress(bytes, source_name, &mut |_, _| {})
}

/// Splits `line` into `tokens` (cleared first; reused so no allocation per line).
fn split<'a>(line: &'a str, tokens: &mut Vec<&'a str>) {
    tokens.clear();
    if line.contains(',') || line.contains(';') {
        tokens.extend(line.split([',', ';']).map(str::trim));
    } else {
        tokens.extend(line.split_ascii_whitespace());
    }
}

fn header_name(token: &str) -> String {
    let lower = token.to_ascii_lowercase();
    if BUILT_IN.contains(&lower.as_str()) {
        canonical(&lower).to_string()
    } else {
        token.to_string()
    }
}

/// Column values while reading: f32 parsed directly (bit-exact for shortest-round-trip
/// output), or f64 for columns that may turn out to be integers.
enum Values {
    Float(Vec<f32>),
    Wide(Vec<f64>),
}

/// [`read_xyz`], calling `progress(done_bytes, total_bytes)` a few hundred times at most.
pub fn read_xyz_with_progress(bytes: &[u8], source_name: &str, progress: &mut dyn FnMut(u64, u64)) -> Result<PointCloud> {
    let text = std::str::from_utf8(bytes)
        .map_err(|e| Error::malformed(source_name, Location::Byte(e.valid_up_to() as u64), "UTF-8 text", "non-UTF-8 bytes"))?;
    let mut throttle = Throttle::new(bytes.len() as u64, progress);
    let mut names: Option<Vec<String>> = None;
    let mut columns: Vec<Values> = Vec::new();
    let mut grid = None;
    let mut rows = 0usize;
    let mut tokens: Vec<&str> = Vec::new();
    for (k, raw) in text.split('\n').enumerate() {
        let line_no = k + 1;
        let line = raw.trim();
        if let Some(comment) = line.strip_prefix('#') {
            grid = grid.or(columns::parse_grid_note(comment.trim()));
            continue;
        }
        if line.is_empty() || line.starts_with("//") && names.is_some() {
            continue;
        }
        split(line.trim_start_matches("//"), &mut tokens);
        let Some(names) = names.as_ref() else {
            let numeric = tokens.iter().all(|t| t.parse::<f64>().is_ok());
            let header =
                if numeric { default_names(tokens.len(), source_name, line_no)? } else { tokens.iter().map(|t| header_name(t)).collect() };
            columns = header
                .iter()
                .map(|n| if INTEGER_CANDIDATES.contains(&n.as_str()) { Values::Wide(Vec::new()) } else { Values::Float(Vec::new()) })
                .collect();
            names = Some(header);
            if numeric {
                push_row(&mut columns, &tokens, source_name, line_no, names.as_deref().unwrap_or_default())?;
                rows += 1;
            }
            continue;
        };
        if tokens.len() != names.len() {
            return Err(Error::malformed(
                source_name,
                Location::Line(line_no),
                format!("{} values", names.len()),
                format!("{} values", tokens.len()),
            ));
        }
        push_row(&mut columns, &tokens, source_name, line_no, names)?;
        rows += 1;
        if rows.is_multiple_of(8192) {
            throttle.report((raw.as_ptr() as usize - text.as_ptr() as usize) as u64);
        }
    }
    let Some(names) = names.filter(|_| rows > 0) else {
        return Err(Error::malformed(source_name, Location::Whole, "at least one point line", "no points"));
    };
    let cloud = assemble(&names, columns, rows, grid, source_name)?;
    throttle.finish();
    Ok(cloud)
}

fn default_names(n: usize, source_name: &str, line_no: usize) -> Result<Vec<String>> {
    let base = ["x", "y", "z", "nx", "ny", "nz"];
    match n {
        0..=2 => Err(Error::malformed(source_name, Location::Line(line_no), "at least 3 values (x y z)", format!("{n} values"))),
        3 | 6 => Ok(base[..n].iter().map(|s| s.to_string()).collect()),
        _ => Ok(base[..3].iter().map(|s| s.to_string()).chain((3..n).map(|k| format!("s{k}"))).collect()),
    }
}

fn push_row(columns: &mut [Values], tokens: &[&str], source_name: &str, line_no: usize, names: &[String]) -> Result<()> {
    for (k, (col, token)) in columns.iter_mut().zip(tokens).enumerate() {
        let bad = || {
            Error::malformed(
                source_name,
                Location::Line(line_no),
                format!("a number for column '{}'", names[k]),
                format!("'{}'", token.chars().take(40).collect::<String>()),
            )
        };
        match col {
            Values::Float(v) => v.push(token.parse::<f32>().map_err(|_| bad())?),
            Values::Wide(v) => v.push(token.parse::<f64>().map_err(|_| bad())?),
        }
    }
    Ok(())
}

fn assemble(names: &[String], columns: Vec<Values>, rows: usize, grid: Option<Grid>, source_name: &str) -> Result<PointCloud> {
    let integer: Vec<bool> = columns
        .iter()
        .zip(names)
        .map(|(c, n)| match c {
            Values::Wide(v) => {
                let max = if n == "row" || n == "col" { u32::MAX as f64 } else { u16::MAX as f64 };
                v.iter().all(|x| x.fract() == 0.0 && (0.0..=max).contains(x))
            }
            Values::Float(_) => false,
        })
        .collect();
    let mut builder = CloudBuilder::new(names, &integer, rows, source_name)?;
    for (field, col) in columns.iter().enumerate() {
        let mut store =
            |i: usize, v: f64| builder.set(i, field, v).map_err(|e| Error::malformed(source_name, Location::Whole, e, format!("{v}")));
        match col {
            Values::Float(v) => v.iter().enumerate().try_for_each(|(i, &x)| store(i, x as f64))?,
            Values::Wide(v) => v.iter().enumerate().try_for_each(|(i, &x)| store(i, x))?,
        }
    }
    let mut cloud = builder.cloud;
    cloud.grid = grid.filter(|g| g.rows.checked_mul(g.cols) == Some(rows));
    Ok(cloud)
}

/// Writes `cloud` as text columns separated by `delimiter` (b' ' or b','), with a header line
/// naming the columns (and a `# organised R C` line for an organised cloud). Floats are
/// printed shortest-round-trip, so reading gives back the same f32 bits.
pub fn write_xyz(out: &mut dyn Write, sink_name: &str, cloud: &PointCloud, delimiter: u8) -> Result<()> {
    columns::check_writable(cloud, sink_name)?;
    let cols = columns::out_columns(cloud);
    let names: Vec<&str> = cols
        .iter()
        .flat_map(|c| match c {
            OutCol::Triple(_, n) => n.to_vec(),
            OutCol::U16(_, n) | OutCol::U32(_, n) => vec![*n],
            OutCol::F32(_, n) | OutCol::Byte(_, n) => vec![*n],
        })
        .collect();
    let io = |e| Error::Io { action: "write", path: sink_name.to_string(), source: e };
    if let Some(g) = cloud.grid {
        writeln!(out, "# organised {} {}", g.rows, g.cols).map_err(io)?;
    }
    let mut header = names.join(&(delimiter as char).to_string());
    header.push('\n');
    out.write_all(header.as_bytes()).map_err(io)?;
    let mut buf = Vec::new();
    let block = 1 << 18;
    for start in (0..cloud.len()).step_by(block) {
        columns::encode_ascii(&cols, start..(start + block).min(cloud.len()), delimiter, &mut buf);
        out.write_all(&buf).map_err(io)?;
    }
    out.flush().map_err(io)
}

/// [`write_xyz`] into one new buffer.
pub fn xyz_bytes(cloud: &PointCloud, delimiter: u8) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    write_xyz(&mut out, "<memory>", cloud, delimiter)?;
    Ok(out)
}
