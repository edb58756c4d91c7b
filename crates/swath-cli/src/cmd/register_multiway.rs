//! `swath register multiway S0 … SN --voxel 0.5 [--out DIR] --json`: multiway registration of
//! N scans (swath-register's [`multiway`]). `"poses"` holds one 4×4 per input (nested rows, mm)
//! mapping input i into the frame of input 0 (the first is the identity); `--out DIR` writes
//! every input aligned (full resolution, every attribute) as `aligned_<i>.ply` and their merge
//! as `merged.ply`. `"inputs"` holds per input what the registration could not measure
//! (`"unmeasured"`: translations along / rotations about unit axes in the frame of input 0, e.g.
//! a sweep of one plane) and `"sigma_mm"` / `"sigma_deg"` over the rest. A scan that cannot be
//! registered is an error with the failed pairs' figures.
//! `--voxel 0` takes the scans as given (already voxelled); the JSON's `"voxel_mm"` (null then)
//! and the table's last line say which was done.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use nalgebra::Isometry3;
use swath_cloud::PointCloud;
use swath_register::{multiway, transformed, MultiwayOptions};

use crate::cmd::filter::write_cloud;
use crate::cmd::inputs::{read_cloud, require_sensor_positions, SWEEPS_WITH_SENSOR};
use crate::output::{count_bar, print_json, Table};

/// Arguments of `swath register multiway`.
#[derive(Debug, clap::Args)]
pub struct MultiwayArgs {
    /// The scans (at least two; each with sensor_x/y/z), roughly in one frame already.
    #[arg(required = true, num_args = 2..)]
    scans: Vec<PathBuf>,
    /// Voxel edge of the downsampling before registration, mm; 0 takes the scans as given
    /// (already voxelled, e.g. by `swath filter voxel`).
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true, value_parser = voxel_mm)]
    voxel: f64,
    /// Largest correspondence distance of the pairwise ICP, mm.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    max_dist: f64,
    /// Skip the refinement pass (a second ICP of every pair from the optimised poses).
    #[arg(long)]
    no_refine: bool,
    /// Folder for `aligned_<i>.ply` (each input in the frame of input 0) and `merged.ply`.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Runs `swath register multiway`.
