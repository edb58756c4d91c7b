//! `swath deviation IN REF [--no-fit] [--init FILE.json] [--tolerance MM] [--out COLOURED.ply]
//! [--report REPORT.md]`: signed deviation of a scan (or a mesh's vertices) from a reference
//! mesh, after the best fit (swath-register) unless `--no-fit` (swath-deviation).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use swath_deviation::{check_tolerance, colour_cloud, deviation, report_markdown, ColourScale, DeviationStats};
use swath_mesh::SignedMesh;
use swath_register::CadFitOptions;

use crate::cmd::filter::write_cloud;
use crate::cmd::inputs::read_with_progress;
use crate::cmd::register_cad::{fit_json, fit_rows, fit_with_spinner, moved, read_init, read_reference};
use crate::output::{count_bar, print_json, Table};

/// Arguments of `swath deviation`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scan: a cloud, or a mesh (the deviation of its vertices).
    pub input: PathBuf,
    /// The reference mesh (STL, OBJ or PLY with faces), mm.
    pub reference: PathBuf,
    /// Take the scan as given (already in the reference's frame): no best fit.
    #[arg(long)]
    pub no_fit: bool,
    /// Initial (or, with --no-fit, the fixed) cad_from_scan: a JSON file holding a 4×4.
    #[arg(long)]
    pub init: Option<PathBuf>,
    /// Tolerance on |d|, mm (> 0): green within, yellow → red up to twice it.
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    pub tolerance: f64,
    /// Write the scan (in the reference frame) with `deviation_mm` and `red green blue`.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write a short markdown report.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Write ASCII instead of binary PLY.
    #[arg(long)]
    pub ascii: bool,
}

/// Runs `swath deviation`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    let started = Instant::now();
    check_tolerance(args.tolerance).context("--tolerance")?;
    let scan = read_with_progress(&args.input, json)?.cloud;
    let reference = read_reference(&args.reference, json)?;
    let initial = read_init(args.init.as_deref())?;
    let fit = if args.no_fit { None } else { Some(fit_with_spinner(&scan, &reference, &initial, &CadFitOptions::default(), json)?) };
    let cad_from_scan = fit.as_ref().map_or(initial, |f| f.cad_from_scan);
    let aligned = moved(&scan, &cad_from_scan);
    let bar = count_bar(0, "deviation", json);
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    let signed = SignedMesh::new(&reference).context("reference mesh")?;
    let d = deviation(&aligned.positions, &signed, args.tolerance).with_context(|| format!("deviation of {}", args.input.display()));
    bar.finish_and_clear();
    let d = d?;
    let scale = ColourScale::new(args.tolerance);
    if let Some(out) = &args.out {
        write_cloud(out, &colour_cloud(&aligned, &d.distances, &scale)?, args.ascii, json)?;
    }
    let fit_line =
        fit.as_ref().map(|f| format!("best fit, point-to-plane RMS {:.4} mm, {:.2} % inliers", f.rms_mm, 100.0 * f.inlier_share));
    if let Some(path) = &args.report {
        let title = format!("Deviation of {} from {}", args.input.display(), args.reference.display());
        let text = report_markdown(&title, &d.stats, &scale, Some(fit_line.as_deref().unwrap_or("as given (--no-fit)")));
        std::fs::write(path, text).with_context(|| format!("--report {}", path.display()))?;
    }
    let seconds = started.elapsed().as_secs_f64();
    let s = &d.stats;
    if json {
        print_json(&serde_json::json!({
            "count": s.count,
            "mean_mm": s.mean_mm,
            "rms_mm": s.rms_mm,
            "p95_mm": s.p95_abs_mm,
            "max_mm": s.max_abs_mm,
            "min_signed_mm": s.min_signed_mm,
            "max_signed_mm": s.max_signed_mm,
            "tolerance_mm": s.tolerance_mm,
            "within_tolerance_share": s.within_tolerance_share,
            "fit": fit.as_ref().map(fit_json),
            "out": args.out.as_ref().map(|p| p.display().to_string()),
            "report": args.report.as_ref().map(|p| p.display().to_string()),
            "seconds": seconds,
        }));
        return Ok(());
    }
    let mut t = Table::new(&["deviation", "value"]);
    stats_rows(&mut t, s);
    if let Some(f) = &fit {
        fit_rows(&mut t, f);
    } else {
        t.row(&["alignment".to_string(), "as given (--no-fit)".to_string()]);
    }
    t.row(&["total (s)".to_string(), format!("{seconds:.3}")]);
    for path in args.out.iter().chain(&args.report) {
        t.row(&["written".to_string(), path.display().to_string()]);
    }
    t.print();
    Ok(())
}

fn stats_rows(t: &mut Table, s: &DeviationStats) {
    t.row(&["points".to_string(), s.count.to_string()]);
    t.row(&["mean, signed (mm)".to_string(), format!("{:+.4}", s.mean_mm)]);
    t.row(&["RMS (mm)".to_string(), format!("{:.4}", s.rms_mm)]);
    t.row(&["P95 of |d| (mm)".to_string(), format!("{:.4}", s.p95_abs_mm)]);
    t.row(&["max of |d| (mm)".to_string(), format!("{:.4}", s.max_abs_mm)]);
    t.row(&["most inside / outside (mm)".to_string(), format!("{:+.4} / {:+.4}", s.min_signed_mm, s.max_signed_mm)]);
    t.row(&["within tolerance".to_string(), format!("{:.2} % (|d| ≤ {} mm)", 100.0 * s.within_tolerance_share, s.tolerance_mm)]);
}
