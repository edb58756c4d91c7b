//! The cell configuration: every frame of the cell, the mounts, the parts and the robot's
//! conventions, read from and written to TOML (see `docs/cell.md`).

use std::path::Path;

use nalgebra::{Translation3, UnitQuaternion};
use swath_geom::pose::Convention;
use swath_geom::Iso3;

use crate::calibration::Calibration;
use crate::error::{Error, Result};
use crate::kind::{parse_error, FileKind};
use crate::sensor_model::{SensorModel, SensorToml};
use crate::transform::TransformToml;

/// A part (workpiece) placed in the cell.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// Name of the part (scene or CAD name).
    pub name: String,
    /// Where the part sits: maps part (CAD) coordinates into robot-base coordinates, mm.
    pub base_from_part: Iso3,
}

/// Everything Swath needs to know about a cell. All transforms are rigid, translation in mm.
#[derive(Debug, Clone, PartialEq)]
pub struct CellConfig {
    /// Human name of the cell.
    pub name: String,
    /// Robot base in the cell (world) frame. Default identity: world = robot base.
    pub world_from_base: Iso3,
    /// Active tool: the TCP in the flange frame. Default identity: the TCP is the flange.
    pub flange_from_tcp: Iso3,
    /// Where the arm's kinematic root (the frame its inverse kinematics and joint angles refer
    /// to: KUKA's `$ROBROOT`, the foot of the arm) stands in the base frame — the frame the robot
    /// reports `base_from_tcp` in (a KUKA `$BASE`), mm. Reachability checks and robot programs use
    /// it; the pose stream does not. Default: the root 600 mm behind the base origin (−x), where a
    /// KUKA KR 30-3 reaches the twin's parts around x = 800 mm in its front configuration.
    pub base_from_robot: Iso3,
    /// Sensor mount: the sensor frame in the flange frame. Default 100 mm out along flange Z,
    /// sensor axes parallel to the flange axes (looking along flange +Z).
    pub flange_from_sensor: Iso3,
    /// For a scanner that reports in its own beam frame: the beam frame in the sensor frame
    /// (the 3D-modelling system's HSL). Default none: profiles are in the sensor frame.
    pub sensor_from_beam: Option<Iso3>,
    /// Parts placed in the cell.
    pub parts: Vec<Part>,
    /// The robot's home pose: TCP in base.
    pub home_base_from_tcp: Iso3,
    /// Clock offset δ, milliseconds: the profile stamped t takes the pose stamped t + δ.
    pub time_offset_ms: f64,
    /// Pose convention of the robot's stream (TOML: `kuka`, `fanuc`, `abb`, `ur`, `urdf`, `matrix`).
    pub robot_convention: Convention,
    /// Rate of the robot's pose stream, Hz.
    pub pose_rate_hz: f64,
    /// Name of the sensor model (e.g. the twin's `twin-profiler`).
    pub sensor_model: String,
    /// Collision bodies: what the robot carries and the static obstacles (`[collision]`).
    pub collision: crate::collision_bodies::CollisionBodies,
    /// The profiler's geometry for scan coverage (`[sensor]`; default the twin's profiler).
    pub sensor: SensorModel,
}

/// The default arm root's x in the base frame, mm ([`CellConfig::base_from_robot`]).
pub const DEFAULT_ROBOT_X_MM: f64 = -600.0;

impl Default for CellConfig {
    /// The built-in simulated cell (the digital twin's defaults).
    fn default() -> Self {
        Self {
            name: "simulated cell".to_string(),
            world_from_base: Iso3::identity(),
            base_from_robot: Iso3::translation(DEFAULT_ROBOT_X_MM, 0.0, 0.0),
            flange_from_tcp: Iso3::identity(),
            flange_from_sensor: Iso3::translation(0.0, 0.0, 100.0),
            sensor_from_beam: None,
            parts: vec![Part { name: "part".to_string(), base_from_part: Iso3::translation(1000.0, 0.0, 0.0) }],
            home_base_from_tcp: Iso3::from_parts(
                Translation3::new(1000.0, 0.0, 600.0),
                UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0),
            ),
            time_offset_ms: 0.0,
            robot_convention: Convention::Kuka,
            pose_rate_hz: 50.0,
            sensor_model: "twin-profiler".to_string(),
            collision: crate::collision_bodies::CollisionBodies::twin_default(),
            sensor: SensorModel::default(),
        }
    }
}

