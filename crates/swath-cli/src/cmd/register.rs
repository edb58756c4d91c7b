//! `swath register …`: bringing clouds into one frame. `swath register icp SRC TGT` registers
//! one cloud onto another (swath-register's ICP / GICP); `multiway` (N scans) and `cad` (a scan
//! onto a reference mesh) live in their own files.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use nalgebra::{Isometry3, Matrix3, Matrix4, Rotation3, Translation3, UnitQuaternion};
use swath_register::{icp, transformed, IcpOptions, Kernel, Method, Registration};

use crate::cmd::filter::write_cloud;
use crate::cmd::inputs::read_cloud;
use crate::cmd::register_multiway::{run_multiway, MultiwayArgs};
use crate::output::{count_bar, print_json, Table};

/// The registration methods.
#[derive(Debug, clap::Subcommand)]
pub enum RegisterCommand {
    /// Register one cloud onto another: ICP (point-to-plane, point-to-point) or GICP, from an
    /// initial pose, with a robust kernel; refuses starts too far off and small overlaps.
    Icp(IcpArgs),
    /// Register N scans into the frame of the first: pairwise point-to-plane ICP of the
    /// overlapping pairs, a pose graph with pruning of disagreeing loops, a refinement pass.
    Multiway(MultiwayArgs),
    /// Best-fit a scan (cloud or mesh vertices) to a reference mesh (STL/OBJ/PLY) by ICP against
    /// its triangles; prints `cad_from_scan`, RMS, σ of the six parameters and the inlier share.
    Cad(crate::cmd::register_cad::Args),
}

/// Arguments of `swath register icp`.
#[derive(Debug, clap::Args)]
pub struct IcpArgs {
    /// The cloud to move (source).
    source: PathBuf,
    /// The cloud it is registered onto (target); the result maps source into its frame.
    target: PathBuf,
    /// Largest distance of a correspondence, mm.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    max_dist: f64,
    /// point-to-plane | point-to-point | gicp.
    #[arg(long, default_value = "point-to-plane")]
    method: String,
    /// Robust kernel: huber:K | tukey:C (mm) | none.
    #[arg(long, default_value = "huber:0.1")]
    kernel: String,
    /// Initial `target_from_source`: a JSON file holding a 4×4 (nested rows, mm), or an object
    /// with such a "transform" (the output of an earlier run).
    #[arg(long)]
    init: Option<PathBuf>,
    /// Largest number of iterations.
    #[arg(long, default_value_t = 50)]
    max_iterations: usize,
    /// Smallest share of the source's points that must match, 0 … 1.
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    min_overlap: f64,
    /// Folder to write `aligned.ply` (the source in the target's frame) and `merged.ply`
    /// (target + aligned source), every attribute kept.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Runs `swath register …`.
pub fn run(command: &RegisterCommand, json: bool) -> Result<()> {
    match command {
        RegisterCommand::Icp(args) => run_icp(args, json),
        RegisterCommand::Multiway(args) => run_multiway(args, json),
        RegisterCommand::Cad(args) => crate::cmd::register_cad::run(args, json),
    }
}

fn run_icp(args: &IcpArgs, json: bool) -> Result<()> {
    let started = Instant::now();
    let options = IcpOptions {
        method: parse_method(&args.method)?,
        kernel: parse_kernel(&args.kernel)?,
        max_correspondence_mm: args.max_dist,
        max_iterations: args.max_iterations,
        min_inlier_share: args.min_overlap,
        ..IcpOptions::default()
    };
    options.validate()?;
    let initial = match &args.init {
        Some(path) => read_transform(path)?,
        None => Isometry3::identity(),
    };
    let needs = "`swath register icp` aligns two point clouds; to fit a scan to a mesh use `swath register cad SCAN MESH`";
    let source = read_cloud(&args.source, json, needs)?;
    let target = read_cloud(&args.target, json, needs)?;
    let read_s = started.elapsed().as_secs_f64();
    let bar = count_bar(0, "registering", json);
    let result = icp(&source, &target, &initial, &options)
        .with_context(|| format!("registering {} onto {}", args.source.display(), args.target.display()));
    bar.finish_and_clear();
    let registration = result?;
    let icp_s = started.elapsed().as_secs_f64() - read_s;
    if let Some(dir) = &args.out {
        let aligned = transformed(&source, &registration.target_from_source);
        write_cloud(&dir.join("aligned.ply"), &aligned, false, json)?;
        let mut merged = target;
        merged.append(&aligned);
        write_cloud(&dir.join("merged.ply"), &merged, false, json)?;
    }
    report(args, &options, &registration, (read_s, icp_s, started.elapsed().as_secs_f64()), json);
    Ok(())
}

fn parse_method(text: &str) -> Result<Method> {
    Ok(match text {
        "point-to-plane" => Method::PointToPlane,
        "point-to-point" => Method::PointToPoint,
        "gicp" => Method::Gicp,
        _ => bail!("--method '{text}': expected point-to-plane, point-to-point or gicp"),
    })
}

fn parse_kernel(text: &str) -> Result<Kernel> {
    if text == "none" {
        return Ok(Kernel::None);
    }
    let parsed = text.split_once(':').and_then(|(name, value)| Some((name, value.trim().parse::<f64>().ok()?)));
    let kernel = match parsed {
        Some(("huber", k)) => Kernel::Huber(k),
        Some(("tukey", c)) => Kernel::Tukey(c),
        _ => bail!("--kernel '{text}': expected huber:K, tukey:C (mm) or none"),
    };
    kernel.validate()?;
    Ok(kernel)
}

/// A rigid 4×4 from a JSON file: nested rows, or an object with a "transform".
fn read_transform(path: &Path) -> Result<Isometry3<f64>> {
    let text = std::fs::read_to_string(path).with_context(|| format!("reading --init {}", path.display()))?;
    let value: serde_json::Value = serde_json::from_str(&text).with_context(|| format!("--init {}: not JSON", path.display()))?;
    let rows = value.get("transform").unwrap_or(&value);
    let rows: Vec<Vec<f64>> = serde_json::from_value(rows.clone())
        .with_context(|| format!("--init {}: expected a 4×4 of numbers (nested rows)", path.display()))?;
    if rows.len() != 4 || rows.iter().any(|r| r.len() != 4) || rows.iter().flatten().any(|v| !v.is_finite()) {
        bail!("--init {}: expected a 4×4 of finite numbers (nested rows)", path.display());
    }
    let m = Matrix4::from_fn(|i, j| rows[i][j]);
    let r: Matrix3<f64> = m.fixed_view::<3, 3>(0, 0).into_owned();
    let off = (r.transpose() * r - Matrix3::identity()).norm();
    let bottom = (m[(3, 0)].abs() + m[(3, 1)].abs() + m[(3, 2)].abs() + (m[(3, 3)] - 1.0).abs()) > 1e-9;
    if off > 1e-6 || r.determinant() < 0.0 || bottom {
        bail!("--init {}: not a rigid transform (rotation not orthonormal by {off:.1e}, or last row not 0 0 0 1)", path.display());
    }
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix(&r));
    Ok(Isometry3::from_parts(Translation3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]), rotation))
}

