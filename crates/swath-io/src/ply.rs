//! PLY (Stanford polygon format): ASCII, binary little-endian and binary big-endian.
//!
//! Vertex properties map onto [`PointCloud`] columns: `x y z` → positions (mm), `nx ny nz` →
//! normals, `intensity` / `width` / `scan_id` (any integer type) → u16 columns, `row` / `col`
//! (any integer type) → u32 columns, `sensor_x sensor_y sensor_z` → sensor positions (mm);
//! every other property, and a built-in name stored with a float type, becomes a named
//! [`swath_cloud::Scalar`]. A `face` element (`vertex_indices` or `vertex_index` lists,
//! polygons fan-triangulated) gives the triangles of a mesh. An organised grid is written as
//! `obj_info organised <rows> <cols>` and read back from that line (or a comment saying the
//! same). Other elements are skipped, as are face properties other than the index list.
//!
//! Binary bodies are decoded column by column from one byte slice with rayon, and written by
//! filling one buffer per block of records: no allocation per point.

use std::io::{Read, Write};
use std::sync::mpsc;

use rayon::prelude::*;
use swath_cloud::{Grid, PointCloud, Scalar};

use crate::error::{Error, Location, Result};
use crate::format::Throttle;

/// Records decoded or encoded per parallel task.
const TASK_RECORDS: usize = 1 << 15;
/// Bytes of vertex records read per block when streaming a binary file (two blocks in flight).
const STREAM_BLOCK_BYTES: usize = 2 << 20;

/// The body encoding of a PLY file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlyEncoding {
    /// Text, one element per line.
    Ascii,
    /// Binary, little-endian numbers.
    BinaryLittleEndian,
    /// Binary, big-endian numbers.
    BinaryBigEndian,
}

impl PlyEncoding {
    /// The keyword of the `format` header line.
    pub fn keyword(self) -> &'static str {
        match self {
            PlyEncoding::Ascii => "ascii",
            PlyEncoding::BinaryLittleEndian => "binary_little_endian",
            PlyEncoding::BinaryBigEndian => "binary_big_endian",
        }
    }
}

/// Numeric type of a PLY property or PCD field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScalarType {
    /// Signed 8-bit integer.
    I8,
    /// Unsigned 8-bit integer.
    U8,
    /// Signed 16-bit integer.
    I16,
    /// Unsigned 16-bit integer.
    U16,
    /// Signed 32-bit integer.
    I32,
    /// Unsigned 32-bit integer.
    U32,
    /// Signed 64-bit integer (PCD only).
    I64,
    /// Unsigned 64-bit integer (PCD only).
    U64,
    /// 32-bit float.
    F32,
    /// 64-bit float.
    F64,
}

impl ScalarType {
    /// Size in bytes.
    pub fn size(self) -> usize {
        match self {
            ScalarType::I8 | ScalarType::U8 => 1,
            ScalarType::I16 | ScalarType::U16 => 2,
            ScalarType::I32 | ScalarType::U32 | ScalarType::F32 => 4,
            ScalarType::I64 | ScalarType::U64 | ScalarType::F64 => 8,
        }
    }

    /// True for the integer types.
    pub fn is_integer(self) -> bool {
        !matches!(self, ScalarType::F32 | ScalarType::F64)
    }

    /// The type of a PLY type name (`uchar`, `uint8`, `float`, `float32`, …).
    pub fn from_ply_name(name: &str) -> Option<Self> {
        Some(match name {
            "char" | "int8" => ScalarType::I8,
            "uchar" | "uint8" => ScalarType::U8,
            "short" | "int16" => ScalarType::I16,
            "ushort" | "uint16" => ScalarType::U16,
            "int" | "int32" => ScalarType::I32,
            "uint" | "uint32" => ScalarType::U32,
            "float" | "float32" => ScalarType::F32,
            "double" | "float64" => ScalarType::F64,
            _ => return None,
        })
    }

    /// The PLY name of this type; 64-bit integers have none and are written as `double`.
    pub fn ply_name(self) -> &'static str {
        match self {
            ScalarType::I8 => "char",
            ScalarType::U8 => "uchar",
            ScalarType::I16 => "short",
            ScalarType::U16 => "ushort",
            ScalarType::I32 => "int",
            ScalarType::U32 => "uint",
            ScalarType::F32 => "float",
            ScalarType::I64 | ScalarType::U64 | ScalarType::F64 => "double",
        }
    }

    /// Reads one value from the first `size()` bytes of `b` (which must hold them).
    #[inline]
    pub(crate) fn load(self, b: &[u8], big: bool) -> f64 {
        macro_rules! get {
            ($t:ty, $n:expr) => {{
                let mut a = [0u8; $n];
                a.copy_from_slice(&b[..$n]);
                (if big { <$t>::from_be_bytes(a) } else { <$t>::from_le_bytes(a) }) as f64
            }};
        }
        match self {
            ScalarType::I8 => b[0] as i8 as f64,
            ScalarType::U8 => b[0] as f64,
            ScalarType::I16 => get!(i16, 2),
            ScalarType::U16 => get!(u16, 2),
            ScalarType::I32 => get!(i32, 4),
            ScalarType::U32 => get!(u32, 4),
            ScalarType::I64 => get!(i64, 8),
            ScalarType::U64 => get!(u64, 8),
            ScalarType::F32 => get!(f32, 4),
            ScalarType::F64 => get!(f64, 8),
        }
    }

    /// Parses a text token as this type; floats parse at their own precision so f32 values
    /// printed shortest-round-trip come back bit-exact. NaN and infinities are accepted.
    pub(crate) fn parse_token(self, token: &str) -> Option<f64> {
        match self {
            ScalarType::F32 => token.parse::<f32>().ok().map(f64::from),
            ScalarType::F64 => token.parse::<f64>().ok(),
            ScalarType::U8 | ScalarType::U16 | ScalarType::U32 | ScalarType::U64 => token.parse::<u64>().ok().map(|v| v as f64),
            _ => token.parse::<i64>().ok().map(|v| v as f64),
        }
        .filter(|v| !self.is_integer() || self.holds(*v))
    }

    fn holds(self, v: f64) -> bool {
        let (lo, hi) = match self {
            ScalarType::I8 => (i8::MIN as f64, i8::MAX as f64),
            ScalarType::U8 => (0.0, u8::MAX as f64),
            ScalarType::I16 => (i16::MIN as f64, i16::MAX as f64),
            ScalarType::U16 => (0.0, u16::MAX as f64),
            ScalarType::I32 => (i32::MIN as f64, i32::MAX as f64),
            ScalarType::U32 => (0.0, u32::MAX as f64),
            _ => return true,
        };
        (lo..=hi).contains(&v)
    }
}

// ---------------------------------------------------------------------------------------------
// Column mapping shared by PLY, PCD and XYZ readers.

/// Where one input field goes in the cloud.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Target {
    Position(usize),
    Normal(usize),
    Sensor(usize),
    Intensity,
    Width,
    ScanId,
    Row,
    Col,
    Scalar(usize),
    Skip,
}

/// The canonical name of a field name across formats (`normal_x` → `nx`).
pub(crate) fn canonical(name: &str) -> &str {
    match name {
        "normal_x" => "nx",
        "normal_y" => "ny",
        "normal_z" => "nz",
        other => other,
    }
}

/// A cloud under construction: columns pre-sized to the point count, one [`Target`] per field.
pub(crate) struct CloudBuilder {
    pub(crate) cloud: PointCloud,
    pub(crate) targets: Vec<Target>,
}

