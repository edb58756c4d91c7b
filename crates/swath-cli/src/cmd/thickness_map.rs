//! `swath thickness map --scene SCENE --x X0,X1 --y Y0,Y1 [--step MM] [--line MM] --out MESH`:
//! a simulated ultrasonic raster over a twin scene — a serpentine of probe poses on the top
//! face, the local thickness from the scene's mesh, one simulated A-scan per reading gauged
//! back (swath-thickness), fused with the poses and Delaunay-meshed. The mesh is written with
//! per-vertex colours (blue at the nominal thickness → red at `--tolerance` or more off it;
//! PLY `red green blue`), `--picture` draws the map from above with its colour bar (|deviation|
//! from the nominal, 0 … tolerance, on the same ramp), and the table / JSON give the figures.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use swath::render::{render_mesh_coloured, Colouring, Ramp, View};
use swath_io::WriteOptions;
use swath_thickness::{fuse, map_colours, map_stats, serpentine, simulate_ascan, thickness_mm, AScanSim, Gauge, Nominal, Record};

use crate::cmd::inputs::load_scene;
use crate::cmd::mesh::write_mesh;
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
}

/// The probe poses: the targets of --plan, or the serpentine over --x, --y.
fn probe_poses(args: &MapArgs) -> Result<Vec<swath_geom::Iso3>> {
    if let Some(path) = &args.plan {
        let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        let plan = swath::plan::Plan::from_json(&text).with_context(|| format!("--plan {}", path.display()))?;
        return Ok(plan.resolve()?.into_iter().map(|t| t.base_from_tcp).collect());
    }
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
    let poses = probe_poses(args)?;
    let scene = load_scene(&args.scene)?;
    let raycaster = scene.raycaster()?;
    let gauge = Gauge::default();
    let bar = count_bar(poses.len() as u64, "readings", json);
    let (mut placed, mut readings) = (Vec::with_capacity(poses.len()), Vec::with_capacity(poses.len()));
    for (k, pose) in poses.iter().enumerate() {
        bar.inc(1);
        let p = pose.translation.vector;
        let from = [p.x, p.y, 1e4];
        let Some(top) = raycaster.cast(from, [0.0, 0.0, -1.0], 2e4) else { continue };
        let z_top = from[2] - top.distance_mm;
        let Some(back) = raycaster.cast([p.x, p.y, z_top - 1e-3], [0.0, 0.0, -1.0], 2e4) else { continue };
        let sim = AScanSim {
            thickness_mm: back.distance_mm + 1e-3,
            velocity_m_s: args.velocity,
            shots: 4,
            seed: k as u64,
            ..AScanSim::default()
        };
        let sim = AScanSim { duration_us: (3.5 * sim.round_trip_us() + 3.0).max(10.0), ..sim };
        let (t, trace) = simulate_ascan(&sim)?;
        let record = Record::new(&t, vec![format!("reading {}", k + 1)], vec![trace])?;
        let reading = gauge.read(&record, 0)?;
        placed.push(swath_geom::Iso3::translation(p.x, p.y, z_top) * pose.rotation);
        readings.push(thickness_mm(reading.delay_us, args.velocity));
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
