//! The sensor parameters of `PP` (and the key–value lines of `VV` and `II`).
//!
//! Each data line is `KEY:VALUE;` followed by a checksum over `KEY:VALUE` — the semicolon is
//! not summed (hokuyolx's `_process_info_line` and the SCIP 2.0 listings agree).

use crate::error::{Error, Result};
use crate::hokuyo::encoding::checksum;

/// What `PP` reports: the geometry of the sensor's scan.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SensorParameters {
    /// Model name (`MODL`).
    pub model: String,
    /// Shortest valid range, mm (`DMIN`); smaller values are error codes.
    pub dmin_mm: u32,
    /// Longest valid range, mm (`DMAX`).
    pub dmax_mm: u32,
    /// Steps in a full turn (`ARES`): one step is 2π / ARES.
    pub steps_per_turn: u32,
    /// First measured step (`AMIN`).
    pub first_step: u32,
    /// Last measured step (`AMAX`).
    pub last_step: u32,
    /// The step straight ahead (`AFRT`).
    pub front_step: u32,
    /// Scanner speed, revolutions per minute (`SCAN`): one scan takes 60 000 / SCAN ms.
    pub scan_rpm: u32,
}

impl SensorParameters {
    /// The angle of `step` from straight ahead, counter-clockwise seen from above, radians.
    pub fn step_angle_rad(&self, step: f64) -> f64 {
        (step - self.front_step as f64) * std::f64::consts::TAU / self.steps_per_turn as f64
    }

    /// Time for one scan, ms.
    pub fn scan_period_ms(&self) -> f64 {
        60_000.0 / self.scan_rpm as f64
    }

    /// The `PP` data lines as on the wire (`KEY:VALUE;` + checksum).
    pub fn to_lines(&self) -> Vec<Vec<u8>> {
        [
            ("MODL", self.model.clone()),
            ("DMIN", self.dmin_mm.to_string()),
            ("DMAX", self.dmax_mm.to_string()),
            ("ARES", self.steps_per_turn.to_string()),
            ("AMIN", self.first_step.to_string()),
            ("AMAX", self.last_step.to_string()),
            ("AFRT", self.front_step.to_string()),
            ("SCAN", self.scan_rpm.to_string()),
        ]
        .iter()
        .map(|(k, v)| key_value_line(k, v))
        .collect()
    }

    /// Parameters from `PP` data lines as [`key_values`] reads them; every key is required.
    pub fn from_pairs(pairs: &[(String, String)]) -> Result<Self> {
        let get = |key: &str| {
            pairs
                .iter()
                .find(|(k, _)| k == key)
                .map(|(_, v)| v.as_str())
                .ok_or_else(|| Error::malformed("PP reply", format!("no {key} line")))
        };
        let number = |key: &str| -> Result<u32> {
            let text = get(key)?;
            text.parse().map_err(|_| Error::malformed("PP reply", format!("{key} is '{text}', not a whole number")))
        };
        let p = Self {
            model: get("MODL")?.to_string(),
            dmin_mm: number("DMIN")?,
            dmax_mm: number("DMAX")?,
            steps_per_turn: number("ARES")?,
            first_step: number("AMIN")?,
            last_step: number("AMAX")?,
            front_step: number("AFRT")?,
            scan_rpm: number("SCAN")?,
        };
        if p.steps_per_turn == 0 || p.scan_rpm == 0 || p.first_step > p.last_step {
            return Err(Error::malformed(
                "PP reply",
                format!(
                    "ARES {} / SCAN {} must be positive and AMIN {} ≤ AMAX {}",
                    p.steps_per_turn, p.scan_rpm, p.first_step, p.last_step
                ),
            ));
        }
        Ok(p)
    }
}

/// One `KEY:VALUE;s` line as on the wire (`s` the checksum of `KEY:VALUE`), without its line feed.
pub fn key_value_line(key: &str, value: &str) -> Vec<u8> {
    let body = format!("{key}:{value}");
    let mut line = body.clone().into_bytes();
    line.push(b';');
    line.push(checksum(body.as_bytes()));
    line
}

/// The key–value pairs of `PP`/`VV`/`II` data lines, each line `KEY:VALUE;s` with `s` the
/// checksum of `KEY:VALUE`.
pub fn key_values(raw_lines: &[Vec<u8>]) -> Result<Vec<(String, String)>> {
    raw_lines
        .iter()
        .map(|line| {
            let text = String::from_utf8_lossy(line);
            let (body, sum) = match line.len().checked_sub(2).map(|n| (&line[..n], &line[n..])) {
                Some((body, [b';', sum])) => (body, *sum),
                _ => return Err(Error::malformed("PP/VV/II line", format!("'{text}' does not end with ';' and a checksum"))),
            };
            let computed = checksum(body);
            if computed != sum {
                return Err(Error::Checksum { what: format!("line '{text}'"), computed: computed as char, received: sum as char });
            }
            let body = String::from_utf8_lossy(body);
            let (k, v) = body.split_once(':').ok_or_else(|| Error::malformed("PP/VV/II line", format!("'{text}' has no ':'")))?;
            Ok((k.to_string(), v.to_string()))
        })
        .collect()
}
