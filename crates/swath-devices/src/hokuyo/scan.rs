//! Scan data of `GD`/`GE` replies and `MD`/`ME` streams: a time stamp line, then the values in
//! three-character groups (range, or range and intensity interleaved) cut into 64-character
//! blocks, each block with its checksum.
//!
//! **Frames.** SCIP angles count counter-clockwise seen from above, from the step straight
//! ahead. A profile (swath-cloud's [`Profile`]) measures beam angles from the sensor's +Z
//! towards +X, so the sensor frame of a Hokuyo profile is: Z straight ahead, X to the left, Y
//! up (right-handed: Z × X = Y), origin at the sensor's optical centre. The twin's LiDAR uses
//! the same frame, so a fake and the twin agree beam for beam.

use swath_cloud::Profile;

use crate::error::{Error, Result};
use crate::hokuyo::encoding::{decode, encode};
use crate::hokuyo::frame::BLOCK_CHARS;
use crate::hokuyo::params::SensorParameters;
use crate::hokuyo::request::StepRange;

/// The largest value three SCIP characters carry (18 bits).
pub const MAX_VALUE: u32 = (1 << 18) - 1;

/// One scan as the device sent it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Scan {
    /// The device's 24-bit millisecond clock at the scan.
    pub device_ms: u32,
    /// Ranges, mm; values below `DMIN` are the device's error codes.
    pub ranges_mm: Vec<u32>,
    /// Intensities (`GE`/`ME` only), the device's counts.
    pub intensity: Option<Vec<u32>>,
}

/// The data lines of a scan (without checksums: the frame adds them): the time stamp, then the
/// values in blocks of 64 characters. Values above [`MAX_VALUE`] are sent as `MAX_VALUE`.
pub fn encode_scan(scan: &Scan) -> Vec<Vec<u8>> {
    let three = |v: u32| encode(v.min(MAX_VALUE), 3).unwrap_or_else(|| b"ooo".to_vec());
    let mut data = Vec::with_capacity(scan.ranges_mm.len() * 6);
    for (i, &r) in scan.ranges_mm.iter().enumerate() {
        data.extend(three(r));
        if let Some(intensity) = &scan.intensity {
            data.extend(three(intensity.get(i).copied().unwrap_or(0)));
        }
    }
    let stamp = encode(scan.device_ms & 0xFF_FFFF, 4).unwrap_or_else(|| b"0000".to_vec());
    std::iter::once(stamp).chain(data.chunks(BLOCK_CHARS).map(<[u8]>::to_vec)).collect()
}

/// A scan from a reply's verified data lines (time stamp first); `values` is the count the
/// request asked for, so a short or long scan is an error rather than misplaced beams.
pub fn decode_scan(lines: &[&[u8]], values: usize, intensity: bool) -> Result<Scan> {
    let (stamp, blocks) = lines.split_first().ok_or_else(|| Error::malformed("scan data", "no time stamp line"))?;
    if stamp.len() != 4 {
        return Err(Error::malformed("scan time stamp", format!("{} characters, not 4", stamp.len())));
    }
    let device_ms = decode(stamp, "scan time stamp")?;
    let data: Vec<u8> = blocks.concat();
    let per_value = if intensity { 6 } else { 3 };
    if data.len() != values * per_value {
        return Err(Error::malformed("scan data", format!("{} characters where {values} values need {}", data.len(), values * per_value)));
    }
    let numbers = data.chunks(3).map(|c| decode(c, "scan value")).collect::<Result<Vec<u32>>>()?;
    let (ranges_mm, intensity) = if intensity {
        (numbers.iter().step_by(2).copied().collect(), Some(numbers.iter().skip(1).step_by(2).copied().collect()))
    } else {
        (numbers, None)
    };
    Ok(Scan { device_ms, ranges_mm, intensity })
}

/// A scan as a profile in the sensor frame (see the module docs), stamped `stamp_nanos`:
/// ranges outside `DMIN..=DMAX` become invalid (NaN) samples; a grouped value sits at the middle
/// of its steps. Intensities are clamped to u16.
pub fn scan_to_profile(scan: &Scan, params: &SensorParameters, range: &StepRange, stamp_nanos: i64, seq: u64) -> Result<Profile> {
    let group = range.group() as f64;
    let angles: Vec<f32> = (0..scan.ranges_mm.len())
        .map(|k| params.step_angle_rad(range.start as f64 + k as f64 * group + (group - 1.0) / 2.0) as f32)
        .collect();
    let valid = |r: u32| (params.dmin_mm..=params.dmax_mm).contains(&r);
    let ranges: Vec<f32> = scan.ranges_mm.iter().map(|&r| if valid(r) { r as f32 } else { f32::NAN }).collect();
    let mut profile = Profile::from_polar(stamp_nanos, seq, &ranges, &angles).map_err(|e| Error::malformed("scan", e.to_string()))?;
    profile.intensity = scan
        .intensity
        .as_ref()
        .map(|i| i.iter().zip(&scan.ranges_mm).map(|(&v, &r)| if valid(r) { v.min(u16::MAX as u32) as u16 } else { 0 }).collect());
    Ok(profile)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> SensorParameters {
        SensorParameters {
            model: "T".into(),
            dmin_mm: 100,
            dmax_mm: 8000,
            steps_per_turn: 1000,
            first_step: 0,
            last_step: 750,
            front_step: 375,
            scan_rpm: 900,
        }
    }

    #[test]
    fn a_scan_round_trips_through_its_lines() {
        let scan = Scan {
            device_ms: 0xAB_CDEF,
            ranges_mm: (0..751).map(|i| 100 + 7 * i).collect(),
            intensity: Some((0..751).map(|i| 3 * i).collect()),
        };
        let lines = encode_scan(&scan);
        assert_eq!(lines.len(), 1 + (751 * 6usize).div_ceil(64));
        assert!(lines[1..].iter().all(|l| l.len() <= 64));
        let refs: Vec<&[u8]> = lines.iter().map(Vec::as_slice).collect();
        assert_eq!(decode_scan(&refs, 751, true).unwrap(), scan);
        assert!(decode_scan(&refs, 750, true).unwrap_err().to_string().contains("4506 characters where 750 values need 4500"));
    }

    #[test]
    fn the_profile_frame_puts_the_front_step_on_z_and_left_on_x() {
        let range = StepRange { start: 0, end: 750, grouping: 0 };
        let mut ranges = vec![1u32; 751];
        ranges[375] = 1000; // straight ahead
        ranges[375 + 250] = 2000; // 90° to the left (250 steps × 0.36°)
        let p = scan_to_profile(&Scan { device_ms: 0, ranges_mm: ranges, intensity: None }, &params(), &range, 5, 9).unwrap();
        assert!((p.z_mm[375] - 1000.0).abs() < 1e-3 && p.x_mm[375].abs() < 1e-3);
        assert!((p.x_mm[625] - 2000.0).abs() < 1e-3 && p.z_mm[625].abs() < 1e-2);
        assert!(p.x_mm[0].is_nan(), "1 mm is an error code below DMIN");
        assert_eq!(p.valid_count(), 2);
    }
}
