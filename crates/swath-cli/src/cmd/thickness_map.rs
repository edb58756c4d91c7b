//! `swath thickness map --scene SCENE --x X0,X1 --y Y0,Y1 [--step MM] [--line MM] --out MESH`:
//! a simulated ultrasonic raster over a twin scene — a serpentine of probe poses on the top
//! face, the local thickness from the scene's mesh, one simulated A-scan per reading gauged
//! back (swath-thickness), fused with the poses and Delaunay-meshed. The mesh is written with
//! per-vertex colours (blue at the nominal thickness → red at `--tolerance` or more off it;
//! PLY `red green blue`), `--picture` draws the map from above with its colour bar (|deviation|
//! from the nominal, 0 … tolerance, on the same ramp), and the table / JSON give the figures.
//! With `--plan RASTER.json` the readings are taken at the plan's targets; adding `--broker URL
//! --robot-id R` runs the plan on the networked cell's robot and takes them where the robot
//! reports the probe (thickness_robot.rs).

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use swath::render::{render_mesh_coloured, Colouring, Ramp, View};
use swath_io::WriteOptions;
use swath_thickness::{fuse, map_colours, map_stats, serpentine, Nominal};

use crate::cmd::inputs::load_scene;
use crate::cmd::mesh::write_mesh;
use crate::cmd::thickness_probe::read_at;
use crate::cmd::thickness_robot::{run_on_robot, RobotArgs};
use crate::output::{count_bar, print_json, Table};
use crate::picture::{picture_format, write_picture};

/// Arguments of `swath thickness map`.
#[derive(Debug, clap::Args)]
pub struct MapArgs {
    /// The scene: a built-in twin scene (e.g. nde-plate) or a mesh file, mm.
    #[arg(long)]
    pub scene: String,
    /// Raster extent along x, mm: X0,X1.
    #[arg(long, value_delimiter = ',', num_args = 1..=2, allow_negative_numbers = true)]
    pub x: Vec<f64>,
    /// Raster extent along y, mm: Y0,Y1.
    #[arg(long, value_delimiter = ',', num_args = 1..=2, allow_negative_numbers = true)]
    pub y: Vec<f64>,
    /// Read at the targets of a plan instead of --x/--y's serpentine: PLAN.json as `swath plan
    /// raster --json` prints it (each target's x, y; its z axis, into the part, is the beam).
    #[arg(long, conflicts_with_all = ["x", "y"])]
    pub plan: Option<PathBuf>,
    /// Distance between readings along a line, mm.
    #[arg(long, default_value_t = 4.0, allow_hyphen_values = true)]
    pub step: f64,
    /// Distance between raster lines, mm.
    #[arg(long, default_value_t = 2.0, allow_hyphen_values = true)]
    pub line: f64,
    /// Wave speed of the material, m/s.
    #[arg(long, default_value_t = 5920.0, allow_hyphen_values = true)]
    pub velocity: f64,
    /// The expected thickness, mm (blue on the map); default: the median reading.
    #[arg(long, allow_hyphen_values = true)]
    pub nominal: Option<f64>,
    /// A reading this far or more off the nominal thickness is abnormal (red), mm.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub tolerance: f64,
    /// The meshed map to write: the surface points; .ply keeps the per-vertex colours (.stl and
    /// .obj hold the triangles only).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// A picture of the map seen from above with its colour bar (.png, .jpg).
    #[arg(long)]
    pub picture: Option<PathBuf>,
    /// The networked cell: run --plan on the robot and read where it reports the probe.
    #[command(flatten)]
    pub robot: RobotArgs,
}

/// The targets of --plan (the probe's `base_from_tcp`), if given.
fn plan_targets(args: &MapArgs) -> Result<Option<Vec<swath::plan::ResolvedTarget>>> {
    let Some(path) = &args.plan else { return Ok(None) };
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let plan = swath::plan::Plan::from_json(&text).with_context(|| format!("--plan {}", path.display()))?;
    Ok(Some(plan.resolve()?))
}

/// The serpentine over --x, --y.
fn serpentine_poses(args: &MapArgs) -> Result<Vec<swath_geom::Iso3>> {
    let (x, y) = match (args.x.as_slice(), args.y.as_slice()) {
        ([a, b], [c, d]) => ([*a, *b], [*c, *d]),
        _ => bail!("--x X0,X1 and --y Y0,Y1 (or --plan PLAN.json) are needed"),
    };
    Ok(serpentine(x, y, 0.0, args.step, args.line)?)
}

