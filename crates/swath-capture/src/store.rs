//! Raw profiles, compact in memory up to a limit, then appended to one spill file.
//!
//! ## Record layout (memory and spill file alike)
//! Every profile of a capture has the same samples count `n` and the same columns, so every
//! record has the same size and record `i` is found by arithmetic:
//!
//! | bytes | content |
//! |---|---|
//! | 8 | stamp, ns, `i64` LE |
//! | 8 | seq, `u64` LE |
//! | 4·n | `x_mm`, `f32` LE |
//! | 4·n | `z_mm`, `f32` LE |
//! | 2·n | intensity, `u16` LE (only when the capture's profiles have it) |
//! | 2·n | width, `u16` LE (only when they have it) |
//!
//! The spill file starts with a 24-byte header: `b"SWATHCAP"`, `u32` LE version (1), `u32` LE
//! `n`, one flag byte (bit 0 intensity, bit 1 width), 7 zero bytes; record `i` of the file
//! starts at `24 + i · record size`. Records are appended in arrival order; the memory buffer
//! holds the records after the file's. When the next record would take the buffer beyond the
//! memory limit the whole buffer is appended to the file (one write) and emptied; when that
//! would take the file beyond the disk cap nothing is written and the store stops taking
//! profiles. The file is a temporary file in the spill directory, deleted with the store.

use std::io::{Read, Seek, SeekFrom, Write};
use std::path::PathBuf;

use swath_cloud::Profile;
use tempfile::NamedTempFile;

use crate::error::{CaptureError, Result};

/// Bytes of the spill file header.
pub const SPILL_HEADER_BYTES: u64 = 24;

/// The shape every record of a capture shares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Layout {
    pub(crate) samples: usize,
    intensity: bool,
    width: bool,
}

impl Layout {
    fn of(p: &Profile) -> Result<Self> {
        p.validate().map_err(|e| CaptureError::BadProfile(e.to_string()))?;
        if p.is_empty() {
            return Err(CaptureError::BadProfile(format!("profile seq {} has no samples", p.seq)));
        }
        Ok(Self { samples: p.len(), intensity: p.intensity.is_some(), width: p.width.is_some() })
    }

    /// Bytes of one record.
    pub(crate) fn record_bytes(&self) -> usize {
        16 + self.samples * (8 + 2 * (usize::from(self.intensity) + usize::from(self.width)))
    }

    fn check(&self, p: &Profile) -> Result<()> {
        let got = Self::of(p)?;
        if got != *self {
            return Err(CaptureError::BadProfile(format!(
                "profile seq {} has {} samples (intensity {}, width {}) but the capture's have {} (intensity {}, width {})",
                p.seq, got.samples, got.intensity, got.width, self.samples, self.intensity, self.width
            )));
        }
        Ok(())
    }

    /// Appends the record of `p` (whose shape was checked) to `out`: one resize, then each
    /// column copied in place — no allocation per sample.
    fn encode(&self, p: &Profile, out: &mut Vec<u8>) {
        fn put<const N: usize, T: Copy>(dst: &mut [u8], values: &[T], bytes: impl Fn(T) -> [u8; N]) {
            dst.chunks_exact_mut(N).zip(values).for_each(|(d, &v)| d.copy_from_slice(&bytes(v)));
        }
        let n = self.samples;
        let start = out.len();
        out.resize(start + self.record_bytes(), 0);
        let rec = &mut out[start..];
        rec[..8].copy_from_slice(&p.stamp_nanos.to_le_bytes());
        rec[8..16].copy_from_slice(&p.seq.to_le_bytes());
        let (x, rest) = rec[16..].split_at_mut(4 * n);
        let (z, mut rest) = rest.split_at_mut(4 * n);
        put(x, &p.x_mm, f32::to_le_bytes);
        put(z, &p.z_mm, f32::to_le_bytes);
        for column in [&p.intensity, &p.width].into_iter().flatten() {
            let (dst, tail) = rest.split_at_mut(2 * n);
            put(dst, column, u16::to_le_bytes);
            rest = tail;
        }
    }

