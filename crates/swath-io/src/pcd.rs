//! PCD (the Point Cloud Library's format), version 0.7: `DATA ascii` and `DATA binary`
//! (little-endian); `binary_compressed` is reported as [`Error::Unsupported`].
//!
//! Fields map onto cloud columns like PLY properties (the shared column codec): `x y z` positions (mm),
//! `normal_x normal_y normal_z` (or `nx ny nz`) normals, integer `intensity` / `width` /
//! `scan_id` / `row` / `col`, `sensor_x sensor_y sensor_z`, anything else a named scalar
//! (a field with `COUNT` c > 1 becomes scalars `name_0 … name_{c-1}`; `_` padding is skipped).
//! `HEIGHT > 1` makes the cloud organised (rows = HEIGHT, cols = WIDTH); a `# organised R C`
//! comment, which Swath writes, restores a one-row grid too. `VIEWPOINT tx ty tz qw qx qy qz`
//! is the sensor pose in the cloud's frame (translation mm).

use std::io::Write;

use swath_cloud::{Grid, PointCloud};
use swath_geom::{Iso3, UnitQuat, Vector3};

use crate::columns::{self, CloudBuilder, OutCol, ScalarType, VertexLayout};
use crate::error::{Error, Location, Result};
use crate::progress::Throttle;

/// The body encoding of a PCD file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PcdEncoding {
    /// `DATA ascii`.
    Ascii,
    /// `DATA binary` (little-endian records).
    Binary,
}

/// What a PCD file holds.
#[derive(Debug, Clone, PartialEq)]
pub struct PcdData {
    /// The points with every field.
    pub cloud: PointCloud,
    /// `VIEWPOINT`: the acquisition pose in the cloud's frame (translation mm).
    pub viewpoint: Iso3,
    /// Body encoding.
    pub encoding: PcdEncoding,
    /// `VERSION` value.
    pub version: String,
}

impl PcdData {
    /// A one-line description such as `binary 0.7`.
    pub fn detail(&self) -> String {
        let data = match self.encoding {
            PcdEncoding::Ascii => "ascii",
            PcdEncoding::Binary => "binary",
        };
        format!("{data} {}", self.version)
    }
}

struct PcdHeader {
    names: Vec<String>,
    types: Vec<ScalarType>,
    width: usize,
    height: usize,
    points: usize,
    viewpoint: Iso3,
    encoding: PcdEncoding,
    version: String,
    grid_note: Option<Grid>,
    body_offset: usize,
    lines: usize,
}

fn header_err(source_name: &str, expected: &str, found: impl Into<String>) -> Error {
    Error::malformed(source_name, Location::Header, expected, found)
}

fn pcd_type(ty: &str, size: &str) -> Option<ScalarType> {
    Some(match (ty, size) {
        ("I", "1") => ScalarType::I8,
        ("I", "2") => ScalarType::I16,
        ("I", "4") => ScalarType::I32,
        ("I", "8") => ScalarType::I64,
        ("U", "1") => ScalarType::U8,
        ("U", "2") => ScalarType::U16,
        ("U", "4") => ScalarType::U32,
        ("U", "8") => ScalarType::U64,
        ("F", "4") => ScalarType::F32,
        ("F", "8") => ScalarType::F64,
        _ => return None,
    })
}

#[derive(Default)]
struct RawHeader {
    version: String,
    fields: Vec<String>,
    sizes: Vec<String>,
    types: Vec<String>,
    counts: Vec<String>,
    width: Option<usize>,
    height: Option<usize>,
    points: Option<usize>,
    viewpoint: Option<Iso3>,
    grid_note: Option<Grid>,
}