impl CloudBuilder {
    /// Plans targets for fields `names` (`integer[i]`: the field holds integers) and allocates
    /// `n` points. Errors (at `Location::Header`) when x, y or z is missing or a name repeats.
    pub(crate) fn new(names: &[String], integer: &[bool], n: usize, source_name: &str) -> Result<Self> {
        for (i, a) in names.iter().enumerate() {
            if a != "_" && names[..i].iter().any(|b| canonical(b) == canonical(a)) {
                return Err(Error::malformed(source_name, Location::Header, "unique field names", format!("'{a}' twice")));
            }
        }
        let find = |want: &str| names.iter().position(|n| canonical(n) == want);
        let triple = |a: &str, b: &str, c: &str| Some([find(a)?, find(b)?, find(c)?]);
        let Some(pos) = triple("x", "y", "z") else {
            return Err(Error::malformed(source_name, Location::Header, "fields x, y and z", format!("fields [{}]", names.join(" "))));
        };
        let normals = triple("nx", "ny", "nz");
        let sensor = triple("sensor_x", "sensor_y", "sensor_z");
        let mut cloud = PointCloud::from_positions(vec![[0.0; 3]; n]);
        let mut targets = Vec::with_capacity(names.len());
        for (i, name) in names.iter().enumerate() {
            let int = integer.get(i).copied().unwrap_or(false);
            let in_triple = |t: Option<[usize; 3]>| t.and_then(|t| t.iter().position(|&j| j == i));
            let target = if let Some(k) = pos.iter().position(|&j| j == i) {
                Target::Position(k)
            } else if let Some(k) = in_triple(normals) {
                Target::Normal(k)
            } else if let Some(k) = in_triple(sensor) {
                Target::Sensor(k)
            } else {
                match (canonical(name), int) {
                    ("_", _) => Target::Skip,
                    ("intensity", true) => Target::Intensity,
                    ("width", true) => Target::Width,
                    ("scan_id", true) => Target::ScanId,
                    ("row", true) => Target::Row,
                    ("col", true) => Target::Col,
                    _ => {
                        cloud.scalars.push(Scalar { name: name.clone(), values: vec![0.0; n] });
                        Target::Scalar(cloud.scalars.len() - 1)
                    }
                }
            };
            targets.push(target);
        }
        for t in &targets {
            match t {
                Target::Normal(0) => cloud.normals = Some(vec![[0.0; 3]; n]),
                Target::Sensor(0) => cloud.sensor_position = Some(vec![[0.0; 3]; n]),
                Target::Intensity => cloud.intensity = Some(vec![0; n]),
                Target::Width => cloud.width = Some(vec![0; n]),
                Target::ScanId => cloud.scan_id = Some(vec![0; n]),
                Target::Row => cloud.row = Some(vec![0; n]),
                Target::Col => cloud.col = Some(vec![0; n]),
                _ => {}
            }
        }
        Ok(Self { cloud, targets })
    }

    /// Stores value `v` of field `field` for point `i`; on a value the column cannot hold
    /// returns what was expected.
    pub(crate) fn set(&mut self, i: usize, field: usize, v: f64) -> std::result::Result<(), String> {
        let c = &mut self.cloud;
        let ok = match self.targets[field] {
            Target::Position(k) => set3(&mut c.positions, i, k, v),
            Target::Normal(k) => c.normals.as_mut().is_some_and(|col| set3(col, i, k, v)),
            Target::Sensor(k) => c.sensor_position.as_mut().is_some_and(|col| set3(col, i, k, v)),
            Target::Intensity => set_u16(&mut c.intensity, i, v),
            Target::Width => set_u16(&mut c.width, i, v),
            Target::ScanId => set_u16(&mut c.scan_id, i, v),
            Target::Row => set_u32(&mut c.row, i, v),
            Target::Col => set_u32(&mut c.col, i, v),
            Target::Scalar(j) => c.scalars.get_mut(j).and_then(|s| s.values.get_mut(i)).map(|s| *s = v as f32).is_some(),
            Target::Skip => true,
        };
        if ok {
            Ok(())
        } else {
            Err(self.expectation(field))
        }
    }

    /// What field `field` accepts, for error messages.
    pub(crate) fn expectation(&self, field: usize) -> String {
        match self.targets[field] {
            Target::Intensity => "intensity as an integer in 0..=65535".into(),
            Target::Width => "width as an integer in 0..=65535".into(),
            Target::ScanId => "scan_id as an integer in 0..=65535".into(),
            Target::Row => "row as an integer in 0..=4294967295".into(),
            Target::Col => "col as an integer in 0..=4294967295".into(),
            _ => "a number".into(),
        }
    }

    /// Decodes field `field` of `count` fixed-size records of `stride` bytes from `records`
    /// (field at byte `offset` of each record) into points `first..first + count`, in parallel.
    /// On a value the column cannot hold returns the index of the first such record.
    pub(crate) fn decode_field(&mut self, field: usize, view: &RecordView) -> std::result::Result<(), usize> {
        let c = &mut self.cloud;
        let range = view.first..view.first + view.count;
        match self.targets[field] {
            Target::Position(k) => gather(view, &mut c.positions[range], move |p: &mut [f32; 3], v| store3(p, k, v)),
            Target::Normal(k) => match c.normals.as_mut() {
                Some(col) => gather(view, &mut col[range], move |p: &mut [f32; 3], v| store3(p, k, v)),
                None => Ok(()),
            },
            Target::Sensor(k) => match c.sensor_position.as_mut() {
                Some(col) => gather(view, &mut col[range], move |p: &mut [f32; 3], v| store3(p, k, v)),
                None => Ok(()),
            },
            Target::Intensity => gather_opt(view, &mut c.intensity, range, store_u16),
            Target::Width => gather_opt(view, &mut c.width, range, store_u16),
            Target::ScanId => gather_opt(view, &mut c.scan_id, range, store_u16),
            Target::Row => gather_opt(view, &mut c.row, range, store_u32),
            Target::Col => gather_opt(view, &mut c.col, range, store_u32),
            Target::Scalar(j) => match c.scalars.get_mut(j) {
                Some(s) => gather(view, &mut s.values[range], |s: &mut f32, v| {
                    *s = v as f32;
                    true
                }),
                None => Ok(()),
            },
            Target::Skip => Ok(()),
        }
    }
}

impl CloudBuilder {
    /// Decodes the three adjacent little-endian f32 fields starting at `field` (see
    /// [`VertexLayout::is_f32_le_triple`]) in one pass.
    fn decode_triple(&mut self, field: usize, view: &RecordView) {
        let range = view.first..view.first + view.count;
        let c = &mut self.cloud;
        let col = match self.targets[field] {
            Target::Position(_) => Some(&mut c.positions),
            Target::Normal(_) => c.normals.as_mut(),
            Target::Sensor(_) => c.sensor_position.as_mut(),
            _ => None,
        };
        let Some(col) = col else { return };
        let (stride, offset, bytes) = (view.stride, view.offset, view.bytes);
        col[range].par_chunks_mut(TASK_RECORDS).enumerate().for_each(|(t, chunk)| {
            let start = t * TASK_RECORDS * stride;
            let records = &bytes[start..start + chunk.len() * stride];
            for (p, rec) in chunk.iter_mut().zip(records.chunks_exact(stride)) {
                let mut a = [0u8; 12];
                a.copy_from_slice(&rec[offset..offset + 12]);
                *p = [
                    f32::from_le_bytes([a[0], a[1], a[2], a[3]]),
                    f32::from_le_bytes([a[4], a[5], a[6], a[7]]),
                    f32::from_le_bytes([a[8], a[9], a[10], a[11]]),
                ];
            }
        });
    }
}

