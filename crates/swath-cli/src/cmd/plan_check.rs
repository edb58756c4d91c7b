//! `swath plan check PLAN.json [--robot kr30-3|irb2400-10|ur5e] [--base-from-robot X,Y,Z,A,B,C]`:
//! the reachability of every target (inverse kinematics, joint limits, wrist-singularity margin,
//! a configuration kept continuous along the path). Unreachable targets are listed with their
//! reason, never clipped; the exit code is 0 when all are reachable, 3 when some are not
//! (1 stays for errors, 2 for usage errors). Collisions are not checked.

use std::path::PathBuf;

use anyhow::{Context, Result};
use swath::plan::robot::reach::{check_plan, ReachOptions, ReachReport};
use swath::plan::robot::{Arm, ROBOTS};
use swath::plan::Plan;

use crate::output::{print_json, Table};

/// Exit code of `swath plan check` when some target is unreachable.
pub const UNREACHABLE_EXIT: i32 = 3;

/// Arguments of `swath plan check`.
#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// The plan: what `swath plan … --json` printed.
    plan: PathBuf,
    /// The robot (its geometry, limits and sources: docs/reachability.md).
    #[arg(long, default_value = "kr30-3", value_parser = robot_names())]
    robot: String,
    /// `base_from_robot`: where the robot's base stands in the plan's base frame, KUKA
    /// convention X,Y,Z,A,B,C (mm, degrees). Default: the plan's base is the robot's.
    #[arg(long, allow_hyphen_values = true)]
    base_from_robot: Option<String>,
    /// A target whose j5 is within this of 0° or ±180° is at the wrist singularity, degrees.
    #[arg(long, default_value_t = 5.0)]
    wrist_margin_deg: f64,
    /// A joint moving more than this between two targets is reported as a flip, degrees.
    #[arg(long, default_value_t = 90.0)]
    max_jump_deg: f64,
}

fn robot_names() -> clap::builder::PossibleValuesParser {
    clap::builder::PossibleValuesParser::new(ROBOTS.iter().map(|r| r.name))
}

/// Runs `swath plan check`: prints the report, exits 3 when some target is unreachable.
pub fn run(args: &CheckArgs, json: bool) -> Result<()> {
    let text = std::fs::read_to_string(&args.plan).with_context(|| format!("cannot read {}", args.plan.display()))?;
    let plan = Plan::from_json(&text).with_context(|| args.plan.display().to_string())?;
    let targets = plan.resolve()?;
    let arm = Arm::named(&args.robot).map_err(anyhow::Error::msg)?;
    let options = options(args)?;
    let report = check_plan(&arm, &targets, &options);
    if json {
        print_json(&serde_json::to_value(&report)?);
    } else {
        summary(&report).print();
        for f in &report.flips {
            println!(
                "flip between targets {} and {}: j{} moves {:.1}°{}",
                f.from,
                f.to,
                f.joint,
                f.jump_deg,
                if f.wrist_flip { " (wrist flip)" } else { "" }
            );
        }
    }
    if !report.all_reachable {
        eprintln!("{} of {} targets unreachable on the {}", report.unreachable.len(), report.targets.len(), arm.spec.model);
        std::process::exit(UNREACHABLE_EXIT);
    }
    Ok(())
}

fn options(args: &CheckArgs) -> Result<ReachOptions> {
    let positive = |v: f64, name: &str| {
        anyhow::ensure!(v.is_finite() && v >= 0.0, "--{name} {v}: must be finite and ≥ 0");
        Ok(v.to_radians())
    };
    let base_from_robot = match &args.base_from_robot {
        Some(text) => kuka_pose(text).with_context(|| format!("--base-from-robot {text:?}"))?,
        None => swath::geom::Iso3::identity(),
    };
    Ok(ReachOptions {
        base_from_robot,
        wrist_margin_rad: positive(args.wrist_margin_deg, "wrist-margin-deg")?,
        max_jump_rad: positive(args.max_jump_deg, "max-jump-deg")?,
    })
}

/// `X,Y,Z,A,B,C` (mm, degrees) as a pose.
pub(crate) fn kuka_pose(text: &str) -> Result<swath::geom::Iso3> {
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

/// One row per target: reachable or the reason, and the joints.
fn summary(report: &ReachReport) -> Table {
    let mut t = Table::new(&["target", "reachable", "j1°", "j2°", "j3°", "j4°", "j5°", "j6°", "reason"]);
    for target in &report.targets {
        let mut cells = vec![target.index.to_string()];
        match (&target.joints_deg, &target.unreachable) {
            (Some(q), _) => {
                cells.push("yes".into());
                cells.extend(q.iter().map(|v| format!("{v:.2}")));
                cells.push(String::new());
            }
            (None, why) => {
                cells.push("no".into());
                cells.extend(std::iter::repeat_n(String::new(), 6));
                cells.push(why.as_ref().map_or(String::new(), |w| w.describe()));
            }
        }
        t.row(&cells);
    }
    t
}
