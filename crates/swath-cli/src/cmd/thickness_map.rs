//! `swath thickness map --scene SCENE --x X0,X1 --y Y0,Y1 [--step MM] [--line MM] --out MESH`:
//! a simulated ultrasonic raster over a twin scene — a serpentine of probe poses on the top
//! face, the local thickness from the scene's mesh, one simulated A-scan per reading gauged
//! back (swath-thickness), fused with the poses and Delaunay-meshed.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use swath_thickness::{fuse, serpentine, simulate_ascan, thickness_mm, AScanSim, Gauge, Record};

use crate::cmd::inputs::load_scene;
use crate::cmd::mesh::write_mesh;
use crate::output::{count_bar, print_json, Table};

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
    /// Distance between readings along a line, mm.
    #[arg(long, default_value_t = 4.0, allow_hyphen_values = true)]
    pub step: f64,
    /// Distance between raster lines, mm.
    #[arg(long, default_value_t = 2.0, allow_hyphen_values = true)]
    pub line: f64,
    /// Wave speed of the material, m/s.
    #[arg(long, default_value_t = 5920.0, allow_hyphen_values = true)]
    pub velocity: f64,
    /// The meshed map to write (.ply, .stl, .obj): the surface points.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Runs `swath thickness map`.
pub fn run(args: &MapArgs, json: bool) -> Result<()> {
    swath_thickness::check_velocity(args.velocity).context("--velocity")?;
    let (x, y) = match (args.x.as_slice(), args.y.as_slice()) {
        ([a, b], [c, d]) => ([*a, *b], [*c, *d]),
        _ => bail!("--x X0,X1 and --y Y0,Y1 are needed"),
    };
    let scene = load_scene(&args.scene)?;
    let raycaster = scene.raycaster()?;
    let poses = serpentine(x, y, 0.0, args.step, args.line)?;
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
    if let Some(out) = &args.out {
        let mesh = swath_mesh::TriMesh {
            vertices: map.points.iter().map(|p| p.surface.map(|v| v as f32)).collect(),
            triangles: map.triangles.iter().map(|t| t.map(|i| i as u32)).collect(),
            vertex_normals: None,
        };
        write_mesh(out, &mesh, false, json)?;
    }
    let d: Vec<f64> = map.points.iter().map(|p| p.thickness_mm).collect();
    let (lo, hi) = d.iter().fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(*v), b.max(*v)));
    if json {
        print_json(&serde_json::json!({
            "readings": d.len(),
            "triangles": map.triangles.len(),
            "min_thickness_mm": lo,
            "max_thickness_mm": hi,
            "points": map.points.iter().map(|p| serde_json::json!({"surface": p.surface, "far_side": p.far_side, "thickness_mm": p.thickness_mm})).collect::<Vec<_>>(),
            "out": args.out.as_ref().map(|p| p.display().to_string()),
        }));
        return Ok(());
    }
    let mut t = Table::new(&["thickness map", "value"]);
    t.row(&["readings".to_string(), d.len().to_string()]);
    t.row(&["triangles".to_string(), map.triangles.len().to_string()]);
    t.row(&["thinnest / thickest (mm)".to_string(), format!("{lo:.3} / {hi:.3}")]);
    if let Some(out) = &args.out {
        t.row(&["written".to_string(), out.display().to_string()]);
    }
    t.print();
    Ok(())
}
