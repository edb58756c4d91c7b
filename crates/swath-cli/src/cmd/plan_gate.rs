//! The check every plan passes before it is written (`swath plan script|raster|weld|polish`,
//! and `swath plan check` on its own): reachability on the robot (inverse kinematics, joint
//! limits, wrist margin, continuity) and, with a part mesh or cell obstacles, collisions of the
//! carried tool and sensor boxes along every move (docs/reachability.md). Failing targets are
//! listed with their reason — in the table, and in the JSON as `"unreachable": [...]` — and the
//! command exits 3; nothing is clipped. `--no-check` skips it explicitly.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use serde::Serialize;
use swath::cell::{BodyFrame, CellConfig, ObstacleShape};
use swath::plan::collision::{check_collisions, Attach, Body, CollisionOptions, CollisionReport, Obstacle};
use swath::plan::robot::reach::{check_plan, ReachOptions, ReachReport, UnreachableTarget};
use swath::plan::robot::{Arm, ROBOTS};
use swath::plan::ResolvedTarget;

use crate::cmd::inputs::{load_cell, load_scene};

/// Exit code of a plan command when some target is unreachable or collides.
pub const UNREACHABLE_EXIT: i32 = 3;

/// The robot, its place and the collision settings of the check, without the cell file (for
/// commands that read the cell for their own work too, as `swath plan auto` does).
#[derive(Debug, clap::Args)]
pub struct GateCore {
    /// The robot (its geometry, limits and sources: docs/reachability.md).
    #[arg(long, default_value = "kr30-3", value_parser = robot_names())]
    robot: String,
    /// `base_from_robot`: where the robot's base stands in the plan's base frame, KUKA
    /// convention X,Y,Z,A,B,C (mm, degrees). Default: the cell's `base_from_robot` (the built-in
    /// twin cell's: −600, 0, 0).
    #[arg(long, allow_hyphen_values = true)]
    base_from_robot: Option<String>,
    /// A target whose j5 is within this of 0° or ±180° is at the wrist singularity, degrees.
    #[arg(long, default_value_t = 5.0)]
    wrist_margin_deg: f64,
    /// A joint moving more than this between two targets is reported as a flip, degrees.
    #[arg(long, default_value_t = 90.0)]
    max_jump_deg: f64,
    /// A carried body nearer than this to the part or an obstacle collides, mm.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    clearance: f64,
    /// Moves are checked for collisions at TCP steps of at most this, mm …
    #[arg(long, default_value_t = 2.0)]
    collision_step_mm: f64,
    /// … and at most this rotation, degrees.
    #[arg(long, default_value_t = 1.0)]
    collision_step_deg: f64,
    /// Write the plan without checking reachability or collisions.
    #[arg(long)]
    no_check: bool,
}

/// The check's settings and the cell file whose bodies, obstacles and robot place it uses.
#[derive(Debug, clap::Args)]
pub struct GateArgs {
    #[command(flatten)]
    core: GateCore,
    /// Cell configuration (TOML, docs/cell.md): the carried collision bodies, the static
    /// obstacles and `flange_from_sensor` (default: the built-in twin cell).
    #[arg(long)]
    cell: Option<PathBuf>,
}

impl GateArgs {
    /// Checks `targets` (None with `--no-check`); see [`GateCore::check`].
    ///
    /// # Errors
    /// As [`GateCore::check`].
    pub fn check(&self, targets: &[ResolvedTarget], part: Option<&str>) -> Result<Option<Verdict>> {
        self.core.check(targets, part, self.cell.as_deref())
    }
}

fn robot_names() -> clap::builder::PossibleValuesParser {
    clap::builder::PossibleValuesParser::new(ROBOTS.iter().map(|r| r.name))
}

