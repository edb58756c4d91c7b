//! `swath obstacles CLOUD --stiffener-spacing MM --stiffener-height MM --json [--xml OUT.xml]`:
//! obstacles in a double hull from a 360° LiDAR cloud (swath-obstacles): the block frame
//! (origin at a corner, axes along the walls), stiffeners found and excluded, boxes in the
//! block frame, largest first.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use serde_json::json;
use swath_obstacles::{detect_obstacles, xml::to_xml, ObstacleOptions};

use crate::cmd::inputs::read_with_progress;
use crate::output::{count_bar, print_json, Table};

/// Arguments of `swath obstacles`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Input cloud file (a 360° LiDAR scan of the space).
    input: PathBuf,
    /// Hint: spacing of the longitudinal stiffeners, mm.
    #[arg(long, allow_hyphen_values = true)]
    stiffener_spacing: f64,
    /// Hint: height of a stiffener, mm.
    #[arg(long, allow_hyphen_values = true)]
    stiffener_height: f64,
    /// Inlier band of the floor, ceiling and wall planes, mm (≈ 3 σ of the range noise).
    #[arg(long, default_value_t = 30.0, allow_hyphen_values = true)]
    plane_threshold: f64,
    /// Voxel edge of the connected components, mm.
    #[arg(long, default_value_t = 50.0, allow_hyphen_values = true)]
    voxel: f64,
    /// Fewest points of a reported obstacle.
    #[arg(long, default_value_t = 50)]
    min_points: usize,
    /// Also write the obstacles as XML here.
    #[arg(long)]
    xml: Option<PathBuf>,
}

/// Runs `swath obstacles`.
pub fn run(args: &Args, json_out: bool) -> Result<()> {
    let started = Instant::now();
    let options = ObstacleOptions {
        stiffener_spacing_mm: args.stiffener_spacing,
        stiffener_height_mm: args.stiffener_height,
        plane_threshold_mm: args.plane_threshold,
        voxel_mm: args.voxel,
        min_points: args.min_points,
        ..ObstacleOptions::default()
    };
    let cloud = read_with_progress(&args.input, json_out)?.cloud;
    let bar = count_bar(0, "obstacles", json_out);
    let report = detect_obstacles(&cloud, &options)?;
    bar.finish_and_clear();
    if let Some(path) = &args.xml {
        std::fs::write(path, to_xml(&report)).with_context(|| format!("writing {}", path.display()))?;
    }
    let seconds = started.elapsed().as_secs_f64();
    let m = report.block_from_input.to_homogeneous();
    let block_from_input: Vec<[f64; 4]> = (0..4).map(|r| [m[(r, 0)], m[(r, 1)], m[(r, 2)], m[(r, 3)]]).collect();
    if json_out {
        print_json(&json!({
            "input": args.input.display().to_string(),
            "points": report.finite_points,
            "block_from_input": block_from_input,
            "ceiling_z_mm": report.ceiling_z_mm,
            "stiffeners": report.stiffeners,
            "obstacles": report.obstacles,
            "dropped_components": report.dropped,
            "xml": args.xml.as_ref().map(|p| p.display().to_string()),
            "seconds": seconds,
        }));
    } else {
        let mut t = Table::new(&["#", "min (block, mm)", "max (block, mm)", "points"]);
        let f = |v: &[f64; 3]| format!("{:.0} {:.0} {:.0}", v[0], v[1], v[2]);
        for (k, o) in report.obstacles.iter().enumerate() {
            t.row(&[k.to_string(), f(&o.min), f(&o.max), o.points.to_string()]);
        }
        t.print();
        println!(
            "{} obstacles, {} stiffeners excluded, {} small components dropped; {} points, {seconds:.2} s",
            report.obstacles.len(),
            report.stiffeners.len(),
            report.dropped,
            report.finite_points
        );
    }
    Ok(())
}
