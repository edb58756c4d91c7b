//! The PLY header: format line, elements with their properties, comments and the organised
//! grid note.

use swath_cloud::Grid;

use crate::columns::{parse_grid_note, ScalarType};
use crate::error::{Error, Location, Result};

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

/// The type of a property: one value, or a list with its count and item types.
#[derive(Debug, Clone)]
pub(super) enum PropKind {
    Scalar(ScalarType),
    List { count: ScalarType, item: ScalarType },
}

/// One property of an element.
#[derive(Debug, Clone)]
pub(super) struct Property {
    pub(super) name: String,
    pub(super) kind: PropKind,
}

/// One element (`vertex`, `face`, …) with its record count and properties.
#[derive(Debug, Clone)]
pub(super) struct Element {
    pub(super) name: String,
    pub(super) count: usize,
    pub(super) props: Vec<Property>,
}

/// A parsed PLY header.
#[derive(Debug, Clone)]
pub(super) struct Header {
    pub(super) encoding: PlyEncoding,
    pub(super) version: String,
    pub(super) elements: Vec<Element>,
    pub(super) grid: Option<Grid>,
    pub(super) comments: Vec<String>,
    /// Byte offset of the body.
    pub(super) body_offset: usize,
    /// Number of header lines (the body starts on line `lines + 1`).
    pub(super) lines: usize,
}

/// Longest header accepted, bytes.
const MAX_HEADER_BYTES: usize = 1 << 20;

pub(super) fn header_err(source_name: &str, expected: &str, found: impl Into<String>) -> Error {
    Error::malformed(source_name, Location::Header, expected, found)
}

/// Parses the header at the start of `bytes`; `Ok(None)` when `end_header` is not (yet) in
/// `bytes` and more input may follow (`complete == false`).
pub(super) fn parse_header(bytes: &[u8], source_name: &str, complete: bool) -> Result<Option<Header>> {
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

pub(super) fn clip(s: &str) -> String {
    s.chars().take(80).collect()
}