    fn decode(&self, rec: &[u8]) -> Profile {
        let n = self.samples;
        let word = |at: usize| {
            let mut b = [0u8; 8];
            b.copy_from_slice(&rec[at..at + 8]);
            b
        };
        let f32s = |at: usize| rec[at..at + 4 * n].chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
        let u16s = |at: usize| rec[at..at + 2 * n].chunks_exact(2).map(|c| u16::from_le_bytes([c[0], c[1]])).collect::<Vec<u16>>();
        let mut at = 16 + 8 * n;
        let mut column = |present: bool| {
            present.then(|| {
                let v = u16s(at);
                at += 2 * n;
                v
            })
        };
        let intensity = column(self.intensity);
        let width = column(self.width);
        Profile {
            stamp_nanos: i64::from_le_bytes(word(0)),
            seq: u64::from_le_bytes(word(8)),
            x_mm: f32s(16),
            z_mm: f32s(16 + 4 * n),
            intensity,
            width,
        }
    }

    fn header(&self) -> [u8; SPILL_HEADER_BYTES as usize] {
        let mut h = [0u8; SPILL_HEADER_BYTES as usize];
        h[..8].copy_from_slice(b"SWATHCAP");
        h[8..12].copy_from_slice(&1u32.to_le_bytes());
        h[12..16].copy_from_slice(&(self.samples as u32).to_le_bytes());
        h[16] = u8::from(self.intensity) | (u8::from(self.width) << 1);
        h
    }
}

/// The raw profiles of one capture.
#[derive(Debug)]
pub(crate) struct ProfileStore {
    layout: Option<Layout>,
    memory: Vec<u8>,
    in_memory: usize,
    on_disk: usize,
    spill: Option<NamedTempFile>,
    disk_bytes: u64,
    memory_limit: usize,
    disk_cap: u64,
    spill_dir: PathBuf,
    stopped: bool,
}

impl ProfileStore {
    pub(crate) fn new(spill_dir: PathBuf, memory_limit: usize, disk_cap: u64) -> Self {
        Self {
            layout: None,
            memory: Vec::new(),
            in_memory: 0,
            on_disk: 0,
            spill: None,
            disk_bytes: 0,
            memory_limit,
            disk_cap,
            spill_dir,
            stopped: false,
        }
    }

    /// Profiles held.
    pub(crate) fn len(&self) -> usize {
        self.in_memory + self.on_disk
    }

    /// The records' shape, once a profile was taken.
    pub(crate) fn layout(&self) -> Option<Layout> {
        self.layout
    }

    /// Bytes of memory the store holds for records (the buffer's capacity).
    pub(crate) fn memory_bytes(&self) -> usize {
        self.memory.capacity()
    }

    /// Bytes of the spill file.
    pub(crate) fn disk_bytes(&self) -> u64 {
        self.disk_bytes
    }

    /// True once the disk cap (or a spill write error) stopped the store.
    pub(crate) fn stopped(&self) -> bool {
        self.stopped
    }

    /// The spill file's path, once there is one.
    pub(crate) fn spill_path(&self) -> Option<PathBuf> {
        self.spill.as_ref().map(|f| f.path().to_path_buf())
    }

    fn cap_reached(&self) -> CaptureError {
        CaptureError::DiskCapReached { cap: self.disk_cap, held: self.len() }
    }

    /// Appends a profile (spilling first when the buffer is full).
    pub(crate) fn push(&mut self, p: &Profile) -> Result<()> {
        if self.stopped {
            return Err(self.cap_reached());
        }
        let layout = match self.layout {
            Some(l) => {
                l.check(p)?;
                l
            }
            None => Layout::of(p)?,
        };
        let rec = layout.record_bytes();
        if self.in_memory > 0 && self.memory.len() + rec > self.memory_limit {
            self.spill_buffer(&layout)?;
        }
        let want = self.memory.len() + rec;
        if want > self.memory.capacity() {
            // Grow by doubling, but never past the limit (or one record): the capacity is what
            // the accounting reports.
            let target = want.max((self.memory.capacity() * 2).min(self.memory_limit.max(rec)));
            self.memory.reserve_exact(target - self.memory.len());
        }
        layout.encode(p, &mut self.memory);
        self.layout = Some(layout);
        self.in_memory += 1;
        Ok(())
    }