fn set3(col: &mut [[f32; 3]], i: usize, k: usize, v: f64) -> bool {
    col.get_mut(i).is_some_and(|p| store3(p, k, v))
}

fn set_u16(col: &mut Option<Vec<u16>>, i: usize, v: f64) -> bool {
    col.as_mut().and_then(|c| c.get_mut(i)).is_some_and(|s| store_u16(s, v))
}

fn set_u32(col: &mut Option<Vec<u32>>, i: usize, v: f64) -> bool {
    col.as_mut().and_then(|c| c.get_mut(i)).is_some_and(|s| store_u32(s, v))
}

#[inline]
fn store3(p: &mut [f32; 3], k: usize, v: f64) -> bool {
    p[k] = v as f32;
    true
}

#[inline]
fn store_u16(s: &mut u16, v: f64) -> bool {
    let ok = v.fract() == 0.0 && (0.0..=u16::MAX as f64).contains(&v);
    *s = v as u16;
    ok
}

#[inline]
fn store_u32(s: &mut u32, v: f64) -> bool {
    let ok = v.fract() == 0.0 && (0.0..=u32::MAX as f64).contains(&v);
    *s = v as u32;
    ok
}

/// A run of fixed-size binary records and where one field sits in them.
pub(crate) struct RecordView<'a> {
    /// The records, `count * stride` bytes.
    pub(crate) bytes: &'a [u8],
    /// Bytes per record.
    pub(crate) stride: usize,
    /// Byte offset of the field in a record.
    pub(crate) offset: usize,
    /// Type of the field.
    pub(crate) ty: ScalarType,
    /// Big-endian numbers.
    pub(crate) big: bool,
    /// Index of the first record's point.
    pub(crate) first: usize,
    /// Number of records.
    pub(crate) count: usize,
}

fn gather_opt<T: Send>(
    view: &RecordView,
    col: &mut Option<Vec<T>>,
    range: std::ops::Range<usize>,
    put: fn(&mut T, f64) -> bool,
) -> std::result::Result<(), usize> {
    match col.as_mut() {
        Some(c) => gather(view, &mut c[range], put),
        None => Ok(()),
    }
}

/// `out[j] ← field of record j`, in parallel tasks; returns the first record `put` refused.
fn gather<T: Send>(view: &RecordView, out: &mut [T], put: impl Fn(&mut T, f64) -> bool + Sync) -> std::result::Result<(), usize> {
    macro_rules! run {
        ($n:expr, $conv:expr) => {
            gather_typed::<T, $n>(view, out, $conv, &put)
        };
    }
    let big = view.big;
    let bad = match view.ty {
        ScalarType::F32 if !big => run!(4, |a: [u8; 4]| f32::from_le_bytes(a) as f64),
        ScalarType::F64 if !big => run!(8, |a: [u8; 8]| f64::from_le_bytes(a)),
        ScalarType::U16 if !big => run!(2, |a: [u8; 2]| u16::from_le_bytes(a) as f64),
        ScalarType::U32 if !big => run!(4, |a: [u8; 4]| u32::from_le_bytes(a) as f64),
        ScalarType::U8 => run!(1, |a: [u8; 1]| a[0] as f64),
        ty => {
            let n = ty.size();
            let (stride, offset) = (view.stride, view.offset);
            let bytes = view.bytes;
            let bad: Option<usize> = out
                .par_chunks_mut(TASK_RECORDS)
                .enumerate()
                .filter_map(|(t, chunk)| {
                    let mut bad = None;
                    for (j, slot) in chunk.iter_mut().enumerate() {
                        let r = t * TASK_RECORDS + j;
                        let at = r * stride + offset;
                        if !put(slot, ty.load(&bytes[at..at + n], big)) && bad.is_none() {
                            bad = Some(r);
                        }
                    }
                    bad
                })
                .min();
            bad
        }
    };
    bad.map_or(Ok(()), Err)
}

fn gather_typed<T: Send, const N: usize>(
    view: &RecordView,
    out: &mut [T],
    conv: impl Fn([u8; N]) -> f64 + Sync,
    put: &(impl Fn(&mut T, f64) -> bool + Sync),
) -> Option<usize> {
    let (stride, offset, bytes) = (view.stride, view.offset, view.bytes);
    out.par_chunks_mut(TASK_RECORDS)
        .enumerate()
        .filter_map(|(t, chunk)| {
            let start = t * TASK_RECORDS * stride;
            let records = &bytes[start..start + chunk.len() * stride];
            let mut bad = None;
            for (j, (slot, rec)) in chunk.iter_mut().zip(records.chunks_exact(stride)).enumerate() {
                let mut a = [0u8; N];
                a.copy_from_slice(&rec[offset..offset + N]);
                if !put(slot, conv(a)) && bad.is_none() {
                    bad = Some(t * TASK_RECORDS + j);
                }
            }
            bad
        })
        .min()
}

// ---------------------------------------------------------------------------------------------
// Header.

#[derive(Debug, Clone)]
enum PropKind {
    Scalar(ScalarType),
    List { count: ScalarType, item: ScalarType },
}

#[derive(Debug, Clone)]
struct Property {
    name: String,
    kind: PropKind,
}

#[derive(Debug, Clone)]
struct Element {
    name: String,
    count: usize,
    props: Vec<Property>,
}

/// A parsed PLY header.
#[derive(Debug, Clone)]
struct Header {
    encoding: PlyEncoding,
    version: String,
    elements: Vec<Element>,
    grid: Option<Grid>,
    comments: Vec<String>,
    /// Byte offset of the body.
    body_offset: usize,
    /// Number of header lines (the body starts on line `lines + 1`).
    lines: usize,
}

/// Longest header accepted, bytes.
const MAX_HEADER_BYTES: usize = 1 << 20;

fn header_err(source_name: &str, expected: &str, found: impl Into<String>) -> Error {
    Error::malformed(source_name, Location::Header, expected, found)
}

