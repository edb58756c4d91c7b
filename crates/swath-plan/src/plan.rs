//! PLAN.json: the one plan type every `swath plan` command prints and `swath plan export`
//! reads — a list of targets, each a `base_from_tcp` pose (4×4 rows, base frame, mm), the
//! profiles taken on the move into it, the speed of that move (mm/s) and the tool.
//!
//! ```
//! let json = r#"{"targets": [{"pose": [[1,0,0,10],[0,1,0,0],[0,0,1,0],[0,0,0,1]], "profiles": 0}]}"#;
//! let plan = swath_plan::Plan::from_json(json).unwrap();
//! let resolved = plan.resolve().unwrap();
//! assert_eq!(resolved[0].base_from_tcp.translation.x, 10.0);
//! ```

use serde::{Deserialize, Serialize};
use swath_geom::pose::iso_from_matrix;
use swath_geom::{matrix_rows, Iso3, Matrix4};

use crate::error::{Error, Result};

/// A plan: targets in the order the robot visits them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// The targets, in visiting order.
    pub targets: Vec<Target>,
}

/// One target of a plan, as PLAN.json writes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Target {
    /// `base_from_tcp` as the rows of a 4×4 homogeneous matrix, translation in mm.
    pub pose: [[f64; 4]; 4],
    /// Profiles taken on the move into this target (0: a move without scanning).
    #[serde(default)]
    pub profiles: u64,
    /// TCP speed of the move into this target, mm/s; absent when the plan does not say.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_mm_s: Option<f64>,
    /// The tool whose TCP the pose places; absent when the plan does not say.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tool: Option<Tool>,
    /// How the robot moves into this target: `lin` (straight, the default when absent) or
    /// `circ` (a circular arc through `aux_mm`, which KRL writes as CIRC).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motion: Option<Motion>,
    /// A `circ` move's auxiliary point: a point of the arc between the previous target and this
    /// one, base frame, mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aux_mm: Option<[f64; 3]>,
}

/// The move into a target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Motion {
    /// A straight move of the TCP.
    Lin,
    /// A circular move through the target's auxiliary point.
    Circ,
}

/// A tool as PLAN.json writes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tool {
    /// The tool's name, as the script's `tool` command gave it.
    pub name: String,
    /// `flange_from_tcp` as the rows of a 4×4 homogeneous matrix, translation in mm.
    pub flange_from_tcp: [[f64; 4]; 4],
    /// The tool's mass, kg, when the script gave it (RAPID's tooldata needs it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
}

/// A target with its poses checked and converted: what the program writers use.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedTarget {
    /// `base_from_tcp`, mm.
    pub base_from_tcp: Iso3,
    /// Profiles taken on the move into this target.
    pub profiles: u64,
    /// TCP speed of the move into this target, mm/s.
    pub speed_mm_s: Option<f64>,
    /// The tool.
    pub tool: Option<ResolvedTool>,
    /// The auxiliary point (base frame, mm) when the move into this target is a circular arc
    /// through it; `None` for a straight move.
    pub circ_aux_mm: Option<[f64; 3]>,
}

/// A tool with its frame checked and converted.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedTool {
    /// The tool's name.
    pub name: String,
    /// `flange_from_tcp`, mm.
    pub flange_from_tcp: Iso3,
    /// Mass, kg.
    pub mass_kg: Option<f64>,
}

impl Plan {
    /// Reads PLAN.json text and checks every pose, speed and tool ([`Plan::resolve`]).
    ///
    /// # Errors
    /// [`Error::PlanJson`] (with serde's line and column) when the text is not a plan;
    /// [`Error::PlanField`] naming the field when a pose is not rigid or a speed not positive.
    pub fn from_json(text: &str) -> Result<Self> {
        let plan: Plan = serde_json::from_str(text)?;
        plan.resolve()?;
        Ok(plan)
    }

