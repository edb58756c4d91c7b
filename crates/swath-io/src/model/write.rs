//! Writing a [`Model`] as XML with Base64 buffers.

use std::io::Write;

use base64::Engine;
use swath_geom::Iso3;
use swath_mesh::TriMesh;

use super::content::Model;
use crate::error::{Error, Result};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;").replace('\'', "&apos;")
}

fn b64(bytes: &[u8]) -> String {
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

/// Writes `model` as a model file to `out`: every block that has data, every per-vertex
/// attribute of its cloud and its grid.
pub fn write_model(out: &mut dyn Write, sink_name: &str, model: &Model) -> Result<()> {
    let c = &model.cloud;
    c.validate()?;
    TriMesh { vertices: c.positions.clone(), triangles: model.triangles.clone(), vertex_normals: None }.validate()?;
    let version = if model.version.is_empty() { "1" } else { &model.version };
    let mut x = format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Model version=\"{}\">\n", escape(version));
    metadata_block(&mut x, &model.metadata);
    let n = c.len();
    if n > 0 {
        triple_block(&mut x, "Vertices", &c.positions);
    }
    if !model.triangles.is_empty() {
        let bytes: Vec<u8> = model.triangles.iter().flat_map(|t| t.iter().flat_map(|c| c.to_le_bytes())).collect();
        x += &format!(
            "  <Indices count=\"{}\" type=\"uint32\" components=\"3\" encoding=\"base64\">{}</Indices>\n",
            model.triangles.len(),
            b64(&bytes)
        );
    }
    trajectory_block(&mut x, &model.trajectory);
    if let Some(v) = &c.normals {
        triple_block(&mut x, "Normals", v);
    }
    for (name, col) in [("ReflectedIntensity", &c.intensity), ("ReflectionWidth", &c.width), ("ScanId", &c.scan_id)] {
        if let Some(v) = col {
            let bytes: Vec<u8> = v.iter().flat_map(|v| v.to_le_bytes()).collect();
            x += &format!("  <{name} count=\"{n}\" type=\"uint16\" encoding=\"base64\">{}</{name}>\n", b64(&bytes));
        }
    }
    for (name, col) in [("Row", &c.row), ("Col", &c.col)] {
        if let Some(v) = col {
            let bytes: Vec<u8> = v.iter().flat_map(|v| v.to_le_bytes()).collect();
            x += &format!("  <{name} count=\"{n}\" type=\"uint32\" encoding=\"base64\">{}</{name}>\n", b64(&bytes));
        }
    }
    if let Some(v) = &c.sensor_position {
        triple_block(&mut x, "SensorPositions", v);
    }
    for s in &c.scalars {
        let bytes: Vec<u8> = s.values.iter().flat_map(|v| v.to_le_bytes()).collect();
        x += &format!(
            "  <Scalar name=\"{}\" count=\"{n}\" type=\"float32\" encoding=\"base64\">{}</Scalar>\n",
            escape(&s.name),
            b64(&bytes)
        );
    }
    if let Some(g) = c.grid {
        x += &format!("  <Organised rows=\"{}\" cols=\"{}\"/>\n", g.rows, g.cols);
    }
    x += "</Model>\n";
    let io = |e| Error::Io { action: "write", path: sink_name.to_string(), source: e };
    out.write_all(x.as_bytes()).map_err(io)?;
    out.flush().map_err(io)
}

fn metadata_block(x: &mut String, metadata: &[(String, String)]) {
    if !metadata.is_empty() {
        *x += "  <Metadata>\n";
        for (k, v) in metadata {
            *x += &format!("    <Entry key=\"{}\">{}</Entry>\n", escape(k), escape(v));
        }
        *x += "  </Metadata>\n";
    }
}

fn trajectory_block(x: &mut String, trajectory: &[(i64, Iso3)]) {
    if !trajectory.is_empty() {
        *x += &format!("  <Trajectory count=\"{}\">\n", trajectory.len());
        for (t, pose) in trajectory {
            let p = pose.translation.vector;
            let q = pose.rotation.quaternion();
            *x += &format!("{t} {} {} {} {} {} {} {}\n", p.x, p.y, p.z, q.w, q.i, q.j, q.k);
        }
        *x += "  </Trajectory>\n";
    }
}

fn triple_block(x: &mut String, name: &str, values: &[[f32; 3]]) {
    let bytes: Vec<u8> = values.iter().flat_map(|v| v.iter().flat_map(|c| c.to_le_bytes())).collect();
    *x += &format!("  <{name} count=\"{}\" type=\"float32\" components=\"3\" encoding=\"base64\">{}</{name}>\n", values.len(), b64(&bytes));
}

/// [`write_model`] into one new buffer.
pub fn model_bytes(model: &Model) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    write_model(&mut out, "<memory>", model)?;
    Ok(out)
}