/// Parses the header at the start of `bytes`; `Ok(None)` when `end_header` is not (yet) in
/// `bytes` and more input may follow (`complete == false`).
fn parse_header(bytes: &[u8], source_name: &str, complete: bool) -> Result<Option<Header>> {
    if bytes.is_empty() && complete {
        return Err(header_err(source_name, "'ply' magic line", "an empty input"));
    }
    let mut h = Header {
        encoding: PlyEncoding::Ascii,
        version: String::new(),
        elements: Vec::new(),
        grid: None,
        comments: Vec::new(),
        body_offset: 0,
        lines: 0,
    };
    let mut at = 0;
    let mut saw_format = false;
    while at < bytes.len().min(MAX_HEADER_BYTES) {
        let Some(nl) = bytes[at..].iter().position(|&b| b == b'\n') else { break };
        let raw = &bytes[at..at + nl];
        at += nl + 1;
        h.lines += 1;
        let line = std::str::from_utf8(raw)
            .map_err(|_| header_err(source_name, "a text header line", format!("non-UTF-8 bytes on line {}", h.lines)))?;
        let line = line.trim_end_matches('\r').trim();
        if h.lines == 1 {
            if line != "ply" {
                return Err(header_err(source_name, "'ply' magic line", format!("'{}'", clip(line))));
            }
            continue;
        }
        let mut words = line.split_whitespace();
        let keyword = words.next().unwrap_or("");
        let rest: Vec<&str> = words.collect();
        let found = || format!("line {}: '{}'", h.lines, clip(line));
        match keyword {
            "" => {}
            "format" => {
                h.encoding = match rest.first().copied() {
                    Some("ascii") => PlyEncoding::Ascii,
                    Some("binary_little_endian") => PlyEncoding::BinaryLittleEndian,
                    Some("binary_big_endian") => PlyEncoding::BinaryBigEndian,
                    _ => return Err(header_err(source_name, "format ascii | binary_little_endian | binary_big_endian", found())),
                };
                h.version = rest.get(1).unwrap_or(&"1.0").to_string();
                saw_format = true;
            }
            "comment" | "obj_info" => {
                let text = line[keyword.len()..].trim().to_string();
                if let Some(g) = parse_grid_note(&text) {
                    h.grid = Some(g);
                }
                h.comments.push(text);
            }
            "element" => {
                let (Some(name), Some(Ok(count)), None) = (rest.first(), rest.get(1).map(|c| c.parse::<usize>()), rest.get(2)) else {
                    return Err(header_err(source_name, "element <name> <count>", found()));
                };
                h.elements.push(Element { name: name.to_string(), count, props: Vec::new() });
            }
            "property" => {
                let prop = parse_property(&rest).ok_or_else(|| {
                    header_err(source_name, "property <type> <name> or property list <count type> <item type> <name>", found())
                })?;
                let Some(el) = h.elements.last_mut() else {
                    return Err(header_err(source_name, "an element line before its properties", found()));
                };
                el.props.push(prop);
            }
            "end_header" => {
                if !saw_format {
                    return Err(header_err(source_name, "a format line", "end_header without one"));
                }
                h.body_offset = at;
                return Ok(Some(h));
            }
            _ => {
                return Err(header_err(source_name, "a header keyword (format, comment, obj_info, element, property, end_header)", found()))
            }
        }
    }
    if !complete && bytes.len() < MAX_HEADER_BYTES {
        return Ok(None);
    }
    // A file may end right after `end_header` with no newline (no body, e.g. zero vertices).
    let last = bytes.get(at..).and_then(|b| std::str::from_utf8(b).ok()).map(str::trim);
    if last == Some("end_header") && saw_format && h.lines > 0 {
        h.body_offset = bytes.len();
        return Ok(Some(h));
    }
    Err(header_err(source_name, "an end_header line", format!("end of header data after {} lines", h.lines)))
}

fn parse_property(rest: &[&str]) -> Option<Property> {
    match rest {
        ["list", count, item, name] => {
            let count = ScalarType::from_ply_name(count).filter(|t| t.is_integer())?;
            let item = ScalarType::from_ply_name(item)?;
            Some(Property { name: name.to_string(), kind: PropKind::List { count, item } })
        }
        [ty, name] => Some(Property { name: name.to_string(), kind: PropKind::Scalar(ScalarType::from_ply_name(ty)?) }),
        _ => None,
    }
}

/// Reads `organised <rows> <cols>` (or `organized …`) from a comment text.
pub(crate) fn parse_grid_note(text: &str) -> Option<Grid> {
    let mut w = text.split_whitespace();
    let word = w.next()?;
    if word != "organised" && word != "organized" {
        return None;
    }
    let rows = w.next()?.parse().ok()?;
    let cols = w.next()?.parse().ok()?;
    Some(Grid { rows, cols })
}

fn clip(s: &str) -> String {
    s.chars().take(80).collect()
}

// ---------------------------------------------------------------------------------------------
// Reading.

/// What a PLY file holds.
#[derive(Debug, Clone, PartialEq)]
pub struct PlyData {
    /// The vertices with every attribute; organised when the header says so.
    pub cloud: PointCloud,
    /// Triangles of the `face` element (polygons fan-triangulated), if the file has one.
    pub triangles: Option<Vec<[u32; 3]>>,
    /// Body encoding.
    pub encoding: PlyEncoding,
    /// `format` version string (normally `1.0`).
    pub version: String,
    /// Text of the `comment` and `obj_info` lines.
    pub comments: Vec<String>,
}

impl PlyData {
    /// A one-line description such as `binary_little_endian 1.0`.
    pub fn detail(&self) -> String {
        format!("{} {}", self.encoding.keyword(), self.version)
    }
}

/// Parses a whole PLY file held in memory.
pub fn read_ply(bytes: &[u8], source_name: &str) -> Result<PlyData> {
    read_ply_with_progress(bytes, source_name, &mut |_, _| {})
}

/// [`read_ply`], calling `progress(done_bytes, total_bytes)` a few hundred times at most.
pub fn read_ply_with_progress(bytes: &[u8], source_name: &str, progress: &mut dyn FnMut(u64, u64)) -> Result<PlyData> {
    let Some(header) = parse_header(bytes, source_name, true)? else {
        return Err(header_err(source_name, "an end_header line", "end of input"));
    };
    let mut throttle = Throttle::new(bytes.len() as u64, progress);
    let mut reader = BodyReader::new(&header, source_name, bytes, header.body_offset);
    for el in &header.elements {
        reader.element(el, &mut throttle)?;
    }
    throttle.finish();
    reader.finish(header)
}

