//! Decoding: a [`CloudBuilder`] plans one [`Target`] column per input field and stores
//! values one at a time (text formats) or whole fields of fixed-size binary records at once
//! (in parallel, rayon).

use rayon::prelude::*;
use swath_cloud::{PointCloud, Scalar};

use super::types::{canonical, ScalarType, TASK_RECORDS};
use crate::error::{Error, Location, Result};

/// Where one input field goes in the cloud.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Target {
    Position(usize),
    Normal(usize),
    Sensor(usize),
    Intensity,
    Width,
    ScanId,
    Row,
    Col,
    Scalar(usize),
    Skip,
}

/// A cloud under construction: columns pre-sized to the point count, one [`Target`] per field.
pub(crate) struct CloudBuilder {
    pub(crate) cloud: PointCloud,
    pub(crate) targets: Vec<Target>,
}

impl CloudBuilder {
    /// Plans targets for fields `names` (`integer[i]`: the field holds integers) and allocates
    /// `n` points. Errors (at `Location::Header`) when x, y or z is missing or a name repeats.
    pub(crate) fn new(names: &[String], integer: &[bool], n: usize, source_name: &str) -> Result<Self> {
        for (i, a) in names.iter().enumerate() {
            if a != "_" && names[..i].iter().any(|b| canonical(b) == canonical(a)) {
                return Err(Error::malformed(source_name, Location::Header, "unique field names", format!("'{a}' twice")));
            }
        }
        let find = |want: &str| names.iter().position(|n| canonical(n) == want);
        let triple = |a: &str, b: &str, c: &str| Some([find(a)?, find(b)?, find(c)?]);
        let Some(pos) = triple("x", "y", "z") else {
            return Err(Error::malformed(source_name, Location::Header, "fields x, y and z", format!("fields [{}]", names.join(" "))));
        };
        let normals = triple("nx", "ny", "nz");
        let sensor = triple("sensor_x", "sensor_y", "sensor_z");
        let mut cloud = PointCloud::from_positions(vec![[0.0; 3]; n]);
        let mut targets = Vec::with_capacity(names.len());
        for (i, name) in names.iter().enumerate() {
            let int = integer.get(i).copied().unwrap_or(false);
            let in_triple = |t: Option<[usize; 3]>| t.and_then(|t| t.iter().position(|&j| j == i));
            let target = if let Some(k) = pos.iter().position(|&j| j == i) {
                Target::Position(k)
            } else if let Some(k) = in_triple(normals) {
                Target::Normal(k)
            } else if let Some(k) = in_triple(sensor) {
                Target::Sensor(k)
            } else {
                match (canonical(name), int) {
                    ("_", _) => Target::Skip,
                    ("intensity", true) => Target::Intensity,
                    ("width", true) => Target::Width,
                    ("scan_id", true) => Target::ScanId,
                    ("row", true) => Target::Row,
                    ("col", true) => Target::Col,
                    _ => {
                        cloud.scalars.push(Scalar { name: name.clone(), values: vec![0.0; n] });
                        Target::Scalar(cloud.scalars.len() - 1)
                    }
                }
            };
            targets.push(target);
        }
        for t in &targets {
            match t {
                Target::Normal(0) => cloud.normals = Some(vec![[0.0; 3]; n]),
                Target::Sensor(0) => cloud.sensor_position = Some(vec![[0.0; 3]; n]),
                Target::Intensity => cloud.intensity = Some(vec![0; n]),
                Target::Width => cloud.width = Some(vec![0; n]),
                Target::ScanId => cloud.scan_id = Some(vec![0; n]),
                Target::Row => cloud.row = Some(vec![0; n]),
                Target::Col => cloud.col = Some(vec![0; n]),
                _ => {}
            }
        }
        Ok(Self { cloud, targets })
    }

