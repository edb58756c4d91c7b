//! The 3D-modelling system's XML model file: metadata, vertices, triangle indices, the
//! sensor trajectory and per-vertex reflected intensity / reflection width.
//!
//! ```xml
//! <?xml version="1.0" encoding="UTF-8"?>
//! <Model version="1">
//!   <Metadata><Entry key="scanner">…</Entry>…</Metadata>
//!   <Vertices count="N" type="float32" components="3" encoding="base64">…</Vertices>
//!   <Indices count="M" type="uint32" components="3" encoding="base64">…</Indices>
//!   <Trajectory count="K">t_ns x y z qw qx qy qz per line (text)</Trajectory>
//!   <ReflectedIntensity count="N" type="uint16" encoding="base64">…</ReflectedIntensity>
//!   <ReflectionWidth count="N" type="uint16" encoding="base64">…</ReflectionWidth>
//! </Model>
//! ```
//! Every block is optional; buffers are little-endian; positions in mm, trajectory stamps in
//! ns and poses `world_from_sensor` (translation mm, quaternion scalar first). The reader is a
//! small tolerant XML parser of its own: it skips `<?…?>`, comments and `<!DOCTYPE>`, takes
//! attributes in any order and white space inside Base64, decodes the five standard entities
//! and character references, and ignores unknown elements. `Vertices` may also be float64 and
//! `Indices` uint16; `Indices count` may count triangles or single indices.

use std::io::Write;

use base64::Engine;
use swath_cloud::PointCloud;
use swath_geom::{Iso3, UnitQuat, Vector3};
use swath_mesh::TriMesh;

use crate::error::{Error, Location, Result};

/// The content of a model file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Model {
    /// `version` attribute of the root (`1`).
    pub version: String,
    /// `Metadata` entries as (key, value), in file order.
    pub metadata: Vec<(String, String)>,
    /// Vertex positions, mm.
    pub vertices: Vec<[f32; 3]>,
    /// Triangles as vertex-index triples (empty for a point cloud).
    pub triangles: Vec<[u32; 3]>,
    /// Sensor poses `world_from_sensor` by time stamp (ns), translation mm.
    pub trajectory: Vec<(i64, Iso3)>,
    /// Reflected intensity per vertex.
    pub intensity: Option<Vec<u16>>,
    /// Reflection width per vertex.
    pub width: Option<Vec<u16>>,
}

impl Model {
    /// The vertices with intensity and width as a cloud.
    pub fn to_cloud(&self) -> PointCloud {
        PointCloud { intensity: self.intensity.clone(), width: self.width.clone(), ..PointCloud::from_positions(self.vertices.clone()) }
    }

    /// The vertices and triangles as a mesh.
    pub fn to_mesh(&self) -> TriMesh {
        TriMesh { vertices: self.vertices.clone(), triangles: self.triangles.clone(), vertex_normals: None }
    }

    /// A model of `cloud`'s positions, intensity and width; other columns give
    /// [`Error::Unsupported`] (named `sink_name`) rather than being dropped.
    pub fn from_cloud(cloud: &PointCloud, sink_name: &str) -> Result<Model> {
        cloud.validate()?;
        let extra: Vec<String> = cloud.attribute_names().into_iter().filter(|n| n != "intensity" && n != "width").collect();
        if !extra.is_empty() || cloud.grid.is_some() {
            let grid = if cloud.grid.is_some() { " and the organised grid" } else { "" };
            return Err(Error::Unsupported {
                what: format!("the model file cannot hold the columns [{}]{grid}; write PLY or PCD to keep them", extra.join(", ")),
                source_name: sink_name.into(),
            });
        }
        Ok(Model {
            version: "1".into(),
            vertices: cloud.positions.clone(),
            intensity: cloud.intensity.clone(),
            width: cloud.width.clone(),
            ..Model::default()
        })
    }