fn parse_header(bytes: &[u8], source_name: &str) -> Result<PcdHeader> {
    if bytes.is_empty() {
        return Err(header_err(source_name, "a PCD header", "an empty input"));
    }
    let mut raw = RawHeader::default();
    let (mut at, mut lines) = (0usize, 0usize);
    loop {
        let rest = &bytes[at..];
        let Some(nl) = rest.iter().position(|&b| b == b'\n') else {
            return Err(header_err(source_name, "a DATA line ending the header", format!("end of input after {lines} header lines")));
        };
        at += nl + 1;
        lines += 1;
        let line = std::str::from_utf8(&rest[..nl])
            .map_err(|_| header_err(source_name, "a text header line", format!("non-UTF-8 bytes on line {lines}")))?
            .trim();
        if let Some(comment) = line.strip_prefix('#') {
            raw.grid_note = raw.grid_note.or(columns::parse_grid_note(comment.trim()));
            continue;
        }
        let mut words = line.split_whitespace();
        let key = words.next().unwrap_or("");
        let values: Vec<String> = words.map(str::to_string).collect();
        let found = || format!("line {lines}: '{}'", line.chars().take(80).collect::<String>());
        let number = |v: &[String]| {
            v.first().and_then(|s| s.parse::<usize>().ok()).ok_or_else(|| header_err(source_name, &format!("{key} <count>"), found()))
        };
        match key {
            "" => {}
            "VERSION" => raw.version = values.first().cloned().unwrap_or_default(),
            "FIELDS" => raw.fields = values,
            "SIZE" => raw.sizes = values,
            "TYPE" => raw.types = values,
            "COUNT" => raw.counts = values,
            "WIDTH" => raw.width = Some(number(&values)?),
            "HEIGHT" => raw.height = Some(number(&values)?),
            "POINTS" => raw.points = Some(number(&values)?),
            "VIEWPOINT" => {
                raw.viewpoint =
                    Some(parse_viewpoint(&values).ok_or_else(|| header_err(source_name, "VIEWPOINT tx ty tz qw qx qy qz", found()))?)
            }
            "DATA" => {
                let encoding = match values.first().map(String::as_str) {
                    Some("ascii") => PcdEncoding::Ascii,
                    Some("binary") => PcdEncoding::Binary,
                    Some("binary_compressed") => {
                        return Err(Error::Unsupported {
                            what: "PCD DATA binary_compressed (save as binary or ascii)".into(),
                            source_name: source_name.into(),
                        })
                    }
                    _ => return Err(header_err(source_name, "DATA ascii | binary | binary_compressed", found())),
                };
                return finish_header(raw, encoding, at, lines, source_name);
            }
            _ => {
                return Err(header_err(
                    source_name,
                    "a PCD header keyword (VERSION FIELDS SIZE TYPE COUNT WIDTH HEIGHT VIEWPOINT POINTS DATA)",
                    found(),
                ))
            }
        }
    }
}

fn parse_viewpoint(v: &[String]) -> Option<Iso3> {
    let n: Vec<f64> = v.iter().map(|s| s.parse().ok()).collect::<Option<_>>()?;
    let [tx, ty, tz, qw, qx, qy, qz] = n.as_slice().try_into().ok()?;
    let q = nalgebra::Quaternion::new(qw, qx, qy, qz);
    (q.norm() > 0.0).then(|| Iso3::from_parts(Vector3::new(tx, ty, tz).into(), UnitQuat::from_quaternion(q)))
}

fn finish_header(raw: RawHeader, encoding: PcdEncoding, body_offset: usize, lines: usize, source_name: &str) -> Result<PcdHeader> {
    let n = raw.fields.len();
    if n == 0 {
        return Err(header_err(source_name, "a FIELDS line", "none before DATA"));
    }
    let counts: Vec<String> = if raw.counts.is_empty() { vec!["1".into(); n] } else { raw.counts.clone() };
    if raw.sizes.len() != n || raw.types.len() != n || counts.len() != n {
        return Err(header_err(
            source_name,
            &format!("SIZE, TYPE and COUNT with {n} entries like FIELDS"),
            format!("{}, {} and {}", raw.sizes.len(), raw.types.len(), counts.len()),
        ));
    }
    let (mut names, mut types) = (Vec::new(), Vec::new());
    for (i, field) in raw.fields.iter().enumerate() {
        let ty = pcd_type(&raw.types[i], &raw.sizes[i]).ok_or_else(|| {
            header_err(source_name, "TYPE I|U|F with SIZE 1|2|4|8", format!("field '{field}' TYPE {} SIZE {}", raw.types[i], raw.sizes[i]))
        })?;
        let count: usize = counts[i]
            .parse()
            .ok()
            .filter(|&c| c > 0)
            .ok_or_else(|| header_err(source_name, "COUNT ≥ 1", format!("field '{field}' COUNT {}", counts[i])))?;
        for k in 0..count {
            names.push(if count == 1 { field.clone() } else { format!("{field}_{k}") });
            types.push(ty);
        }
    }
    let width = raw.width.ok_or_else(|| header_err(source_name, "a WIDTH line", "none before DATA"))?;
    let height = raw.height.unwrap_or(1);
    let points = raw.points.unwrap_or(width.saturating_mul(height));
    if width.checked_mul(height) != Some(points) {
        return Err(header_err(source_name, &format!("POINTS = WIDTH × HEIGHT = {width} × {height}"), format!("POINTS {points}")));
    }
    Ok(PcdHeader {
        names,
        types,
        width,
        height,
        points,
        viewpoint: raw.viewpoint.unwrap_or_else(Iso3::identity),
        encoding,
        version: if raw.version.is_empty() { "0.7".into() } else { raw.version },
        grid_note: raw.grid_note,
        body_offset,
        lines,
    })
}