/// The verdict on a plan: reachability, collisions (when bodies met anything to check) and the
/// failing targets of both, in plan order.
#[derive(Debug, Clone, Serialize)]
pub struct Verdict {
    /// The reachability report.
    pub reach: ReachReport,
    /// The collision report; absent when there was nothing to collide with.
    pub collision: Option<CollisionReport>,
    /// Every failing target with its reason (reachability and collisions), in plan order.
    pub unreachable: Vec<UnreachableTarget>,
}

impl Verdict {
    /// True when every target is reachable and free of collisions.
    pub fn ok(&self) -> bool {
        self.unreachable.is_empty()
    }

    /// The `check` summary written beside `unreachable` in a plan's JSON.
    pub fn summary_json(&self) -> serde_json::Value {
        serde_json::json!({
            "robot": self.reach.robot,
            "all_reachable": self.reach.all_reachable,
            "flips": self.reach.flips,
            "collisions": self.collision.as_ref().map(|c| serde_json::json!({
                "bodies": c.bodies, "obstacles": c.obstacles, "margin_mm": c.margin_mm,
                "poses_checked": c.poses_checked, "min_clearance_mm": c.min_clearance_mm,
            })),
        })
    }
}

impl GateCore {
    /// Checks `targets` (None with `--no-check`) with the cell file `cell_path` (None: the
    /// built-in twin cell). `part` is the part mesh spec (a file or a built-in scene, base
    /// frame), collided with as `part`.
    ///
    /// # Errors
    /// Bad options, an unreadable cell, part or obstacle mesh, a bad collision body.
    pub fn check(&self, targets: &[ResolvedTarget], part: Option<&str>, cell_path: Option<&Path>) -> Result<Option<Verdict>> {
        if self.no_check {
            return Ok(None);
        }
        let arm = Arm::named(&self.robot).map_err(anyhow::Error::msg)?;
        let collision_options = self.collision_options()?;
        let cell = load_cell(cell_path)?;
        let reach = check_plan(&arm, targets, &self.reach_options(&cell)?);
        let mut obstacles = Vec::new();
        if let Some(spec) = part {
            let mesh = load_scene(spec).with_context(|| format!("--part {spec}"))?.mesh;
            obstacles.push(Obstacle::mesh("part", &mesh)?);
        }
        obstacles.extend(cell_obstacles(&cell, cell_path)?);
        let collision = if obstacles.is_empty() {
            None
        } else {
            Some(check_collisions(&carried_bodies(&cell)?, &obstacles, targets, &collision_options))
        };
        let mut unreachable = reach.unreachable.clone();
        unreachable.extend(collision.iter().flat_map(|c| c.collisions.iter().cloned()));
        unreachable.sort_by_key(|u| u.index);
        Ok(Some(Verdict { reach, collision, unreachable }))
    }

    /// The reachability options of the flags; the robot stands at the cell's `base_from_robot`
    /// unless `--base-from-robot` says otherwise.
    ///
    /// # Errors
    /// A margin that is not finite and ≥ 0, a `--base-from-robot` that is not 6 numbers.
    pub fn reach_options(&self, cell: &CellConfig) -> Result<ReachOptions> {
        let base_from_robot = match &self.base_from_robot {
            Some(text) => kuka_pose(text).with_context(|| format!("--base-from-robot {text:?}"))?,
            None => cell.base_from_robot,
        };
        Ok(ReachOptions {
            base_from_robot,
            wrist_margin_rad: non_negative(self.wrist_margin_deg, "wrist-margin-deg")?.to_radians(),
            max_jump_rad: non_negative(self.max_jump_deg, "max-jump-deg")?.to_radians(),
        })
    }

    fn collision_options(&self) -> Result<CollisionOptions> {
        let positive = |v: f64, name: &str| {
            anyhow::ensure!(v.is_finite() && v > 0.0, "--{name} {v}: must be finite and > 0");
            Ok(v)
        };
        Ok(CollisionOptions {
            margin_mm: non_negative(self.clearance, "clearance")?,
            step_mm: positive(self.collision_step_mm, "collision-step-mm")?,
            step_rad: positive(self.collision_step_deg, "collision-step-deg")?.to_radians(),
            ..CollisionOptions::default()
        })
    }
}

