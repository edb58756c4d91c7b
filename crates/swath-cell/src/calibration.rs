//! The calibration file (TOML): the hand-eye `flange_from_sensor` and the clock offset a
//! calibration estimated, their one-sigma uncertainties, where they came from and how well
//! they fit (see `docs/cell.md`).

use std::path::Path;
use std::str::FromStr;

use swath_geom::Iso3;

use crate::error::{Error, Result};
use crate::kind::{parse_error, FileKind};
use crate::transform::TransformToml;

/// One-sigma uncertainties of a calibration.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibrationSigma {
    /// Translation of `flange_from_sensor` along flange X, Y, Z, mm.
    pub translation_mm: [f64; 3],
    /// Rotation of `flange_from_sensor` about flange X, Y, Z (small angles), degrees.
    pub rotation_deg: [f64; 3],
    /// Clock offset, ms.
    pub time_offset_ms: f64,
}

/// How well the calibration fits its data.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResidualStats {
    /// Root mean square of the point residuals, mm.
    pub rms_mm: f64,
    /// Largest absolute point residual, mm.
    pub max_mm: f64,
    /// Number of residuals (points) used.
    pub count: usize,
}

/// A calibration result as stored in a calibration file.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    /// Sensor frame in the flange frame, mm.
    pub flange_from_sensor: Iso3,
    /// Clock offset δ, ms: the profile stamped t takes the pose stamped t + δ.
    pub time_offset_ms: f64,
    /// One-sigma uncertainties.
    pub sigma: CalibrationSigma,
    /// Files (sessions, recordings) the calibration was computed from.
    pub source: Vec<String>,
    /// Fit residuals.
    pub residuals: ResidualStats,
    /// When it was computed, RFC 3339 (e.g. `2026-12-12T11:00:00Z`).
    pub created: String,
}

/// The TOML shape of a [`Calibration`].
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct CalibrationToml {
    created: String,
    time_offset_ms: f64,
    source: Vec<String>,
    flange_from_sensor: TransformToml,
    sigma: CalibrationSigma,
    residuals: ResidualStats,
}

impl Calibration {
    /// Parses a calibration file's TOML text; `source_name` names the input in errors.
    pub fn from_toml_str(text: &str, source_name: &str) -> Result<Self> {
        let raw: CalibrationToml =
            toml::from_str(text).map_err(|e| parse_error(text, FileKind::Calibration, e.to_string(), source_name))?;
        let calibration = Self {
            flange_from_sensor: raw.flange_from_sensor.to_iso("flange_from_sensor")?,
            time_offset_ms: raw.time_offset_ms,
            sigma: raw.sigma,
            source: raw.source,
            residuals: raw.residuals,
            created: raw.created,
        };
        calibration.validate()?;
        Ok(calibration)
    }

    /// Checks a finite offset, finite non-negative sigmas and residuals and an RFC 3339 `created`.
    pub fn validate(&self) -> Result<()> {
        if !self.time_offset_ms.is_finite() {
            return Err(Error::bad_value("time_offset_ms", self.time_offset_ms, "must be a finite number of ms"));
        }
        let s = &self.sigma;
        let sigmas = s.translation_mm.iter().chain(&s.rotation_deg).chain([&s.time_offset_ms]);
        if let Some(bad) = sigmas.copied().find(|v| !(v.is_finite() && *v >= 0.0)) {
            return Err(Error::bad_value("sigma", bad, "every sigma must be finite and ≥ 0"));
        }
        let r = &self.residuals;
        if let Some(bad) = [r.rms_mm, r.max_mm].into_iter().find(|v| !(v.is_finite() && *v >= 0.0)) {
            return Err(Error::bad_value("residuals", bad, "residuals must be finite and ≥ 0 mm"));
        }
        check_rfc3339(&self.created)
    }

    /// The calibration file's TOML text.
    pub fn to_toml_string(&self) -> Result<String> {
        let raw = CalibrationToml {
            created: self.created.clone(),
            time_offset_ms: self.time_offset_ms,
            source: self.source.clone(),
            flange_from_sensor: TransformToml::from_iso(&self.flange_from_sensor),
            sigma: self.sigma,
            residuals: self.residuals,
        };
        toml::to_string(&raw).map_err(|e| Error::Serialize(e.to_string()))
    }

    /// Reads a calibration file.
    pub fn load(path: &Path) -> Result<Self> {
        Self::from_toml_str(&crate::file::read_text(path)?, &path.display().to_string())
    }

    /// Writes a calibration file.
    pub fn save(&self, path: &Path) -> Result<()> {
        crate::file::write_text(path, &self.to_toml_string()?)
    }

    /// The clock offset δ in nanoseconds (rounded to the nearest ns).
    pub fn time_offset_nanos(&self) -> i64 {
        (self.time_offset_ms * 1e6).round() as i64
    }
}

/// Accepts an RFC 3339 date-time with a time zone (`2026-12-12T11:00:00Z`,
/// `2026-12-12T12:00:00.5+01:00`) or a full date (`2026-12-12`).
fn check_rfc3339(created: &str) -> Result<()> {
    let bad = || Error::bad_value("created", created, "must be an RFC 3339 date-time such as 2026-12-12T11:00:00Z");
    let parsed = toml::value::Datetime::from_str(created).map_err(|_| bad())?;
    let full_date_time = parsed.date.is_some() && parsed.time.is_some() && parsed.offset.is_some();
    let date_only = parsed.date.is_some() && parsed.time.is_none();
    if full_date_time || date_only {
        Ok(())
    } else {
        Err(bad())
    }
}