/// Parses a whole PCD file held in memory.
pub fn read_pcd(bytes: &[u8], source_name: &str) -> Result<PcdData> {
    read_pcd_with_progress(bytes, source_name, &mut |_, _| {})
}

/// [`read_pcd`], calling `progress(done_bytes, total_bytes)` a few hundred times at most.
pub fn read_pcd_with_progress(bytes: &[u8], source_name: &str, progress: &mut dyn FnMut(u64, u64)) -> Result<PcdData> {
    let h = parse_header(bytes, source_name)?;
    let mut throttle = Throttle::new(bytes.len() as u64, progress);
    let integer: Vec<bool> = h.types.iter().map(|t| t.is_integer()).collect();
    let body = &bytes[h.body_offset..];
    let mut cloud = match h.encoding {
        PcdEncoding::Binary => read_binary(&h, body, &integer, source_name)?,
        PcdEncoding::Ascii => read_ascii(&h, body, &integer, source_name, &mut throttle)?,
    };
    if h.height > 1 {
        cloud.grid = Some(Grid { rows: h.height, cols: h.width });
    } else if let Some(g) = h.grid_note.filter(|g| g.rows.checked_mul(g.cols) == Some(h.points)) {
        cloud.grid = Some(g);
    }
    throttle.finish();
    Ok(PcdData { cloud, viewpoint: h.viewpoint, encoding: h.encoding, version: h.version })
}

fn read_binary(h: &PcdHeader, body: &[u8], integer: &[bool], source_name: &str) -> Result<PointCloud> {
    let mut stride = 0;
    let fields: Vec<(usize, ScalarType)> = h
        .types
        .iter()
        .map(|&t| {
            stride += t.size();
            (stride - t.size(), t)
        })
        .collect();
    let need = (h.points as u64).checked_mul(stride as u64);
    if need.is_none_or(|need| need > body.len() as u64) {
        return Err(Error::malformed(
            source_name,
            Location::Byte((h.body_offset + body.len()) as u64),
            format!("{} bytes of point data ({} points × {stride} bytes)", h.points as u128 * stride as u128, h.points),
            format!("{} bytes", body.len()),
        ));
    }
    let mut builder = CloudBuilder::new(&h.names, integer, h.points, source_name)?;
    let layout = VertexLayout { stride, fields };
    layout.decode(&mut builder, &body[..h.points * stride], 0, h.points, false, h.body_offset as u64, source_name)?;
    Ok(builder.cloud)
}

fn read_ascii(h: &PcdHeader, body: &[u8], integer: &[bool], source_name: &str, throttle: &mut Throttle) -> Result<PointCloud> {
    if h.points > body.len() {
        return Err(Error::malformed(
            source_name,
            Location::Line(h.lines + 1),
            format!("{} point lines", h.points),
            format!("only {} bytes of data", body.len()),
        ));
    }
    let mut builder = CloudBuilder::new(&h.names, integer, h.points, source_name)?;
    let text = std::str::from_utf8(body).map_err(|e| {
        Error::malformed(source_name, Location::Byte((h.body_offset + e.valid_up_to()) as u64), "ASCII point data", "non-UTF-8 bytes")
    })?;
    let mut lines =
        text.split('\n').enumerate().map(|(k, l)| (h.lines + 1 + k, l.trim())).filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    for i in 0..h.points {
        let Some((line_no, line)) = lines.next() else {
            return Err(Error::malformed(
                source_name,
                Location::Line(h.lines + text.split('\n').count()),
                format!("{} point lines", h.points),
                format!("{i} lines"),
            ));
        };
        let count = line.split_ascii_whitespace().count();
        if count != h.names.len() {
            return Err(Error::malformed(
                source_name,
                Location::Line(line_no),
                format!("{} values", h.names.len()),
                format!("{count} values"),
            ));
        }
        for (field, token) in line.split_ascii_whitespace().enumerate() {
            let ty = h.types[field];
            let v = ty.parse_token(token).ok_or_else(|| {
                Error::malformed(
                    source_name,
                    Location::Line(line_no),
                    format!("a {ty:?} value for '{}'", h.names[field]),
                    format!("'{token}'"),
                )
            })?;
            builder
                .set(i, field, v)
                .map_err(|expected| Error::malformed(source_name, Location::Line(line_no), expected, format!("'{token}'")))?;
        }
        if i.is_multiple_of(4096) {
            throttle.report((h.body_offset + line.as_ptr() as usize - text.as_ptr() as usize) as u64);
        }
    }
    if let Some((line_no, _)) = lines.next() {
        return Err(Error::malformed(source_name, Location::Line(line_no), format!("{} point lines (POINTS)", h.points), "more lines"));
    }
    Ok(builder.cloud)
}