/// Reads a PLY file from a stream of `total_bytes` bytes. A binary vertex element that comes
/// first is decoded in blocks as it arrives, so peak memory stays near the size of the cloud;
/// the rest of the file is read into memory and parsed like [`read_ply`].
pub fn read_ply_stream(
    input: &mut (dyn Read + Send),
    total_bytes: u64,
    source_name: &str,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<PlyData> {
    let io = |e| Error::Io { action: "read", path: source_name.to_string(), source: e };
    let mut head = Vec::new();
    let header = loop {
        let before = head.len();
        (&mut *input).take(64 << 10).read_to_end(&mut head).map_err(io)?;
        let complete = head.len() == before;
        if let Some(h) = parse_header(&head, source_name, complete)? {
            break h;
        }
    };
    let first = header.elements.first();
    let streamable = header.encoding != PlyEncoding::Ascii
        && first.is_some_and(|e| e.name == "vertex" && e.props.iter().all(|p| matches!(p.kind, PropKind::Scalar(_))));
    if !streamable {
        input.read_to_end(&mut head).map_err(io)?;
        return read_ply_with_progress(&head, source_name, progress);
    }
    let mut throttle = Throttle::new(total_bytes, progress);
    let vertex = &header.elements[0];
    let layout = VertexLayout::of(vertex);
    let big = header.encoding == PlyEncoding::BinaryBigEndian;
    let body_offset = header.body_offset as u64;
    let need = (vertex.count as u64).checked_mul(layout.stride as u64);
    let available = total_bytes.saturating_sub(body_offset);
    if need.is_none_or(|need| need > available) {
        return Err(truncated(source_name, total_bytes, vertex, layout.stride, available));
    }
    let mut builder = layout.builder(vertex, source_name)?;
    let pending = head.split_off(header.body_offset);
    let plan = StreamPlan { stride: layout.stride, count: vertex.count, per_block: records_per_block(layout.stride) };
    let reader_input = &mut *input;
    let pending = std::thread::scope(|scope| -> Result<Vec<u8>> {
        let (free_tx, free_rx) = mpsc::channel::<Vec<u8>>();
        let (full_tx, full_rx) = mpsc::sync_channel::<(Vec<u8>, usize)>(1);
        for _ in 0..2 {
            // Two buffers: one being filled by the reader thread while the other is decoded.
            let _ = free_tx.send(vec![0u8; plan.per_block.min(plan.count) * plan.stride]);
        }
        let reader = scope.spawn(move || read_blocks(reader_input, pending, plan, &free_rx, &full_tx));
        let mut done = 0usize;
        let mut outcome = Ok(());
        while done < plan.count {
            let count = plan.per_block.min(plan.count - done);
            let want = count * plan.stride;
            let file_offset = body_offset + (done * plan.stride) as u64;
            let Ok((block, got)) = full_rx.recv() else { break };
            if got < want {
                let end = file_offset + got as u64;
                outcome = Err(truncated(source_name, end, vertex, plan.stride, end - body_offset));
                break;
            }
            if let Err(e) = layout.decode(&mut builder, &block[..want], done, count, big, file_offset, source_name) {
                outcome = Err(e);
                break;
            }
            done += count;
            throttle.report(file_offset + want as u64);
            let _ = free_tx.send(block);
        }
        drop(free_tx);
        drop(full_rx);
        let pending = match reader.join() {
            Ok(r) => r.map_err(io)?,
            Err(_) => {
                return Err(Error::Unsupported {
                    what: "the PLY reader thread stopped unexpectedly".into(),
                    source_name: source_name.into(),
                })
            }
        };
        outcome?;
        Ok(pending)
    })?;
    let mut block = pending;
    let rest_offset = body_offset as usize + vertex.count * layout.stride;
    input.read_to_end(&mut block).map_err(io)?;
    // Error offsets of later elements must count from the file start: parse the rest as if it
    // followed `rest_offset` bytes.
    let mut reader = BodyReader::new(&header, source_name, &block, 0);
    reader.base = rest_offset as u64;
    reader.cloud = Some(builder.cloud);
    for el in &header.elements[1..] {
        reader.element(el, &mut throttle)?;
    }
    throttle.finish();
    reader.finish(header)
}

/// Sizes of the blocks a binary vertex element is streamed in.
#[derive(Debug, Clone, Copy)]
struct StreamPlan {
    /// Bytes per record.
    stride: usize,
    /// Records in the element.
    count: usize,
    /// Records per block.
    per_block: usize,
}

/// Records per streaming block: about `STREAM_BLOCK_BYTES`, a whole number of parallel tasks.
fn records_per_block(stride: usize) -> usize {
    let records = STREAM_BLOCK_BYTES / stride.max(1);
    if records >= TASK_RECORDS {
        records / TASK_RECORDS * TASK_RECORDS
    } else {
        records.max(1)
    }
}

/// The reader thread of [`read_ply_stream`]: fills free buffers with consecutive blocks (the
/// bytes already read past the header first) and hands them over with the byte count read;
/// stops after a short block or when the decoder hangs up. Returns the unread rest of
/// `pending`.
fn read_blocks(
    input: &mut (dyn Read + Send),
    mut pending: Vec<u8>,
    plan: StreamPlan,
    free: &mpsc::Receiver<Vec<u8>>,
    full: &mpsc::SyncSender<(Vec<u8>, usize)>,
) -> std::io::Result<Vec<u8>> {
    let mut done = 0usize;
    while done < plan.count {
        let want = plan.per_block.min(plan.count - done) * plan.stride;
        let Ok(mut block) = free.recv() else { break };
        let carried = pending.len().min(want);
        block[..carried].copy_from_slice(&pending[..carried]);
        pending.drain(..carried);
        let got = carried + fill(input, &mut block[carried..want])?;
        if full.send((block, got)).is_err() || got < want {
            break;
        }
        done += want / plan.stride;
    }
    Ok(pending)
}

/// Reads until `buf` is full or the input ends; returns the bytes read.
fn fill(input: &mut (dyn Read + Send), buf: &mut [u8]) -> std::io::Result<usize> {
    let mut got = 0;
    while got < buf.len() {
        match input.read(&mut buf[got..]) {
            Ok(0) => break,
            Ok(n) => got += n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(got)
}

fn truncated(source_name: &str, at: u64, el: &Element, stride: usize, available: u64) -> Error {
    Error::malformed(
        source_name,
        Location::Byte(at),
        format!("{} bytes of '{}' data ({} records × {} bytes)", el.count as u128 * stride as u128, el.name, el.count, stride),
        format!("{available} bytes"),
    )
}

/// Byte layout of a binary vertex record.
pub(crate) struct VertexLayout {
    pub(crate) stride: usize,
    pub(crate) fields: Vec<(usize, ScalarType)>,
}

impl VertexLayout {
    fn of(el: &Element) -> Self {
        let mut stride = 0;
        let fields = el
            .props
            .iter()
            .map(|p| {
                let ty = match p.kind {
                    PropKind::Scalar(t) => t,
                    PropKind::List { item, .. } => item,
                };
                let at = stride;
                stride += ty.size();
                (at, ty)
            })
            .collect();
        Self { stride, fields }
    }

    fn builder(&self, el: &Element, source_name: &str) -> Result<CloudBuilder> {
        let names: Vec<String> = el.props.iter().map(|p| p.name.clone()).collect();
        let integer: Vec<bool> = self.fields.iter().map(|(_, t)| t.is_integer()).collect();
        CloudBuilder::new(&names, &integer, el.count, source_name)
    }

    /// Decodes `count` records starting at point `first` (file offset `file_offset`, for errors).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn decode(
        &self,
        b: &mut CloudBuilder,
        records: &[u8],
        first: usize,
        count: usize,
        big: bool,
        file_offset: u64,
        source_name: &str,
    ) -> Result<()> {
        let mut done_by_triple = 0;
        for (field, &(offset, ty)) in self.fields.iter().enumerate() {
            let view = RecordView { bytes: records, stride: self.stride, offset, ty, big, first, count };
            if field < done_by_triple {
                continue;
            }
            if self.is_f32_le_triple(b, field, big) {
                b.decode_triple(field, &view);
                done_by_triple = field + 3;
                continue;
            }
            if let Err(r) = b.decode_field(field, &view) {
                let at = file_offset + (r * self.stride + offset) as u64;
                let value = ty.load(&records[r * self.stride + offset..], big);
                return Err(Error::malformed(source_name, Location::Byte(at), b.expectation(field), format!("{value}")));
            }
        }
        Ok(())
    }
}

impl VertexLayout {
    /// True when fields `field..field + 3` are the x, y, z of one triple column, adjacent
    /// little-endian f32 values: they can be copied in one pass.
    fn is_f32_le_triple(&self, b: &CloudBuilder, field: usize, big: bool) -> bool {
        let (Some(f), Some(t)) = (self.fields.get(field..field + 3), b.targets.get(field..field + 3)) else {
            return false;
        };
        let same_column = matches!(
            (t[0], t[1], t[2]),
            (Target::Position(0), Target::Position(1), Target::Position(2))
                | (Target::Normal(0), Target::Normal(1), Target::Normal(2))
                | (Target::Sensor(0), Target::Sensor(1), Target::Sensor(2))
        );
        same_column && !big && f.iter().all(|(_, ty)| *ty == ScalarType::F32) && f[1].0 == f[0].0 + 4 && f[2].0 == f[0].0 + 8
    }
}

fn apply_grid(mut cloud: PointCloud, header: &Header, source_name: &str) -> Result<PointCloud> {
    if let Some(g) = header.grid {
        if g.rows.checked_mul(g.cols) != Some(cloud.len()) {
            return Err(header_err(
                source_name,
                &format!("organised {}×{} = vertex count", g.rows, g.cols),
                format!("{} vertices", cloud.len()),
            ));
        }
        cloud.grid = Some(g);
    }
    Ok(cloud)
}

/// Walks the body element by element.
struct BodyReader<'a> {
    source_name: &'a str,
    bytes: &'a [u8],
    /// Position in `bytes`.
    at: usize,
    /// Offset of `bytes[0]` in the file (for error locations).
    base: u64,
    /// Current 1-based line (ASCII).
    line: usize,
    encoding: PlyEncoding,
    cloud: Option<PointCloud>,
    triangles: Option<Vec<[u32; 3]>>,
    vertex_count: usize,
}

impl<'a> BodyReader<'a> {
    fn new(header: &Header, source_name: &'a str, bytes: &'a [u8], at: usize) -> Self {
        let vertex_count = header.elements.iter().find(|e| e.name == "vertex").map_or(0, |e| e.count);
        Self { source_name, bytes, at, base: 0, line: header.lines, encoding: header.encoding, cloud: None, triangles: None, vertex_count }
    }

    fn finish(self, header: Header) -> Result<PlyData> {
        let cloud = apply_grid(self.cloud.unwrap_or_default(), &header, self.source_name)?;
        Ok(PlyData { cloud, triangles: self.triangles, encoding: header.encoding, version: header.version, comments: header.comments })
    }

    fn element(&mut self, el: &Element, throttle: &mut Throttle) -> Result<()> {
        let is_vertex = el.name == "vertex" && self.cloud.is_none();
        let is_face = el.name == "face" && self.triangles.is_none();
        match (self.encoding, is_vertex, is_face) {
            (PlyEncoding::Ascii, true, _) => self.ascii_vertices(el, throttle),
            (_, true, _) => self.binary_vertices(el, throttle),
            (_, _, true) => self.faces(el, throttle),
            _ => self.skip(el),
        }
    }

    fn binary_vertices(&mut self, el: &Element, throttle: &mut Throttle) -> Result<()> {
        if let Some(p) = el.props.iter().find(|p| matches!(p.kind, PropKind::List { .. })) {
            return Err(Error::Unsupported {
                what: format!("list property '{}' in the vertex element", p.name),
                source_name: self.source_name.into(),
            });
        }
        let layout = VertexLayout::of(el);
        let available = (self.bytes.len() - self.at) as u64;
        let need = (el.count as u64).checked_mul(layout.stride as u64);
        if need.is_none_or(|n| n > available) {
            return Err(truncated(self.source_name, self.base + self.bytes.len() as u64, el, layout.stride, available));
        }
        let mut builder = layout.builder(el, self.source_name)?;
        let end = self.at + el.count * layout.stride;
        let big = self.encoding == PlyEncoding::BinaryBigEndian;
        layout.decode(&mut builder, &self.bytes[self.at..end], 0, el.count, big, self.base + self.at as u64, self.source_name)?;
        self.at = end;
        throttle.report(self.base + end as u64);
        self.cloud = Some(builder.cloud);
        Ok(())
    }

    fn ascii_vertices(&mut self, el: &Element, throttle: &mut Throttle) -> Result<()> {
        let types: Vec<ScalarType> = el
            .props
            .iter()
            .map(|p| match p.kind {
                PropKind::Scalar(t) => Ok(t),
                PropKind::List { .. } => Err(Error::Unsupported {
                    what: format!("list property '{}' in the vertex element", p.name),
                    source_name: self.source_name.into(),
                }),
            })
            .collect::<Result<_>>()?;
        let remaining = self.bytes.len() - self.at;
        if el.count.saturating_mul(types.len().max(1)) > remaining {
            return Err(Error::malformed(
                self.source_name,
                Location::Line(self.line + 1),
                format!("{} vertex lines", el.count),
                format!("only {remaining} bytes of body"),
            ));
        }
        let names: Vec<String> = el.props.iter().map(|p| p.name.clone()).collect();
        let integer: Vec<bool> = types.iter().map(|t| t.is_integer()).collect();
        let mut builder = CloudBuilder::new(&names, &integer, el.count, self.source_name)?;
        for i in 0..el.count {
            let (line_no, line) = self.next_line(el)?;
            let mut tokens = line.split_ascii_whitespace();
            for (field, ty) in types.iter().enumerate() {
                let token = tokens.next().ok_or_else(|| self.count_err(line_no, types.len(), line))?;
                let v = ty.parse_token(token).ok_or_else(|| {
                    Error::malformed(
                        self.source_name,
                        Location::Line(line_no),
                        format!("a {} for '{}'", ty.ply_name(), names[field]),
                        format!("'{}'", clip(token)),
                    )
                })?;
                builder
                    .set(i, field, v)
                    .map_err(|expected| Error::malformed(self.source_name, Location::Line(line_no), expected, format!("'{token}'")))?;
            }
            if tokens.next().is_some() {
                return Err(self.count_err(line_no, types.len(), line));
            }
            if i.is_multiple_of(4096) {
                throttle.report(self.base + self.at as u64);
            }
        }
        self.cloud = Some(builder.cloud);
        Ok(())
    }

    fn count_err(&self, line_no: usize, want: usize, line: &str) -> Error {
        Error::malformed(
            self.source_name,
            Location::Line(line_no),
            format!("{want} values"),
            format!("{} values", line.split_ascii_whitespace().count()),
        )
    }

    /// The next non-blank body line (ASCII), with its 1-based number.
    fn next_line(&mut self, el: &Element) -> Result<(usize, &'a str)> {
        loop {
            if self.at >= self.bytes.len() {
                return Err(Error::malformed(
                    self.source_name,
                    Location::Line(self.line + 1),
                    format!("a '{}' line ({} expected)", el.name, el.count),
                    "end of input",
                ));
            }
            let rest = &self.bytes[self.at..];
            let len = rest.iter().position(|&b| b == b'\n').unwrap_or(rest.len());
            self.at += (len + 1).min(rest.len());
            self.line += 1;
            let text = std::str::from_utf8(&rest[..len])
                .map_err(|_| Error::malformed(self.source_name, Location::Line(self.line), "text", "non-UTF-8 bytes"))?;
            let text = text.trim();
            if !text.is_empty() {
                return Ok((self.line, text));
            }
        }
    }

    /// One value of type `ty`: the next token (ASCII) or the next bytes (binary).
    fn value(&mut self, ty: ScalarType, tokens: &mut std::str::SplitAsciiWhitespace<'a>, line_no: usize, what: &str) -> Result<f64> {
        if self.encoding == PlyEncoding::Ascii {
            let token = tokens.next().ok_or_else(|| {
                Error::malformed(self.source_name, Location::Line(line_no), format!("a {} for {what}", ty.ply_name()), "end of line")
            })?;
            return ty.parse_token(token).ok_or_else(|| {
                Error::malformed(
                    self.source_name,
                    Location::Line(line_no),
                    format!("a {} for {what}", ty.ply_name()),
                    format!("'{}'", clip(token)),
                )
            });
        }
        let n = ty.size();
        if self.at + n > self.bytes.len() {
            return Err(Error::malformed(
                self.source_name,
                Location::Byte(self.base + self.bytes.len() as u64),
                format!("{n} more bytes for {what}"),
                format!("{} bytes", self.bytes.len() - self.at),
            ));
        }
        let v = ty.load(&self.bytes[self.at..self.at + n], self.encoding == PlyEncoding::BinaryBigEndian);
        self.at += n;
        Ok(v)
    }

    fn location(&self, line_no: usize, byte: usize) -> Location {
        if self.encoding == PlyEncoding::Ascii {
            Location::Line(line_no)
        } else {
            Location::Byte(self.base + byte as u64)
        }
    }

    fn faces(&mut self, el: &Element, throttle: &mut Throttle) -> Result<()> {
        let index_prop = el
            .props
            .iter()
            .position(|p| matches!(p.kind, PropKind::List { .. }) && (p.name == "vertex_indices" || p.name == "vertex_index"));
        let Some(index_prop) = index_prop else {
            return Err(header_err(
                self.source_name,
                "a face property list 'vertex_indices' or 'vertex_index'",
                format!("face properties [{}]", el.props.iter().map(|p| p.name.as_str()).collect::<Vec<_>>().join(" ")),
            ));
        };
        let mut triangles = Vec::with_capacity(el.count.min(self.bytes.len()));
        let mut polygon: Vec<u32> = Vec::new();
        let empty = "";
        for f in 0..el.count {
            let (line_no, line) = if self.encoding == PlyEncoding::Ascii { self.next_line(el)? } else { (0, empty) };
            let mut tokens = line.split_ascii_whitespace();
            for (p, prop) in el.props.iter().enumerate() {
                let start = self.at;
                match prop.kind {
                    PropKind::Scalar(t) => {
                        self.value(t, &mut tokens, line_no, &prop.name)?;
                    }
                    PropKind::List { count, item } => {
                        let n = self.value(count, &mut tokens, line_no, &prop.name)?;
                        if n < 0.0 {
                            return Err(Error::malformed(
                                self.source_name,
                                self.location(line_no, start),
                                "a list length ≥ 0",
                                format!("{n}"),
                            ));
                        }
                        polygon.clear();
                        for _ in 0..n as usize {
                            let at = self.at;
                            let v = self.value(item, &mut tokens, line_no, &prop.name)?;
                            if p == index_prop {
                                if !(v >= 0.0 && v < self.vertex_count as f64) {
                                    return Err(Error::malformed(
                                        self.source_name,
                                        self.location(line_no, at),
                                        format!("a vertex index in 0..{} (face {f})", self.vertex_count),
                                        format!("{v}"),
                                    ));
                                }
                                polygon.push(v as u32);
                            }
                        }
                        if p == index_prop {
                            if polygon.len() < 3 {
                                return Err(Error::malformed(
                                    self.source_name,
                                    self.location(line_no, start),
                                    format!("at least 3 vertex indices (face {f})"),
                                    format!("{}", polygon.len()),
                                ));
                            }
                            triangles.extend((1..polygon.len() - 1).map(|k| [polygon[0], polygon[k], polygon[k + 1]]));
                        }
                    }
                }
            }
            if self.encoding == PlyEncoding::Ascii && tokens.next().is_some() {
                return Err(Error::malformed(
                    self.source_name,
                    Location::Line(line_no),
                    "no more values on a face line",
                    format!("'{}'", clip(line)),
                ));
            }
            if f.is_multiple_of(65536) {
                throttle.report(self.base + self.at as u64);
            }
        }
        self.triangles = Some(triangles);
        Ok(())
    }

    fn skip(&mut self, el: &Element) -> Result<()> {
        let empty = "";
        for _ in 0..el.count {
            let (line_no, line) = if self.encoding == PlyEncoding::Ascii { self.next_line(el)? } else { (0, empty) };
            if self.encoding == PlyEncoding::Ascii {
                continue;
            }
            let mut tokens = line.split_ascii_whitespace();
            for prop in &el.props {
                match prop.kind {
                    PropKind::Scalar(t) => {
                        self.value(t, &mut tokens, line_no, &prop.name)?;
                    }
                    PropKind::List { count, item } => {
                        let n = self.value(count, &mut tokens, line_no, &prop.name)?.max(0.0) as usize;
                        let bytes = n.saturating_mul(item.size());
                        if self.at.checked_add(bytes).is_none_or(|end| end > self.bytes.len()) {
                            return Err(Error::malformed(
                                self.source_name,
                                Location::Byte(self.base + self.bytes.len() as u64),
                                format!("{bytes} bytes of list '{}'", prop.name),
                                format!("{} bytes", self.bytes.len() - self.at),
                            ));
                        }
                        self.at += bytes;
                    }
                }
            }
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Writing.

/// One output vertex property group.
pub(crate) enum OutCol<'a> {
    Triple(&'a [[f32; 3]], [&'static str; 3]),
    U16(&'a [u16], &'static str),
    U32(&'a [u32], &'static str),
    F32(&'a [f32], &'a str),
}

impl OutCol<'_> {
    pub(crate) fn size(&self) -> usize {
        match self {
            OutCol::Triple(..) => 12,
            OutCol::U16(..) => 2,
            OutCol::U32(..) | OutCol::F32(..) => 4,
        }
    }
}

/// Names Swath writes for its built-in columns; a scalar may not reuse them.
const BUILT_IN: [&str; 14] =
    ["x", "y", "z", "nx", "ny", "nz", "intensity", "width", "scan_id", "row", "col", "sensor_x", "sensor_y", "sensor_z"];

/// Checks the cloud and that each scalar name is a non-empty token not used by another column.
pub(crate) fn check_writable(cloud: &PointCloud, sink_name: &str) -> Result<()> {
    cloud.validate()?;
    for (i, s) in cloud.scalars.iter().enumerate() {
        let bad_token = s.name.is_empty() || s.name.chars().any(|c| c.is_whitespace() || c == ',') || !s.name.is_ascii();
        let taken = BUILT_IN.contains(&canonical(&s.name)) || cloud.scalars[..i].iter().any(|o| o.name == s.name);
        if bad_token || taken {
            return Err(Error::Unsupported {
                what: format!(
                    "scalar name '{}' (names must be unique ASCII tokens without spaces or commas, and not a built-in column name)",
                    s.name
                ),
                source_name: sink_name.to_string(),
            });
        }
    }
    Ok(())
}

pub(crate) fn out_columns(cloud: &PointCloud) -> Vec<OutCol<'_>> {
    let mut cols = vec![OutCol::Triple(&cloud.positions, ["x", "y", "z"])];
    if let Some(n) = &cloud.normals {
        cols.push(OutCol::Triple(n, ["nx", "ny", "nz"]));
    }
    let u16s = [(&cloud.intensity, "intensity"), (&cloud.width, "width"), (&cloud.scan_id, "scan_id")];
    cols.extend(u16s.into_iter().filter_map(|(c, name)| c.as_deref().map(|c| OutCol::U16(c, name))));
    let u32s = [(&cloud.row, "row"), (&cloud.col, "col")];
    cols.extend(u32s.into_iter().filter_map(|(c, name)| c.as_deref().map(|c| OutCol::U32(c, name))));
    if let Some(s) = &cloud.sensor_position {
        cols.push(OutCol::Triple(s, ["sensor_x", "sensor_y", "sensor_z"]));
    }
    cols.extend(cloud.scalars.iter().map(|s| OutCol::F32(&s.values, &s.name)));
    cols
}

