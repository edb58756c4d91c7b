//! The line profiler as scan coverage sees it: the cell file's `[sensor]` table (docs/cell.md).
//!
//! Sensor frame (mm): the laser fan leaves the origin in the X–Z plane; its `samples` rays go
//! through `(x_i, 0, reference_mm)`, `x_i` evenly spaced over `line_width_mm`; a point is
//! measured when its Z lies in `reference_mm ± range_half_mm`, its incidence (laser ray vs the
//! surface normal) is at most `max_incidence_rad`, and the camera at `camera_in_sensor` sees it.
//! The defaults are the twin's simulated Keyence LJ-X8400 (`swath_twin::ProfilerModel::lj_x8400`),
//! so a coverage prediction and a simulated scan use the same sensor.

use crate::error::{Error, Result};

/// Triangulation angle of the default camera at the reference distance, degrees.
pub const DEFAULT_TRIANGULATION_DEG: f64 = 25.0;

/// The profiler's geometry for scan coverage (see the module docs). Lengths mm, angles radians.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorModel {
    /// Points (laser rays) per profile.
    pub samples: usize,
    /// Length of the laser line at the reference distance, mm.
    pub line_width_mm: f64,
    /// Middle of the measuring range along sensor Z, mm.
    pub reference_mm: f64,
    /// Half the measuring range: valid Z is `reference_mm ± range_half_mm`, mm.
    pub range_half_mm: f64,
    /// Steepest measurable incidence (laser ray vs surface normal), radians.
    pub max_incidence_rad: f64,
    /// The receiving camera's projection centre, sensor frame, mm.
    pub camera_in_sensor: [f64; 3],
    /// The point density a surface needs to count as covered (`swath plan cover`), points/mm².
    pub min_density_per_mm2: f64,
}

impl Default for SensorModel {
    /// The twin's profiler: 3200 points over 210 mm at 380 ± 60 mm, 80°, camera at 25°; 1 point/mm².
    fn default() -> Self {
        let reference_mm = 380.0;
        Self {
            samples: 3200,
            line_width_mm: 210.0,
            reference_mm,
            range_half_mm: 60.0,
            max_incidence_rad: 80f64.to_radians(),
            camera_in_sensor: default_camera(reference_mm),
            min_density_per_mm2: 1.0,
        }
    }
}

/// The default camera for a reference distance: `(0, −reference · tan 25°, 0)`, mm.
pub fn default_camera(reference_mm: f64) -> [f64; 3] {
    [0.0, -reference_mm * DEFAULT_TRIANGULATION_DEG.to_radians().tan(), 0.0]
}

impl SensorModel {
    /// Nearest valid Z, mm.
    pub fn min_range_mm(&self) -> f64 {
        self.reference_mm - self.range_half_mm
    }

    /// Farthest valid Z, mm.
    pub fn max_range_mm(&self) -> f64 {
        self.reference_mm + self.range_half_mm
    }

    /// The full opening angle of the laser fan, radians: `2·atan(line_width / (2·reference))`.
    pub fn fan_angle_rad(&self) -> f64 {
        2.0 * (0.5 * self.line_width_mm / self.reference_mm).atan()
    }

    /// Spacing of the rays in X/Z (the tangent of the ray angle): `line_width / ((samples − 1)·reference)`.
    pub fn ray_step(&self) -> f64 {
        self.line_width_mm / ((self.samples.max(2) - 1) as f64 * self.reference_mm)
    }