    /// A model of `mesh`; vertex normals (which the format cannot hold) give
    /// [`Error::Unsupported`].
    pub fn from_mesh(mesh: &TriMesh, sink_name: &str) -> Result<Model> {
        mesh.validate()?;
        if mesh.vertex_normals.is_some() {
            return Err(Error::Unsupported {
                what: "vertex normals in a model file (write PLY or OBJ to keep them)".into(),
                source_name: sink_name.into(),
            });
        }
        Ok(Model { version: "1".into(), vertices: mesh.vertices.clone(), triangles: mesh.triangles.clone(), ..Model::default() })
    }
}

// ---------------------------------------------------------------------------------------------
// A small XML reader.

/// One XML element.
#[derive(Debug, Clone, Default)]
struct Node {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<Node>,
    text: String,
    line: usize,
}

impl Node {
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }
}

const MAX_DEPTH: usize = 32;

struct XmlParser<'a> {
    s: &'a str,
    at: usize,
    source_name: &'a str,
    line_at: usize,
    line: usize,
}

impl<'a> XmlParser<'a> {
    fn line(&mut self) -> usize {
        let upto = self.at.min(self.s.len());
        if upto < self.line_at {
            self.line_at = 0;
            self.line = 1;
        }
        self.line += self.s.as_bytes()[self.line_at..upto].iter().filter(|&&b| b == b'\n').count();
        self.line_at = upto;
        self.line
    }

    fn err(&mut self, expected: &str, found: impl Into<String>) -> Error {
        let line = self.line();
        Error::malformed(self.source_name, Location::Line(line), expected, found)
    }

