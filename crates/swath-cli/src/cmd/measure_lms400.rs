//! `swath measure part CLOUD --fit-plane [--all]`: the board and the objects on it, above a
//! support plane the data fits (swath-measure `scene`); and `swath measure lms400-scale
//! FILE.bin [--encoder-from FILE1.bin]`: the encoder's mm per tick from the hexagonal prism
//! (swath-measure `regular`).

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use nalgebra::Point3;
use swath_io::lms400::{read_lms400_file, Lms400Record};
use swath_io::lms400_cloud::{encoder_positions, lms400_cloud, matched_positions, Match};
use swath_measure::regular::isotropy_scale;
use swath_measure::{fit_regular_polygon, measure_scene, MeasureOptions, PartMeasurement, RegularFit, SceneMeasurement, SceneOptions};

use crate::cmd::measure::{part_json, PartArgs};
use crate::output::{print_json, Table};
use swath_cloud::PointCloud;
use swath_measure::SurfaceOptions;

/// Arguments of `swath measure lms400-scale`.
#[derive(Debug, clap::Args)]
pub struct ScaleArgs {
    /// The LMS400 recording (.bin) that sees the hexagonal prism.
    pub input: PathBuf,
    /// The recording of the scanner with the encoder, when `input` has none.
    #[arg(long)]
    pub encoder_from: Option<PathBuf>,
    /// With --encoder-from: match scans by `scan-counter` (default) or `syscount`.
    #[arg(long = "match", default_value = "scan-counter")]
    pub match_by: String,
    /// Sides of the regular footprint.
    #[arg(long, default_value_t = 6)]
    pub sides: usize,
    /// Height threshold that isolates the objects above the board, mm.
    #[arg(long, default_value_t = 9.0, allow_hyphen_values = true)]
    pub threshold: f64,
    /// Largest distance of a plane inlier (and of a board point below the plane), mm.
    #[arg(long, default_value_t = 20.0)]
    pub plane_inlier: f64,
    /// Heights are the median over (2·N+1)² grid neighbours (0: raw).
    #[arg(long, default_value_t = 2)]
    pub median: usize,
}

/// `swath measure part --fit-plane`.
pub fn scene(args: &PartArgs, cloud: &PointCloud, json: bool) -> Result<()> {
    let options = SceneOptions {
        part: MeasureOptions { threshold_mm: args.threshold, cell_mm: args.cell, min_cells: args.min_cells, ..MeasureOptions::default() },
        surface: SurfaceOptions { inlier_mm: args.plane_inlier, ..SurfaceOptions::default() },
        board_tolerance_mm: args.plane_inlier,
        median_half: args.median,
        ..SceneOptions::default()
    };
    let mut m = measure_scene(cloud, &options).with_context(|| args.input.display().to_string())?;
    sort_along_belt(&mut m);
    if !args.all {
        m.objects.truncate(1);
    }
    if json {
        print_json(&scene_json(&m));
        return Ok(());
    }
    let mut t = Table::new(&[
        "part",
        "centre x (mm)",
        "centre y (mm)",
        "min dist (mm)",
        "max dist (mm)",
        "height (mm)",
        "border height (mm)",
        "area (mm²)",
    ]);
    for (name, p) in
        std::iter::once(("board".to_string(), &m.board)).chain(m.objects.iter().enumerate().map(|(k, p)| (format!("object {}", k + 1), p)))
    {
        t.row(&[
            name,
            format!("{:.2}", p.center[0]),
            format!("{:.2}", p.center[1]),
            format!("{:.2}", p.min_distance_mm),
            format!("{:.2}", p.max_distance_mm),
            format!("{:.2}", p.top_height_mm),
            format!("{:.2}", p.border_height_mm),
            format!("{:.0}", p.area_mm2),
        ]);
    }
    t.print();
    let n = m.surface.normal;
    println!(
        "support plane: normal ({:.4}, {:.4}, {:.4}), d {:.2} mm, {} inliers, RMS {:.3} mm; cell {:.3} mm",
        n[0], n[1], n[2], m.surface.d, m.surface.inliers, m.surface.rms_mm, m.cell_mm
    );
    Ok(())
}

/// Objects in the order the belt brings them: by their centre's y in the input frame.
fn sort_along_belt(m: &mut SceneMeasurement) {
    let iso = m.surface.input_from_surface;
    let y = |p: &PartMeasurement| (iso * Point3::new(p.center[0], p.center[1], 0.0)).y;
    m.objects.sort_by(|a, b| y(a).total_cmp(&y(b)));
}

