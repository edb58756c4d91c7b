//! The register map (docs/modbus.md): holding registers, 0-based PDU addresses (the "4x"
//! reference is address + 40001). 32-bit values take two registers, high word first (big-endian
//! words of big-endian bytes, "ABCD"). Lengths are signed 32-bit integers in micrometres
//! (0.001 mm per count).
//!
//! | address | name | type | meaning |
//! |---|---|---|---|
//! | 0 | `version` | u16 | map version, 1 |
//! | 1 | `ready` | u16 | 1: a job is in the registers and not yet acknowledged |
//! | 2–3 | `job` | u32 | job counter: the number of the job in the registers (0: none yet) |
//! | 4–5 | `sequence` | u32 | measurements read from the file so far |
//! | 6 | `pending` | u16 | 1: a newer measurement waits for the acknowledgement |
//! | 7 | `rim_count` | u16 | N, rim points in the map |
//! | 8–9 | `ack` | u32 | **written by the robot**: the job it has finished reading |
//! | 10–11 | `center_x` | i32 µm | part centre x |
//! | 12–13 | `center_y` | i32 µm | part centre y |
//! | 14–15 | `rim_height` | i32 µm | height of the part next to its rim |
//! | 16–17 | `top_height` | i32 µm | height of the part's top |
//! | 18–99 | reserved | | read as 0 |
//! | 100 + 4k | `rim[k].x` | i32 µm | rim point k (k = 0 … N − 1), clockwise from above |
//! | 102 + 4k | `rim[k].y` | i32 µm | |

use crate::error::{Error, Result};
use crate::measurement::Measurement;
use crate::resample::resample_closed;

/// The map version in register [`VERSION`].
pub const MAP_VERSION: u16 = 1;
/// Address of the map version (u16).
pub const VERSION: u16 = 0;
/// Address of the ready flag (u16, 0 or 1).
pub const READY: u16 = 1;
/// Address of the job counter (u32, two registers).
pub const JOB: u16 = 2;
/// Address of the measurement sequence number (u32).
pub const SEQUENCE: u16 = 4;
/// Address of the pending flag (u16, 0 or 1).
pub const PENDING: u16 = 6;
/// Address of the rim point count N (u16).
pub const RIM_COUNT: u16 = 7;
/// Address of the acknowledgement (u32), the only registers the robot may write.
pub const ACK: u16 = 8;
/// Address of the centre x (i32 µm); y follows at +2.
pub const CENTER_X: u16 = 10;
/// Address of the centre y (i32 µm).
pub const CENTER_Y: u16 = 12;
/// Address of the rim height (i32 µm).
pub const RIM_HEIGHT: u16 = 14;
/// Address of the top height (i32 µm).
pub const TOP_HEIGHT: u16 = 16;
/// Address of the first rim point's x (i32 µm).
pub const RIM: u16 = 100;
/// Registers per rim point: x (2) then y (2).
pub const RIM_STRIDE: u16 = 4;
/// Rim points when none are asked for (every 5° on a round plate).
pub const DEFAULT_RIM_POINTS: usize = 72;
/// The most rim points the map holds.
pub const MAX_RIM_POINTS: usize = 4096;
/// Counts per millimetre of the length registers (micrometres).
pub const COUNTS_PER_MM: f64 = 1000.0;
/// Most registers one read may ask for (Modbus: 125).
pub const MAX_READ: u16 = 125;
/// Most registers one write may carry (Modbus: 123).
pub const MAX_WRITE: u16 = 123;

/// The number of registers of a map with `rim_count` rim points.
pub fn map_len(rim_count: usize) -> usize {
    usize::from(RIM) + usize::from(RIM_STRIDE) * rim_count
}

