//! LMS400 records → an organised cloud in the scanner's frame, and the along-belt position of
//! every scan.
//!
//! Frame (mm): beam `i` at angle a = start + i · step in the scan plane, distance d:
//! x = d cos a across the belt, z = d sin a along the range (away from the scanner), and
//! y = the scan's along-belt position. Rows are scans, columns the [`BEAMS`] beams; a beam
//! without echo (d = 0) or a scan without a position is a NaN point, so the grid stays whole.
//! Every point's sensor position is the scanner's origin at that scan, (0, y, 0).
//!
//! Along-belt positions: from the scan's own encoder ([`encoder_positions`], y = (ticks −
//! first ticks) × mm/tick), or — for a scanner without an encoder — from a reference
//! scanner's encoder, interpolated at the matching scan ([`matched_positions`], by scan
//! counter or by SyscountScan, [`Match`]).

use swath_cloud::{Grid, PointCloud};

use crate::error::{Error, Location, Result};
use crate::lms400::{Lms400Record, BEAMS};

/// How a scanner's scans are matched to the reference scanner's (see [`matched_positions`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Match {
    /// Equal device scan counters (16-bit, unwrapped): exact scan steps, blind to a constant
    /// offset between the devices' counters.
    ScanCounter,
    /// Equal SyscountScan (µs): the devices' clocks, quantised to 1 ms in this recorder.
    Syscount,
}

impl std::str::FromStr for Match {
    type Err = String;

    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "scan-counter" => Ok(Match::ScanCounter),
            "syscount" => Ok(Match::Syscount),
            other => Err(format!("unknown scan match {other:?}: use scan-counter or syscount")),
        }
    }
}

/// Along-belt position of every scan from its own encoder: (ticks − the first scan's ticks) ×
/// `mm_per_tick`, mm. Errors: a bad scale, or a recording whose encoder never moves (a
/// scanner without an encoder: match it to one with [`matched_positions`]).
pub fn encoder_positions(records: &[Lms400Record], mm_per_tick: f64, source_name: &str) -> Result<Vec<f64>> {
    check_scale(mm_per_tick, source_name)?;
    let Some(first) = records.first() else {
        return Err(Error::malformed(source_name, Location::Whole, "at least one record", "none"));
    };
    if records.iter().all(|r| r.encoder_ticks == first.encoder_ticks) {
        return Err(Error::malformed(
            source_name,
            Location::Whole,
            "encoder positions that change along the recording",
            format!("{} on every scan: this scanner has no encoder (use --encoder-from the scanner that has one)", first.encoder_ticks),
        ));
    }
    let t0 = i64::from(first.encoder_ticks);
    Ok(records.iter().map(|r| (i64::from(r.encoder_ticks) - t0) as f64 * mm_per_tick).collect())
}

/// Along-belt position of every scan of `records`, mm, from the encoder of `reference`
/// (another scanner of the same recording): the reference's encoder, linearly interpolated at
/// the scan's key (scan counter or SyscountScan, `by`), minus the reference's first ticks, ×
/// `mm_per_tick`. Scans outside the reference's span get NaN (their rows stay unposed).
pub fn matched_positions(
    records: &[Lms400Record],
    reference: &[Lms400Record],
    by: Match,
    mm_per_tick: f64,
    source_name: &str,
) -> Result<Vec<f64>> {
    let reference_mm = encoder_positions(reference, mm_per_tick, source_name)?;
    let key_ref = keys(reference, by);
    if key_ref.windows(2).any(|w| w[1] <= w[0]) {
        return Err(Error::malformed(
            source_name,
            Location::Whole,
            format!("{by:?} rising from scan to scan in the encoder's recording"),
            "a repeated or falling value",
        ));
    }
    Ok(keys(records, by).iter().map(|&k| interpolate(&key_ref, &reference_mm, k)).collect())
}

/// The organised cloud of `records` at along-belt positions `y_mm` (one per record), in the
/// scanner's frame (module doc). Errors: a position count that is not the record count.
pub fn lms400_cloud(records: &[Lms400Record], y_mm: &[f64]) -> Result<PointCloud> {
    if y_mm.len() != records.len() {
        return Err(Error::Unsupported {
            what: format!("{} along-belt positions for {} scans", y_mm.len(), records.len()),
            source_name: "lms400_cloud".into(),
        });
    }
    let n = records.len() * BEAMS;
    let (mut positions, mut sensor, mut row, mut col) =
        (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
    for (r, (record, &y)) in records.iter().zip(y_mm).enumerate() {
        for (i, &d) in record.distances_mm.iter().enumerate() {
            let a = record.beam_angle_rad(i);
            let d = f64::from(d);
            let p = if d > 0.0 && y.is_finite() { [(d * a.cos()) as f32, y as f32, (d * a.sin()) as f32] } else { [f32::NAN; 3] };
            positions.push(p);
            sensor.push([0.0, y as f32, 0.0]);
            row.push(r as u32);
            col.push(i as u32);
        }
    }
    let mut cloud = PointCloud::from_positions(positions);
    cloud.sensor_position = Some(sensor);
    cloud.row = Some(row);
    cloud.col = Some(col);
    cloud.grid = Some(Grid { rows: records.len(), cols: BEAMS });
    Ok(cloud)
}

/// Each record's matching key: the 16-bit scan counter unwrapped, or SyscountScan (µs).
fn keys(records: &[Lms400Record], by: Match) -> Vec<f64> {
    match by {
        Match::Syscount => records.iter().map(|r| f64::from(r.syscount_us)).collect(),
        Match::ScanCounter => {
            let mut out = Vec::with_capacity(records.len());
            let mut total = 0_i64;
            let mut last: Option<u16> = None;
            for r in records {
                if let Some(l) = last {
                    total += i64::from(r.scan_counter.wrapping_sub(l));
                } else {
                    total = i64::from(r.scan_counter);
                }
                last = Some(r.scan_counter);
                out.push(total as f64);
            }
            out
        }
    }
}

/// `values` linearly interpolated at `at` over the rising `keys`; NaN outside them.
fn interpolate(keys: &[f64], values: &[f64], at: f64) -> f64 {
    let (Some(&first), Some(&last)) = (keys.first(), keys.last()) else { return f64::NAN };
    if !(at >= first && at <= last) {
        return f64::NAN;
    }
    let j = keys.partition_point(|&k| k <= at).clamp(1, keys.len().max(2) - 1);
    if keys.len() == 1 {
        return values[0];
    }
    let (k0, k1) = (keys[j - 1], keys[j]);
    values[j - 1] + (values[j] - values[j - 1]) * (at - k0) / (k1 - k0)
}

fn check_scale(mm_per_tick: f64, source_name: &str) -> Result<()> {
    if mm_per_tick.is_finite() && mm_per_tick > 0.0 {
        Ok(())
    } else {
        Err(Error::malformed(source_name, Location::Whole, "--mm-per-tick finite and > 0", mm_per_tick.to_string()))
    }
}