    fn spill_buffer(&mut self, layout: &Layout) -> Result<()> {
        let header = if self.spill.is_none() { SPILL_HEADER_BYTES } else { 0 };
        if self.disk_bytes + header + self.memory.len() as u64 > self.disk_cap {
            self.stopped = true;
            return Err(self.cap_reached());
        }
        let dir = self.spill_dir.clone();
        let io = |source| CaptureError::Spill { path: dir.clone(), source };
        if self.spill.is_none() {
            let mut file = tempfile::Builder::new().prefix("swath-capture-").suffix(".spill").tempfile_in(&dir).map_err(io)?;
            file.write_all(&layout.header()).map_err(io)?;
            self.disk_bytes = SPILL_HEADER_BYTES;
            self.spill = Some(file);
        }
        let Some(file) = self.spill.as_mut() else { return Err(io(std::io::Error::other("no spill file"))) };
        if let Err(e) = file.write_all(&self.memory) {
            // Keep the file consistent with what was counted; stop taking profiles.
            let _ = file.as_file().set_len(self.disk_bytes);
            self.stopped = true;
            return Err(io(e));
        }
        self.disk_bytes += self.memory.len() as u64;
        self.on_disk += self.in_memory;
        self.in_memory = 0;
        self.memory.clear();
        Ok(())
    }

    /// Profiles `start..end` (indices in arrival order), read from the file and the buffer.
    pub(crate) fn read(&self, start: usize, end: usize) -> Result<Vec<Profile>> {
        let (Some(layout), true) = (self.layout, start <= end && end <= self.len()) else { return Ok(Vec::new()) };
        let rec = layout.record_bytes();
        let mut out = Vec::with_capacity(end - start);
        if start < self.on_disk {
            let disk_end = end.min(self.on_disk);
            let mut bytes = vec![0u8; (disk_end - start) * rec];
            if let Some(spill) = &self.spill {
                let path = spill.path().to_path_buf();
                let io = |source| CaptureError::Spill { path: path.clone(), source };
                let mut file = spill.reopen().map_err(io)?;
                file.seek(SeekFrom::Start(SPILL_HEADER_BYTES + (start * rec) as u64)).map_err(io)?;
                file.read_exact(&mut bytes).map_err(io)?;
            }
            out.extend(bytes.chunks_exact(rec).map(|r| layout.decode(r)));
        }
        let mem_start = start.max(self.on_disk) - self.on_disk;
        let mem_end = end.max(self.on_disk) - self.on_disk;
        out.extend(self.memory[mem_start * rec..mem_end * rec].chunks_exact(rec).map(|r| layout.decode(r)));
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profile(seq: u64, n: usize) -> Profile {
        let x = (0..n).map(|i| i as f32 * 0.5 - 3.0).collect();
        let mut z: Vec<f32> = (0..n).map(|i| 100.0 + seq as f32 + i as f32 * 1e-3).collect();
        z[0] = f32::NAN;
        Profile { intensity: Some((0..n as u16).collect()), ..Profile::new(1_000 + seq as i64, seq, x, z).expect("profile") }
    }

    #[test]
    fn records_round_trip_bit_for_bit_across_memory_and_disk() {
        let dir = tempfile::tempdir().expect("dir");
        let mut store = ProfileStore::new(dir.path().to_path_buf(), 3 * 1000, u64::MAX);
        let profiles: Vec<Profile> = (0..20).map(|s| profile(s, 37)).collect();
        for p in &profiles {
            store.push(p).expect("push");
        }
        assert!(store.disk_bytes() > 0 && store.memory_bytes() <= 3000 + 37 * 10 + 16);
        let back = store.read(0, 20).expect("read");
        let bits = |p: &Profile| {
            (p.stamp_nanos, p.seq, p.x_mm.iter().chain(&p.z_mm).map(|v| v.to_bits()).collect::<Vec<_>>(), p.intensity.clone())
        };
        assert_eq!(back.iter().map(bits).collect::<Vec<_>>(), profiles.iter().map(bits).collect::<Vec<_>>());
        assert_eq!(store.read(5, 7).expect("read").iter().map(|p| p.seq).collect::<Vec<_>>(), vec![5, 6]);
    }

    #[test]
    fn a_profile_of_another_shape_is_refused() {
        let mut store = ProfileStore::new(std::env::temp_dir(), 1 << 20, 0);
        store.push(&profile(0, 10)).expect("first");
        let err = store.push(&profile(1, 11)).expect_err("ragged");
        assert!(err.to_string().contains("11 samples"), "{err}");
        let no_intensity = Profile { intensity: None, ..profile(2, 10) };
        assert!(matches!(store.push(&no_intensity), Err(CaptureError::BadProfile(_))));
        assert_eq!(store.len(), 1);
    }
}
