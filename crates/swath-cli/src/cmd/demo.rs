//! `swath demo`: the steel-node job of the first published system on the digital twin —
//! six sweeps → organised clouds → files → a summary with accuracy against ground truth.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use swath::pipeline::{run_sweep, PreparedScene, ScanJob, SweepResult};
use swath_cell::CellConfig;
use swath_cloud::PointCloud;
use swath_io::WriteOptions;
use swath_twin::distance::{stats, DistanceStats};

use crate::cmd::inputs::{load_scene, parse_xyz};
use crate::output::{count_bar, print_json, Table};

/// Arguments of `swath demo`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Folder for the outputs (created if missing).
    #[arg(long, default_value = "swath-out")]
    out: PathBuf,
    /// A built-in scene name, or a mesh file (.stl/.ply/.obj) in robot-base coordinates, mm.
    #[arg(long, default_value = "steel-node")]
    scene: String,
    /// Centre the sweeps look at, "X,Y,Z" in mm, base frame (default: the scene's scan centre).
    #[arg(long, allow_hyphen_values = true)]
    center: Option<String>,
    /// Cell configuration (TOML); default: the built-in simulated cell.
    #[arg(long)]
    cell: Option<PathBuf>,
    /// Seed of all simulated noise.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Profile spacing along each sweep, mm (0.1 gives 1500 profiles per 150 mm sweep).
    #[arg(long, default_value_t = 0.1)]
    spacing_mm: f64,
    /// Samples per profile (the LJ-X8400 class has 3200).
    #[arg(long, default_value_t = 3200)]
    samples: usize,
}

/// Runs `swath demo`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    let started = Instant::now();
    std::fs::create_dir_all(&args.out).with_context(|| format!("cannot create {}", args.out.display()))?;
    let cell = match &args.cell {
        Some(path) => CellConfig::load(path)?,
        None => CellConfig::default(),
    };
    let scene = load_scene(&args.scene)?;
    let center = args.center.as_deref().map(|c| parse_xyz(c, "--center")).transpose()?;
    let mut job = ScanJob::steel_node(scene, center, &cell, args.seed)?;
    job.sweep.profile_spacing_mm = args.spacing_mm;
    job.profiler.samples = args.samples;

    let t = Instant::now();
    swath_io::write_mesh_file(&args.out.join("scene.stl"), &job.scene.mesh, &WriteOptions::default())?;
    let prepared = PreparedScene::new(&job.scene)?;
    let scene_seconds = t.elapsed().as_secs_f64();

    let results = run_sweeps(&job, &prepared, &args.out, json)?;
    let t = Instant::now();
    let merged = merge_sweeps(&results);
    write_cloud(&args.out.join("cloud.ply"), &merged)?;
    let picture = crate::picture::draw(&merged, crate::picture::ColourBy::Height, &swath::render::View::default())?;
    crate::picture::write_picture(&args.out.join("cloud.png"), &picture)?;
    let merge_seconds = t.elapsed().as_secs_f64();

    let summary = summarise(args, &job, &results, &merged, scene_seconds, merge_seconds, started.elapsed().as_secs_f64());
    std::fs::write(args.out.join("summary.json"), serde_json::to_string_pretty(&summary)?).context("writing summary.json")?;
    if json {
        print_json(&summary);
    } else {
        print_summary(&results, &summary);
    }
    Ok(())
}

