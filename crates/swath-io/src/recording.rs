//! Plain-text recordings from real hardware: profiles as CSV and poses as CSV.
//!
//! **Profile CSV** — one profile per line: `t_ns, seq, x0, z0, x1, z1, …` (stamp in ns on the
//! sensor clock, sequence number, then sample pairs in the sensor's X–Z plane, mm). An invalid
//! sample is `NaN` or empty. Every line must hold the same number of samples (the organised
//! grid). An optional header line starts with `t_ns`.
//!
//! **Pose CSV** — one pose per line: `t_ns` then the pose values in the convention the caller
//! names (e.g. `t_ns,X,Y,Z,A,B,C` for KUKA, mm and degrees; see [`swath_geom::pose`]). The
//! optional header line starts with `t_ns`.
//!
//! In both, blank lines and lines starting with `#` are skipped, fields may carry surrounding
//! white space, and every error names the 1-based line. See `docs/recordings.md`.
//!
//! ```
//! use swath_geom::pose::Convention;
//! use swath_io::recording::{parse_pose_csv, parse_profile_csv};
//! let profiles = parse_profile_csv(b"t_ns,seq,x0,z0,x1,z1\n1000,0,-5,200,NaN,NaN\n", "scan.csv").unwrap();
//! assert!(profiles[0].is_valid(0) && !profiles[0].is_valid(1));
//! let poses = parse_pose_csv(b"t_ns,X,Y,Z,A,B,C\n1000,800,0,500,0,90,0\n", "poses.csv", Convention::Kuka).unwrap();
//! assert_eq!(poses[0].1.translation.vector.x, 800.0);
//! let err = parse_profile_csv(b"1000,0,-5\n", "bad.csv").unwrap_err();
//! assert!(err.to_string().starts_with("line 1:"));
//! ```

use std::fmt::Write as _;
use std::path::Path;

use swath_cloud::Profile;
use swath_geom::pose::{iso_from_values, values_from_iso, Convention};
use swath_geom::Iso3;

use crate::error::{Error, Location, Result};

/// Parses a profile CSV (see the module docs); `source_name` names the input in errors.
pub fn parse_profile_csv(bytes: &[u8], source_name: &str) -> Result<Vec<Profile>> {
    let text = utf8(bytes, source_name)?;
    let mut profiles: Vec<Profile> = Vec::new();
    let mut width_line: Option<(usize, usize)> = None;
    for (line_no, line) in data_lines(text) {
        let profile = parse_profile_line(line, line_no, source_name)?;
        match width_line {
            None => width_line = Some((profile.len(), line_no)),
            Some((width, first_line)) if width != profile.len() => {
                return Err(Error::malformed(
                    source_name,
                    Location::Line(line_no),
                    format!("{width} samples like line {first_line}"),
                    format!("{} samples", profile.len()),
                ));
            }
            Some(_) => {}
        }
        profiles.push(profile);
    }
    Ok(profiles)
}

/// Parses a pose CSV of `convention` (see the module docs) into `(stamp_nanos, pose)` pairs,
/// poses in mm; `source_name` names the input in errors.
pub fn parse_pose_csv(bytes: &[u8], source_name: &str, convention: Convention) -> Result<Vec<(i64, Iso3)>> {
    let text = utf8(bytes, source_name)?;
    let mut poses = Vec::new();
    let mut values = Vec::with_capacity(convention.value_count());
    for (line_no, line) in data_lines(text) {
        let mut fields = line.split(',').map(str::trim);
        let stamp = parse_stamp(fields.next().unwrap_or(""), line_no, source_name)?;
        values.clear();
        for field in fields {
            values.push(parse_finite(field, line_no, source_name)?);
        }
        if values.len() != convention.value_count() {
            return Err(Error::malformed(
                source_name,
                Location::Line(line_no),
                format!("t_ns and {} {convention} values", convention.value_count()),
                format!("{} values after t_ns", values.len()),
            ));
        }
        let pose = iso_from_values(convention, &values)
            .map_err(|e| Error::malformed(source_name, Location::Line(line_no), format!("a valid {convention} pose"), e.to_string()))?;
        poses.push((stamp, pose));
    }
    Ok(poses)
}

/// Writes profiles as a profile CSV with a header line; invalid samples as `NaN`. Values are
/// written with the shortest text that reads back to the same `f32`, so a round trip is exact.
pub fn write_profile_csv(profiles: &[Profile]) -> String {
    let width = profiles.first().map_or(0, Profile::len);
    let mut out = String::from("t_ns,seq");
    for i in 0..width {
        let _ = write!(out, ",x{i},z{i}");
    }
    out.push('\n');
    for p in profiles {
        let _ = write!(out, "{},{}", p.stamp_nanos, p.seq);
        for (x, z) in p.x_mm.iter().zip(&p.z_mm) {
            let _ = write!(out, ",{},{}", csv_f32(*x), csv_f32(*z));
        }
        out.push('\n');
    }
    out
}

