//! Writing PLY: header, vertex records (every column) and faces.

use std::io::Write;

use swath_cloud::PointCloud;

use super::header::PlyEncoding;
use crate::columns::{check_writable, encode_ascii, encode_binary, out_columns, OutCol, TASK_RECORDS};
use crate::error::{Error, Result};
use crate::progress::Throttle;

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
            OutCol::Byte(_, n) => h += &format!("property uchar {n}\n"),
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