/// Nested rows of a 4×4 or 6×6.
fn rows<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Vec<Vec<f64>> {
    (0..R).map(|i| (0..C).map(|j| m[(i, j)]).collect()).collect()
}

fn report(args: &IcpArgs, options: &IcpOptions, r: &Registration, (read_s, icp_s, seconds): (f64, f64, f64), json: bool) {
    let m = r.target_from_source.to_homogeneous();
    let t = r.target_from_source.translation.vector;
    let angle_deg = r.target_from_source.rotation.angle().to_degrees();
    if json {
        print_json(&serde_json::json!({
            "source": args.source.display().to_string(),
            "target": args.target.display().to_string(),
            "method": args.method,
            "kernel": args.kernel,
            "max_dist_mm": options.max_correspondence_mm,
            "transform": rows(&m),
            "rms_mm": r.rms_mm,
            "inlier_share": r.inlier_share,
            "correspondences": r.correspondences,
            "iterations": r.iterations,
            "information": rows(&r.information),
            "out": args.out.as_ref().map(|d| d.display().to_string()),
            "read_s": read_s,
            "icp_s": icp_s,
            "seconds": seconds,
        }));
        return;
    }
    let mut table = Table::new(&["register icp", "value"]);
    table.row(&["method / kernel".to_string(), format!("{} / {}", args.method, args.kernel)]);
    table.row(&["translation (mm)".to_string(), format!("{:.4} {:.4} {:.4}", t.x, t.y, t.z)]);
    table.row(&["rotation (°)".to_string(), format!("{angle_deg:.5}")]);
    let residual = if options.method == Method::PointToPoint { "RMS point-to-point (mm)" } else { "RMS point-to-plane (mm)" };
    table.row(&[residual.to_string(), format!("{:.4}", r.rms_mm)]);
    table.row(&["matched".to_string(), format!("{:.1} % ({} pairs)", 100.0 * r.inlier_share, r.correspondences)]);
    table.row(&["iterations".to_string(), r.iterations.to_string()]);
    table.row(&["seconds (read, icp)".to_string(), format!("{seconds:.3} ({read_s:.3}, {icp_s:.3})")]);
    if let Some(dir) = &args.out {
        table.row(&["written".to_string(), format!("{0}/aligned.ply, {0}/merged.ply", dir.display())]);
    }
    table.print();
}