/// The registers from [`CENTER_X`] to the end of the map for one part, its border resampled to
/// `rim_count` points ([`resample_closed`]).
///
/// # Errors
/// A length beyond ±2 147 483 647 µm (names the field), or a count outside 1 ..= [`MAX_RIM_POINTS`].
pub fn encode_part(m: &Measurement, rim_count: usize) -> Result<Vec<u16>> {
    check_rim_count(rim_count)?;
    let mut words = vec![0_u16; map_len(rim_count) - usize::from(CENTER_X)];
    let mut put = |address: u16, mm: f64, name: &str| -> Result<()> {
        let at = usize::from(address - CENTER_X);
        words[at..at + 2].copy_from_slice(&i32_words(micrometres(mm, name)?));
        Ok(())
    };
    put(CENTER_X, m.center[0], "center[0]")?;
    put(CENTER_Y, m.center[1], "center[1]")?;
    put(RIM_HEIGHT, m.border_height_mm, "border_height_mm")?;
    put(TOP_HEIGHT, m.top_height_mm, "top_height_mm")?;
    for (k, p) in resample_closed(&m.border, rim_count).iter().enumerate() {
        let at = RIM + RIM_STRIDE * k as u16;
        put(at, p[0], &format!("border (resampled rim point {k} x)"))?;
        put(at + 2, p[1], &format!("border (resampled rim point {k} y)"))?;
    }
    Ok(words)
}

/// Checks a rim point count against the map's room.
///
/// # Errors
/// [`Error::RimPoints`] outside 1 ..= [`MAX_RIM_POINTS`].
pub fn check_rim_count(rim_count: usize) -> Result<()> {
    if (1..=MAX_RIM_POINTS).contains(&rim_count) {
        Ok(())
    } else {
        Err(Error::RimPoints(rim_count))
    }
}

/// A u32 as two registers, high word first.
pub fn u32_words(value: u32) -> [u16; 2] {
    [(value >> 16) as u16, value as u16]
}

/// An i32 as two registers (two's complement), high word first.
pub fn i32_words(value: i32) -> [u16; 2] {
    u32_words(value as u32)
}

/// Two registers, high word first, as a u32.
pub fn words_u32(high: u16, low: u16) -> u32 {
    (u32::from(high) << 16) | u32::from(low)
}

fn micrometres(mm: f64, name: &str) -> Result<i32> {
    let counts = (mm * COUNTS_PER_MM).round();
    if counts.is_finite() && counts >= f64::from(i32::MIN) && counts <= f64::from(i32::MAX) {
        Ok(counts as i32)
    } else {
        Err(Error::Field { field: name.into(), problem: format!("{mm} mm does not fit a 32-bit count of micrometres") })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_are_high_first_twos_complement() {
        // −1 234 567 µm = 0xFFED_2979: high word 0xFFED, low 0x2979.
        assert_eq!(i32_words(-1_234_567), [0xFFED, 0x2979]);
        assert_eq!(words_u32(0x0001, 0x0002), 65_538);
    }

    #[test]
    fn part_is_laid_out_as_documented() {
        let m = Measurement {
            center: [12.3456, -0.0004],
            border: vec![[0.0, 0.0], [0.0, 2.0], [2.0, 2.0], [2.0, 0.0]],
            border_height_mm: 9.5,
            top_height_mm: 11.0,
        };
        let w = encode_part(&m, 4).expect("fits");
        assert_eq!(w.len(), 90 + 16);
        assert_eq!(&w[0..2], &[0, 12_346]); // 12.3456 mm → 12 346 µm
        assert_eq!(&w[2..4], &[0, 0]); // −0.4 µm rounds to 0
        assert_eq!(&w[4..6], &[0, 9_500]);
        assert_eq!(&w[90..94], &[0, 0, 0, 0]); // rim[0] = (0, 0)
        assert_eq!(&w[94..98], &[0, 0, 0, 2_000]); // rim[1] = (0, 2)
        assert!(encode_part(&m, 0).is_err() && encode_part(&m, MAX_RIM_POINTS + 1).is_err());
    }
}
