//! PLY files of one layout joined into one file, body bytes copied, never loaded whole.
//!
//! The sweeps of a scan are written one at a time (binary, vertex element only, the same
//! properties); the merged cloud is their vertices in order. The merged header is the first
//! file's with the total vertex count, known once every part's header has been read.

use std::fs::File;
use std::io::{BufRead, BufReader, BufWriter, Read, Write};
use std::path::Path;

use crate::error::{Error, Result};

/// Longest PLY header read, bytes (a vertex-only header is well under 1 KiB).
const MAX_HEADER_BYTES: usize = 64 << 10;

/// A part's header: its lines with the vertex count taken out, and the count.
struct PartHeader {
    lines: Vec<String>,
    vertices: u64,
}

/// Writes the vertices of `parts` (binary PLY files with one `vertex` element and identical
/// properties) in order into one PLY at `out`; returns the vertex count. Errors name the part
/// whose header differs, is not binary or holds another element, or that ends early.
pub fn concatenate_ply(parts: &[&Path], out: &Path) -> Result<u64> {
    let Some(first) = parts.first() else {
        return Err(Error::BadJob("no PLY files to join".into()));
    };
    let headers = parts.iter().map(|p| read_part_header(p)).collect::<Result<Vec<_>>>()?;
    let reference = &headers[0];
    for (path, header) in parts.iter().zip(&headers).skip(1) {
        if header.lines != reference.lines {
            return Err(Error::BadJob(format!("{}: its PLY header differs from that of {}", path.display(), first.display())));
        }
    }
    let total: u64 = headers.iter().map(|h| h.vertices).sum();
    let file = File::create(out).map_err(|reason| Error::File { action: "create", path: out.display().to_string(), reason })?;
    let mut writer = BufWriter::with_capacity(1 << 20, file);
    let write_err = |reason| Error::File { action: "write", path: out.display().to_string(), reason };
    writer.write_all(merged_header(reference, total).as_bytes()).map_err(write_err)?;
    for (path, header) in parts.iter().zip(&headers) {
        copy_body(path, header, &mut writer)?;
    }
    writer.flush().map_err(write_err)?;
    Ok(total)
}

/// Reads and checks the header of one part.
fn read_part_header(path: &Path) -> Result<PartHeader> {
    let file = File::open(path).map_err(|reason| Error::File { action: "open", path: path.display().to_string(), reason })?;
    let lines = header_lines(&mut BufReader::new(file), path)?;
    let bad = |why: &str| Error::BadJob(format!("{}: cannot join this PLY file: {why}", path.display()));
    if !lines.iter().any(|l| l.starts_with("format binary_")) {
        return Err(bad("it is not binary"));
    }
    let elements: Vec<&String> = lines.iter().filter(|l| l.starts_with("element ")).collect();
    let [vertex] = elements[..] else {
        return Err(bad("it must hold exactly one element (vertex)"));
    };
    let vertices = vertex
        .strip_prefix("element vertex ")
        .and_then(|n| n.trim().parse::<u64>().ok())
        .ok_or_else(|| bad(&format!("expected 'element vertex N', found '{vertex}'")))?;
    let lines = lines.into_iter().map(|l| if l.starts_with("element vertex ") { "element vertex".to_string() } else { l }).collect();
    Ok(PartHeader { lines, vertices })
}

/// The header lines up to and including `end_header`.
fn header_lines(reader: &mut impl BufRead, path: &Path) -> Result<Vec<String>> {
    let mut lines = Vec::new();
    let mut length = 0;
    let mut line = Vec::new();
    loop {
        line.clear();
        let n = reader.read_until(b'\n', &mut line).map_err(|reason| Error::File {
            action: "read",
            path: path.display().to_string(),
            reason,
        })?;
        length += n;
        if n == 0 || length > MAX_HEADER_BYTES {
            return Err(Error::BadJob(format!("{}: no PLY end_header within its first {length} bytes", path.display())));
        }
        let text = String::from_utf8_lossy(&line).trim_end().to_string();
        let done = text == "end_header";
        lines.push(text);
        if done {
            return Ok(lines);
        }
    }
}

