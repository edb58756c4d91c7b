//! `swath plan cover PART --plan FILE` (the coverage a plan gives a part: share, shortfall,
//! gaps, per-move contribution, `--out` a PLY coloured by coverage) and `swath plan auto PART
//! --coverage S` (sweeps chosen greedily from the spherical family until S is covered).
//! docs/trajectory.md, "Scan coverage".

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use swath::cell::CellConfig;
use swath::geom::pose::iso_from_kuka;
use swath::geom::Point3;
use swath::mesh::TriMesh;
use swath::plan::coverage::auto::{auto_plan, AutoOptions, AutoResult};
use swath::plan::coverage::{cover, pieces_mesh, Coverage, CoverageOptions, CoverageReport};
use swath::plan::{plan_from_script, Plan, Tool};

use crate::cmd::inputs::{load_cell, load_scene, parse_xyz};
use crate::output::{print_json, Table};

/// Exit code of `swath plan auto` when the share cannot be reached.
pub const NOT_REACHED_EXIT: i32 = 3;

/// What every coverage command reads: the part, the cell, the sampling and the density.
#[derive(Debug, clap::Args)]
pub struct CoverCommon {
    /// The part: a mesh file (STL, PLY, OBJ; base frame, mm) or a built-in scene (steel-node, …).
    part: String,
    /// The cell file: its `[sensor]` (stand-off window, line, fan, incidence, camera, density)
    /// and mounts. Default: the built-in simulated cell (the twin's profiler).
    #[arg(long)]
    cell: Option<PathBuf>,
    /// Spacing of the surface samples, mm.
    #[arg(long, default_value_t = 1.0)]
    spacing: f64,
    /// Density a sample needs to be covered, points/mm² (default: the cell's
    /// `sensor.min_density_per_mm2`, 1).
    #[arg(long)]
    min_density: Option<f64>,
    /// How many of the largest gaps to list.
    #[arg(long, default_value_t = 10)]
    gaps: usize,
    /// Write the part's surface pieces coloured by coverage (green covered, red not) as PLY.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Arguments of `swath plan cover`.
#[derive(Debug, clap::Args)]
pub struct CoverArgs {
    #[command(flatten)]
    common: CoverCommon,
    /// The plan: a trajectory script (.traj) or PLAN.json (what `swath plan … --json` printed).
    #[arg(long)]
    plan: PathBuf,
}

/// Arguments of `swath plan auto`.
#[derive(Debug, clap::Args)]
pub struct AutoArgs {
    #[command(flatten)]
    common: CoverCommon,
    /// The covered share to reach, 0…1.
    #[arg(long, default_value_t = 0.95)]
    coverage: f64,
    /// The point every candidate sweep views, X,Y,Z mm (default: the middle of the part's box).
    #[arg(long, allow_hyphen_values = true)]
    center: Option<String>,
    /// Distance from the centre to the middle of each sweep, mm (default: the sensor's reference).
    #[arg(long)]
    radius: Option<f64>,
    /// φ range of the candidates, degrees, `A..B`.
    #[arg(long, default_value = "-60..60", allow_hyphen_values = true)]
    phi: String,
    /// θ range of the candidates, degrees, `C..D`.
    #[arg(long, default_value = "-60..60", allow_hyphen_values = true)]
    theta: String,
    /// Step of the φ and θ grids, degrees.
    #[arg(long, default_value_t = 20.0)]
    step: f64,
    /// Length of every sweep, mm (default: the diagonal of the part's box).
    #[arg(long)]
    sweep: Option<f64>,
    /// One profile every this many mm along a sweep.
    #[arg(long, default_value_t = 0.1)]
    profile_step: f64,
    /// Most sweeps to take.
    #[arg(long, default_value_t = 20)]
    max_sweeps: usize,
    /// TCP speed of the plan, mm/s.
    #[arg(long, default_value_t = 100.0)]
    speed: f64,
    /// Name of the tool in the plan.
    #[arg(long, default_value = "profiler")]
    tool_name: String,
    /// The tool's `flange_from_tcp`, KUKA X,Y,Z,A,B,C (mm, degrees; default the cell's
    /// flange_from_sensor: the TCP at the sensor, so `--radius` is the sensor's stand-off).
    #[arg(long, allow_hyphen_values = true)]
    tool_frame: Option<String>,
    /// The tool's mass, kg (RAPID needs it).
    #[arg(long)]
    tool_mass: Option<f64>,
    /// The check of the chosen plan: reachability, and collisions with the part and the cell's
    /// obstacles (the cell is `--cell`'s).
    #[command(flatten)]
    gate: crate::cmd::plan_gate::GateCore,
}

/// Runs `swath plan cover`.
pub fn run_cover(args: &CoverArgs, json: bool) -> Result<()> {
    let (mesh, cell, options) = inputs(&args.common)?;
    let plan = read_plan(&args.plan)?;
    let coverage = cover(&mesh, &plan, &cell, &options).with_context(|| format!("{} over {}", args.plan.display(), args.common.part))?;
    write_out(&args.common, &mesh, &coverage)?;
    if json {
        print_json(&serde_json::to_value(&coverage.report)?);
    } else {
        print_report(&coverage.report);
    }
    Ok(())
}

/// Runs `swath plan auto`: prints the plan (PLAN.json with `--json`), exits 3 when the share
/// cannot be reached.
pub fn run_auto(args: &AutoArgs, json: bool) -> Result<()> {
    let (mesh, cell, cover_options) = inputs(&args.common)?;
    let options = auto_options(args, &mesh, &cell)?;
    let result = auto_plan(&mesh, &cell, &cover_options, &options).with_context(|| args.common.part.clone())?;
    write_out(&args.common, &mesh, &result.coverage)?;
    let targets = result.plan.resolve()?;
    let verdict = args.gate.check(&targets, Some(&args.common.part), args.common.cell.as_deref())?;
    if json {
        let mut value = auto_json(&result, options.target_share)?;
        crate::cmd::plan_gate::annotate(&mut value, verdict.as_ref())?;
        print_json(&value);
    } else {
        print_auto(&result);
        crate::cmd::plan_gate::print_failures(verdict.as_ref());
    }
    if !result.reached {
        let r = &result.coverage.report;
        eprintln!(
            "cannot reach {:.1} % coverage: the {} chosen sweeps cover {:.2} % and all {} candidates together {:.2} %; \
             unseen {:.0} mm² not crossed by any laser plane, {:.0} mm² outside the stand-off window or fan, {:.0} mm² too steep, \
             {:.0} mm² occluded from the laser, {:.0} mm² hidden from the camera, {:.0} mm² below the density",
            100.0 * options.target_share,
            result.chosen.len(),
            100.0 * r.covered_area_share,
            result.candidates,
            100.0 * result.all_candidates_share,
            r.uncovered.not_crossed_mm2,
            r.uncovered.outside_window_mm2,
            r.uncovered.incidence_mm2,
            r.uncovered.laser_occluded_mm2,
            r.uncovered.camera_mm2,
            r.uncovered.low_density_mm2
        );
        crate::cmd::plan_gate::exit_if_failed(verdict.as_ref(), targets.len());
        std::process::exit(NOT_REACHED_EXIT);
    }
    crate::cmd::plan_gate::exit_if_failed(verdict.as_ref(), targets.len());
    Ok(())
}

fn inputs(common: &CoverCommon) -> Result<(TriMesh, CellConfig, CoverageOptions)> {
    let cell = load_cell(common.cell.as_deref())?;
    let mesh = load_scene(&common.part)?.mesh;
    let options = CoverageOptions {
        spacing_mm: common.spacing,
        min_density_per_mm2: common.min_density.unwrap_or(cell.sensor.min_density_per_mm2),
        max_gaps: common.gaps,
    };
    Ok((mesh, cell, options))
}

/// A trajectory script or PLAN.json (told apart by a first non-blank character `{`).
fn read_plan(path: &Path) -> Result<Plan> {
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let plan = if text.trim_start().starts_with('{') { Plan::from_json(&text) } else { plan_from_script(&text) };
    plan.with_context(|| path.display().to_string())
}

fn write_out(common: &CoverCommon, mesh: &TriMesh, coverage: &Coverage) -> Result<()> {
    let Some(out) = &common.out else { return Ok(()) };
    let pieces = pieces_mesh(mesh, common.spacing)?;
    let colours: Vec<[u8; 3]> =
        coverage.covered.iter().flat_map(|&c| std::iter::repeat_n(if c { [40, 180, 60] } else { [220, 40, 40] }, 3)).collect();
    swath::io::write_coloured_mesh_file(out, &pieces, &colours, &swath::io::WriteOptions::default())
        .with_context(|| format!("--out {}", out.display()))
}

fn auto_options(args: &AutoArgs, mesh: &TriMesh, cell: &CellConfig) -> Result<AutoOptions> {
    let (lo, hi) = mesh.bounds().context("the part has no vertices")?;
    let middle = Point3::new(0.5 * f64::from(lo[0] + hi[0]), 0.5 * f64::from(lo[1] + hi[1]), 0.5 * f64::from(lo[2] + hi[2]));
    let diagonal = (0..3).map(|k| f64::from(hi[k] - lo[k]).powi(2)).sum::<f64>().sqrt();
    let centre = args.center.as_deref().map(|c| parse_xyz(c, "--center")).transpose()?.unwrap_or(middle);
    let flange_from_tcp = match &args.tool_frame {
        Some(text) => iso_from_kuka(kuka(text)?),
        None => cell.flange_from_sensor,
    };
    Ok(AutoOptions {
        centre,
        radius_mm: args.radius.unwrap_or(cell.sensor.reference_mm),
        phi_deg: grid("phi", &args.phi, args.step)?,
        theta_deg: grid("theta", &args.theta, args.step)?,
        sweep_mm: args.sweep.unwrap_or(diagonal.max(1.0)),
        profile_step_mm: args.profile_step,
        target_share: args.coverage,
        max_sweeps: args.max_sweeps,
        speed_mm_s: args.speed,
        tool: Tool::new(&args.tool_name, &flange_from_tcp, args.tool_mass),
    })
}

/// `A..B` with `step` degrees: A, A + step, …, up to B (B included when it falls on the grid).
fn grid(flag: &str, text: &str, step: f64) -> Result<Vec<f64>> {
    let (a, b) = text.split_once("..").with_context(|| format!("--{flag} \"{text}\": expected A..B (degrees)"))?;
    let parse = |v: &str| v.trim().parse::<f64>().ok().filter(|v| v.is_finite());
    let (Some(a), Some(b)) = (parse(a), parse(b)) else { bail!("--{flag} \"{text}\": A and B must be finite numbers (degrees)") };
    if b < a {
        bail!("--{flag} \"{text}\": B must not be below A");
    }
    if !(step.is_finite() && step > 0.0) {
        bail!("--step {step}: must be finite and > 0 degrees");
    }
    let n = ((b - a) / step + 1e-9).floor() as usize;
    Ok((0..=n).map(|k| a + k as f64 * step).collect())
}

fn kuka(text: &str) -> Result<[f64; 6]> {
    let values: Vec<f64> = text.split(',').filter_map(|v| v.trim().parse::<f64>().ok().filter(|v| v.is_finite())).collect();
    values.try_into().map_err(|_| anyhow::anyhow!("--tool-frame \"{text}\": expected 6 finite numbers X,Y,Z,A,B,C (mm, degrees)"))
}

fn auto_json(result: &AutoResult, target: f64) -> Result<serde_json::Value> {
    let mut value = serde_json::to_value(&result.plan)?;
    value["target_share"] = target.into();
    value["reached"] = result.reached.into();
    value["covered_area_share"] = result.coverage.report.covered_area_share.into();
    value["all_candidates_share"] = result.all_candidates_share.into();
    value["candidates"] = result.candidates.into();
    value["chosen"] = serde_json::to_value(&result.chosen)?;
    value["coverage"] = serde_json::to_value(&result.coverage.report)?;
    Ok(value)
}

fn print_report(r: &CoverageReport) {
    let mut t = Table::new(&["coverage", "value"]);
    let rows = [
        ("covered share", format!("{:.4}", r.covered_area_share)),
        ("area mm²", format!("{:.1}", r.area_mm2)),
        ("covered mm²", format!("{:.1}", r.covered_area_mm2)),
        ("samples", format!("{} (spacing {} mm, mean {:.3} mm²)", r.samples, r.sample_spacing_mm, r.mean_sample_area_mm2)),
        ("min density /mm²", format!("{}", r.min_density_per_mm2)),
        ("profiles", r.profiles.to_string()),
    ];
    for (k, v) in rows {
        t.row(&[k.to_string(), v]);
    }
    t.print();
    let u = &r.uncovered;
    let mut t = Table::new(&["uncovered because", "mm²"]);
    for (k, v) in [
        ("no laser plane crosses it", u.not_crossed_mm2),
        ("outside the stand-off window or fan", u.outside_window_mm2),
        ("incidence beyond the limit", u.incidence_mm2),
        ("laser occluded by the part", u.laser_occluded_mm2),
        ("camera cannot see it", u.camera_mm2),
        ("density below the minimum", u.low_density_mm2),
    ] {
        t.row(&[k.to_string(), format!("{v:.1}")]);
    }
    t.print();
    let mut t = Table::new(&["move into target", "profiles", "length mm", "seen mm²", "only this mm²"]);
    for m in &r.moves {
        t.row(&[
            m.target.to_string(),
            m.profiles.to_string(),
            format!("{:.1}", m.length_mm),
            format!("{:.1}", m.seen_area_mm2),
            format!("{:.1}", m.sole_area_mm2),
        ]);
    }
    t.print();
    let mut t = Table::new(&["gap", "area mm²", "centre x", "y", "z", "normal x", "y", "z"]);
    for (i, g) in r.gaps.iter().enumerate() {
        let mut cells = vec![(i + 1).to_string(), format!("{:.1}", g.area_mm2)];
        cells.extend(g.centre.iter().map(|v| format!("{v:.1}")));
        cells.extend(g.normal.iter().map(|v| format!("{v:.3}")));
        t.row(&cells);
    }
    t.print();
    println!("{} gaps in all", r.gap_count);
}

fn print_auto(result: &AutoResult) {
    let mut t = Table::new(&["sweep", "φ°", "θ°", "added mm²", "share after"]);
    for (i, c) in result.chosen.iter().enumerate() {
        t.row(&[
            (i + 1).to_string(),
            format!("{}", c.phi_deg),
            format!("{}", c.theta_deg),
            format!("{:.1}", c.added_area_mm2),
            format!("{:.4}", c.share_after),
        ]);
    }
    t.print();
    println!(
        "{} of {} candidates chosen; covered share {:.4} (all candidates together {:.4}); --json prints the plan",
        result.chosen.len(),
        result.candidates,
        result.coverage.report.covered_area_share,
        result.all_candidates_share
    );
}
