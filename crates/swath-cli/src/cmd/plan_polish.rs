//! `swath plan polish MEASUREMENT.json --tool-radius MM`: the tool held against the measured
//! rim, clockwise; `--json` prints PLAN.json with a role per target.

use std::path::PathBuf;

use anyhow::{Context, Result};
use swath::plan::path_target::Role;
use swath::plan::polish::input::read_part;
use swath::plan::polish::{polish_plan, PolishOptions};

use crate::cmd::plan_weld::{role_count, ToolArgs};
use crate::output::{print_json, Table};

/// Arguments of `swath plan polish`.
#[derive(Debug, clap::Args)]
pub struct PolishArgs {
    /// The measurement: what `swath measure part --json` printed (one part or `{"parts": …}`).
    measurement: PathBuf,
    /// Tool (disc) radius, mm.
    #[arg(long)]
    tool_radius: f64,
    /// How far the tool presses into the rim, mm: its centre is radius − offset from the rim.
    #[arg(long, default_value_t = 0.5)]
    contact_offset: f64,
    /// Which part of a `{"parts": [...]}` file, from 1 (default: the first that is not the board).
    #[arg(long)]
    part: Option<usize>,
    /// Approach and retreat: this much further outward than the first contact, mm (0: none).
    #[arg(long, default_value_t = 20.0)]
    approach: f64,
    /// Speed along the rim, mm/s.
    #[arg(long, default_value_t = 20.0)]
    speed: f64,
    /// Speed of the approach, the move onto the rim and the retreat, mm/s.
    #[arg(long, default_value_t = 100.0)]
    approach_speed: f64,
    /// Arc length either side of a border point over which its normal is taken, mm (0: its
    /// neighbours; a measured rim is jagged at its cell size).
    #[arg(long, default_value_t = 2.0)]
    normal_window: f64,
    /// The straight moves between centres stay within this of radius − offset from the rim, mm.
    #[arg(long, default_value_t = 0.01)]
    chord_tolerance: f64,
    #[command(flatten)]
    tool: ToolArgs,
    /// The part mesh (STL, PLY, OBJ; base frame, mm) or a built-in scene, checked for
    /// collisions with the carried tool and sensor before the plan is written (`--part` picks
    /// the part of the measurement here).
    #[arg(long)]
    part_mesh: Option<String>,
    #[command(flatten)]
    gate: crate::cmd::plan_gate::GateArgs,
}

/// Runs `swath plan polish`.
pub fn polish(args: &PolishArgs, json: bool) -> Result<()> {
    let name = args.measurement.display().to_string();
    let text = std::fs::read_to_string(&args.measurement).with_context(|| format!("cannot read {name}"))?;
    let (number, rim) = read_part(&text, args.part).with_context(|| name.clone())?;
    let options = PolishOptions {
        tool_radius_mm: args.tool_radius,
        contact_offset_mm: args.contact_offset,
        normal_window_mm: args.normal_window,
        chord_tolerance_mm: args.chord_tolerance,
        approach_mm: args.approach,
        speed_mm_s: args.speed,
        approach_speed_mm_s: args.approach_speed,
        tool: args.tool.tool("polisher")?,
    };
    let plan = polish_plan(number, &rim, &options).with_context(|| name.clone())?;
    let targets = plan.plan().resolve()?;
    let verdict = args.gate.check(&targets, args.part_mesh.as_deref())?;
    if json {
        let mut value = serde_json::to_value(&plan)?;
        crate::cmd::plan_gate::annotate(&mut value, verdict.as_ref())?;
        print_json(&value);
        crate::cmd::plan_gate::exit_if_failed(verdict.as_ref(), targets.len());
        return Ok(());
    }
    let mut t =
        Table::new(&["part", "border points", "contacts", "centre distance mm", "rim height mm", "targets", "pushed out", "worst push mm"]);
    t.row(&[
        plan.part.to_string(),
        plan.border_points.to_string(),
        role_count(&plan.targets, Role::Polish).to_string(),
        format!("{:.3}", plan.centre_distance_mm),
        format!("{:.3}", plan.rim_height_mm),
        plan.targets.len().to_string(),
        plan.pushed.to_string(),
        format!("{:.3}", plan.worst_push_mm),
    ]);
    t.print();
    crate::cmd::plan_gate::print_failures(verdict.as_ref());
    crate::cmd::plan_gate::exit_if_failed(verdict.as_ref(), targets.len());
    Ok(())
}
