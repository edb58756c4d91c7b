//! `swath plan check PLAN.json [--robot kr30-3|irb2400-10|ur5e] [--base-from-robot X,Y,Z,A,B,C]
//! [--part PART.stl] [--cell C.toml]`: the reachability of every target (inverse kinematics,
//! joint limits, wrist-singularity margin, a configuration kept continuous along the path) and,
//! with a part mesh or the cell's obstacles, collisions of the carried tool and sensor boxes at
//! every target and along every move (plan_gate). Failing targets are listed with their reason,
//! never clipped; the exit code is 0 when all pass, 3 when some do not (1 stays for errors, 2
//! for usage errors).

use std::path::PathBuf;

use anyhow::{Context, Result};
use swath::plan::Plan;

use crate::cmd::plan_gate::{exit_if_failed, GateArgs, Verdict};
use crate::output::{print_json, Table};

/// Arguments of `swath plan check`.
#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// The plan: what `swath plan … --json` printed.
    plan: PathBuf,
    /// The part mesh (STL, PLY, OBJ; base frame, mm) or a built-in scene, checked for collisions
    /// with the carried tool and sensor.
    #[arg(long)]
    part: Option<String>,
    #[command(flatten)]
    gate: GateArgs,
}

/// Runs `swath plan check`: prints the report, exits 3 when some target fails.
pub fn run(args: &CheckArgs, json: bool) -> Result<()> {
    let text = std::fs::read_to_string(&args.plan).with_context(|| format!("cannot read {}", args.plan.display()))?;
    let plan = Plan::from_json(&text).with_context(|| args.plan.display().to_string())?;
    let targets = plan.resolve()?;
    let verdict = args.gate.check(&targets, args.part.as_deref())?.context("--no-check: plan check has nothing left to do")?;
    if json {
        let mut value = serde_json::to_value(&verdict.reach)?;
        value["unreachable"] = serde_json::to_value(&verdict.unreachable)?;
        value["all_clear"] = verdict.ok().into();
        value["collision"] = serde_json::to_value(&verdict.collision)?;
        print_json(&value);
    } else {
        summary(&verdict).print();
        for f in &verdict.reach.flips {
            println!(
                "flip between targets {} and {}: j{} moves {:.1}°{}",
                f.from,
                f.to,
                f.joint,
                f.jump_deg,
                if f.wrist_flip { " (wrist flip)" } else { "" }
            );
        }
        if let Some(c) = &verdict.collision {
            let within = swath::plan::collision::CollisionOptions::default().report_within_mm.max(c.margin_mm);
            let least = c.min_clearance_mm.map_or(format!("> {within} mm"), |d| format!("{d:.2} mm"));
            println!(
                "collisions: {} against {} over {} poses; least clearance {least}",
                c.bodies.join(", "),
                c.obstacles.join(", "),
                c.poses_checked
            );
        }
    }
    exit_if_failed(Some(&verdict), targets.len());
    Ok(())
}

/// One row per target: reachable or the reason, the joints, and its collisions.
fn summary(verdict: &Verdict) -> Table {
    let mut t = Table::new(&["target", "reachable", "j1°", "j2°", "j3°", "j4°", "j5°", "j6°", "reason"]);
    for target in &verdict.reach.targets {
        let mut cells = vec![target.index.to_string()];
        let reasons: Vec<String> = verdict.unreachable.iter().filter(|u| u.index == target.index).map(|u| u.reason.clone()).collect();
        cells.push(if reasons.is_empty() { "yes".into() } else { "no".into() });
        match &target.joints_deg {
            Some(q) => cells.extend(q.iter().map(|v| format!("{v:.2}"))),
            None => cells.extend(std::iter::repeat_n(String::new(), 6)),
        }
        cells.push(reasons.join("; "));
        t.row(&cells);
    }
    t
}
