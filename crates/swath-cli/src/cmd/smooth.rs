//! `swath smooth taubin MESH --out OUT`: Taubin λ/μ smoothing of a mesh without shrinkage
//! (swath-reconstruct).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use swath_reconstruct::{taubin_smooth, TaubinOptions};

use crate::cmd::inputs::read_with_progress;
use crate::cmd::mesh::write_mesh;
use crate::output::{print_json, Table};

/// The smoothing methods.
#[derive(Debug, clap::Subcommand)]
pub enum SmoothCommand {
    /// Taubin λ/μ smoothing: a shrinking and an inflating umbrella step per iteration.
    Taubin(TaubinArgs),
}

/// Arguments of `swath smooth taubin`.
#[derive(Debug, clap::Args)]
pub struct TaubinArgs {
    /// The mesh to smooth (.ply, .stl, .obj, model file).
    mesh: PathBuf,
    /// The smoothed mesh to write (.ply binary by default, .stl, .obj).
    #[arg(long)]
    out: PathBuf,
    /// λ/μ pairs, ≥ 1.
    #[arg(long, default_value_t = 10)]
    iterations: usize,
    /// Shrinking factor, 0 < λ ≤ 1.
    #[arg(long, default_value_t = 0.5)]
    lambda: f64,
    /// Inflating factor, −1 ≤ μ < −λ.
    #[arg(long, default_value_t = -0.53, allow_hyphen_values = true)]
    mu: f64,
    /// Write ASCII instead of binary (PLY, STL).
    #[arg(long)]
    ascii: bool,
}

/// Runs `swath smooth …`.
pub fn run(command: &SmoothCommand, json: bool) -> Result<()> {
    match command {
        SmoothCommand::Taubin(args) => taubin(args, json),
    }
}

fn taubin(args: &TaubinArgs, json: bool) -> Result<()> {
    let started = Instant::now();
    let options = TaubinOptions { lambda: args.lambda, mu: args.mu, iterations: args.iterations };
    options.validate()?;
    let loaded = read_with_progress(&args.mesh, json)?;
    let Some(mesh) = loaded.mesh.as_ref().filter(|m| m.triangle_count() > 0) else {
        bail!("{} holds no triangles: smoothing needs a mesh (e.g. from `swath mesh grid`)", args.mesh.display());
    };
    let smoothing = Instant::now();
    let smoothed = taubin_smooth(mesh, &options).with_context(|| format!("smoothing {}", args.mesh.display()))?;
    let smooth_seconds = smoothing.elapsed().as_secs_f64();
    write_mesh(&args.out, &smoothed, args.ascii, json)?;
    let seconds = started.elapsed().as_secs_f64();
    if json {
        print_json(&serde_json::json!({
            "out": args.out.display().to_string(),
            "vertices": smoothed.vertices.len(),
            "triangles": smoothed.triangles.len(),
            "iterations": args.iterations,
            "lambda": args.lambda,
            "mu": args.mu,
            "smooth_seconds": smooth_seconds,
            "seconds": seconds,
        }));
        return Ok(());
    }
    let mut t = Table::new(&["smooth taubin", "value"]);
    t.row(&["vertices".to_string(), smoothed.vertices.len().to_string()]);
    t.row(&["triangles".to_string(), smoothed.triangles.len().to_string()]);
    t.row(&["iterations × (λ, μ)".to_string(), format!("{} × ({}, {})", args.iterations, args.lambda, args.mu)]);
    t.row(&["smoothing (s)".to_string(), format!("{smooth_seconds:.3}")]);
    t.row(&["total (s)".to_string(), format!("{seconds:.3}")]);
    t.row(&["written".to_string(), args.out.display().to_string()]);
    t.print();
    Ok(())
}