    fn rest(&self) -> &'a str {
        self.s.get(self.at..).unwrap_or("")
    }

    fn found(&self) -> String {
        let r = self.rest();
        if r.is_empty() {
            "end of input".into()
        } else {
            format!("'{}'", r.chars().take(30).collect::<String>())
        }
    }

    fn skip_ws(&mut self) {
        let r = self.rest();
        self.at += r.len() - r.trim_start().len();
    }

    /// Skips to just after `end`, or errors naming `what`.
    fn skip_past(&mut self, end: &str, what: &str) -> Result<()> {
        match self.rest().find(end) {
            Some(i) => {
                self.at += i + end.len();
                Ok(())
            }
            None => Err(self.err(&format!("'{end}' closing {what}"), "end of input")),
        }
    }

    /// Skips white space, declarations, processing instructions and comments.
    fn skip_misc(&mut self) -> Result<()> {
        loop {
            self.skip_ws();
            let r = self.rest();
            if r.starts_with("<?") {
                self.skip_past("?>", "a processing instruction")?;
            } else if r.starts_with("<!--") {
                self.skip_past("-->", "a comment")?;
            } else if r.starts_with("<!") && !r.starts_with("<![CDATA[") {
                self.skip_past(">", "a declaration")?;
            } else {
                return Ok(());
            }
        }
    }

    fn name(&mut self) -> Result<String> {
        let r = self.rest();
        let len = r.find(|c: char| c.is_whitespace() || c == '>' || c == '/' || c == '=').unwrap_or(r.len());
        if len == 0 {
            return Err(self.err("a name", self.found()));
        }
        self.at += len;
        Ok(r[..len].to_string())
    }

    fn element(&mut self, depth: usize) -> Result<Node> {
        if depth > MAX_DEPTH {
            return Err(self.err(&format!("at most {MAX_DEPTH} nested elements"), "deeper nesting"));
        }
        if !self.rest().starts_with('<') {
            return Err(self.err("an element '<…>'", self.found()));
        }
        self.at += 1;
        let line = self.line();
        let mut node = Node { name: self.name()?, line, ..Node::default() };
        loop {
            self.skip_ws();
            let r = self.rest();
            if r.starts_with("/>") {
                self.at += 2;
                return Ok(node);
            }
            if r.starts_with('>') {
                self.at += 1;
                break;
            }
            let key = self.name()?;
            self.skip_ws();
            if !self.rest().starts_with('=') {
                return Err(self.err(&format!("'=' after attribute {key} of <{}>", node.name), self.found()));
            }
            self.at += 1;
            self.skip_ws();
            let value = self.quoted(&key)?;
            node.attrs.push((key, value));
        }
        self.content(&mut node, depth)?;
        Ok(node)
    }

    fn quoted(&mut self, key: &str) -> Result<String> {
        let r = self.rest();
        let Some(q) = r.chars().next().filter(|&c| c == '"' || c == '\'') else {
            return Err(self.err(&format!("a quoted value for attribute {key}"), self.found()));
        };
        let Some(end) = r[1..].find(q) else {
            return Err(self.err(&format!("the closing quote of attribute {key}"), "end of input"));
        };
        let raw = &r[1..1 + end];
        self.at += end + 2;
        self.decode(raw)
    }

    fn content(&mut self, node: &mut Node, depth: usize) -> Result<()> {
        loop {
            let r = self.rest();
            let Some(lt) = r.find('<') else {
                self.at = self.s.len();
                return Err(self.err(&format!("</{}>", node.name), "end of input"));
            };
            let text = self.decode(&r[..lt])?;
            node.text.push_str(&text);
            self.at += lt;
            let r = self.rest();
            if let Some(after) = r.strip_prefix("</") {
                let Some(len) = after.find('>') else {
                    self.at = self.s.len();
                    return Err(self.err(&format!("'>' closing </{}", node.name), "end of input"));
                };
                let closing = after[..len].trim();
                if closing != node.name {
                    return Err(self.err(&format!("</{}>", node.name), format!("</{closing}>")));
                }
                self.at += 2 + len + 1;
                return Ok(());
            } else if r.starts_with("<!--") {
                self.skip_past("-->", "a comment")?;
            } else if let Some(cdata) = r.strip_prefix("<![CDATA[") {
                let Some(end) = cdata.find("]]>") else {
                    return Err(self.err("']]>' closing CDATA", "end of input"));
                };
                node.text.push_str(&cdata[..end]);
                self.at += 9 + end + 3;
            } else if r.starts_with("<?") {
                self.skip_past("?>", "a processing instruction")?;
            } else {
                let child = self.element(depth + 1)?;
                node.children.push(child);
            }
        }
    }

    /// Decodes entity and character references.
    fn decode(&mut self, raw: &str) -> Result<String> {
        if !raw.contains('&') {
            return Ok(raw.to_string());
        }
        let mut out = String::with_capacity(raw.len());
        let mut rest = raw;
        while let Some(amp) = rest.find('&') {
            out.push_str(&rest[..amp]);
            let after = &rest[amp + 1..];
            let Some(semi) = after.find(';').filter(|&s| s <= 10) else {
                return Err(self.err("an entity like &amp;", format!("'&{}'", after.chars().take(10).collect::<String>())));
            };
            let entity = &after[..semi];
            let c = match entity {
                "amp" => Some('&'),
                "lt" => Some('<'),
                "gt" => Some('>'),
                "quot" => Some('"'),
                "apos" => Some('\''),
                e if e.starts_with("#x") => u32::from_str_radix(&e[2..], 16).ok().and_then(char::from_u32),
                e if e.starts_with('#') => e[1..].parse().ok().and_then(char::from_u32),
                _ => None,
            };
            let Some(c) = c else {
                return Err(self.err("a known entity (&amp; &lt; &gt; &quot; &apos; &#…;)", format!("'&{entity};'")));
            };
            out.push(c);
            rest = &after[semi + 1..];
        }
        out.push_str(rest);
        Ok(out)
    }
}

fn parse_xml(bytes: &[u8], source_name: &str) -> Result<Node> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let s = std::str::from_utf8(bytes)
        .map_err(|e| Error::malformed(source_name, Location::Byte(e.valid_up_to() as u64), "UTF-8 XML text", "non-UTF-8 bytes"))?;
    let mut p = XmlParser { s, at: 0, source_name, line_at: 0, line: 1 };
    p.skip_misc()?;
    if p.rest().is_empty() {
        return Err(p.err("a <Model> element", "an empty document"));
    }
    let root = p.element(0)?;
    p.skip_misc()?;
    if !p.rest().is_empty() {
        return Err(p.err("the end of the document after </Model>", p.found()));
    }
    Ok(root)
}

