//! `swath mesh tsdf IN.ply [more…] --out MESH.ply|.stl`: every input fused along its sensor rays
//! into one surface (swath-reconstruct's TSDF), with a summary table or `--json`.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use swath_cloud::PointCloud;
use swath_reconstruct::{fuse_tsdf, TsdfMesh, TsdfOptions};

use crate::cmd::demo::peak_memory_mb;
use crate::cmd::inputs::{expand_files, parse_xyz, read_cloud, require_sensor_positions, SWEEPS_WITH_SENSOR};
use crate::cmd::mesh::write_mesh;
use crate::output::{count_bar, print_json, Table};

/// Arguments of `swath mesh tsdf`.
#[derive(Debug, clap::Args)]
pub struct TsdfArgs {
    /// The clouds (files or globs), one frame, each with sensor positions (sensor_x/y/z) unless
    /// `--viewpoint` is given: sweeps as built, or voxelled.
    #[arg(required = true)]
    inputs: Vec<String>,
    /// The mesh to write: .ply (binary, shared vertex indices), .stl or .obj.
    #[arg(long)]
    out: PathBuf,
    /// Distance between the volume's samples, mm.
    #[arg(long, default_value_t = TsdfOptions::default().voxel_mm, allow_hyphen_values = true)]
    voxel: f32,
    /// Truncation distance along each ray, mm (> the voxel; default 3 × the voxel).
    #[arg(long, allow_hyphen_values = true)]
    truncation: Option<f32>,
    /// Ray origin for clouds without sensor positions, "X,Y,Z" mm (same frame).
    #[arg(long, allow_hyphen_values = true)]
    viewpoint: Option<String>,
    /// Disconnected pieces with fewer triangles are dropped.
    #[arg(long, default_value_t = TsdfOptions::default().min_fragment_triangles)]
    min_fragment: usize,
    /// Write ASCII instead of binary (PLY, STL).
    #[arg(long)]
    ascii: bool,
}

/// Runs `swath mesh tsdf`.
pub fn run(args: &TsdfArgs, json: bool) -> Result<()> {
    let started = Instant::now();
    let files = expand_files(&args.inputs)?;
    let viewpoint = match &args.viewpoint {
        Some(text) => Some(parse_xyz(text, "--viewpoint")?.coords.map(|x| x as f32).into()),
        None => None,
    };
    let options = TsdfOptions {
        voxel_mm: args.voxel,
        truncation_mm: args.truncation,
        min_fragment_triangles: args.min_fragment,
        viewpoint,
        ..TsdfOptions::default()
    };
    let mut clouds: Vec<PointCloud> = Vec::with_capacity(files.len());
    for file in &files {
        let cloud = read_cloud(file, json, &format!("TSDF fusion needs point clouds with sensor positions: {SWEEPS_WITH_SENSOR}"))?;
        if viewpoint.is_none() {
            let needs =
                format!("TSDF fusion casts each point's ray from its sensor position: {SWEEPS_WITH_SENSOR}; or give --viewpoint X,Y,Z");
            require_sensor_positions(file, &cloud, &needs)?;
        }
        clouds.push(cloud);
    }
    let refs: Vec<&PointCloud> = clouds.iter().collect();
    let bar = count_bar(files.len() as u64 + 1, "fusing", json);
    let fused = fuse_tsdf(&refs, &options, &mut |done, _| bar.set_position(done as u64)).map_err(|e| match e {
        swath_reconstruct::Error::NoSensorPositions { cloud } => {
            anyhow::anyhow!("{}: {e}", files[cloud].display())
        }
        e => anyhow::Error::new(e),
    });
    bar.finish_and_clear();
    let fused = fused.context("fusing the inputs (TSDF)")?;
    drop(clouds);
    write_mesh(&args.out, &fused.mesh, args.ascii, json)?;
    report(args, &files, &options, &fused, started.elapsed().as_secs_f64(), json);
    Ok(())
}

fn report(args: &TsdfArgs, files: &[PathBuf], options: &TsdfOptions, m: &TsdfMesh, seconds: f64, json: bool) {
    let peak = peak_memory_mb();
    if json {
        print_json(&serde_json::json!({
            "out": args.out.display().to_string(),
            "inputs": files.iter().map(|f| f.display().to_string()).collect::<Vec<_>>(),
            "points": m.points,
            "voxel_mm": options.voxel_mm,
            "truncation_mm": options.truncation(),
            "blocks": m.blocks,
            "observed_voxels": m.observed_samples,
            "volume_mb": m.volume_bytes as f64 / 1e6,
            "vertices": m.mesh.vertices.len(),
            "triangles": m.mesh.triangles.len(),
            "dropped_fragments": m.dropped_fragments,
            "integrate_seconds": m.integrate_seconds,
            "extract_seconds": m.extract_seconds,
            "seconds": seconds,
            "peak_memory_mb": peak,
        }));
        return;
    }
    let mut t = Table::new(&["mesh tsdf", "value"]);
    t.row(&["inputs".to_string(), files.len().to_string()]);
    t.row(&["points fused".to_string(), m.points.to_string()]);
    t.row(&["voxel / truncation (mm)".to_string(), format!("{} / {}", options.voxel_mm, options.truncation())]);
    t.row(&["blocks (8³) / voxels seen".to_string(), format!("{} / {}", m.blocks, m.observed_samples)]);
    t.row(&["volume (MB)".to_string(), format!("{:.1}", m.volume_bytes as f64 / 1e6)]);
    t.row(&["vertices".to_string(), m.mesh.vertices.len().to_string()]);
    t.row(&["triangles".to_string(), m.mesh.triangles.len().to_string()]);
    t.row(&["fragments dropped".to_string(), m.dropped_fragments.to_string()]);
    t.row(&["integrate / extract (s)".to_string(), format!("{:.3} / {:.3}", m.integrate_seconds, m.extract_seconds)]);
    t.row(&["total (s)".to_string(), format!("{seconds:.3}")]);
    if let Some(mb) = peak {
        t.row(&["peak memory (MB)".to_string(), format!("{mb:.0}")]);
    }
    t.row(&["written".to_string(), args.out.display().to_string()]);
    t.print();
}
