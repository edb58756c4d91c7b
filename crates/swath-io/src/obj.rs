//! Wavefront OBJ: meshes (`v`, optional `vn`, `f` with 1-based indices) and point clouds
//! (`v` and, when present, `vn` lines only). Lengths in mm.
//!
//! The reader takes `v`, `vn` and `f` (forms `a`, `a/t`, `a//n`, `a/t/n`, negative indices
//! counting back from the latest vertex, polygons fan-triangulated); `vt`, groups, objects,
//! smoothing groups and materials are ignored. Normals become per-vertex normals when every
//! vertex gets one through the faces (or when there is exactly one `vn` per `v` and faces
//! name none).

use std::io::Write;

use swath_cloud::PointCloud;
use swath_mesh::TriMesh;

use crate::error::{Error, Location, Result};

/// Writes `mesh` as OBJ (`v`, `vn` when the mesh has vertex normals, `f` 1-based).
pub fn write_obj_mesh(out: &mut dyn Write, sink_name: &str, mesh: &TriMesh) -> Result<()> {
    mesh.validate()?;
    let mut buf = Vec::new();
    vertex_lines(&mut buf, &mesh.vertices, mesh.vertex_normals.as_deref());
    let with_normals = mesh.vertex_normals.as_ref().is_some_and(|n| n.len() == mesh.vertices.len());
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| i as u64 + 1);
        // Writing into a Vec<u8> cannot fail.
        let _ = if with_normals { writeln!(buf, "f {a}//{a} {b}//{b} {c}//{c}") } else { writeln!(buf, "f {a} {b} {c}") };
    }
    flush(out, sink_name, &buf)
}

/// Writes the points of `cloud` as OBJ `v` lines (and `vn` lines for normals). Columns OBJ
/// cannot hold give [`Error::Unsupported`] rather than being dropped.
pub fn write_obj_cloud(out: &mut dyn Write, sink_name: &str, cloud: &PointCloud) -> Result<()> {
    check_cloud(cloud, sink_name)?;
    let mut buf = Vec::new();
    vertex_lines(&mut buf, &cloud.positions, cloud.normals.as_deref());
    flush(out, sink_name, &buf)
}

/// Checks that `cloud` is consistent and holds nothing but positions and normals.
pub(crate) fn check_cloud(cloud: &PointCloud, sink_name: &str) -> Result<()> {
    cloud.validate()?;
    let mut extra: Vec<String> = cloud.attribute_names().into_iter().filter(|n| n != "normal").collect();
    if cloud.grid.is_some() {
        extra.push("organised grid".into());
    }
    if extra.is_empty() {
        Ok(())
    } else {
        Err(Error::Unsupported {
            what: format!("OBJ cannot hold [{}]; write PLY or PCD to keep them", extra.join(", ")),
            source_name: sink_name.into(),
        })
    }
}

fn vertex_lines(buf: &mut Vec<u8>, vertices: &[[f32; 3]], normals: Option<&[[f32; 3]]>) {
    let _ = writeln!(buf, "# written by swath (mm)");
    for v in vertices {
        let _ = writeln!(buf, "v {} {} {}", v[0], v[1], v[2]);
    }
    for n in normals.unwrap_or(&[]) {
        let _ = writeln!(buf, "vn {} {} {}", n[0], n[1], n[2]);
    }
}

fn flush(out: &mut dyn Write, sink_name: &str, buf: &[u8]) -> Result<()> {
    let io = |e| Error::Io { action: "write", path: sink_name.to_string(), source: e };
    out.write_all(buf).map_err(io)?;
    out.flush().map_err(io)
}

/// [`write_obj_mesh`] into one new buffer.
pub fn obj_mesh_bytes(mesh: &TriMesh) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    write_obj_mesh(&mut out, "<memory>", mesh)?;
    Ok(out)
}