    /// Stores value `v` of field `field` for point `i`; on a value the column cannot hold
    /// returns what was expected.
    pub(crate) fn set(&mut self, i: usize, field: usize, v: f64) -> std::result::Result<(), String> {
        let c = &mut self.cloud;
        let ok = match self.targets[field] {
            Target::Position(k) => set3(&mut c.positions, i, k, v),
            Target::Normal(k) => c.normals.as_mut().is_some_and(|col| set3(col, i, k, v)),
            Target::Sensor(k) => c.sensor_position.as_mut().is_some_and(|col| set3(col, i, k, v)),
            Target::Intensity => set_u16(&mut c.intensity, i, v),
            Target::Width => set_u16(&mut c.width, i, v),
            Target::ScanId => set_u16(&mut c.scan_id, i, v),
            Target::Row => set_u32(&mut c.row, i, v),
            Target::Col => set_u32(&mut c.col, i, v),
            Target::Scalar(j) => c.scalars.get_mut(j).and_then(|s| s.values.get_mut(i)).map(|s| *s = v as f32).is_some(),
            Target::Skip => true,
        };
        if ok {
            Ok(())
        } else {
            Err(self.expectation(field))
        }
    }

    /// What field `field` accepts, for error messages.
    pub(crate) fn expectation(&self, field: usize) -> String {
        match self.targets[field] {
            Target::Intensity => "intensity as an integer in 0..=65535".into(),
            Target::Width => "width as an integer in 0..=65535".into(),
            Target::ScanId => "scan_id as an integer in 0..=65535".into(),
            Target::Row => "row as an integer in 0..=4294967295".into(),
            Target::Col => "col as an integer in 0..=4294967295".into(),
            _ => "a number".into(),
        }
    }

    /// Decodes field `field` of `count` fixed-size records of `stride` bytes from `records`
    /// (field at byte `offset` of each record) into points `first..first + count`, in parallel.
    /// On a value the column cannot hold returns the index of the first such record.
    pub(crate) fn decode_field(&mut self, field: usize, view: &RecordView) -> std::result::Result<(), usize> {
        let c = &mut self.cloud;
        let range = view.first..view.first + view.count;
        match self.targets[field] {
            Target::Position(k) => gather(view, &mut c.positions[range], move |p: &mut [f32; 3], v| store3(p, k, v)),
            Target::Normal(k) => match c.normals.as_mut() {
                Some(col) => gather(view, &mut col[range], move |p: &mut [f32; 3], v| store3(p, k, v)),
                None => Ok(()),
            },
            Target::Sensor(k) => match c.sensor_position.as_mut() {
                Some(col) => gather(view, &mut col[range], move |p: &mut [f32; 3], v| store3(p, k, v)),
                None => Ok(()),
            },
            Target::Intensity => gather_opt(view, &mut c.intensity, range, store_u16),
            Target::Width => gather_opt(view, &mut c.width, range, store_u16),
            Target::ScanId => gather_opt(view, &mut c.scan_id, range, store_u16),
            Target::Row => gather_opt(view, &mut c.row, range, store_u32),
            Target::Col => gather_opt(view, &mut c.col, range, store_u32),
            Target::Scalar(j) => match c.scalars.get_mut(j) {
                Some(s) => gather(view, &mut s.values[range], |s: &mut f32, v| {
                    *s = v as f32;
                    true
                }),
                None => Ok(()),
            },
            Target::Skip => Ok(()),
        }
    }
}