    /// Checks every value's range, naming the `[sensor]` key at fault.
    ///
    /// # Errors
    /// [`Error::BadValue`] for fewer than 2 samples, a non-positive or non-finite length, a half
    /// range not below the reference, an incidence outside (0°, 90°], a non-finite camera or a
    /// negative density.
    pub fn validate(&self) -> Result<()> {
        if self.samples < 2 {
            return Err(Error::bad_value("sensor.samples", self.samples, "must be ≥ 2"));
        }
        for (key, v) in [
            ("sensor.line_width_mm", self.line_width_mm),
            ("sensor.reference_mm", self.reference_mm),
            ("sensor.range_half_mm", self.range_half_mm),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::bad_value(key, v, "must be finite and > 0 mm"));
            }
        }
        if self.range_half_mm >= self.reference_mm {
            return Err(Error::bad_value("sensor.range_half_mm", self.range_half_mm, "must be below sensor.reference_mm"));
        }
        let deg = self.max_incidence_rad.to_degrees();
        if !(deg > 0.0 && deg <= 90.0) {
            return Err(Error::bad_value("sensor.max_incidence_deg", deg, "must be within (0, 90]"));
        }
        if !self.camera_in_sensor.iter().all(|c| c.is_finite()) {
            return Err(Error::bad_value("sensor.camera_xyz_mm", format!("{:?}", self.camera_in_sensor), "must be finite"));
        }
        if !(self.min_density_per_mm2.is_finite() && self.min_density_per_mm2 >= 0.0) {
            return Err(Error::bad_value("sensor.min_density_per_mm2", self.min_density_per_mm2, "must be finite and ≥ 0"));
        }
        Ok(())
    }
}

/// The TOML shape of `[sensor]`; every key optional.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SensorToml {
    #[serde(skip_serializing_if = "Option::is_none")]
    samples: Option<u64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    line_width_mm: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    fan_angle_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    reference_mm: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    range_half_mm: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    max_incidence_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    camera_xyz_mm: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    min_density_per_mm2: Option<f64>,
}

impl SensorToml {
    /// The model: given keys over the defaults (the camera follows the reference when not given).
    pub(crate) fn to_model(&self) -> Result<SensorModel> {
        let d = SensorModel::default();
        let reference_mm = self.reference_mm.unwrap_or(d.reference_mm);
        let line_width_mm = match (self.line_width_mm, self.fan_angle_deg) {
            (Some(_), Some(_)) => {
                return Err(Error::bad_value(
                    "sensor.fan_angle_deg",
                    "given",
                    "give sensor.line_width_mm or sensor.fan_angle_deg, not both",
                ))
            }
            (Some(w), None) => w,
            (None, Some(a)) => {
                if !(a.is_finite() && a > 0.0 && a < 180.0) {
                    return Err(Error::bad_value("sensor.fan_angle_deg", a, "must be within (0, 180)"));
                }
                2.0 * reference_mm * (0.5 * a).to_radians().tan()
            }
            (None, None) => d.line_width_mm,
        };
        let samples = match self.samples {
            Some(n) => usize::try_from(n).map_err(|_| Error::bad_value("sensor.samples", n, "too many"))?,
            None => d.samples,
        };
        let model = SensorModel {
            samples,
            line_width_mm,
            reference_mm,
            range_half_mm: self.range_half_mm.unwrap_or(d.range_half_mm),
            max_incidence_rad: self.max_incidence_deg.map_or(d.max_incidence_rad, f64::to_radians),
            camera_in_sensor: self.camera_xyz_mm.unwrap_or_else(|| default_camera(reference_mm)),
            min_density_per_mm2: self.min_density_per_mm2.unwrap_or(d.min_density_per_mm2),
        };
        model.validate()?;
        Ok(model)
    }

    /// Every key of `model` (the line as `line_width_mm`).
    pub(crate) fn from_model(model: &SensorModel) -> Self {
        Self {
            samples: Some(model.samples as u64),
            line_width_mm: Some(model.line_width_mm),
            fan_angle_deg: None,
            reference_mm: Some(model.reference_mm),
            range_half_mm: Some(model.range_half_mm),
            max_incidence_deg: Some(model.max_incidence_rad.to_degrees()),
            camera_xyz_mm: Some(model.camera_in_sensor),
            min_density_per_mm2: Some(model.min_density_per_mm2),
        }
    }
}
