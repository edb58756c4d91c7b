//! `swath measure part CLOUD --threshold MM [--cell MM] [--all]`: parts on a conveyor (any
//! cloud whose z is height above the surface they lie on): centre, clockwise border
//! distances, border height (swath-measure).

use std::path::PathBuf;

use anyhow::{Context, Result};
use swath_measure::{measure_parts, MeasureOptions, PartMeasurement};

use crate::cmd::inputs::read_with_progress;
use crate::output::{print_json, Table};

/// The measurement commands.
#[derive(Debug, clap::Subcommand)]
pub enum MeasureCommand {
    /// Parts above a height threshold: centre, clockwise border distances, border height.
    Part(PartArgs),
    /// A SICK LMS400 recording's encoder scale (mm per tick) from the hexagonal prism's
    /// footprint, which must be a regular hexagon.
    #[command(name = "lms400-scale")]
    Lms400Scale(crate::cmd::measure_lms400::ScaleArgs),
}

/// Arguments of `swath measure part`.
#[derive(Debug, clap::Args)]
pub struct PartArgs {
    /// The cloud (z = height above the belt), any supported format.
    pub input: PathBuf,
    /// Height threshold that isolates the parts, mm.
    #[arg(long, default_value_t = 9.0, allow_hyphen_values = true)]
    pub threshold: f64,
    /// Height-map cell, mm (default: the input's own spacing).
    #[arg(long, allow_hyphen_values = true)]
    pub cell: Option<f64>,
    /// Report every part (`{"parts": […]}`), not only the largest.
    #[arg(long)]
    pub all: bool,
    /// Parts with fewer height-map cells are noise.
    #[arg(long, default_value_t = 16)]
    pub min_cells: usize,
    /// Fit the support plane (RANSAC + least squares) and measure the board and the objects
    /// on it above it (e.g. a tilted scanner's cloud in its own frame, `swath build --lms400`).
    /// Also chosen without the flag when fewer than a quarter of the points lie within the
    /// threshold of z = 0 (z is then not height above the belt).
    #[arg(long)]
    pub fit_plane: bool,
    /// With a fitted plane: largest distance of a plane inlier, and of a board point below the
    /// plane, mm (a few times the sensor's range noise).
    #[arg(long, default_value_t = 20.0)]
    pub plane_inlier: f64,
    /// With a fitted plane: heights are the median over (2·N+1)² grid neighbours (0: raw).
    #[arg(long, default_value_t = 2)]
    pub median: usize,
}

/// Runs a measurement command.
pub fn run(command: &MeasureCommand, json: bool) -> Result<()> {
    match command {
        MeasureCommand::Part(args) => part(args, json),
        MeasureCommand::Lms400Scale(args) => crate::cmd::measure_lms400::scale(args, json),
    }
}

fn part(args: &PartArgs, json: bool) -> Result<()> {
    let cloud = read_with_progress(&args.input, json)?.cloud;
    if args.fit_plane || !z_is_height(&cloud.positions, args.threshold) {
        return crate::cmd::measure_lms400::scene(args, &cloud, json);
    }
    let options =
        MeasureOptions { threshold_mm: args.threshold, cell_mm: args.cell, min_cells: args.min_cells, ..MeasureOptions::default() };
    let mut parts = measure_parts(&cloud.positions, &options).with_context(|| args.input.display().to_string())?;
    if !args.all {
        parts.truncate(1);
    }
    if json {
        let list: Vec<serde_json::Value> = parts.iter().map(part_json).collect();
        if args.all {
            print_json(&serde_json::json!({ "parts": list }));
        } else if let Some(one) = list.first() {
            print_json(one);
        }
        return Ok(());
    }
    let mut t = Table::new(&[
        "part",
        "centre x (mm)",
        "centre y (mm)",
        "min dist (mm)",
        "max dist (mm)",
        "border height (mm)",
        "border points",
        "area (mm²)",
    ]);
    for (k, p) in parts.iter().enumerate() {
        t.row(&[
            (k + 1).to_string(),
            format!("{:.3}", p.center[0]),
            format!("{:.3}", p.center[1]),
            format!("{:.3}", p.min_distance_mm),
            format!("{:.3}", p.max_distance_mm),
            format!("{:.3}", p.border_height_mm),
            p.border.len().to_string(),
            format!("{:.1}", p.area_mm2),
        ]);
    }
    t.print();
    Ok(())
}

/// Whether z looks like height above a belt at z = 0: at least a quarter of the finite points
/// within max(threshold, 5 mm) of it.
fn z_is_height(positions: &[[f32; 3]], threshold: f64) -> bool {
    let band = threshold.abs().max(5.0) as f32;
    let finite = positions.iter().filter(|p| p.iter().all(|v| v.is_finite()));
    let (near, all) = finite.fold((0_usize, 0_usize), |(n, a), p| (n + usize::from(p[2].abs() <= band), a + 1));
    all == 0 || 4 * near >= all
}

/// One part as the interface's JSON object.
pub fn part_json(p: &PartMeasurement) -> serde_json::Value {
    serde_json::json!({
        "center": p.center,
        "border_distances_mm": p.border_distances_mm,
        "min_distance_mm": p.min_distance_mm,
        "max_distance_mm": p.max_distance_mm,
        "border_height_mm": p.border_height_mm,
        "border": p.border,
        "area_mm2": p.area_mm2,
        "cells": p.cells,
        "top_height_mm": p.top_height_mm,
    })
}
