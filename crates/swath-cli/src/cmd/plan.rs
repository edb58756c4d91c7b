//! `swath plan script FILE.traj` (the trajectory script expanded into targets: a table,
//! `--json` PLAN.json, `--png` a preview) and `swath plan export PLAN.json --to ROBOT --out DIR`
//! (robot programs).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use swath::plan::export::{export, Robot};
use swath::plan::preview::preview;
use swath::plan::{plan_from_script, Plan, ResolvedTarget};
use swath::render::{render_mesh_coloured, Colouring, Ramp, View};
use swath::twin::scene::{builtin_scene, builtin_scene_names};

use crate::output::{print_json, Table};
use crate::picture::{picture_format, write_picture};

/// Plan subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum PlanCommand {
    /// Expand a trajectory script (docs/trajectory.md) into targets: a table, `--json` PLAN.json,
    /// `--png` a preview (green dots at the scanner positions, red arrows where it looks, the part
    /// blue).
    Script(ScriptArgs),
    /// Write a plan (PLAN.json) as a robot program: krl (.src + .dat), rapid (.mod), urscript
    /// (.script), fanuc (.ls) or csv.
    Export(ExportArgs),
    /// A raster tool path over a plane, a cylinder or a mesh (the NDE system): grid points
    /// projected by ray casting, tool z into the surface, serpentine; misses skipped and listed.
    Raster(Box<crate::cmd::plan_raster::RasterArgs>),
    /// Check that the robot reaches every target (inverse kinematics, joint limits, wrist
    /// singularity, continuity): unreachable targets listed with the reason; exit 3 if any.
    Check(super::plan_check::CheckArgs),
    /// A torch path per seam of `swath seams --json`: approach, the torch at every seam point
    /// (frame from the two surface normals, work and travel angles), retreat (docs/trajectory.md).
    Weld(crate::cmd::plan_weld::WeldArgs),
    /// A polishing path round a measured rim (`swath measure part --json`): the tool's centre
    /// radius − offset outward, at the rim height, clockwise (docs/trajectory.md).
    Polish(crate::cmd::plan_polish::PolishArgs),
    /// The coverage a plan gives a part: share of the area seen within the sensor's limits at
    /// the density, the shortfall, the largest gaps, `--out` a PLY coloured by coverage.
    Cover(Box<crate::cmd::plan_cover::CoverArgs>),
    /// Sweeps chosen greedily from the spherical family until a covered share is reached (or
    /// why not: exit 3); `--json` prints PLAN.json.
    Auto(Box<crate::cmd::plan_cover::AutoArgs>),
}

/// Arguments of `swath plan script`.
#[derive(Debug, clap::Args)]
pub struct ScriptArgs {
    /// The trajectory script.
    script: PathBuf,
    /// Write a preview picture (.png or .jpg).
    #[arg(long)]
    png: Option<PathBuf>,
    /// Draw the preview over this part: a mesh file (STL, PLY, OBJ; base frame, mm) or a
    /// built-in scene (steel-node, …).
    #[arg(long, requires = "png")]
    mesh: Option<String>,
    /// Length of the preview's view arrows, mm (default: 15 % of the scene's extent).
    #[arg(long, requires = "png")]
    arrow_mm: Option<f64>,
    /// Preview width including the colour bar, pixels.
    #[arg(long, default_value_t = 1200)]
    width: usize,
    /// The part mesh (STL, PLY, OBJ; base frame, mm) or a built-in scene, checked for
    /// collisions with the carried tool and sensor before the plan is written.
    #[arg(long)]
    part: Option<String>,
    #[command(flatten)]
    gate: super::plan_gate::GateArgs,
}

/// Robot languages of `swath plan export --to`.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum RobotArg {
    /// KUKA KRL: .src + .dat, LIN (CIRC for a plan's "circ" targets), $VEL.CP, BASE/TOOL frames, A B C degrees.
    Krl,
    /// ABB RAPID: MoveL to robtargets (quaternion q1 = w), tooldata.
    Rapid,
    /// URScript: movel(p[x, y, z, rx, ry, rz]) in metres and rotation vectors.
    Urscript,
    /// FANUC TP (.ls): L P[i], W P R degrees.
    Fanuc,
    /// CSV: one row per target, mm and quaternion.
    Csv,
}

/// Arguments of `swath plan export`.
#[derive(Debug, clap::Args)]
pub struct ExportArgs {
    /// The plan: what `swath plan … --json` printed.
    plan: PathBuf,
    /// The robot language.
    #[arg(long, value_enum)]
    to: RobotArg,
    /// The folder to write the program into (created when missing).
    #[arg(long)]
    out: PathBuf,
}