// ---------------------------------------------------------------------------------------------
// Model blocks.

fn at_line(source_name: &str, node: &Node, expected: impl Into<String>, found: impl Into<String>) -> Error {
    Error::malformed(source_name, Location::Line(node.line), expected, found)
}

fn count_of(node: &Node, source_name: &str) -> Result<Option<usize>> {
    node.attr("count")
        .map(|c| {
            c.trim()
                .parse::<usize>()
                .map_err(|_| at_line(source_name, node, format!("a count=\"<n>\" on <{}>", node.name), format!("count=\"{c}\"")))
        })
        .transpose()
}

/// Base64 payload of `node`, after checking its encoding attribute.
fn payload(node: &Node, source_name: &str) -> Result<Vec<u8>> {
    match node.attr("encoding") {
        None | Some("base64") => {}
        Some(other) => {
            return Err(Error::Unsupported {
                what: format!("encoding=\"{other}\" on <{}> (line {}); only base64", node.name, node.line),
                source_name: source_name.into(),
            })
        }
    }
    let clean: Vec<u8> = node.text.bytes().filter(|b| !b.is_ascii_whitespace()).collect();
    base64::engine::general_purpose::STANDARD
        .decode(&clean)
        .map_err(|e| at_line(source_name, node, format!("Base64 data in <{}>", node.name), e.to_string()))
}

fn check_len(node: &Node, source_name: &str, bytes: &[u8], want: usize, what: &str) -> Result<()> {
    if bytes.len() == want {
        Ok(())
    } else {
        Err(at_line(source_name, node, format!("{want} bytes of {what} in <{}>", node.name), format!("{} bytes", bytes.len())))
    }
}

fn vertices(node: &Node, source_name: &str) -> Result<Vec<[f32; 3]>> {
    let bytes = payload(node, source_name)?;
    let size = match node.attr("type").unwrap_or("float32") {
        "float32" | "float" => 4,
        "float64" | "double" => 8,
        other => {
            return Err(Error::Unsupported {
                what: format!("<Vertices type=\"{other}\"> (line {}); float32 or float64", node.line),
                source_name: source_name.into(),
            })
        }
    };
    components_are(node, source_name, 3)?;
    let n = count_of(node, source_name)?.unwrap_or(bytes.len() / (3 * size));
    check_len(node, source_name, &bytes, n.saturating_mul(3 * size), &format!("{n} vertices × 3 × {size}"))?;
    let value = |c: &[u8]| {
        if size == 4 {
            f32::from_le_bytes([c[0], c[1], c[2], c[3]])
        } else {
            f64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]) as f32
        }
    };
    Ok(bytes.chunks_exact(3 * size).map(|v| [value(&v[..size]), value(&v[size..2 * size]), value(&v[2 * size..])]).collect())
}

fn components_are(node: &Node, source_name: &str, want: usize) -> Result<()> {
    match node.attr("components") {
        None => Ok(()),
        Some(c) if c.trim() == want.to_string() => Ok(()),
        Some(c) => Err(at_line(source_name, node, format!("components=\"{want}\" on <{}>", node.name), format!("components=\"{c}\""))),
    }
}

fn indices(node: &Node, source_name: &str, vertex_count: usize) -> Result<Vec<[u32; 3]>> {
    let bytes = payload(node, source_name)?;
    let size = match node.attr("type").unwrap_or("uint32") {
        "uint32" => 4,
        "uint16" => 2,
        other => {
            return Err(Error::Unsupported {
                what: format!("<Indices type=\"{other}\"> (line {}); uint32 or uint16", node.line),
                source_name: source_name.into(),
            })
        }
    };
    components_are(node, source_name, 3)?;
    let count = count_of(node, source_name)?.unwrap_or(bytes.len() / (3 * size));
    let singles = count.is_multiple_of(3) && bytes.len() == count.saturating_mul(size) && count.saturating_mul(3 * size) != bytes.len();
    if !singles {
        check_len(node, source_name, &bytes, count.saturating_mul(3 * size), &format!("{count} triangles × 3 × {size}"))?;
    }
    let flat: Vec<u32> = bytes
        .chunks_exact(size)
        .map(|c| if size == 4 { u32::from_le_bytes([c[0], c[1], c[2], c[3]]) } else { u16::from_le_bytes([c[0], c[1]]) as u32 })
        .collect();
    if let Some((k, &v)) = flat.iter().enumerate().find(|(_, &v)| v as usize >= vertex_count) {
        return Err(at_line(
            source_name,
            node,
            format!("vertex indices below {vertex_count} (the vertex count)"),
            format!("index {v} in triangle {}", k / 3),
        ));
    }
    Ok(flat.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect())
}