/// The reference header with `total` vertices.
fn merged_header(reference: &PartHeader, total: u64) -> String {
    reference.lines.iter().map(|l| if l == "element vertex" { format!("element vertex {total}\n") } else { format!("{l}\n") }).collect()
}

/// Copies the body of one part (everything after its header) to `out`, checking its length
/// against the vertex count and the record size the header implies.
fn copy_body(path: &Path, header: &PartHeader, out: &mut impl Write) -> Result<()> {
    let name = path.display().to_string();
    let file = File::open(path).map_err(|reason| Error::File { action: "open", path: name.clone(), reason })?;
    let mut reader = BufReader::with_capacity(1 << 20, file);
    header_lines(&mut reader, path)?;
    let expected = header.vertices * record_bytes(&header.lines, path)?;
    let copied =
        std::io::copy(&mut reader.by_ref().take(expected), out).map_err(|reason| Error::File { action: "copy", path: name, reason })?;
    if copied != expected {
        return Err(Error::BadJob(format!("{}: its body holds {copied} bytes, its header promises {expected}", path.display())));
    }
    Ok(())
}

/// Bytes per vertex record: the sum of the scalar property sizes.
fn record_bytes(lines: &[String], path: &Path) -> Result<u64> {
    let mut bytes = 0;
    for l in lines.iter().filter(|l| l.starts_with("property ")) {
        let kind = l.split_whitespace().nth(1).unwrap_or("");
        bytes += match kind {
            "char" | "uchar" | "int8" | "uint8" => 1,
            "short" | "ushort" | "int16" | "uint16" => 2,
            "int" | "uint" | "float" | "int32" | "uint32" | "float32" => 4,
            "double" | "float64" => 8,
            _ => return Err(Error::BadJob(format!("{}: cannot join a PLY file with property '{l}'", path.display()))),
        };
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use swath_cloud::PointCloud;
    use swath_io::WriteOptions;

    fn cloud(points: &[[f32; 3]]) -> PointCloud {
        let mut c = PointCloud::from_positions(points.to_vec());
        c.intensity = Some((0..points.len() as u16).collect());
        c
    }

    #[test]
    fn joined_files_read_back_as_every_vertex_in_order() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b, out) = (dir.path().join("a.ply"), dir.path().join("b.ply"), dir.path().join("ab.ply"));
        let (ca, cb) = (cloud(&[[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]), cloud(&[[7.0, 8.0, 9.0]]));
        swath_io::write_cloud_file(&a, &ca, &WriteOptions::default()).unwrap();
        swath_io::write_cloud_file(&b, &cb, &WriteOptions::default()).unwrap();
        assert_eq!(concatenate_ply(&[&a, &b], &out).unwrap(), 3);
        let joined = swath_io::read_cloud_file(&out).unwrap();
        assert_eq!(joined.positions, vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
        assert_eq!(joined.intensity, Some(vec![0, 1, 0]));
    }

    #[test]
    fn parts_of_different_layouts_or_short_bodies_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b, out) = (dir.path().join("a.ply"), dir.path().join("b.ply"), dir.path().join("ab.ply"));
        swath_io::write_cloud_file(&a, &cloud(&[[1.0, 2.0, 3.0]]), &WriteOptions::default()).unwrap();
        swath_io::write_cloud_file(&b, &PointCloud::from_positions(vec![[1.0, 2.0, 3.0]]), &WriteOptions::default()).unwrap();
        let err = concatenate_ply(&[&a, &b], &out).unwrap_err().to_string();
        assert!(err.contains("b.ply") && err.contains("differs"), "{err}");
        let bytes = std::fs::read(&a).unwrap();
        std::fs::write(&b, &bytes[..bytes.len() - 1]).unwrap();
        let err = concatenate_ply(&[&a, &b], &out).unwrap_err().to_string();
        assert!(err.contains("b.ply") && err.contains("promises"), "{err}");
        assert!(concatenate_ply(&[], &out).is_err());
    }
}
