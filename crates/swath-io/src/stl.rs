//! STL: binary and ASCII read, binary and ASCII write. Lengths in mm.
//!
//! Detection: a file is read as ASCII when it starts with `solid` and parses as ASCII; a
//! binary file may start with `solid` too, so when ASCII parsing fails and the size equals
//! 84 + 50·n (n from the header) it is read as binary. Identical vertices are merged on read
//! (−0.0 and +0.0 count as the same); facet normals are recomputed from the vertex order on
//! write and not kept on read.

use std::collections::HashMap;
use std::io::Write;

use swath_mesh::TriMesh;

use crate::error::{Error, Location, Result};

/// What an STL file holds.
#[derive(Debug, Clone, PartialEq)]
pub struct StlData {
    /// The triangles over merged vertices.
    pub mesh: TriMesh,
    /// True when the file was ASCII.
    pub ascii: bool,
}

/// Parses an STL file held in memory (binary or ASCII, detected as the module doc says).
pub fn read_stl(bytes: &[u8], source_name: &str) -> Result<StlData> {
    if bytes.is_empty() {
        return Err(Error::malformed(source_name, Location::Whole, "an STL file", "an empty input"));
    }
    let binary_size = (bytes.len() >= 84).then(|| 84 + 50 * u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64);
    let size_fits = binary_size == Some(bytes.len() as u64);
    let looks_ascii = bytes.trim_ascii_start().starts_with(b"solid");
    if looks_ascii {
        match read_ascii(bytes, source_name) {
            Ok(mesh) => return Ok(StlData { mesh, ascii: true }),
            Err(e) if !size_fits && !looks_binary(bytes) => return Err(e),
            Err(_) => {}
        }
    }
    read_binary(bytes, source_name, binary_size).map(|mesh| StlData { mesh, ascii: false })
}

/// True when the bytes after the 84-byte header hold control bytes no ASCII STL has.
fn looks_binary(bytes: &[u8]) -> bool {
    bytes.iter().skip(80).take(4096).any(|&b| b < 9 || (b > 13 && b < 32))
}

fn read_binary(bytes: &[u8], source_name: &str, binary_size: Option<u64>) -> Result<TriMesh> {
    let Some(want) = binary_size else {
        return Err(Error::malformed(
            source_name,
            Location::Byte(bytes.len() as u64),
            "an 84-byte binary STL header",
            format!("{} bytes", bytes.len()),
        ));
    };
    if want != bytes.len() as u64 {
        let n = (want - 84) / 50;
        return Err(Error::malformed(
            source_name,
            Location::Byte(bytes.len().min(want as usize) as u64),
            format!("{want} bytes (84 + 50 × {n} triangles)"),
            format!("{} bytes", bytes.len()),
        ));
    }
    let mut merger = Merger::default();
    let mut triangles = Vec::with_capacity((bytes.len() - 84) / 50);
    for rec in bytes[84..].chunks_exact(50) {
        let mut tri = [0u32; 3];
        for (k, v) in tri.iter_mut().enumerate() {
            let at = 12 + 12 * k;
            let f = |o: usize| f32::from_le_bytes([rec[at + o], rec[at + o + 1], rec[at + o + 2], rec[at + o + 3]]);
            *v = merger.index([f(0), f(4), f(8)]);
        }
        triangles.push(tri);
    }
    Ok(TriMesh { vertices: merger.vertices, triangles, vertex_normals: None })
}

/// Merges bit-identical vertices (with −0.0 folded onto +0.0).
#[derive(Default)]
struct Merger {
    vertices: Vec<[f32; 3]>,
    index: HashMap<[u32; 3], u32>,
}

impl Merger {
    fn index(&mut self, v: [f32; 3]) -> u32 {
        let key = v.map(|x| if x == 0.0 { 0 } else { x.to_bits() });
        let next = self.vertices.len() as u32;
        let i = *self.index.entry(key).or_insert(next);
        if i == next {
            self.vertices.push(v);
        }
        i
    }
}

struct Tokens<'a> {
    words: Vec<(usize, &'a str)>,
    at: usize,
    source_name: &'a str,
}

impl<'a> Tokens<'a> {
    fn next(&mut self, expected: &str) -> Result<(usize, &'a str)> {
        let last_line = self.words.last().map_or(1, |w| w.0);
        let t = self
            .words
            .get(self.at)
            .copied()
            .ok_or_else(|| Error::malformed(self.source_name, Location::Line(last_line), expected, "end of input"))?;
        self.at += 1;
        Ok(t)
    }

    fn keyword(&mut self, want: &str) -> Result<()> {
        let (line, w) = self.next(&format!("'{want}'"))?;
        if w.eq_ignore_ascii_case(want) {
            Ok(())
        } else {
            Err(Error::malformed(self.source_name, Location::Line(line), format!("'{want}'"), format!("'{w}'")))
        }
    }