fn field_spec(c: &OutCol) -> Vec<(String, &'static str, &'static str)> {
    match c {
        OutCol::Triple(_, names) => names.iter().map(|n| (pcd_name(n).to_string(), "4", "F")).collect(),
        OutCol::U16(_, n) => vec![(n.to_string(), "2", "U")],
        OutCol::U32(_, n) => vec![(n.to_string(), "4", "U")],
        OutCol::F32(_, n) => vec![(n.to_string(), "4", "F")],
        OutCol::Byte(_, n) => vec![(n.to_string(), "1", "U")],
    }
}

fn pcd_name(name: &str) -> &str {
    match name {
        "nx" => "normal_x",
        "ny" => "normal_y",
        "nz" => "normal_z",
        other => other,
    }
}

/// Writes `cloud` as PCD v0.7 (`DATA ascii` when `ascii`, else `DATA binary`) to `out`,
/// `viewpoint` being the acquisition pose in the cloud's frame (translation mm).
pub fn write_pcd(out: &mut dyn Write, sink_name: &str, cloud: &PointCloud, viewpoint: &Iso3, ascii: bool) -> Result<()> {
    columns::check_writable(cloud, sink_name)?;
    let cols = columns::out_columns(cloud);
    let specs: Vec<_> = cols.iter().flat_map(field_spec).collect();
    let join = |f: &dyn Fn(&(String, &str, &str)) -> String| specs.iter().map(f).collect::<Vec<_>>().join(" ");
    let (rows, width) = match cloud.grid {
        Some(g) if g.rows > 1 => (g.rows, g.cols),
        _ => (1, cloud.len()),
    };
    let t = viewpoint.translation.vector;
    let q = viewpoint.rotation.quaternion();
    let mut header = String::from("# .PCD v0.7 - Point Cloud Data file format (written by swath, lengths in mm)\n");
    if let Some(g) = cloud.grid {
        header += &format!("# organised {} {}\n", g.rows, g.cols);
    }
    header += &format!(
        "VERSION 0.7\nFIELDS {}\nSIZE {}\nTYPE {}\nCOUNT {}\nWIDTH {width}\nHEIGHT {rows}\nVIEWPOINT {} {} {} {} {} {} {}\nPOINTS {}\nDATA {}\n",
        join(&|s| s.0.clone()),
        join(&|s| s.1.to_string()),
        join(&|s| s.2.to_string()),
        join(&|_| "1".to_string()),
        t.x,
        t.y,
        t.z,
        q.w,
        q.i,
        q.j,
        q.k,
        cloud.len(),
        if ascii { "ascii" } else { "binary" }
    );
    let io = |e| Error::Io { action: "write", path: sink_name.to_string(), source: e };
    out.write_all(header.as_bytes()).map_err(io)?;
    let stride: usize = cols.iter().map(OutCol::size).sum();
    let mut buf = Vec::new();
    let block = 1 << 19;
    for start in (0..cloud.len()).step_by(block) {
        let range = start..(start + block).min(cloud.len());
        if ascii {
            columns::encode_ascii(&cols, range, b' ', &mut buf);
        } else {
            columns::encode_binary(&cols, range, stride, false, &mut buf);
        }
        out.write_all(&buf).map_err(io)?;
    }
    out.flush().map_err(io)
}

/// [`write_pcd`] into one new buffer.
pub fn pcd_bytes(cloud: &PointCloud, viewpoint: &Iso3, ascii: bool) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    write_pcd(&mut out, "<memory>", cloud, viewpoint, ascii)?;
    Ok(out)
}