/// The TOML shape of a part.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct PartToml {
    name: String,
    base_from_part: TransformToml,
}

/// The TOML shape of the cell; every key optional (defaults from [`CellConfig::default`]).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct CellToml {
    #[serde(skip_serializing_if = "Option::is_none")]
    name: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    sensor_model: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    robot_convention: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pose_rate_hz: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    time_offset_ms: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    world_from_base: Option<TransformToml>,
    #[serde(skip_serializing_if = "Option::is_none")]
    base_from_robot: Option<TransformToml>,
    #[serde(skip_serializing_if = "Option::is_none")]
    flange_from_tcp: Option<TransformToml>,
    #[serde(skip_serializing_if = "Option::is_none")]
    flange_from_sensor: Option<TransformToml>,
    #[serde(skip_serializing_if = "Option::is_none")]
    sensor_from_beam: Option<TransformToml>,
    #[serde(skip_serializing_if = "Option::is_none")]
    home_base_from_tcp: Option<TransformToml>,
    #[serde(skip_serializing_if = "Option::is_none")]
    parts: Option<Vec<PartToml>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    collision: Option<crate::collision_bodies::CollisionToml>,
    sensor: Option<SensorToml>,
}

fn parse_convention(name: Option<&str>, default: Convention) -> Result<Convention> {
    match name {
        None => Ok(default),
        Some(name) => name.parse().map_err(|_| {
            let known: Vec<&str> = Convention::ALL.iter().map(|c| c.name()).collect();
            Error::bad_value("robot_convention", name, format!("expected one of {}", known.join(", ")))
        }),
    }
}

fn transform_or(spec: Option<&TransformToml>, key: &str, default: Iso3) -> Result<Iso3> {
    spec.map_or(Ok(default), |t| t.to_iso(key))
}

impl CellConfig {
    /// Parses a cell configuration from TOML text; missing keys take the defaults of
    /// [`CellConfig::default`], unknown keys are an error. `source_name` names the input in errors.
    pub fn from_toml_str(text: &str, source_name: &str) -> Result<Self> {
        let raw: CellToml = toml::from_str(text).map_err(|e| parse_error(text, FileKind::Cell, e.to_string(), source_name))?;
        let d = Self::default();
        let parts = match &raw.parts {
            None => d.parts.clone(),
            Some(parts) => parts
                .iter()
                .map(|p| {
                    Ok(Part { name: p.name.clone(), base_from_part: p.base_from_part.to_iso(&format!("parts.{}.base_from_part", p.name))? })
                })
                .collect::<Result<Vec<_>>>()?,
        };
        let config = Self {
            name: raw.name.unwrap_or(d.name),
            world_from_base: transform_or(raw.world_from_base.as_ref(), "world_from_base", d.world_from_base)?,
            base_from_robot: transform_or(raw.base_from_robot.as_ref(), "base_from_robot", d.base_from_robot)?,
            flange_from_tcp: transform_or(raw.flange_from_tcp.as_ref(), "flange_from_tcp", d.flange_from_tcp)?,
            flange_from_sensor: transform_or(raw.flange_from_sensor.as_ref(), "flange_from_sensor", d.flange_from_sensor)?,
            sensor_from_beam: raw.sensor_from_beam.as_ref().map(|t| t.to_iso("sensor_from_beam")).transpose()?,
            home_base_from_tcp: transform_or(raw.home_base_from_tcp.as_ref(), "home_base_from_tcp", d.home_base_from_tcp)?,
            parts,
            time_offset_ms: raw.time_offset_ms.unwrap_or(d.time_offset_ms),
            robot_convention: parse_convention(raw.robot_convention.as_deref(), d.robot_convention)?,
            pose_rate_hz: raw.pose_rate_hz.unwrap_or(d.pose_rate_hz),
            sensor_model: raw.sensor_model.unwrap_or(d.sensor_model),
            collision: raw.collision.as_ref().map_or(Ok(d.collision), |c| c.to_bodies())?,
            sensor: raw.sensor.as_ref().map_or(Ok(d.sensor), SensorToml::to_model)?,
        };
        config.validate()?;
        Ok(config)
    }

