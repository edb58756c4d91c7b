//! One laser line from a profiler or a 2D LiDAR.

use crate::error::{Error, Result};

/// One profile: samples in the sensor's X–Z plane (mm), stamped on the sensor clock.
///
/// Invalid samples (no return, out of range, occluded) have `x_mm` and `z_mm` set to NaN and
/// stay at their index, so the organised grid survives. Intensity and width, when present,
/// have one value per sample (0 for invalid samples).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Profile {
    /// Time stamp of the exposure on the sensor's (or arrival) clock, nanoseconds.
    pub stamp_nanos: i64,
    /// Sequence number from the sensor (monotonic; gaps mean lost profiles).
    pub seq: u64,
    /// X along the laser line, mm, one per sample.
    pub x_mm: Vec<f32>,
    /// Z along the measuring direction, mm, one per sample.
    pub z_mm: Vec<f32>,
    /// Reflected intensity (sensor units), one per sample.
    pub intensity: Option<Vec<u16>>,
    /// Reflection (beam) width (sensor units), one per sample.
    pub width: Option<Vec<u16>>,
}

impl Profile {
    /// A profile with all columns; checks that their lengths agree.
    pub fn new(stamp_nanos: i64, seq: u64, x_mm: Vec<f32>, z_mm: Vec<f32>) -> Result<Self> {
        let p = Self { stamp_nanos, seq, x_mm, z_mm, intensity: None, width: None };
        p.validate()?;
        Ok(p)
    }

    /// A profile from polar samples of a 2D LiDAR: `range_mm[i]` at beam angle `angle_rad[i]`
    /// measured from the sensor's +Z axis towards +X. Non-finite or non-positive ranges are invalid.
    pub fn from_polar(stamp_nanos: i64, seq: u64, range_mm: &[f32], angle_rad: &[f32]) -> Result<Self> {
        if range_mm.len() != angle_rad.len() {
            return Err(Error::BadProfile { seq, what: format!("{} ranges but {} angles", range_mm.len(), angle_rad.len()) });
        }
        let (x_mm, z_mm) = range_mm
            .iter()
            .zip(angle_rad)
            .map(|(&r, &a)| if r.is_finite() && r > 0.0 { (r * a.sin(), r * a.cos()) } else { (f32::NAN, f32::NAN) })
            .unzip();
        Ok(Self { stamp_nanos, seq, x_mm, z_mm, intensity: None, width: None })
    }

    /// Number of samples, valid or not.
    pub fn len(&self) -> usize {
        self.x_mm.len()
    }

    /// True when the profile has no samples at all.
    pub fn is_empty(&self) -> bool {
        self.x_mm.is_empty()
    }

    /// True when sample `i` holds a measurement.
    pub fn is_valid(&self, i: usize) -> bool {
        self.x_mm[i].is_finite() && self.z_mm[i].is_finite()
    }

    /// Number of valid samples.
    pub fn valid_count(&self) -> usize {
        (0..self.len()).filter(|&i| self.is_valid(i)).count()
    }

    /// Checks that every column has one value per sample.
    pub fn validate(&self) -> Result<()> {
        let n = self.x_mm.len();
        let check = |name: &str, len: usize| {
            if len == n {
                Ok(())
            } else {
                Err(Error::BadProfile { seq: self.seq, what: format!("{name} has {len} values, x has {n}") })
            }
        };
        check("z", self.z_mm.len())?;
        if let Some(v) = &self.intensity {
            check("intensity", v.len())?;
        }
        if let Some(v) = &self.width {
            check("width", v.len())?;
        }
        Ok(())
    }
}