impl CloudBuilder {
    /// Decodes the three adjacent little-endian f32 fields starting at `field` (see
    /// [`VertexLayout::is_f32_le_triple`]) in one pass.
    fn decode_triple(&mut self, field: usize, view: &RecordView) {
        let range = view.first..view.first + view.count;
        let c = &mut self.cloud;
        let col = match self.targets[field] {
            Target::Position(_) => Some(&mut c.positions),
            Target::Normal(_) => c.normals.as_mut(),
            Target::Sensor(_) => c.sensor_position.as_mut(),
            _ => None,
        };
        let Some(col) = col else { return };
        let (stride, offset, bytes) = (view.stride, view.offset, view.bytes);
        col[range].par_chunks_mut(TASK_RECORDS).enumerate().for_each(|(t, chunk)| {
            let start = t * TASK_RECORDS * stride;
            let records = &bytes[start..start + chunk.len() * stride];
            for (p, rec) in chunk.iter_mut().zip(records.chunks_exact(stride)) {
                let mut a = [0u8; 12];
                a.copy_from_slice(&rec[offset..offset + 12]);
                *p = [
                    f32::from_le_bytes([a[0], a[1], a[2], a[3]]),
                    f32::from_le_bytes([a[4], a[5], a[6], a[7]]),
                    f32::from_le_bytes([a[8], a[9], a[10], a[11]]),
                ];
            }
        });
    }
}

fn set3(col: &mut [[f32; 3]], i: usize, k: usize, v: f64) -> bool {
    col.get_mut(i).is_some_and(|p| store3(p, k, v))
}

fn set_u16(col: &mut Option<Vec<u16>>, i: usize, v: f64) -> bool {
    col.as_mut().and_then(|c| c.get_mut(i)).is_some_and(|s| store_u16(s, v))
}

fn set_u32(col: &mut Option<Vec<u32>>, i: usize, v: f64) -> bool {
    col.as_mut().and_then(|c| c.get_mut(i)).is_some_and(|s| store_u32(s, v))
}

#[inline]
fn store3(p: &mut [f32; 3], k: usize, v: f64) -> bool {
    p[k] = v as f32;
    true
}

#[inline]
fn store_u16(s: &mut u16, v: f64) -> bool {
    let ok = v.fract() == 0.0 && (0.0..=u16::MAX as f64).contains(&v);
    *s = v as u16;
    ok
}

#[inline]
fn store_u32(s: &mut u32, v: f64) -> bool {
    let ok = v.fract() == 0.0 && (0.0..=u32::MAX as f64).contains(&v);
    *s = v as u32;
    ok
}

/// A run of fixed-size binary records and where one field sits in them.
pub(crate) struct RecordView<'a> {
    /// The records, `count * stride` bytes.
    pub(crate) bytes: &'a [u8],
    /// Bytes per record.
    pub(crate) stride: usize,
    /// Byte offset of the field in a record.
    pub(crate) offset: usize,
    /// Type of the field.
    pub(crate) ty: ScalarType,
    /// Big-endian numbers.
    pub(crate) big: bool,
    /// Index of the first record's point.
    pub(crate) first: usize,
    /// Number of records.
    pub(crate) count: usize,
}

fn gather_opt<T: Send>(
    view: &RecordView,
    col: &mut Option<Vec<T>>,
    range: std::ops::Range<usize>,
    put: fn(&mut T, f64) -> bool,
) -> std::result::Result<(), usize> {
    match col.as_mut() {
        Some(c) => gather(view, &mut c[range], put),
        None => Ok(()),
    }
}

/// `out[j] ← field of record j`, in parallel tasks; returns the first record `put` refused.
fn gather<T: Send>(view: &RecordView, out: &mut [T], put: impl Fn(&mut T, f64) -> bool + Sync) -> std::result::Result<(), usize> {
    macro_rules! run {
        ($n:expr, $conv:expr) => {
            gather_typed::<T, $n>(view, out, $conv, &put)
        };
    }
    let big = view.big;
    let bad = match view.ty {
        ScalarType::F32 if !big => run!(4, |a: [u8; 4]| f32::from_le_bytes(a) as f64),
        ScalarType::F64 if !big => run!(8, |a: [u8; 8]| f64::from_le_bytes(a)),
        ScalarType::U16 if !big => run!(2, |a: [u8; 2]| u16::from_le_bytes(a) as f64),
        ScalarType::U32 if !big => run!(4, |a: [u8; 4]| u32::from_le_bytes(a) as f64),
        ScalarType::U8 => run!(1, |a: [u8; 1]| a[0] as f64),
        ty => {
            let n = ty.size();
            let (stride, offset) = (view.stride, view.offset);
            let bytes = view.bytes;
            let bad: Option<usize> = out
                .par_chunks_mut(TASK_RECORDS)
                .enumerate()
                .filter_map(|(t, chunk)| {
                    let mut bad = None;
                    for (j, slot) in chunk.iter_mut().enumerate() {
                        let r = t * TASK_RECORDS + j;
                        let at = r * stride + offset;
                        if !put(slot, ty.load(&bytes[at..at + n], big)) && bad.is_none() {
                            bad = Some(r);
                        }
                    }
                    bad
                })
                .min();
            bad
        }
    };
    bad.map_or(Ok(()), Err)
}