    /// The plan as pretty JSON text (the shape [`Plan::from_json`] reads).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Every target with its pose and tool checked and converted to [`Iso3`] (mm).
    ///
    /// # Errors
    /// [`Error::PlanField`] naming the field (`targets[3].pose: …`) when a matrix is not a
    /// rigid transform, a speed is not finite and > 0, or a mass is not finite and > 0; an
    /// empty plan is an error too.
    pub fn resolve(&self) -> Result<Vec<ResolvedTarget>> {
        if self.targets.is_empty() {
            return Err(field_error("targets", "the plan has no targets"));
        }
        self.targets.iter().enumerate().map(|(i, t)| t.resolve(i)).collect()
    }
}

impl Target {
    /// A target from `base_from_tcp` (mm), the profiles taken on the move into it, its speed
    /// (mm/s) and tool.
    pub fn new(base_from_tcp: &Iso3, profiles: u64, speed_mm_s: Option<f64>, tool: Option<Tool>) -> Self {
        Self { pose: matrix_rows(base_from_tcp), profiles, speed_mm_s, tool, motion: None, aux_mm: None }
    }

    /// This target reached by a circular move through `aux_mm` (base frame, mm).
    pub fn circ(self, aux_mm: [f64; 3]) -> Self {
        Self { motion: Some(Motion::Circ), aux_mm: Some(aux_mm), ..self }
    }

    fn resolve(&self, index: usize) -> Result<ResolvedTarget> {
        let at = |what: &str| format!("targets[{index}].{what}");
        let base_from_tcp = iso_from_rows(&self.pose).map_err(|m| field_error(&at("pose"), &m))?;
        if let Some(v) = self.speed_mm_s {
            positive(v).map_err(|m| field_error(&at("speed_mm_s"), &m))?;
        }
        let tool = self.tool.as_ref().map(|t| t.resolve(&at("tool"))).transpose()?;
        let circ_aux_mm = match (self.motion, self.aux_mm) {
            (Some(Motion::Circ), Some(aux)) if aux.iter().all(|v| v.is_finite()) => Some(aux),
            (Some(Motion::Circ), Some(aux)) => return Err(field_error(&at("aux_mm"), &format!("{aux:?} is not finite"))),
            (Some(Motion::Circ), None) => return Err(field_error(&at("aux_mm"), "a circ move needs its auxiliary point")),
            (_, Some(_)) => return Err(field_error(&at("aux_mm"), "only a \"circ\" move has an auxiliary point")),
            (_, None) => None,
        };
        Ok(ResolvedTarget { base_from_tcp, profiles: self.profiles, speed_mm_s: self.speed_mm_s, tool, circ_aux_mm })
    }
}

impl Tool {
    /// A tool named `name` with its `flange_from_tcp` (mm) and mass (kg).
    pub fn new(name: &str, flange_from_tcp: &Iso3, mass_kg: Option<f64>) -> Self {
        Self { name: name.to_string(), flange_from_tcp: matrix_rows(flange_from_tcp), mass_kg }
    }

    fn resolve(&self, at: &str) -> Result<ResolvedTool> {
        let flange_from_tcp = iso_from_rows(&self.flange_from_tcp).map_err(|m| field_error(&format!("{at}.flange_from_tcp"), &m))?;
        if let Some(m) = self.mass_kg {
            positive(m).map_err(|e| field_error(&format!("{at}.mass_kg"), &e))?;
        }
        if self.name.trim().is_empty() {
            return Err(field_error(&format!("{at}.name"), "the tool has no name"));
        }
        Ok(ResolvedTool { name: self.name.clone(), flange_from_tcp, mass_kg: self.mass_kg })
    }
}

/// A rigid transform from 4×4 rows (mm), or why not.
fn iso_from_rows(rows: &[[f64; 4]; 4]) -> std::result::Result<Iso3, String> {
    let m = Matrix4::from_fn(|r, c| rows[r][c]);
    iso_from_matrix(&m).map_err(|e| e.to_string())
}

fn positive(v: f64) -> std::result::Result<(), String> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(format!("{v} must be finite and > 0"))
    }
}

fn field_error(field: &str, message: &str) -> Error {
    Error::PlanField { field: field.to_string(), message: message.to_string() }
}