pub fn run_multiway(args: &MultiwayArgs, json: bool) -> Result<()> {
    let started = Instant::now();
    let defaults = MultiwayOptions::default();
    let options = MultiwayOptions {
        voxel_mm: args.voxel,
        downsample: args.voxel > 0.0,
        coarse: swath_register::IcpOptions { max_correspondence_mm: args.max_dist, ..defaults.coarse },
        fine: swath_register::IcpOptions { max_correspondence_mm: args.max_dist, ..defaults.fine },
        refine: !args.no_refine,
        ..defaults
    };
    let mut scans: Vec<PointCloud> = Vec::with_capacity(args.scans.len());
    for path in &args.scans {
        let needs = format!("multiway registration turns each scan's normals toward its sensor positions: {SWEEPS_WITH_SENSOR}");
        let cloud = read_cloud(path, json, &needs)?;
        require_sensor_positions(path, &cloud, &needs)?;
        scans.push(cloud);
    }
    let read_s = started.elapsed().as_secs_f64();
    let bar = count_bar(1, "registering (voxel, normals, pairwise ICP, pose graph, refinement)", json);
    let result = multiway(&scans, &options);
    bar.finish_and_clear();
    let result = result.context("multiway registration failed")?;
    let register_s = started.elapsed().as_secs_f64() - read_s;
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        let mut merged = PointCloud::default();
        for (i, (scan, pose)) in scans.iter().zip(&result.reference_from_scan).enumerate() {
            let aligned = transformed(scan, pose);
            write_cloud(&dir.join(format!("aligned_{i}.ply")), &aligned, false, json)?;
            merged.append(&aligned);
        }
        write_cloud(&dir.join("merged.ply"), &merged, false, json)?;
    }
    let seconds = started.elapsed().as_secs_f64();
    if json {
        let edges: Vec<serde_json::Value> = result
            .edges
            .iter()
            .map(|e| {
                serde_json::json!({
                    "source": e.source, "target": e.target, "kind": format!("{:?}", e.kind).to_lowercase(),
                    "overlap_share": e.overlap_share, "rms_mm": finite(e.rms_mm), "inlier_share": finite(e.inlier_share),
                    "weight": e.weight, "pruned": e.pruned, "failure": e.failure,
                })
            })
            .collect();
        print_json(&serde_json::json!({
            "poses": result.reference_from_scan.iter().map(matrix_rows).collect::<Vec<_>>(),
            "edges": edges,
            "rms_before_mm": finite(result.rms_before_mm),
            "rms_after_mm": finite(result.rms_after_mm),
            "voxel_mm": options.downsample.then_some(args.voxel),
            "voxelled_points": result.voxelled_points,
            "inputs": result.precision.iter().map(precision_json).collect::<Vec<_>>(),
            "read_seconds": read_s,
            "register_seconds": register_s,
            "seconds": seconds,
        }));
    } else {
        let mut table = Table::new(&["edge", "kind", "overlap", "rms mm", "inliers", "weight", "pruned"]);
        for e in &result.edges {
            table.row(&[
                format!("{} → {}", e.source, e.target),
                format!("{:?}", e.kind).to_lowercase(),
                format!("{:.1} %", 100.0 * e.overlap_share),
                format!("{:.4}", e.rms_mm),
                format!("{:.1} %", 100.0 * e.inlier_share),
                format!("{:.3}", e.weight),
                if e.pruned { "yes".into() } else { e.failure.as_deref().map_or("no".into(), |f| format!("failed: {f}")) },
            ]);
        }
        table.print();
        let mut scans_table = Table::new(&["scan", "σ mm", "σ °", "unmeasured (reference frame)"]);
        for (i, p) in result.precision.iter().enumerate() {
            let unmeasured: Vec<String> = p.unmeasured.iter().map(ToString::to_string).collect();
            let unmeasured = if unmeasured.is_empty() { "none".to_string() } else { unmeasured.join(", ") };
            scans_table.row(&[i.to_string(), format!("{:.5}", p.sigma_mm), format!("{:.5}", p.sigma_deg), unmeasured]);
        }
        scans_table.print();
        if options.downsample {
            println!("each scan voxelled at {} mm before registering (--voxel 0 takes them as given)", args.voxel);
        } else {
            println!("scans taken as given (--voxel 0), not voxelled again");
        }
        println!(
            "{} scans: scan-to-scan RMS {:.4} → {:.4} mm; {:.2} s ({:.2} s reading, {:.2} s registering)",
            scans.len(),
            result.rms_before_mm,
            result.rms_after_mm,
            seconds,
            read_s,
            register_s
        );
    }
    Ok(())
}

/// One input's precision: `"unmeasured"` directions (`"kind"`, unit `"axis"` in the frame of
/// input 0; the scan keeps its input pose along them), `"sigma_mm"` / `"sigma_deg"` over the rest.
fn precision_json(p: &swath_register::ScanPrecision) -> serde_json::Value {
    let unmeasured: Vec<serde_json::Value> = p
        .unmeasured
        .iter()
        .map(|d| {
            let kind = match d.kind {
                swath_register::DirectionKind::Translation => "translation",
                swath_register::DirectionKind::Rotation => "rotation",
            };
            serde_json::json!({ "kind": kind, "axis": [d.axis.x, d.axis.y, d.axis.z] })
        })
        .collect();
    serde_json::json!({
        "unmeasured": unmeasured, "sigma_mm": finite(p.sigma_mm), "sigma_deg": finite(p.sigma_deg),
        "centroid_mm": [p.centroid.x, p.centroid.y, p.centroid.z],
    })
}

/// `--voxel`: a finite voxel edge ≥ 0 mm (0: no downsampling).
fn voxel_mm(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        Ok(_) => Err("must be a finite number of mm ≥ 0 (0 takes the scans as given)".into()),
        Err(e) => Err(format!("{e}: expected a number of mm ≥ 0 (0 takes the scans as given)")),
    }
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// A pose as nested rows of its 4×4 matrix.
fn matrix_rows(pose: &Isometry3<f64>) -> Vec<Vec<f64>> {
    let m = pose.to_homogeneous();
    (0..4).map(|r| (0..4).map(|c| m[(r, c)]).collect()).collect()
}