fn gather_typed<T: Send, const N: usize>(
    view: &RecordView,
    out: &mut [T],
    conv: impl Fn([u8; N]) -> f64 + Sync,
    put: &(impl Fn(&mut T, f64) -> bool + Sync),
) -> Option<usize> {
    let (stride, offset, bytes) = (view.stride, view.offset, view.bytes);
    out.par_chunks_mut(TASK_RECORDS)
        .enumerate()
        .filter_map(|(t, chunk)| {
            let start = t * TASK_RECORDS * stride;
            let records = &bytes[start..start + chunk.len() * stride];
            let mut bad = None;
            for (j, (slot, rec)) in chunk.iter_mut().zip(records.chunks_exact(stride)).enumerate() {
                let mut a = [0u8; N];
                a.copy_from_slice(&rec[offset..offset + N]);
                if !put(slot, conv(a)) && bad.is_none() {
                    bad = Some(t * TASK_RECORDS + j);
                }
            }
            bad
        })
        .min()
}

/// Byte layout of a binary vertex record.
pub(crate) struct VertexLayout {
    pub(crate) stride: usize,
    pub(crate) fields: Vec<(usize, ScalarType)>,
}

impl VertexLayout {
    /// Decodes `count` records starting at point `first` (file offset `file_offset`, for errors).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn decode(
        &self,
        b: &mut CloudBuilder,
        records: &[u8],
        first: usize,
        count: usize,
        big: bool,
        file_offset: u64,
        source_name: &str,
    ) -> Result<()> {
        let mut done_by_triple = 0;
        for (field, &(offset, ty)) in self.fields.iter().enumerate() {
            let view = RecordView { bytes: records, stride: self.stride, offset, ty, big, first, count };
            if field < done_by_triple {
                continue;
            }
            if self.is_f32_le_triple(b, field, big) {
                b.decode_triple(field, &view);
                done_by_triple = field + 3;
                continue;
            }
            if let Err(r) = b.decode_field(field, &view) {
                let at = file_offset + (r * self.stride + offset) as u64;
                let value = ty.load(&records[r * self.stride + offset..], big);
                return Err(Error::malformed(source_name, Location::Byte(at), b.expectation(field), format!("{value}")));
            }
        }
        Ok(())
    }
}

impl VertexLayout {
    /// True when fields `field..field + 3` are the x, y, z of one triple column, adjacent
    /// little-endian f32 values: they can be copied in one pass.
    fn is_f32_le_triple(&self, b: &CloudBuilder, field: usize, big: bool) -> bool {
        let (Some(f), Some(t)) = (self.fields.get(field..field + 3), b.targets.get(field..field + 3)) else {
            return false;
        };
        let same_column = matches!(
            (t[0], t[1], t[2]),
            (Target::Position(0), Target::Position(1), Target::Position(2))
                | (Target::Normal(0), Target::Normal(1), Target::Normal(2))
                | (Target::Sensor(0), Target::Sensor(1), Target::Sensor(2))
        );
        same_column && !big && f.iter().all(|(_, ty)| *ty == ScalarType::F32) && f[1].0 == f[0].0 + 4 && f[2].0 == f[0].0 + 8
    }
}
