//! `swath plan weld SEAMS.json` (a torch path per seam of `swath seams --json`) and the tool
//! options every tool-path command shares; `--json` prints PLAN.json with a role per target.

use std::path::PathBuf;

use anyhow::{Context, Result};
use swath::geom::pose::iso_from_values;
use swath::geom::Convention;
use swath::plan::path_target::PathTarget;
use swath::plan::weld::input::read_seams;
use swath::plan::weld::torch::TorchAngles;
use swath::plan::weld::{weld_plan, WeldOptions};
use swath::plan::Tool;

use crate::output::{print_json, Table};

/// The tool of a tool path.
#[derive(Debug, clap::Args)]
pub struct ToolArgs {
    /// The tool's name in the plan and the robot programs.
    #[arg(long)]
    tool_name: Option<String>,
    /// The tool's `flange_from_tcp` as KUKA X,Y,Z,A,B,C (mm, degrees).
    #[arg(long, default_value = "0,0,0,0,0,0", allow_hyphen_values = true)]
    tool_frame: String,
    /// The tool's mass, kg (RAPID's tooldata needs it).
    #[arg(long)]
    tool_mass: Option<f64>,
}

impl ToolArgs {
    /// The tool, named `default_name` unless `--tool-name` says otherwise.
    pub fn tool(&self, default_name: &str) -> Result<Tool> {
        let values = self
            .tool_frame
            .split(',')
            .map(|v| v.trim().parse::<f64>().with_context(|| format!("--tool-frame {}: {v:?} is not a number", self.tool_frame)))
            .collect::<Result<Vec<_>>>()?;
        let frame = iso_from_values(Convention::Kuka, &values).with_context(|| format!("--tool-frame {}", self.tool_frame))?;
        if let Some(m) = self.tool_mass {
            anyhow::ensure!(m.is_finite() && m > 0.0, "--tool-mass {m}: must be finite and > 0 kg");
        }
        Ok(Tool::new(self.tool_name.as_deref().unwrap_or(default_name), &frame, self.tool_mass))
    }
}

/// Arguments of `swath plan weld`.
#[derive(Debug, clap::Args)]
pub struct WeldArgs {
    /// The seams: what `swath seams CLOUD --json` printed (or the demo's seams.json).
    seams: PathBuf,
    /// Work angle, degrees: the torch turned about the seam from the bisector toward the first
    /// surface's normal (its angle to surface 1 grows by this, to surface 2 shrinks).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    work_angle: f64,
    /// Travel angle, degrees: the torch tilted along the seam; positive pushes (the tip points
    /// ahead), negative drags.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    travel_angle: f64,
    /// Approach and retreat distance back along the torch axis, mm (0: none).
    #[arg(long, default_value_t = 50.0)]
    approach: f64,
    /// Welding speed along the seam, mm/s.
    #[arg(long, default_value_t = 8.0)]
    speed: f64,
    /// Speed of the approach, the plunge onto the seam and the retreat, mm/s.
    #[arg(long, default_value_t = 100.0)]
    approach_speed: f64,
    /// Weld only this seam, from 1 as the file lists them (default: every seam).
    #[arg(long)]
    seam: Option<usize>,
    #[command(flatten)]
    tool: ToolArgs,
    /// The part mesh (STL, PLY, OBJ; base frame, mm) or a built-in scene, checked for
    /// collisions with the carried tool and sensor before the plan is written.
    #[arg(long)]
    part: Option<String>,
    #[command(flatten)]
    gate: crate::cmd::plan_gate::GateArgs,
}

/// Runs `swath plan weld`.
pub fn weld(args: &WeldArgs, json: bool) -> Result<()> {
    let text = std::fs::read_to_string(&args.seams).with_context(|| format!("cannot read {}", args.seams.display()))?;
    let seams = read_seams(&text).with_context(|| args.seams.display().to_string())?;
    let chosen: Vec<_> = match args.seam {
        Some(n) if n == 0 || n > seams.len() => {
            anyhow::bail!("--seam {n}: {} holds {} seam(s), numbered from 1", args.seams.display(), seams.len())
        }
        Some(n) => vec![(n, seams[n - 1].clone())],
        None => seams.into_iter().enumerate().map(|(i, s)| (i + 1, s)).collect(),
    };
    let options = WeldOptions {
        angles: TorchAngles { work_rad: args.work_angle.to_radians(), travel_rad: args.travel_angle.to_radians() },
        approach_mm: args.approach,
        speed_mm_s: args.speed,
        approach_speed_mm_s: args.approach_speed,
        tool: args.tool.tool("torch")?,
    };
    let plan = weld_plan(&chosen, &options).with_context(|| args.seams.display().to_string())?;
    let targets = plan.plan().resolve()?;
    let verdict = args.gate.check(&targets, args.part.as_deref())?;
    if json {
        let mut value = serde_json::to_value(&plan)?;
        crate::cmd::plan_gate::annotate(&mut value, verdict.as_ref())?;
        print_json(&value);
        crate::cmd::plan_gate::exit_if_failed(verdict.as_ref(), targets.len());
        return Ok(());
    }
    let mut t = Table::new(&["seam", "points", "extrapolated", "length mm", "closed", "targets"]);
    for s in &plan.seams {
        let targets = plan.targets.iter().filter(|p| p.source == s.seam).count();
        t.row(&[
            s.seam.to_string(),
            s.points.to_string(),
            s.extrapolated.to_string(),
            format!("{:.1}", s.length_mm),
            s.closed.to_string(),
            targets.to_string(),
        ]);
    }
    t.print();
    crate::cmd::plan_gate::print_failures(verdict.as_ref());
    crate::cmd::plan_gate::exit_if_failed(verdict.as_ref(), targets.len());
    Ok(())
}

/// Counts of each role, for summaries.
pub fn role_count(targets: &[PathTarget], role: swath::plan::path_target::Role) -> usize {
    targets.iter().filter(|t| t.role == role).count()
}
