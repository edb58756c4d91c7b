//! Reading a PLY body held in memory, element by element: vertices (ASCII or binary), faces
//! (fan-triangulated), other elements skipped.

use swath_cloud::PointCloud;

use super::header::{clip, header_err, parse_header, Element, Header, PlyEncoding, PropKind};
use crate::columns::{CloudBuilder, ScalarType, VertexLayout};
use crate::error::{Error, Location, Result};
use crate::progress::Throttle;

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

pub(super) fn truncated(source_name: &str, at: u64, el: &Element, stride: usize, available: u64) -> Error {
    Error::malformed(
        source_name,
        Location::Byte(at),
        format!("{} bytes of '{}' data ({} records × {} bytes)", el.count as u128 * stride as u128, el.name, el.count, stride),
        format!("{available} bytes"),
    )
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
pub(super) struct BodyReader<'a> {
    source_name: &'a str,
    bytes: &'a [u8],
    /// Position in `bytes`.
    at: usize,
    /// Offset of `bytes[0]` in the file (for error locations).
    pub(super) base: u64,
    /// Current 1-based line (ASCII).
    line: usize,
    encoding: PlyEncoding,
    pub(super) cloud: Option<PointCloud>,
    triangles: Option<Vec<[u32; 3]>>,
    vertex_count: usize,
}

impl<'a> BodyReader<'a> {
    pub(super) fn new(header: &Header, source_name: &'a str, bytes: &'a [u8], at: usize) -> Self {
        let vertex_count = header.elements.iter().find(|e| e.name == "vertex").map_or(0, |e| e.count);
        Self { source_name, bytes, at, base: 0, line: header.lines, encoding: header.encoding, cloud: None, triangles: None, vertex_count }
    }

    pub(super) fn finish(self, header: Header) -> Result<PlyData> {
        let cloud = apply_grid(self.cloud.unwrap_or_default(), &header, self.source_name)?;
        Ok(PlyData { cloud, triangles: self.triangles, encoding: header.encoding, version: header.version, comments: header.comments })
    }

    pub(super) fn element(&mut self, el: &Element, throttle: &mut Throttle) -> Result<()> {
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
        let layout = vertex_layout(el);
        let available = (self.bytes.len() - self.at) as u64;
        let need = (el.count as u64).checked_mul(layout.stride as u64);
        if need.is_none_or(|n| n > available) {
            return Err(truncated(self.source_name, self.base + self.bytes.len() as u64, el, layout.stride, available));
        }
        let mut builder = vertex_builder(&layout, el, self.source_name)?;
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

/// The byte layout of a binary record of element `el` (list properties counted at their item
/// size; callers refuse lists first).
pub(super) fn vertex_layout(el: &Element) -> VertexLayout {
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
    VertexLayout { stride, fields }
}

/// A cloud builder for the properties of vertex element `el`.
pub(super) fn vertex_builder(layout: &VertexLayout, el: &Element, source_name: &str) -> Result<CloudBuilder> {
    let names: Vec<String> = el.props.iter().map(|p| p.name.clone()).collect();
    let integer: Vec<bool> = layout.fields.iter().map(|(_, t)| t.is_integer()).collect();
    CloudBuilder::new(&names, &integer, el.count, source_name)
}