/// Writes `(stamp_nanos, pose)` pairs as a pose CSV in `convention`, with a header line.
pub fn write_pose_csv(poses: &[(i64, Iso3)], convention: Convention) -> String {
    let mut out = String::from("t_ns");
    for name in convention.value_names() {
        let _ = write!(out, ",{name}");
    }
    out.push('\n');
    for (stamp, pose) in poses {
        let _ = write!(out, "{stamp}");
        for v in values_from_iso(convention, pose) {
            let _ = write!(out, ",{v}");
        }
        out.push('\n');
    }
    out
}

/// Reads a profile CSV file.
pub fn read_profile_csv_file(path: &Path) -> Result<Vec<Profile>> {
    let bytes = std::fs::read(path).map_err(|e| Error::io("read", path, e))?;
    parse_profile_csv(&bytes, &path.display().to_string())
}

/// Reads a pose CSV file of `convention`.
pub fn read_pose_csv_file(path: &Path, convention: Convention) -> Result<Vec<(i64, Iso3)>> {
    let bytes = std::fs::read(path).map_err(|e| Error::io("read", path, e))?;
    parse_pose_csv(&bytes, &path.display().to_string(), convention)
}

/// Writes a profile CSV file.
pub fn write_profile_csv_file(path: &Path, profiles: &[Profile]) -> Result<()> {
    std::fs::write(path, write_profile_csv(profiles)).map_err(|e| Error::io("write", path, e))
}

/// Writes a pose CSV file in `convention`.
pub fn write_pose_csv_file(path: &Path, poses: &[(i64, Iso3)], convention: Convention) -> Result<()> {
    std::fs::write(path, write_pose_csv(poses, convention)).map_err(|e| Error::io("write", path, e))
}

fn utf8<'a>(bytes: &'a [u8], source_name: &str) -> Result<&'a str> {
    std::str::from_utf8(bytes)
        .map_err(|e| Error::malformed(source_name, Location::Byte(e.valid_up_to() as u64), "UTF-8 text", "invalid UTF-8"))
}

/// Non-blank, non-comment, non-header lines with their 1-based numbers. Only the first
/// content line may be a header (starting with `t_ns`).
fn data_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    let is_content = |l: &str| !(l.is_empty() || l.starts_with('#'));
    let first_content = text.lines().map(str::trim).position(is_content);
    text.lines().map(str::trim).enumerate().filter_map(move |(i, l)| {
        let header = Some(i) == first_content && l.starts_with("t_ns");
        (is_content(l) && !header).then_some((i + 1, l))
    })
}

fn parse_profile_line(line: &str, line_no: usize, source_name: &str) -> Result<Profile> {
    let mut fields = line.split(',').map(str::trim);
    let stamp_nanos = parse_stamp(fields.next().unwrap_or(""), line_no, source_name)?;
    let seq_text = fields.next().unwrap_or("");
    let seq = seq_text
        .parse::<u64>()
        .map_err(|_| Error::malformed(source_name, Location::Line(line_no), "a sequence number (unsigned integer)", quoted(seq_text)))?;
    let rest: Vec<&str> = fields.collect();
    if !rest.chunks_exact(2).remainder().is_empty() {
        return Err(Error::malformed(
            source_name,
            Location::Line(line_no),
            "x, z pairs after t_ns and seq",
            format!("{} values (odd)", rest.len()),
        ));
    }
    let mut x_mm = Vec::with_capacity(rest.len() / 2);
    let mut z_mm = Vec::with_capacity(rest.len() / 2);
    for pair in rest.chunks_exact(2) {
        x_mm.push(parse_sample(pair[0], line_no, source_name)?);
        z_mm.push(parse_sample(pair[1], line_no, source_name)?);
    }
    Ok(Profile { stamp_nanos, seq, x_mm, z_mm, intensity: None, width: None })
}

fn parse_stamp(field: &str, line_no: usize, source_name: &str) -> Result<i64> {
    field
        .parse::<i64>()
        .map_err(|_| Error::malformed(source_name, Location::Line(line_no), "a time stamp t_ns (integer nanoseconds)", quoted(field)))
}

fn parse_sample(field: &str, line_no: usize, source_name: &str) -> Result<f32> {
    if field.is_empty() || field.eq_ignore_ascii_case("nan") {
        return Ok(f32::NAN);
    }
    match field.parse::<f32>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(Error::malformed(source_name, Location::Line(line_no), "a finite number (mm), NaN or empty", quoted(field))),
    }
}

fn parse_finite(field: &str, line_no: usize, source_name: &str) -> Result<f64> {
    match field.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(Error::malformed(source_name, Location::Line(line_no), "a finite pose value", quoted(field))),
    }
}

fn quoted(field: &str) -> String {
    format!("'{field}'")
}

fn csv_f32(v: f32) -> String {
    if v.is_nan() {
        "NaN".to_string()
    } else {
        v.to_string()
    }
}