fn u16_block(node: &Node, source_name: &str) -> Result<Vec<u16>> {
    let bytes = payload(node, source_name)?;
    if let Some(ty) = node.attr("type").filter(|t| *t != "uint16") {
        return Err(Error::Unsupported {
            what: format!("<{} type=\"{ty}\"> (line {}); uint16", node.name, node.line),
            source_name: source_name.into(),
        });
    }
    let n = count_of(node, source_name)?.unwrap_or(bytes.len() / 2);
    check_len(node, source_name, &bytes, n.saturating_mul(2), &format!("{n} × uint16"))?;
    Ok(bytes.chunks_exact(2).map(|c| u16::from_le_bytes([c[0], c[1]])).collect())
}

fn trajectory(node: &Node, source_name: &str) -> Result<Vec<(i64, Iso3)>> {
    let mut poses = Vec::new();
    for (k, line) in node.text.lines().enumerate() {
        let line_no = node.line + k;
        let words: Vec<&str> = line.split_whitespace().collect();
        if words.is_empty() {
            continue;
        }
        let bad = |what: String| Error::malformed(source_name, Location::Line(line_no), "a trajectory line 't_ns x y z qw qx qy qz'", what);
        if words.len() != 8 {
            return Err(bad(format!("{} values", words.len())));
        }
        let stamp: i64 = words[0].parse().map_err(|_| bad(format!("time stamp '{}'", words[0])))?;
        let mut v = [0.0f64; 7];
        for (x, w) in v.iter_mut().zip(&words[1..]) {
            *x = w.parse().map_err(|_| bad(format!("'{w}'")))?;
        }
        let q = nalgebra::Quaternion::new(v[3], v[4], v[5], v[6]);
        let norm = q.norm();
        if !(norm.is_finite() && norm > 0.5 && norm < 1.5) {
            return Err(bad(format!("a quaternion of norm {norm}")));
        }
        let rotation = if (norm - 1.0).abs() < 1e-12 { UnitQuat::new_unchecked(q) } else { UnitQuat::from_quaternion(q) };
        poses.push((stamp, Iso3::from_parts(Vector3::new(v[0], v[1], v[2]).into(), rotation)));
    }
    if let Some(n) = count_of(node, source_name)? {
        if n != poses.len() {
            return Err(at_line(source_name, node, format!("{n} trajectory lines (count)"), format!("{} lines", poses.len())));
        }
    }
    Ok(poses)
}

/// Parses a model file held in memory.
pub fn read_model(bytes: &[u8], source_name: &str) -> Result<Model> {
    let root = parse_xml(bytes, source_name)?;
    if root.name != "Model" {
        return Err(at_line(source_name, &root, "a <Model> root element", format!("<{}>", root.name)));
    }
    let mut m = Model { version: root.attr("version").unwrap_or("1").to_string(), ..Model::default() };
    for node in root.children.iter().filter(|n| n.name == "Metadata") {
        for e in node.children.iter().filter(|e| e.name == "Entry") {
            let key = e.attr("key").ok_or_else(|| at_line(source_name, e, "a key=\"…\" attribute on <Entry>", "none"))?;
            m.metadata.push((key.to_string(), e.text.trim().to_string()));
        }
    }
    if let Some(node) = root.children.iter().find(|n| n.name == "Vertices") {
        m.vertices = vertices(node, source_name)?;
    }
    if let Some(node) = root.children.iter().find(|n| n.name == "Indices") {
        m.triangles = indices(node, source_name, m.vertices.len())?;
    }
    if let Some(node) = root.children.iter().find(|n| n.name == "Trajectory") {
        m.trajectory = trajectory(node, source_name)?;
    }
    for (name, slot) in [("ReflectedIntensity", &mut m.intensity), ("ReflectionWidth", &mut m.width)] {
        if let Some(node) = root.children.iter().find(|n| n.name == name) {
            let values = u16_block(node, source_name)?;
            if values.len() != m.vertices.len() {
                return Err(at_line(
                    source_name,
                    node,
                    format!("{} values, one per vertex", m.vertices.len()),
                    format!("{}", values.len()),
                ));
            }
            *slot = Some(values);
        }
    }
    Ok(m)
}

