//! `swath seams CLOUD --voxel 0.5 [--all-edges] [--viewpoint X,Y,Z] [--out FILE] [--json]`: weld
//! seams (concave junctions of two surfaces) as ordered paths with tangents and both surface
//! normals; `--out` writes them as CSV (`.csv`), JSON (`.json`) or a cloud (`.ply` and the
//! other cloud formats: normals = the first surface normal, the path number as `scan_id`).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use swath_seams::{detect_seams, seams_cloud, seams_csv, seams_json, SeamOptions};

use crate::cmd::filter::write_cloud;
use crate::cmd::inputs::{parse_xyz, read_with_progress};
use crate::output::{count_bar, print_json, Table};

/// Arguments of `swath seams`.
#[derive(Debug, clap::Args)]
#[command(after_help = "--json: {\"seams\": [{\"kind\", \"points\": [[x,y,z],…], \"length_mm\", \"closed\", \"tangents\", \
\"normals\": [[n1, n2],…], \"extrapolated\": [bool per point]}], \"stats\"} (mm, the cloud's frame). \
extrapolated = not where the cloud shows the junction: bridged across a gap, or completed beyond a path's end \
from the two fitted surfaces where one was not seen. Every field: docs/seams.md.")]
pub struct Args {
    /// Input cloud file (sensor positions `sensor_x/y/z` orient the normals when present).
    input: PathBuf,
    /// Voxel size, mm: the cloud is voxelled at it and DBSCAN's eps is 2.1 × it.
    #[arg(long, default_value_t = 0.5)]
    voxel: f64,
    /// Do not voxel the cloud first (it already is, at --voxel).
    #[arg(long)]
    no_downsample: bool,
    /// Orient normals toward this point X,Y,Z (mm) when the cloud has no sensor positions
    /// (default: far above, +z).
    #[arg(long, allow_hyphen_values = true)]
    viewpoint: Option<String>,
    /// Also report convex edges (rims, outer corners).
    #[arg(long)]
    all_edges: bool,
    /// Surface-variation threshold of edge candidates (default 0.01).
    #[arg(long)]
    threshold: Option<f32>,
    /// Neighbours of the per-point eigenvalues (default 20).
    #[arg(long)]
    k: Option<usize>,
    /// Spacing of the resampled path points, mm (default 2 × voxel, at least 0.5).
    #[arg(long)]
    step: Option<f64>,
    /// Write the paths: .csv, .json, or a cloud format (.ply, .pcd, …).
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Runs `swath seams`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    let started = Instant::now();
    let mut options = SeamOptions::for_voxel(args.voxel);
    options.downsample = !args.no_downsample;
    options.all_edges = args.all_edges;
    options.viewpoint = args.viewpoint.as_deref().map(|t| parse_xyz(t, "--viewpoint")).transpose()?.map(|p| p.coords.into());
    if let Some(t) = args.threshold {
        options.variation_threshold = t;
    }
    if let Some(k) = args.k {
        options.k = k;
    }
    if let Some(step) = args.step {
        options.step_mm = step;
    }
    options.validate()?;
    let cloud = read_with_progress(&args.input, json)?.cloud;
    let read_s = started.elapsed().as_secs_f64();
    let bar = count_bar(0, "seams", json);
    bar.set_message("surface variation, DBSCAN, surface fits");
    let seams = detect_seams(&cloud, &options).with_context(|| format!("seams of {}", args.input.display()));
    bar.finish_and_clear();
    let seams = seams?;
    let value = seams_json(&seams, args.all_edges);
    if let Some(out) = &args.out {
        match out.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
            Some("csv") => std::fs::write(out, seams_csv(&seams)).with_context(|| format!("writing {}", out.display()))?,
            Some("json") => {
                std::fs::write(out, serde_json::to_string_pretty(&value)?).with_context(|| format!("writing {}", out.display()))?
            }
            _ => write_cloud(out, &seams_cloud(&seams), false, json)?,
        }
    }
    let seconds = started.elapsed().as_secs_f64();
    if json {
        let mut value = value;
        value["input"] = args.input.display().to_string().into();
        value["read_s"] = read_s.into();
        value["seconds"] = seconds.into();
        print_json(&value);
    } else {
        let mut t = Table::new(&["path", "kind", "length mm", "points", "closed", "extrapolated"]);
        for (i, s) in seams.seams.iter().chain(&seams.edges).enumerate() {
            let kind = if s.kind == swath_seams::EdgeKind::Concave { "seam" } else { "edge" };
            let bridged = s.points.iter().filter(|p| p.extrapolated).count();
            t.row(&[
                i.to_string(),
                kind.to_string(),
                format!("{:.1}", s.length_mm),
                s.points.len().to_string(),
                s.closed.to_string(),
                bridged.to_string(),
            ]);
        }
        t.print();
        let st = seams.stats;
        println!(
            "{} points voxelled, {} edge candidates, {} clusters, {} junctions fitted ({} concave); {seconds:.2} s (read {read_s:.2})",
            st.points, st.candidates, st.clusters, st.junctions, st.concave_junctions
        );
    }
    Ok(())
}
