//! Encoding: the columns of a cloud in file order ([`out_columns`]), written as fixed-size
//! binary records or as text lines, in parallel blocks.

use std::io::Write;

use rayon::prelude::*;
use swath_cloud::PointCloud;

use super::types::{canonical, TASK_RECORDS};
use crate::error::{Error, Result};

/// One output vertex property group.
pub(crate) enum OutCol<'a> {
    Triple(&'a [[f32; 3]], [&'static str; 3]),
    U16(&'a [u16], &'static str),
    U32(&'a [u32], &'static str),
    F32(&'a [f32], &'a str),
    /// A colour channel (`red`, `green`, `blue`, `alpha`) whose values are all whole numbers
    /// 0 … 255: written as one byte, as viewers expect colours.
    Byte(&'a [f32], &'a str),
}

/// Scalar names written as one byte when every value is a whole number 0 … 255.
const COLOUR_CHANNELS: [&str; 4] = ["red", "green", "blue", "alpha"];

/// True when `values` fit a byte exactly (the colour channels' test).
fn fits_a_byte(values: &[f32]) -> bool {
    values.par_iter().all(|&v| (0.0..=255.0).contains(&v) && v.fract() == 0.0)
}

impl OutCol<'_> {
    pub(crate) fn size(&self) -> usize {
        match self {
            OutCol::Triple(..) => 12,
            OutCol::U16(..) => 2,
            OutCol::Byte(..) => 1,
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
    cols.extend(cloud.scalars.iter().map(|s| {
        if COLOUR_CHANNELS.contains(&s.name.as_str()) && fits_a_byte(&s.values) {
            OutCol::Byte(&s.values, &s.name)
        } else {
            OutCol::F32(&s.values, &s.name)
        }
    }));
    cols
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
                // The values were checked to be whole numbers 0 … 255 (`fits_a_byte`).
                OutCol::Byte(v, _) => scatter(chunk, stride, offset, &v[start..end], |x: f32| [x as u8]),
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
            OutCol::Byte(v, _) => write!(text, "{}", v[i] as u8),
        };
    }
    text.push(b'\n');
}
