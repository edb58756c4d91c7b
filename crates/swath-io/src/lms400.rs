//! SICK LMS400 scan records as SICK's "Scandata Recorder v0.4" writes them (real data).
//!
//! A file is a sequence of fixed-size little-endian records, one per scan, of
//! [`RECORD_BYTES`] bytes (layout read from the recorder's `TestScenario.xml` and the bytes;
//! the vendor's byte-level spec is not public):
//!
//! | offset | type | field |
//! |---|---|---|
//! | 0 | u32 | record length after this field ([`RECORD_LENGTH`] = 1166), repeated at 1166 |
//! | 4 | 8 bytes | TimestampUTC (kept raw; its encoding is not documented) |
//! | 12 | u16, u16 | version, device id |
//! | 16 | u32 | serial number |
//! | 20 | u16 × 3 | device state, telegram counter, scan counter |
//! | 26 | u32 | SyscountScan (× 10⁻³ ms, i.e. µs; resolution 1 ms in practice) |
//! | 30 | u16 | scan frequency, Hz |
//! | 32 | u32 | start angle, 10⁻⁴ degree |
//! | 36 | u16 | angular step, 10⁻⁴ degree |
//! | 38 | u16 × [`BEAMS`] | distances, mm; 0 = no echo |
//! | 1158 | u32 | encoder position, ticks |
//! | 1162 | u32 | checksum (not documented; kept, not checked) |
//!
//! Both length fields of every record are checked, so a truncated file, a shifted record or
//! a file of another kind is an [`Error::Malformed`] naming the record and byte offset.

use std::path::Path;

use crate::error::{Error, Location, Result};

/// Bytes of one record, both length fields included.
pub const RECORD_BYTES: usize = 1170;
/// The value of the two length fields: the bytes after the leading one.
pub const RECORD_LENGTH: u32 = 1166;
/// Distances per scan.
pub const BEAMS: usize = 560;

/// One scan record (every field of the layout in the module doc).
#[derive(Debug, Clone, PartialEq)]
pub struct Lms400Record {
    /// TimestampUTC, the 8 bytes as a little-endian integer (encoding undocumented).
    pub timestamp_raw: u64,
    /// Telegram version.
    pub version: u16,
    /// Device id (the recording's scanner number).
    pub device_id: u16,
    /// Serial number.
    pub serial_number: u32,
    /// Device state.
    pub device_state: u16,
    /// Telegram counter.
    pub telegram_counter: u16,
    /// Scan counter of the device (one per scan of its mirror; gaps are dropped scans).
    pub scan_counter: u16,
    /// SyscountScan, µs (10⁻³ ms as the recorder's XML says).
    pub syscount_us: u32,
    /// Scan frequency, Hz.
    pub scan_frequency_hz: u16,
    /// Angle of beam 0, 10⁻⁴ degree.
    pub start_angle_1e4_deg: u32,
    /// Angle between beams, 10⁻⁴ degree.
    pub angular_step_1e4_deg: u16,
    /// Distances, mm, one per beam; 0 = no echo.
    pub distances_mm: Vec<u16>,
    /// Encoder position, ticks (0 on scanners without an encoder).
    pub encoder_ticks: u32,
    /// The record's last field (a checksum or unknown), kept as read.
    pub checksum: u32,
}

impl Lms400Record {
    /// Angle of beam `i` in the scan plane, rad (start + i × step).
    pub fn beam_angle_rad(&self, i: usize) -> f64 {
        (f64::from(self.start_angle_1e4_deg) + i as f64 * f64::from(self.angular_step_1e4_deg)) * 1e-4_f64.to_radians()
    }
}

/// Parses the records of an LMS400 recording. `source_name` names the input in errors.
/// Errors: no record, a length that is not a whole number of records, a length field other
/// than [`RECORD_LENGTH`] at either end of a record, a scan frequency or angular step of 0.
pub fn parse_lms400(bytes: &[u8], source_name: &str) -> Result<Vec<Lms400Record>> {
    if bytes.is_empty() {
        return Err(Error::malformed(source_name, Location::Whole, "at least one LMS400 record", "an empty file"));
    }
    let mut records = Vec::with_capacity(bytes.len() / RECORD_BYTES);
    for (k, chunk) in bytes.chunks(RECORD_BYTES).enumerate() {
        let at = (k * RECORD_BYTES) as u64;
        if chunk.len() < RECORD_BYTES {
            return Err(Error::malformed(
                source_name,
                Location::Byte(at),
                format!("record {} of {RECORD_BYTES} bytes", k + 1),
                format!("{} bytes: the file is truncated (or not an LMS400 recording)", chunk.len()),
            ));
        }
        records.push(parse_record(chunk, k, at, source_name)?);
    }
    Ok(records)
}

/// Reads and parses an LMS400 recording file.
pub fn read_lms400_file(path: &Path) -> Result<Vec<Lms400Record>> {
    let bytes = std::fs::read(path).map_err(|e| Error::io("read", path, e))?;
    parse_lms400(&bytes, &path.display().to_string())
}

/// One record of exactly [`RECORD_BYTES`] bytes (record `k`, at byte `at` of the file).
fn parse_record(r: &[u8], k: usize, at: u64, source_name: &str) -> Result<Lms400Record> {
    let u16_at = |o: usize| u16::from_le_bytes([r[o], r[o + 1]]);
    let u32_at = |o: usize| u32::from_le_bytes([r[o], r[o + 1], r[o + 2], r[o + 3]]);
    for offset in [0, RECORD_BYTES - 4] {
        let length = u32_at(offset);
        if length != RECORD_LENGTH {
            return Err(Error::malformed(
                source_name,
                Location::Byte(at + offset as u64),
                format!("the length field {RECORD_LENGTH} of record {}", k + 1),
                length.to_string(),
            ));
        }
    }
    let mut timestamp = [0_u8; 8];
    timestamp.copy_from_slice(&r[4..12]);
    let record = Lms400Record {
        timestamp_raw: u64::from_le_bytes(timestamp),
        version: u16_at(12),
        device_id: u16_at(14),
        serial_number: u32_at(16),
        device_state: u16_at(20),
        telegram_counter: u16_at(22),
        scan_counter: u16_at(24),
        syscount_us: u32_at(26),
        scan_frequency_hz: u16_at(30),
        start_angle_1e4_deg: u32_at(32),
        angular_step_1e4_deg: u16_at(36),
        distances_mm: (0..BEAMS).map(|i| u16_at(38 + 2 * i)).collect(),
        encoder_ticks: u32_at(38 + 2 * BEAMS),
        checksum: u32_at(42 + 2 * BEAMS),
    };
    if record.scan_frequency_hz == 0 || record.angular_step_1e4_deg == 0 {
        return Err(Error::malformed(
            source_name,
            Location::Byte(at + 30),
            format!("a scan frequency and an angular step > 0 in record {}", k + 1),
            format!("{} Hz and {} × 1e-4°", record.scan_frequency_hz, record.angular_step_1e4_deg),
        ));
    }
    Ok(record)
}