/// Runs `swath thickness map`.
pub fn run(args: &MapArgs, json: bool) -> Result<()> {
    swath_thickness::check_velocity(args.velocity).context("--velocity")?;
    Nominal::new(args.nominal.unwrap_or(1.0), args.tolerance).context("--nominal / --tolerance")?; // checked before the raster runs
    if let Some(picture) = &args.picture {
        picture_format(picture)?;
    }
    let targets = plan_targets(args)?;
    let poses = match &targets {
        Some(t) => t.iter().map(|t| t.base_from_tcp).collect(),
        None => serpentine_poses(args)?,
    };
    let scene = load_scene(&args.scene)?;
    let raycaster = scene.raycaster()?;
    let run = match (&args.robot.broker, &targets) {
        (Some(url), Some(targets)) => Some(run_on_robot(url, &args.robot, targets)?),
        (Some(_), None) => bail!("--broker runs a plan on the robot: give it with --plan RASTER.json"),
        (None, _) => None,
    };
    let bar = count_bar(poses.len() as u64, "readings", json);
    let (mut placed, mut readings) = (Vec::with_capacity(poses.len()), Vec::with_capacity(poses.len()));
    for (k, pose) in poses.iter().enumerate() {
        bar.inc(1);
        let at = match &run {
            Some(run) => match &run.fired[k] {
                Some(reported) => reported,
                None => continue, // the robot never reported the probe there: no reading
            },
            None => pose,
        };
        if let Some(r) = read_at(&raycaster, at, k, args.velocity)? {
            placed.push(r.placed);
            readings.push(r.thickness_mm);
        }
    }
    bar.finish_and_clear();
    let map = fuse(&placed, &readings).context("the raster hits the scene in fewer than 3 places")?;
    let nominal = match args.nominal {
        Some(d) => Nominal::new(d, args.tolerance)?,
        None => Nominal::median_of(&map, args.tolerance)?,
    };
    let colours = map_colours(&map, &nominal);
    let stats = map_stats(&map, &nominal);
    let mesh = swath_mesh::TriMesh {
        vertices: map.points.iter().map(|p| p.surface.map(|v| v as f32)).collect(),
        triangles: map.triangles.iter().map(|t| t.map(|i| i as u32)).collect(),
        vertex_normals: None,
    };
    let mut coloured_out = false;
    if let Some(out) = &args.out {
        if swath_io::Format::from_path(out)?.holds_attribute("red") {
            swath_io::write_coloured_mesh_file(out, &mesh, &colours, &WriteOptions::default())?;
            coloured_out = true;
        } else {
            write_mesh(out, &mesh, false, json)?;
        }
    }
    if let Some(picture) = &args.picture {
        let deviation: Vec<f32> = map.points.iter().map(|p| (p.thickness_mm - nominal.thickness_mm).abs() as f32).collect();
        let colouring = Colouring { values: Some(&deviation), label: "dev mm", range: Some([0.0, nominal.tolerance_mm as f32]) };
        let view = View { width_px: 1200, yaw_rad: 0.0, pitch_rad: std::f64::consts::FRAC_PI_2, ramp: Ramp::Rainbow };
        write_picture(picture, &render_mesh_coloured(&mesh, &colouring, &view))?;
    }
    if json {
        print_json(&serde_json::json!({
            "readings": stats.readings,
            "triangles": map.triangles.len(),
            "min_thickness_mm": stats.min_mm,
            "max_thickness_mm": stats.max_mm,
            "mean_thickness_mm": stats.mean_mm,
            "std_thickness_mm": stats.std_mm,
            "nominal_mm": nominal.thickness_mm,
            "tolerance_mm": nominal.tolerance_mm,
            "abnormal_readings": stats.abnormal,
            "points": map.points.iter().zip(&colours).map(|(p, c)| serde_json::json!({
                "surface": p.surface, "far_side": p.far_side, "thickness_mm": p.thickness_mm, "colour": c,
            })).collect::<Vec<_>>(),
            "out": args.out.as_ref().map(|p| p.display().to_string()),
            "coloured": coloured_out,
            "picture": args.picture.as_ref().map(|p| p.display().to_string()),
            "robot": run.as_ref().map(|r| r.json(&args.robot.robot_id)),
        }));
        return Ok(());
    }
    let mut t = Table::new(&["thickness map", "value"]);
    t.row(&["readings".to_string(), stats.readings.to_string()]);
    t.row(&["triangles".to_string(), map.triangles.len().to_string()]);
    t.row(&["thinnest / thickest (mm)".to_string(), format!("{:.3} / {:.3}", stats.min_mm, stats.max_mm)]);
    t.row(&["mean ± std (mm)".to_string(), format!("{:.3} ± {:.3}", stats.mean_mm, stats.std_mm)]);
    t.row(&["nominal ± tolerance (mm)".to_string(), format!("{:.3} ± {:.3}", nominal.thickness_mm, nominal.tolerance_mm)]);
    t.row(&["abnormal readings (red)".to_string(), stats.abnormal.to_string()]);
    if let Some(r) = &run {
        let missed = r.fired.iter().filter(|f| f.is_none()).count();
        t.row(&[
            format!("robot {} (RunPath)", args.robot.robot_id),
            format!("{} of {} targets fired, {missed} missed, {} states", r.fired.len() - missed, r.fired.len(), r.states),
        ]);
        t.row(&["fired off target (max)".to_string(), format!("{:.4} mm, {:.4}°", r.max_offset_mm, r.max_angle_deg)]);
    }
    if let Some(out) = &args.out {
        let what = if coloured_out { "coloured" } else { "no colours in this format" };
        t.row(&["written".to_string(), format!("{} ({what})", out.display())]);
    }
    if let Some(picture) = &args.picture {
        t.row(&["picture".to_string(), picture.display().to_string()]);
    }
    t.print();
    Ok(())
}