/// Parses an OBJ file held in memory into a mesh (a file without faces gives a mesh with
/// vertices only; a file without vertices is an error).
pub fn read_obj(bytes: &[u8], source_name: &str) -> Result<TriMesh> {
    let text = std::str::from_utf8(bytes)
        .map_err(|e| Error::malformed(source_name, Location::Byte(e.valid_up_to() as u64), "UTF-8 text", "non-UTF-8 bytes"))?;
    let mut mesh = TriMesh::default();
    let mut normals: Vec<[f32; 3]> = Vec::new();
    let mut vertex_normal: Vec<Option<u32>> = Vec::new();
    let mut faces_name_normals = false;
    let mut corners: Vec<(u32, Option<u32>)> = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let line_no = k + 1;
        let mut words = line.split_ascii_whitespace();
        match words.next() {
            Some("v") => {
                mesh.vertices.push(triple(&mut words, source_name, line_no, "v x y z")?);
                vertex_normal.push(None);
            }
            Some("vn") => normals.push(triple(&mut words, source_name, line_no, "vn x y z")?),
            Some("f") => {
                corners.clear();
                for w in words {
                    corners.push(corner(w, mesh.vertices.len(), normals.len(), source_name, line_no)?);
                }
                if corners.len() < 3 {
                    return Err(Error::malformed(
                        source_name,
                        Location::Line(line_no),
                        "a face of at least 3 vertices",
                        format!("{} vertices", corners.len()),
                    ));
                }
                for &(v, n) in &corners {
                    if let Some(n) = n {
                        vertex_normal[v as usize] = Some(n);
                        faces_name_normals = true;
                    }
                }
                mesh.triangles.extend((1..corners.len() - 1).map(|i| [corners[0].0, corners[i].0, corners[i + 1].0]));
            }
            _ => {}
        }
    }
    if mesh.vertices.is_empty() {
        return Err(Error::malformed(source_name, Location::Whole, "at least one vertex ('v x y z' line)", "none"));
    }
    mesh.vertex_normals = if faces_name_normals {
        vertex_normal.iter().map(|n| n.map(|n| normals[n as usize])).collect()
    } else {
        (normals.len() == mesh.vertices.len() && !normals.is_empty()).then_some(normals)
    };
    Ok(mesh)
}

fn triple(words: &mut std::str::SplitAsciiWhitespace, source_name: &str, line_no: usize, expected: &str) -> Result<[f32; 3]> {
    let mut v = [0.0f32; 3];
    for x in &mut v {
        let w = words.next().ok_or_else(|| Error::malformed(source_name, Location::Line(line_no), expected, "too few values"))?;
        *x = w
            .parse()
            .map_err(|_| Error::malformed(source_name, Location::Line(line_no), format!("a number in '{expected}'"), format!("'{w}'")))?;
    }
    Ok(v)
}

/// One face corner `a`, `a/t`, `a//n` or `a/t/n`: (vertex index, normal index), 0-based.
fn corner(word: &str, vertices: usize, normals: usize, source_name: &str, line_no: usize) -> Result<(u32, Option<u32>)> {
    let mut parts = word.split('/');
    let v = resolve(parts.next().unwrap_or(""), vertices, source_name, line_no, "vertex")?;
    let _texture = parts.next();
    let n = match parts.next() {
        Some(s) if !s.is_empty() => Some(resolve(s, normals, source_name, line_no, "normal")?),
        _ => None,
    };
    Ok((v, n))
}

fn resolve(s: &str, count: usize, source_name: &str, line_no: usize, what: &str) -> Result<u32> {
    let i: i64 =
        s.parse().map_err(|_| Error::malformed(source_name, Location::Line(line_no), format!("a {what} index"), format!("'{s}'")))?;
    let zero_based = if i < 0 { count as i64 + i } else { i - 1 };
    if i == 0 || zero_based < 0 || zero_based >= count as i64 {
        return Err(Error::malformed(
            source_name,
            Location::Line(line_no),
            format!("a {what} index in 1..={count} (or -1..=-{count})"),
            format!("{i}"),
        ));
    }
    Ok(zero_based as u32)
}