/// Runs a plan subcommand.
pub fn run(command: &PlanCommand, json: bool) -> Result<()> {
    match command {
        PlanCommand::Script(args) => script(args, json),
        PlanCommand::Export(args) => export_plan(args, json),
        PlanCommand::Raster(args) => crate::cmd::plan_raster::run(args, json),
        PlanCommand::Check(args) => super::plan_check::run(args, json),
        PlanCommand::Weld(args) => crate::cmd::plan_weld::weld(args, json),
        PlanCommand::Polish(args) => crate::cmd::plan_polish::polish(args, json),
        PlanCommand::Cover(args) => crate::cmd::plan_cover::run_cover(args, json),
        PlanCommand::Auto(args) => crate::cmd::plan_cover::run_auto(args, json),
    }
}

fn script(args: &ScriptArgs, json: bool) -> Result<()> {
    if let Some(png) = &args.png {
        picture_format(png)?;
    }
    let text = std::fs::read_to_string(&args.script).with_context(|| format!("cannot read {}", args.script.display()))?;
    let plan = plan_from_script(&text).with_context(|| args.script.display().to_string())?;
    let targets = plan.resolve()?;
    let verdict = args.gate.check(&targets, args.part.as_deref())?;
    if let Some(png) = &args.png {
        draw_preview(&targets, args, png)?;
    }
    if json {
        let mut value = serde_json::to_value(&plan)?;
        super::plan_gate::annotate(&mut value, verdict.as_ref())?;
        print_json(&value);
    } else {
        summary(&targets).print();
        super::plan_gate::print_failures(verdict.as_ref());
    }
    super::plan_gate::exit_if_failed(verdict.as_ref(), targets.len());
    Ok(())
}

/// One row per target: position, view direction, profiles, speed, tool.
fn summary(targets: &[ResolvedTarget]) -> Table {
    let mut t = Table::new(&["target", "x mm", "y mm", "z mm", "view x", "view y", "view z", "profiles", "mm/s", "tool"]);
    for (i, target) in targets.iter().enumerate() {
        let p = target.base_from_tcp.translation.vector;
        let v = swath::plan::families::view_in_base(&target.base_from_tcp);
        let speed = target.speed_mm_s.map_or(String::new(), |s| format!("{s}"));
        let tool = target.tool.as_ref().map_or(String::new(), |t| t.name.clone());
        let cells = [i.to_string(), f3(p.x), f3(p.y), f3(p.z), f4(v.x), f4(v.y), f4(v.z), target.profiles.to_string(), speed, tool];
        t.row(&cells);
    }
    let profiles: u64 = targets.iter().map(|t| t.profiles).sum();
    t.row(&[
        "all".to_string(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        profiles.to_string(),
    ]);
    t
}

fn f3(v: f64) -> String {
    format!("{v:.3}")
}

fn f4(v: f64) -> String {
    format!("{v:.4}")
}

fn draw_preview(targets: &[ResolvedTarget], args: &ScriptArgs, png: &Path) -> Result<()> {
    let part = match &args.mesh {
        Some(spec) if builtin_scene_names().contains(&spec.as_str()) => Some(builtin_scene(spec)?.mesh),
        Some(spec) => Some(swath::io::read_mesh_file(Path::new(spec)).with_context(|| format!("--mesh {spec}"))?),
        None => None,
    };
    if let Some(a) = args.arrow_mm {
        anyhow::ensure!(a.is_finite() && a > 0.0, "--arrow-mm {a}: must be finite and > 0");
    }
    let p = preview(targets, part.as_ref(), args.arrow_mm);
    let view = View { width_px: args.width.clamp(160, 8192), yaw_rad: -0.6, pitch_rad: 0.6, ramp: Ramp::Rainbow };
    let colouring = Colouring { values: Some(&p.values), label: "kind", range: Some([0.0, 2.0]) };
    write_picture(png, &render_mesh_coloured(&p.mesh, &colouring, &view))
}

fn export_plan(args: &ExportArgs, json: bool) -> Result<()> {
    let text = std::fs::read_to_string(&args.plan).with_context(|| format!("cannot read {}", args.plan.display()))?;
    let plan = Plan::from_json(&text).with_context(|| args.plan.display().to_string())?;
    let robot = match args.to {
        RobotArg::Krl => Robot::Krl,
        RobotArg::Rapid => Robot::Rapid,
        RobotArg::Urscript => Robot::Urscript,
        RobotArg::Fanuc => Robot::Fanuc,
        RobotArg::Csv => Robot::Csv,
    };
    let files = export(&plan, robot)?;
    std::fs::create_dir_all(&args.out).with_context(|| format!("cannot create {}", args.out.display()))?;
    let mut written = Vec::new();
    for f in &files {
        let path = args.out.join(&f.name);
        std::fs::write(&path, &f.text).with_context(|| format!("writing {}", path.display()))?;
        written.push(path.display().to_string());
    }
    if json {
        print_json(&serde_json::json!({ "robot": robot.label(), "targets": plan.targets.len(), "files": written }));
    } else {
        let mut t = Table::new(&["file", "bytes"]);
        for (f, path) in files.iter().zip(&written) {
            t.row(&[path.clone(), f.text.len().to_string()]);
        }
        t.print();
    }
    Ok(())
}