fn header_text(cloud: &PointCloud, cols: &[OutCol], faces: usize, encoding: PlyEncoding) -> String {
    let mut h = format!("ply\nformat {} 1.0\ncomment written by swath (lengths in mm)\n", encoding.keyword());
    if let Some(g) = cloud.grid {
        h += &format!("obj_info organised {} {}\n", g.rows, g.cols);
    }
    h += &format!("element vertex {}\n", cloud.len());
    for c in cols {
        match c {
            OutCol::Triple(_, names) => names.iter().for_each(|n| h += &format!("property float {n}\n")),
            OutCol::U16(_, n) => h += &format!("property ushort {n}\n"),
            OutCol::U32(_, n) => h += &format!("property uint {n}\n"),
            OutCol::F32(_, n) => h += &format!("property float {n}\n"),
        }
    }
    if faces > 0 {
        h += &format!("element face {faces}\nproperty list uchar int vertex_indices\n");
    }
    h + "end_header\n"
}

fn check_triangles(triangles: &[[u32; 3]], vertices: usize) -> Result<()> {
    for (t, tri) in triangles.iter().enumerate() {
        if let Some(&v) = tri.iter().find(|&&v| v as usize >= vertices || v > i32::MAX as u32) {
            return Err(Error::Mesh(swath_mesh::BadTriangle { triangle: t, vertex: v, vertices }));
        }
    }
    Ok(())
}