    fn number(&mut self) -> Result<f32> {
        let (line, w) = self.next("a number")?;
        w.parse::<f32>().map_err(|_| {
            Error::malformed(self.source_name, Location::Line(line), "a number", format!("'{}'", w.chars().take(40).collect::<String>()))
        })
    }

    fn peek(&self) -> Option<&'a str> {
        self.words.get(self.at).map(|w| w.1)
    }

    /// Skips the rest of the current line (the solid's name).
    fn skip_line(&mut self, line: usize) {
        while self.words.get(self.at).is_some_and(|w| w.0 == line) {
            self.at += 1;
        }
    }
}

fn read_ascii(bytes: &[u8], source_name: &str) -> Result<TriMesh> {
    let text = std::str::from_utf8(bytes)
        .map_err(|e| Error::malformed(source_name, Location::Byte(e.valid_up_to() as u64), "ASCII STL text", "non-UTF-8 bytes"))?;
    let words = text.lines().enumerate().flat_map(|(k, l)| l.split_ascii_whitespace().map(move |w| (k + 1, w))).collect();
    let mut t = Tokens { words, at: 0, source_name };
    let mut merger = Merger::default();
    let mut triangles = Vec::new();
    while t.peek().is_some() {
        let (line, _) = t.next("'solid'")?;
        t.at -= 1;
        t.keyword("solid")?;
        t.skip_line(line);
        while t.peek().is_some_and(|w| w.eq_ignore_ascii_case("facet")) {
            t.keyword("facet")?;
            t.keyword("normal")?;
            for _ in 0..3 {
                t.number()?;
            }
            t.keyword("outer")?;
            t.keyword("loop")?;
            let mut tri = [0u32; 3];
            for v in &mut tri {
                t.keyword("vertex")?;
                *v = merger.index([t.number()?, t.number()?, t.number()?]);
            }
            t.keyword("endloop")?;
            t.keyword("endfacet")?;
            triangles.push(tri);
        }
        let (line, _) = t.next("'endsolid'")?;
        t.at -= 1;
        t.keyword("endsolid")?;
        t.skip_line(line);
    }
    Ok(TriMesh { vertices: merger.vertices, triangles, vertex_normals: None })
}

/// Writes `mesh` as STL (ASCII when `ascii`, else binary) to `out`; facet normals from the
/// right-hand rule.
pub fn write_stl(out: &mut dyn Write, sink_name: &str, mesh: &TriMesh, ascii: bool) -> Result<()> {
    mesh.validate()?;
    let io = |e| Error::Io { action: "write", path: sink_name.to_string(), source: e };
    let buf = if ascii { ascii_bytes(mesh) } else { binary_bytes(mesh, sink_name)? };
    out.write_all(&buf).map_err(io)?;
    out.flush().map_err(io)
}

fn binary_bytes(mesh: &TriMesh, sink_name: &str) -> Result<Vec<u8>> {
    let n = u32::try_from(mesh.triangle_count()).map_err(|_| Error::Unsupported {
        what: format!("{} triangles in binary STL (at most 4294967295)", mesh.triangle_count()),
        source_name: sink_name.into(),
    })?;
    let mut buf = Vec::with_capacity(84 + 50 * n as usize);
    let mut header = [b' '; 80];
    let title = b"binary STL written by swath (mm)";
    header[..title.len()].copy_from_slice(title);
    buf.extend_from_slice(&header);
    buf.extend_from_slice(&n.to_le_bytes());
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let normal = mesh.face_normal(t);
        let corners = tri.map(|i| mesh.vertices[i as usize]);
        for v in std::iter::once(normal).chain(corners) {
            v.iter().for_each(|x| buf.extend_from_slice(&x.to_le_bytes()));
        }
        buf.extend_from_slice(&[0, 0]);
    }
    Ok(buf)
}

fn ascii_bytes(mesh: &TriMesh) -> Vec<u8> {
    let mut buf = Vec::new();
    // Writing into a Vec<u8> cannot fail.
    let _ = writeln!(buf, "solid swath");
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let n = mesh.face_normal(t);
        let _ = writeln!(buf, "  facet normal {} {} {}\n    outer loop", n[0], n[1], n[2]);
        for &i in tri {
            let v = mesh.vertices[i as usize];
            let _ = writeln!(buf, "      vertex {} {} {}", v[0], v[1], v[2]);
        }
        let _ = writeln!(buf, "    endloop\n  endfacet");
    }
    let _ = writeln!(buf, "endsolid swath");
    buf
}

/// [`write_stl`] into one new buffer.
pub fn stl_bytes(mesh: &TriMesh, ascii: bool) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    write_stl(&mut out, "<memory>", mesh, ascii)?;
    Ok(out)
}