// ---------------------------------------------------------------------------------------------
// Writing.

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;").replace('\'', "&apos;")
}

fn b64(bytes: &[u8]) -> String {
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

/// Writes `model` as a model file to `out`. Blocks with no data are left out.
pub fn write_model(out: &mut dyn Write, sink_name: &str, model: &Model) -> Result<()> {
    let n = model.vertices.len();
    for (name, col) in [("intensity", &model.intensity), ("width", &model.width)] {
        if let Some(c) = col.as_ref().filter(|c| c.len() != n) {
            return Err(swath_cloud::Error::AttributeLength { attribute: name.into(), expected: n, got: c.len() }.into());
        }
    }
    TriMesh { vertices: model.vertices.clone(), triangles: model.triangles.clone(), vertex_normals: None }.validate()?;
    let version = if model.version.is_empty() { "1" } else { &model.version };
    let mut x = format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Model version=\"{}\">\n", escape(version));
    if !model.metadata.is_empty() {
        x += "  <Metadata>\n";
        for (k, v) in &model.metadata {
            x += &format!("    <Entry key=\"{}\">{}</Entry>\n", escape(k), escape(v));
        }
        x += "  </Metadata>\n";
    }
    if n > 0 {
        let bytes: Vec<u8> = model.vertices.iter().flat_map(|v| v.iter().flat_map(|c| c.to_le_bytes())).collect();
        x += &format!("  <Vertices count=\"{n}\" type=\"float32\" components=\"3\" encoding=\"base64\">{}</Vertices>\n", b64(&bytes));
    }
    if !model.triangles.is_empty() {
        let bytes: Vec<u8> = model.triangles.iter().flat_map(|t| t.iter().flat_map(|c| c.to_le_bytes())).collect();
        x += &format!(
            "  <Indices count=\"{}\" type=\"uint32\" components=\"3\" encoding=\"base64\">{}</Indices>\n",
            model.triangles.len(),
            b64(&bytes)
        );
    }
    if !model.trajectory.is_empty() {
        x += &format!("  <Trajectory count=\"{}\">\n", model.trajectory.len());
        for (t, pose) in &model.trajectory {
            let p = pose.translation.vector;
            let q = pose.rotation.quaternion();
            x += &format!("{t} {} {} {} {} {} {} {}\n", p.x, p.y, p.z, q.w, q.i, q.j, q.k);
        }
        x += "  </Trajectory>\n";
    }
    for (name, col) in [("ReflectedIntensity", &model.intensity), ("ReflectionWidth", &model.width)] {
        if let Some(c) = col {
            let bytes: Vec<u8> = c.iter().flat_map(|v| v.to_le_bytes()).collect();
            x += &format!("  <{name} count=\"{n}\" type=\"uint16\" encoding=\"base64\">{}</{name}>\n", b64(&bytes));
        }
    }
    x += "</Model>\n";
    let io = |e| Error::Io { action: "write", path: sink_name.to_string(), source: e };
    out.write_all(x.as_bytes()).map_err(io)?;
    out.flush().map_err(io)
}

/// [`write_model`] into one new buffer.
pub fn model_bytes(model: &Model) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    write_model(&mut out, "<memory>", model)?;
    Ok(out)
}