/// Writes `cloud` (and `triangles`, indices into its points, if any) as PLY to `out`,
/// named `sink_name` in errors. Every column is written (see the module doc for names and
/// types); progress is reported as bytes written out of the total.
pub fn write_ply(
    out: &mut dyn Write,
    sink_name: &str,
    cloud: &PointCloud,
    triangles: Option<&[[u32; 3]]>,
    encoding: PlyEncoding,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<()> {
    check_writable(cloud, sink_name)?;
    let triangles = triangles.unwrap_or(&[]);
    check_triangles(triangles, cloud.len())?;
    let cols = out_columns(cloud);
    let header = header_text(cloud, &cols, triangles.len(), encoding);
    let stride: usize = cols.iter().map(OutCol::size).sum();
    let io = |e| Error::Io { action: "write", path: sink_name.to_string(), source: e };
    let estimate = header.len() as u64 + (cloud.len() * stride + triangles.len() * 13) as u64;
    let mut throttle = Throttle::new(estimate, progress);
    out.write_all(header.as_bytes()).map_err(io)?;
    let mut written = header.len() as u64;
    let mut buf = Vec::new();
    let block = TASK_RECORDS * 8;
    for start in (0..cloud.len()).step_by(block) {
        let range = start..(start + block).min(cloud.len());
        match encoding {
            PlyEncoding::Ascii => encode_ascii(&cols, range, b' ', &mut buf),
            _ => encode_binary(&cols, range, stride, encoding == PlyEncoding::BinaryBigEndian, &mut buf),
        }
        out.write_all(&buf).map_err(io)?;
        written += buf.len() as u64;
        throttle.report(written);
    }
    encode_faces(triangles, encoding, &mut buf);
    out.write_all(&buf).map_err(io)?;
    out.flush().map_err(io)?;
    throttle.finish();
    Ok(())
}

/// [`write_ply`] into one new buffer.
pub fn ply_bytes(cloud: &PointCloud, triangles: Option<&[[u32; 3]]>, encoding: PlyEncoding) -> Result<Vec<u8>> {
    let stride: usize = out_columns(cloud).iter().map(OutCol::size).sum();
    let faces = triangles.map_or(0, <[_]>::len);
    let mut out = Vec::with_capacity(4096 + cloud.len() * stride + faces * 13);
    write_ply(&mut out, "<memory>", cloud, triangles, encoding, &mut |_, _| {})?;
    Ok(out)
}

pub(crate) fn encode_binary(cols: &[OutCol], range: std::ops::Range<usize>, stride: usize, big: bool, buf: &mut Vec<u8>) {
    buf.clear();
    buf.resize(range.len() * stride, 0);
    let first = range.start;
    buf.par_chunks_mut(TASK_RECORDS * stride).enumerate().for_each(|(t, chunk)| {
        let start = first + t * TASK_RECORDS;
        let end = start + chunk.len() / stride;
        let mut offset = 0;
        for c in cols {
            match c {
                OutCol::Triple(v, _) => scatter(chunk, stride, offset, &v[start..end], |p: [f32; 3]| triple_bytes(p, big)),
                OutCol::U16(v, _) => {
                    scatter(chunk, stride, offset, &v[start..end], |x: u16| if big { x.to_be_bytes() } else { x.to_le_bytes() })
                }
                OutCol::U32(v, _) => {
                    scatter(chunk, stride, offset, &v[start..end], |x: u32| if big { x.to_be_bytes() } else { x.to_le_bytes() })
                }
                OutCol::F32(v, _) => {
                    scatter(chunk, stride, offset, &v[start..end], |x: f32| if big { x.to_be_bytes() } else { x.to_le_bytes() })
                }
            }
            offset += c.size();
        }
    });
}

/// Writes `encode(values[j])` at byte `offset` of record `j` of `records`.
#[inline]
fn scatter<T: Copy, const N: usize>(records: &mut [u8], stride: usize, offset: usize, values: &[T], encode: impl Fn(T) -> [u8; N]) {
    for (rec, &v) in records.chunks_exact_mut(stride).zip(values) {
        rec[offset..offset + N].copy_from_slice(&encode(v));
    }
}

#[inline]
fn triple_bytes(p: [f32; 3], big: bool) -> [u8; 12] {
    let b = p.map(|x| if big { x.to_be_bytes() } else { x.to_le_bytes() });
    [b[0][0], b[0][1], b[0][2], b[0][3], b[1][0], b[1][1], b[1][2], b[1][3], b[2][0], b[2][1], b[2][2], b[2][3]]
}

pub(crate) fn encode_ascii(cols: &[OutCol], range: std::ops::Range<usize>, sep: u8, buf: &mut Vec<u8>) {
    let end = range.end;
    let parts: Vec<Vec<u8>> = range
        .step_by(TASK_RECORDS / 8)
        .collect::<Vec<_>>()
        .into_par_iter()
        .map(|s| {
            let mut text = Vec::new();
            for i in s..(s + TASK_RECORDS / 8).min(end) {
                ascii_record(cols, i, sep, &mut text);
            }
            text
        })
        .collect();
    buf.clear();
    parts.iter().for_each(|p| buf.extend_from_slice(p));
}

fn ascii_record(cols: &[OutCol], i: usize, sep: u8, text: &mut Vec<u8>) {
    let s = sep as char;
    for (k, c) in cols.iter().enumerate() {
        if k > 0 {
            text.push(sep);
        }
        // Writing into a Vec<u8> cannot fail.
        let _ = match c {
            OutCol::Triple(v, _) => write!(text, "{}{s}{}{s}{}", v[i][0], v[i][1], v[i][2]),
            OutCol::U16(v, _) => write!(text, "{}", v[i]),
            OutCol::U32(v, _) => write!(text, "{}", v[i]),
            OutCol::F32(v, _) => write!(text, "{}", v[i]),
        };
    }
    text.push(b'\n');
}

fn encode_faces(triangles: &[[u32; 3]], encoding: PlyEncoding, buf: &mut Vec<u8>) {
    buf.clear();
    for t in triangles {
        match encoding {
            PlyEncoding::Ascii => {
                let _ = writeln!(buf, "3 {} {} {}", t[0], t[1], t[2]);
            }
            PlyEncoding::BinaryLittleEndian => {
                buf.push(3);
                t.iter().for_each(|&v| buf.extend_from_slice(&(v as i32).to_le_bytes()));
            }
            PlyEncoding::BinaryBigEndian => {
                buf.push(3);
                t.iter().for_each(|&v| buf.extend_from_slice(&(v as i32).to_be_bytes()));
            }
        }
    }
}