fn non_negative(v: f64, name: &str) -> Result<f64> {
    anyhow::ensure!(v.is_finite() && v >= 0.0, "--{name} {v}: must be finite and ≥ 0");
    Ok(v)
}

/// The cell's carried boxes: sensor bodies placed through `flange_from_sensor`.
fn carried_bodies(cell: &CellConfig) -> Result<Vec<Body>> {
    cell.collision
        .carried
        .iter()
        .map(|b| {
            let (attach, frame) = match b.frame {
                BodyFrame::Flange => (Attach::Flange, b.frame_from_body),
                BodyFrame::Sensor => (Attach::Flange, cell.flange_from_sensor * b.frame_from_body),
                BodyFrame::Tcp => (Attach::Tcp, b.frame_from_body),
            };
            Ok(Body::cuboid(&b.name, attach, frame, b.size_mm)?)
        })
        .collect()
}

/// The cell's static obstacles; mesh files relative to the cell file's folder.
fn cell_obstacles(cell: &CellConfig, cell_path: Option<&Path>) -> Result<Vec<Obstacle>> {
    let folder = cell_path.and_then(Path::parent).unwrap_or(Path::new("."));
    cell.collision
        .obstacles
        .iter()
        .map(|o| match &o.shape {
            ObstacleShape::Box { base_from_box, size_mm } => Ok(Obstacle::cuboid(&o.name, *base_from_box, *size_mm)?),
            ObstacleShape::Mesh { path, base_from_mesh } => {
                let file = folder.join(path);
                let mesh = swath::io::read_mesh_file(&file).with_context(|| format!("obstacle {}: {}", o.name, file.display()))?;
                Ok(Obstacle::mesh(&o.name, &mesh.transformed(base_from_mesh))?)
            }
        })
        .collect()
}

/// `X,Y,Z,A,B,C` (mm, degrees) as a pose.
pub fn kuka_pose(text: &str) -> Result<swath::geom::Iso3> {
    let values: Vec<f64> = text
        .split(',')
        .enumerate()
        .map(|(i, v)| {
            v.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .with_context(|| format!("value {} ({:?}) is not a finite number", i + 1, v.trim()))
        })
        .collect::<Result<_>>()?;
    let xyzabc: [f64; 6] = values.try_into().map_err(|v: Vec<f64>| anyhow::anyhow!("needs 6 values X,Y,Z,A,B,C, got {}", v.len()))?;
    Ok(swath::geom::pose::iso_from_kuka(xyzabc))
}

/// Adds `unreachable` and `check` to a plan's JSON (nothing with `--no-check`).
pub fn annotate(value: &mut serde_json::Value, verdict: Option<&Verdict>) -> Result<()> {
    if let Some(v) = verdict {
        value["unreachable"] = serde_json::to_value(&v.unreachable)?;
        value["check"] = v.summary_json();
    }
    Ok(())
}

/// Prints the failing targets (one line each, stdout) after a table.
pub fn print_failures(verdict: Option<&Verdict>) {
    for u in verdict.iter().flat_map(|v| &v.unreachable) {
        println!("target {}: {}", u.index, u.reason);
    }
}

/// Exits 3 with a line on stderr when some target failed; returns otherwise.
pub fn exit_if_failed(verdict: Option<&Verdict>, targets: usize) {
    if let Some(v) = verdict.filter(|v| !v.ok()) {
        let failing: std::collections::BTreeSet<usize> = v.unreachable.iter().map(|u| u.index).collect();
        eprintln!(
            "{} of {targets} targets unreachable or colliding on the {} (the plan is written with them listed; --no-check skips the check)",
            failing.len(),
            v.reach.robot
        );
        std::process::exit(UNREACHABLE_EXIT);
    }
}