fn scene_json(m: &SceneMeasurement) -> serde_json::Value {
    let tagged = |p: &PartMeasurement, role: &str| {
        let mut v = part_json(p);
        v["role"] = role.into();
        v["height_mm"] = p.top_height_mm.into();
        v
    };
    let board = tagged(&m.board, "board");
    let objects: Vec<serde_json::Value> = m.objects.iter().map(|p| tagged(p, "object")).collect();
    let mut parts = vec![board.clone()];
    parts.extend(objects.iter().cloned());
    let h = m.surface.input_from_surface.to_homogeneous();
    let rows: Vec<Vec<f64>> = (0..4).map(|r| (0..4).map(|c| h[(r, c)]).collect()).collect();
    serde_json::json!({
        "surface": {
            "normal": m.surface.normal, "d": m.surface.d, "inliers": m.surface.inliers, "rms_mm": m.surface.rms_mm,
            "input_from_surface": rows, "height_above_plane_below_mm": m.surface.height_above_below_mm,
            "planes": m.surface.candidates.iter().map(|c| serde_json::json!({"normal": c.0, "d": c.1, "inliers": c.2})).collect::<Vec<_>>(),
        },
        "cell_mm": m.cell_mm,
        "board": board,
        "objects": objects,
        "parts": parts,
    })
}

/// `swath measure lms400-scale`.
pub fn scale(args: &ScaleArgs, json: bool) -> Result<()> {
    let name = args.input.display().to_string();
    let records = read_lms400_file(&args.input)?;
    let by: Match = args.match_by.parse().map_err(anyhow::Error::msg).context("--match")?;
    let reference = args.encoder_from.as_ref().map(|p| read_lms400_file(p)).transpose()?;
    let options = SceneOptions {
        part: MeasureOptions { threshold_mm: args.threshold, ..MeasureOptions::default() },
        surface: SurfaceOptions { inlier_mm: args.plane_inlier, ..SurfaceOptions::default() },
        board_tolerance_mm: args.plane_inlier,
        median_half: args.median,
        ..SceneOptions::default()
    };
    let mut mm_per_tick = 1.0;
    let mut steps = Vec::new();
    let mut last: Option<(RegularFit, Vec<f64>)> = None;
    for _ in 0..4 {
        let y = match &reference {
            None => encoder_positions(&records, mm_per_tick, &name)?,
            Some(r) => matched_positions(&records, r, by, mm_per_tick, &name)?,
        };
        let (fit, moment_scales) = hexagon(&records, &y, &options, args.sides).with_context(|| name.clone())?;
        mm_per_tick *= fit.y_scale;
        steps.push(mm_per_tick);
        let done = (fit.y_scale - 1.0).abs() < 1e-5;
        last = Some((fit, moment_scales));
        if done {
            break;
        }
    }
    let Some((fit, moment_scales)) = last else { bail!("no scale iteration ran") };
    let sigma = mm_per_tick * fit.y_scale_sigma / fit.y_scale;
    let moment_mm_per_tick: Vec<f64> = moment_scales.iter().map(|s| s * mm_per_tick).collect();
    if json {
        print_json(&serde_json::json!({
            "mm_per_tick": mm_per_tick,
            "sigma_mm_per_tick": sigma,
            "iterations": steps,
            "hexagon": {
                "center": fit.center, "circumradius_mm": fit.circumradius_mm, "side_mm": fit.side_mm,
                "across_flats_mm": fit.circumradius_mm * 3f64.sqrt(), "rotation_rad": fit.rotation_rad, "rms_mm": fit.rms_mm,
            },
            "objects_isotropy_mm_per_tick": moment_mm_per_tick,
        }));
        return Ok(());
    }
    let mut t = Table::new(&["", "value"]);
    t.row(&["mm per tick".to_string(), format!("{mm_per_tick:.5} ± {sigma:.5}")]);
    t.row(&["iterations".to_string(), steps.iter().map(|s| format!("{s:.5}")).collect::<Vec<_>>().join(" → ")]);
    t.row(&["hexagon side (mm)".to_string(), format!("{:.2}", fit.side_mm)]);
    t.row(&["hexagon across flats (mm)".to_string(), format!("{:.2}", fit.circumradius_mm * 3f64.sqrt())]);
    t.row(&["hexagon fit RMS (mm)".to_string(), format!("{:.3}", fit.rms_mm)]);
    t.row(&[
        "isotropic-moment scale per object".to_string(),
        moment_mm_per_tick.iter().map(|s| format!("{s:.5}")).collect::<Vec<_>>().join(", "),
    ]);
    t.print();
    Ok(())
}

/// The best regular `sides`-gon among the objects (smallest RMS relative to its size) and every
/// object's isotropic-moment scale, in the cloud at along-belt positions `y`.
fn hexagon(records: &[Lms400Record], y: &[f64], options: &SceneOptions, sides: usize) -> Result<(RegularFit, Vec<f64>)> {
    let cloud = lms400_cloud(records, y)?;
    let mut m = measure_scene(&cloud, options)?;
    sort_along_belt(&mut m);
    let fits: Vec<RegularFit> = m.objects.iter().filter_map(|o| fit_regular_polygon(&o.border, sides).ok()).collect();
    let best = fits
        .into_iter()
        .min_by(|a, b| (a.rms_mm / a.circumradius_mm).total_cmp(&(b.rms_mm / b.circumradius_mm)))
        .context("no object on the board could be fitted with a regular polygon")?;
    let moments = m.objects.iter().map(|o| isotropy_scale(&o.border).unwrap_or(f64::NAN)).collect();
    Ok((best, moments))
}
