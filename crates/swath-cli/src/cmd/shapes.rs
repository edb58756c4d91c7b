//! `swath shapes CLOUD --model plane|cylinder|sphere [--max-shapes N] [--threshold MM] --json`:
//! RANSAC + least-squares shapes (swath-shapes), largest first, with inliers, RMS, surface
//! frame and extent. Conventions: plane `n·p + d = 0` with `n` toward the sensor (else
//! `--viewpoint`, default +z); cylinder axis through `axis_point` along unit `axis_dir`.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::Result;
use serde_json::{json, Value};
use swath_geom::Iso3;
use swath_shapes::{detect_shapes, Model, Params, Shape, ShapeOptions};

use crate::cmd::inputs::{parse_xyz, read_with_progress};
use crate::output::{count_bar, print_json, Table};

/// Arguments of `swath shapes`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Input cloud file.
    input: PathBuf,
    /// Model: plane, cylinder or sphere.
    #[arg(long)]
    model: Model,
    /// Most shapes to report.
    #[arg(long, default_value_t = 1)]
    max_shapes: usize,
    /// Largest distance of an inlier from the surface, mm.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    threshold: f64,
    /// Fewest inliers of a reported shape.
    #[arg(long, default_value_t = 100)]
    min_inliers: usize,
    /// Largest radius of a cylinder or sphere, mm.
    #[arg(long, default_value_t = 10_000.0, allow_hyphen_values = true)]
    max_radius: f64,
    /// Orient plane normals and cylinder axes toward X,Y,Z (mm) when the cloud has no sensor positions.
    #[arg(long, allow_hyphen_values = true)]
    viewpoint: Option<String>,
    /// Seed of the RANSAC sampling.
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

fn v3(v: &swath_geom::Vector3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn rows(t: &Iso3) -> Vec<[f64; 4]> {
    let m = t.to_homogeneous();
    (0..4).map(|r| [m[(r, 0)], m[(r, 1)], m[(r, 2)], m[(r, 3)]]).collect()
}

fn params_json(p: &Params) -> Value {
    match p {
        Params::Plane { normal, d } => json!({ "normal": v3(normal), "d": d }),
        Params::Cylinder { axis_point, axis_dir, radius } => {
            json!({ "axis_point": v3(axis_point), "axis_dir": v3(axis_dir), "radius": radius })
        }
        Params::Sphere { center, radius } => json!({ "center": v3(center), "radius": radius }),
    }
}

fn shape_json(s: &Shape) -> Value {
    json!({
        "model": s.params.model().name(),
        "inliers": s.inliers.len(),
        "params": params_json(&s.params),
        "rms_mm": s.rms_mm,
        "input_from_surface": rows(&s.input_from_surface),
        "extent_min": s.extent_min,
        "extent_max": s.extent_max,
    })
}

fn params_text(p: &Params) -> String {
    let f = |v: &swath_geom::Vector3| format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z);
    match p {
        Params::Plane { normal, d } => format!("n {} d {d:.3}", f(normal)),
        Params::Cylinder { axis_point, axis_dir, radius } => format!("r {radius:.3} axis {} through {}", f(axis_dir), f(axis_point)),
        Params::Sphere { center, radius } => format!("r {radius:.3} centre {}", f(center)),
    }
}

/// Runs `swath shapes`.
pub fn run(args: &Args, json_out: bool) -> Result<()> {
    let started = Instant::now();
    let viewpoint = args.viewpoint.as_deref().map(|t| parse_xyz(t, "--viewpoint")).transpose()?.map(|p| [p.x, p.y, p.z]);
    let options = ShapeOptions {
        model: args.model,
        threshold_mm: args.threshold,
        max_shapes: args.max_shapes,
        min_inliers: args.min_inliers,
        max_radius_mm: args.max_radius,
        viewpoint,
        seed: args.seed,
        ..ShapeOptions::default()
    };
    options.validate()?;
    let cloud = read_with_progress(&args.input, json_out)?.cloud;
    let bar = count_bar(0, "shapes", json_out);
    let shapes = detect_shapes(&cloud, &options)?;
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    if json_out {
        print_json(&json!({
            "input": args.input.display().to_string(),
            "points": cloud.len(),
            "shapes": shapes.iter().map(shape_json).collect::<Vec<_>>(),
            "seconds": seconds,
        }));
    } else {
        let mut t = Table::new(&["#", "model", "inliers", "rms mm", "parameters (mm)"]);
        for (k, s) in shapes.iter().enumerate() {
            t.row(&[
                k.to_string(),
                s.params.model().name().to_string(),
                s.inliers.len().to_string(),
                format!("{:.4}", s.rms_mm),
                params_text(&s.params),
            ]);
        }
        t.print();
        println!("{} shapes in {} points, {seconds:.2} s", shapes.len(), cloud.len());
    }
    Ok(())
}