fn run_sweeps(job: &ScanJob, prepared: &PreparedScene, out: &Path, json: bool) -> Result<Vec<SweepResult>> {
    let bar = count_bar(job.paths.len() as u64, "sweeps", json);
    let mut results = Vec::with_capacity(job.paths.len());
    for index in 0..job.paths.len() {
        bar.set_message(format!("sweep {}/{}", index + 1, job.paths.len()));
        let result = run_sweep(job, prepared, index).with_context(|| format!("sweep {index}"))?;
        write_cloud(&out.join(format!("sweep_{index}.ply")), &result.cloud.compacted())?;
        results.push(result);
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(results)
}

fn write_cloud(path: &Path, cloud: &PointCloud) -> Result<()> {
    swath_io::write_cloud_file(path, cloud, &WriteOptions::default()).with_context(|| format!("writing {}", path.display()))
}

/// All sweeps' valid points in one unorganised cloud (scan id tells them apart).
fn merge_sweeps(results: &[SweepResult]) -> PointCloud {
    let mut merged = PointCloud::default();
    for r in results {
        merged.append(&r.cloud.compacted());
    }
    merged
}

fn accuracy_json(a: &DistanceStats) -> serde_json::Value {
    serde_json::json!({ "points": a.count, "mean_mm": a.mean_mm, "rms_mm": a.rms_mm, "p99_mm": a.p99_mm, "max_mm": a.max_mm })
}

fn summarise(
    args: &Args,
    job: &ScanJob,
    results: &[SweepResult],
    merged: &PointCloud,
    scene_s: f64,
    merge_s: f64,
    total_s: f64,
) -> serde_json::Value {
    let all: Vec<f32> = results.iter().flat_map(|r| r.distances_mm.iter().copied()).collect();
    let overall = stats(&all);
    let sweeps: Vec<serde_json::Value> = results
        .iter()
        .map(|r| {
            serde_json::json!({
                "index": r.index,
                "profiles": r.report.profiles,
                "unposed_profiles": r.report.unposed.len(),
                "pose_samples": r.pose_samples,
                "points": r.cloud.len(),
                "valid_points": r.report.points_valid,
                "accuracy": accuracy_json(&r.accuracy),
                "seconds": r.seconds,
                "file": format!("sweep_{}.ply", r.index),
            })
        })
        .collect();
    let sum = |f: fn(&SweepResult) -> f64| results.iter().map(f).sum::<f64>();
    serde_json::json!({
        "job": "steel-node",
        "scene": job.scene.name,
        "center_mm": [job.center_in_base.x, job.center_in_base.y, job.center_in_base.z],
        "out": args.out.display().to_string(),
        "seed": args.seed,
        "profiler": job.profiler.name,
        "samples_per_profile": job.profiler.samples,
        "profile_spacing_mm": job.sweep.profile_spacing_mm,
        "speed_mm_s": job.sweep.speed_mm_s,
        "pose_rate_hz": job.sweep.robot.rate_hz,
        "time_offset_ms": job.acquire.time_offset_nanos as f64 * 1e-6,
        "flange_from_sensor": swath_geom::matrix_rows(&job.acquire.flange_from_sensor),
        "sweeps": sweeps,
        "points": results.iter().map(|r| r.cloud.len()).sum::<usize>(),
        "valid_points": merged.len(),
        "accuracy": accuracy_json(&overall),
        "seconds": {
            "scene": scene_s,
            "simulate": sum(|r| r.seconds.simulate),
            "acquire": sum(|r| r.seconds.acquire),
            "accuracy": sum(|r| r.seconds.accuracy),
            "merge_and_write": merge_s,
            "total": total_s,
        },
        "files": ["scene.stl", "cloud.ply", "cloud.png", "summary.json"],
    })
}

fn print_summary(results: &[SweepResult], summary: &serde_json::Value) {
    let mut t = Table::new(&["sweep", "profiles", "valid points", "unposed", "mean mm", "RMS mm", "P99 mm", "sim s", "acq s"]);
    for r in results {
        t.row(&[
            r.index.to_string(),
            r.report.profiles.to_string(),
            r.report.points_valid.to_string(),
            r.report.unposed.len().to_string(),
            format!("{:.4}", r.accuracy.mean_mm),
            format!("{:.4}", r.accuracy.rms_mm),
            format!("{:.4}", r.accuracy.p99_mm),
            format!("{:.2}", r.seconds.simulate),
            format!("{:.2}", r.seconds.acquire),
        ]);
    }
    let a = &summary["accuracy"];
    let f = |v: &serde_json::Value| format!("{:.4}", v.as_f64().unwrap_or(f64::NAN));
    t.row(&[
        "all".to_string(),
        String::new(),
        summary["valid_points"].to_string(),
        String::new(),
        f(&a["mean_mm"]),
        f(&a["rms_mm"]),
        f(&a["p99_mm"]),
        String::new(),
        String::new(),
    ]);
    t.print();
    let s = &summary["seconds"];
    crate::output::emit(&format!(
        "\n{} points from {} sweeps in {:.1} s (simulate {:.1} s, acquire {:.1} s, accuracy {:.1} s, write {:.1} s) → {}\n",
        summary["valid_points"],
        results.len(),
        s["total"].as_f64().unwrap_or(0.0),
        s["simulate"].as_f64().unwrap_or(0.0),
        s["acquire"].as_f64().unwrap_or(0.0),
        s["accuracy"].as_f64().unwrap_or(0.0),
        s["merge_and_write"].as_f64().unwrap_or(0.0),
        summary["out"].as_str().unwrap_or(""),
    ));
}