    /// Checks the scalar values: a finite positive pose rate and a finite time offset.
    pub fn validate(&self) -> Result<()> {
        if !(self.pose_rate_hz.is_finite() && self.pose_rate_hz > 0.0) {
            return Err(Error::bad_value("pose_rate_hz", self.pose_rate_hz, "must be a finite rate > 0 Hz"));
        }
        if !self.time_offset_ms.is_finite() {
            return Err(Error::bad_value("time_offset_ms", self.time_offset_ms, "must be a finite number of ms"));
        }
        self.sensor.validate()
    }

    /// The configuration as TOML text (every key written, transforms as `xyz_mm` + `rpy_deg`).
    pub fn to_toml_string(&self) -> Result<String> {
        let raw = CellToml {
            name: Some(self.name.clone()),
            sensor_model: Some(self.sensor_model.clone()),
            robot_convention: Some(self.robot_convention.name().to_string()),
            pose_rate_hz: Some(self.pose_rate_hz),
            time_offset_ms: Some(self.time_offset_ms),
            world_from_base: Some(TransformToml::from_iso(&self.world_from_base)),
            base_from_robot: Some(TransformToml::from_iso(&self.base_from_robot)),
            flange_from_tcp: Some(TransformToml::from_iso(&self.flange_from_tcp)),
            flange_from_sensor: Some(TransformToml::from_iso(&self.flange_from_sensor)),
            sensor_from_beam: self.sensor_from_beam.as_ref().map(TransformToml::from_iso),
            home_base_from_tcp: Some(TransformToml::from_iso(&self.home_base_from_tcp)),
            parts: Some(
                self.parts
                    .iter()
                    .map(|p| PartToml { name: p.name.clone(), base_from_part: TransformToml::from_iso(&p.base_from_part) })
                    .collect(),
            ),
            collision: Some(crate::collision_bodies::CollisionToml::from_bodies(&self.collision)),
            sensor: Some(SensorToml::from_model(&self.sensor)),
        };
        toml::to_string(&raw).map_err(|e| Error::Serialize(e.to_string()))
    }

    /// Reads a cell configuration from a TOML file.
    pub fn load(path: &Path) -> Result<Self> {
        Self::from_toml_str(&crate::file::read_text(path)?, &path.display().to_string())
    }

    /// Writes the configuration to a TOML file.
    pub fn save(&self, path: &Path) -> Result<()> {
        crate::file::write_text(path, &self.to_toml_string()?)
    }

    /// This configuration with a calibration applied: its `flange_from_sensor` and time offset.
    pub fn with_calibration(&self, calibration: &Calibration) -> Self {
        Self { flange_from_sensor: calibration.flange_from_sensor, time_offset_ms: calibration.time_offset_ms, ..self.clone() }
    }

    /// The clock offset δ in nanoseconds (rounded to the nearest ns).
    pub fn time_offset_nanos(&self) -> i64 {
        (self.time_offset_ms * 1e6).round() as i64
    }

    /// The TCP in the world frame at the home pose: `world_from_base · home_base_from_tcp`.
    pub fn home_world_from_tcp(&self) -> Iso3 {
        self.world_from_base * self.home_base_from_tcp
    }

    /// The sensor in base when the TCP is at `base_from_tcp`:
    /// `base_from_tcp · tcp_from_flange · flange_from_sensor`.
    pub fn base_from_sensor(&self, base_from_tcp: &Iso3) -> Iso3 {
        crate::base_from_flange(base_from_tcp, &self.flange_from_tcp) * self.flange_from_sensor
    }

    /// The part of this name, if the cell has one.
    pub fn part(&self, name: &str) -> Option<&Part> {
        self.parts.iter().find(|p| p.name == name)
    }
}
