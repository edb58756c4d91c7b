//! Reading the blocks of a model file into a [`Model`].

use base64::Engine;
use swath_cloud::{Grid, PointCloud, Scalar};
use swath_geom::{Iso3, UnitQuat, Vector3};

use super::content::Model;
use super::xml::{parse_xml, Node};
use crate::error::{Error, Location, Result};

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

/// A block of float32 (or float64) triples: vertices, normals or sensor positions.
fn triples(node: &Node, source_name: &str) -> Result<Vec<[f32; 3]>> {
    let bytes = payload(node, source_name)?;
    let size = match node.attr("type").unwrap_or("float32") {
        "float32" | "float" => 4,
        "float64" | "double" => 8,
        other => {
            return Err(Error::Unsupported {
                what: format!("<{} type=\"{other}\"> (line {}); float32 or float64", node.name, node.line),
                source_name: source_name.into(),
            })
        }
    };
    components_are(node, source_name, 3)?;
    let n = count_of(node, source_name)?.unwrap_or(bytes.len() / (3 * size));
    check_len(node, source_name, &bytes, n.saturating_mul(3 * size), &format!("{n} triples × 3 × {size}"))?;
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

/// A block of one unsigned integer per vertex, of type `want` (`uint16` or `uint32`).
fn uint_block(node: &Node, source_name: &str, want: &str) -> Result<Vec<u32>> {
    let size = if want == "uint16" { 2 } else { 4 };
    let bytes = payload(node, source_name)?;
    if let Some(ty) = node.attr("type").filter(|t| *t != want) {
        return Err(Error::Unsupported {
            what: format!("<{} type=\"{ty}\"> (line {}); {want}", node.name, node.line),
            source_name: source_name.into(),
        });
    }
    let n = count_of(node, source_name)?.unwrap_or(bytes.len() / size);
    check_len(node, source_name, &bytes, n.saturating_mul(size), &format!("{n} × {want}"))?;
    Ok(bytes
        .chunks_exact(size)
        .map(|c| if size == 2 { u16::from_le_bytes([c[0], c[1]]) as u32 } else { u32::from_le_bytes([c[0], c[1], c[2], c[3]]) })
        .collect())
}

/// A `<Scalar name="…" type="float32">` block.
fn scalar_block(node: &Node, source_name: &str) -> Result<Scalar> {
    let name = node.attr("name").ok_or_else(|| at_line(source_name, node, "a name=\"…\" attribute on <Scalar>", "none"))?;
    if let Some(ty) = node.attr("type").filter(|t| *t != "float32") {
        return Err(Error::Unsupported {
            what: format!("<Scalar type=\"{ty}\"> (line {}); float32", node.line),
            source_name: source_name.into(),
        });
    }
    let bytes = payload(node, source_name)?;
    let n = count_of(node, source_name)?.unwrap_or(bytes.len() / 4);
    check_len(node, source_name, &bytes, n.saturating_mul(4), &format!("{n} × float32"))?;
    Ok(Scalar { name: name.to_string(), values: bytes.chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect() })
}

/// `<Organised rows="R" cols="C"/>`: the grid of an organised cloud of `n` vertices.
fn grid_block(node: &Node, source_name: &str, n: usize) -> Result<Grid> {
    let dim = |key: &str| node.attr(key).and_then(|v| v.trim().parse::<usize>().ok());
    match (dim("rows"), dim("cols")) {
        (Some(rows), Some(cols)) if rows.checked_mul(cols) == Some(n) => Ok(Grid { rows, cols }),
        _ => Err(at_line(
            source_name,
            node,
            format!("<Organised rows=\"R\" cols=\"C\"/> with R × C = {n} (the vertex count)"),
            format!("rows={:?} cols={:?}", node.attr("rows"), node.attr("cols")),
        )),
    }
}

/// `values` when it has one entry per vertex (`n`), else an error at `node`.
fn per_vertex<T>(node: &Node, source_name: &str, n: usize, values: Vec<T>) -> Result<Vec<T>> {
    if values.len() == n {
        Ok(values)
    } else {
        Err(at_line(source_name, node, format!("{n} values, one per vertex"), format!("{}", values.len())))
    }
}

/// Reads the per-vertex blocks of `root` into `cloud` (whose positions are already read).
fn attributes(root: &Node, source_name: &str, cloud: &mut PointCloud) -> Result<()> {
    let n = cloud.positions.len();
    let u16s = |v: Vec<u32>| v.into_iter().map(|x| x as u16).collect::<Vec<u16>>();
    for node in &root.children {
        let name = node.name.as_str();
        match name {
            "Normals" => cloud.normals = Some(per_vertex(node, source_name, n, triples(node, source_name)?)?),
            "SensorPositions" => cloud.sensor_position = Some(per_vertex(node, source_name, n, triples(node, source_name)?)?),
            "ReflectedIntensity" | "ReflectionWidth" | "ScanId" => {
                let values = u16s(per_vertex(node, source_name, n, uint_block(node, source_name, "uint16")?)?);
                *match name {
                    "ReflectedIntensity" => &mut cloud.intensity,
                    "ReflectionWidth" => &mut cloud.width,
                    _ => &mut cloud.scan_id,
                } = Some(values);
            }
            "Row" => cloud.row = Some(per_vertex(node, source_name, n, uint_block(node, source_name, "uint32")?)?),
            "Col" => cloud.col = Some(per_vertex(node, source_name, n, uint_block(node, source_name, "uint32")?)?),
            "Scalar" => {
                let s = scalar_block(node, source_name)?;
                per_vertex(node, source_name, n, vec![(); s.values.len()])?;
                cloud.scalars.push(s);
            }
            "Organised" => cloud.grid = Some(grid_block(node, source_name, n)?),
            _ => {}
        }
    }
    Ok(())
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
        m.cloud.positions = triples(node, source_name)?;
    }
    if let Some(node) = root.children.iter().find(|n| n.name == "Indices") {
        m.triangles = indices(node, source_name, m.cloud.positions.len())?;
    }
    if let Some(node) = root.children.iter().find(|n| n.name == "Trajectory") {
        m.trajectory = trajectory(node, source_name)?;
    }
    attributes(&root, source_name, &mut m.cloud)?;
    Ok(m)
}
