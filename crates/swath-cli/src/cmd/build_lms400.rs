//! `swath build --lms400 FILE.bin --out belt.ply [--mm-per-tick K] [--encoder-from FILE1.bin]
//! [--match scan-counter|syscount]`: a SICK LMS400 recording → a cloud in the scanner's frame
//! (x across the belt, z along the range, y along the belt; swath-io `lms400_cloud`).
//!
//! A scanner without an encoder takes the positions of the encoder scanner's scans, matched by
//! scan counter (default: exact scan steps; the devices' counters differ by a constant, which
//! only shifts the cloud along the belt — part of the unknown mounting) or by SyscountScan
//! (the devices' clocks, 1 ms resolution ≈ a third of a scan). Both are computed and their
//! difference reported, so a disagreement beyond a constant shows.

use std::path::Path;

use anyhow::{Context, Result};
use swath_io::lms400::read_lms400_file;
use swath_io::lms400_cloud::{encoder_positions, lms400_cloud, matched_positions, Match};
use swath_io::WriteOptions;

use crate::cmd::build::Args;
use crate::output::{print_json, Table};

/// Runs `swath build --lms400`.
pub fn run(args: &Args, path: &Path, json: bool) -> Result<()> {
    let name = path.display().to_string();
    let records = read_lms400_file(path)?;
    let mm_per_tick = args.mm_per_tick.unwrap_or(1.0);
    let by: Match = args.match_by.parse().map_err(anyhow::Error::msg).context("--match")?;
    let (y, matching) = match &args.encoder_from {
        None => (encoder_positions(&records, mm_per_tick, &name)?, serde_json::Value::Null),
        Some(reference_path) => {
            let reference = read_lms400_file(reference_path)?;
            let y = matched_positions(&records, &reference, by, mm_per_tick, &name)?;
            let other = if by == Match::ScanCounter { Match::Syscount } else { Match::ScanCounter };
            let y_other = matched_positions(&records, &reference, other, mm_per_tick, &name)?;
            (y.clone(), agreement(&y, &y_other, by, other))
        }
    };
    let cloud = lms400_cloud(&records, &y)?;
    let out = if args.organised { cloud.clone() } else { cloud.compacted() };
    swath_io::write_cloud_file(&args.out, &out, &WriteOptions::default()).with_context(|| format!("writing {}", args.out.display()))?;
    let posed = y.iter().filter(|v| v.is_finite()).count();
    let summary = serde_json::json!({
        "out": args.out.display().to_string(),
        "scans": records.len(),
        "posed": posed,
        "beams": swath_io::lms400::BEAMS,
        "valid_points": cloud.valid_count(),
        "points_written": out.len(),
        "mm_per_tick": mm_per_tick,
        "device_id": records.first().map(|r| r.device_id),
        "scan_frequency_hz": records.first().map(|r| r.scan_frequency_hz),
        "along_belt_mm": [y.iter().copied().filter(|v| v.is_finite()).fold(f64::INFINITY, f64::min),
                          y.iter().copied().filter(|v| v.is_finite()).fold(f64::NEG_INFINITY, f64::max)],
        "matching": matching,
    });
    if json {
        print_json(&summary);
        return Ok(());
    }
    let mut t = Table::new(&["", "value"]);
    t.row(&["scans".to_string(), records.len().to_string()]);
    t.row(&["posed scans".to_string(), posed.to_string()]);
    t.row(&["valid points".to_string(), cloud.valid_count().to_string()]);
    t.row(&["points written".to_string(), out.len().to_string()]);
    t.row(&["mm per tick".to_string(), format!("{mm_per_tick}")]);
    if let Some(m) = summary["matching"].as_object() {
        t.row(&["matched by".to_string(), m["by"].as_str().unwrap_or("").to_string()]);
        t.row(&[
            "other match − this (mm)".to_string(),
            format!(
                "median {:.3}, spread (MAD) {:.3}",
                m["median_difference_mm"].as_f64().unwrap_or(f64::NAN),
                m["mad_difference_mm"].as_f64().unwrap_or(f64::NAN)
            ),
        ]);
    }
    t.row(&["written to".to_string(), args.out.display().to_string()]);
    t.print();
    Ok(())
}

/// How two matchings of the same scans differ: median and median absolute deviation of
/// `other − this` over the scans both place, mm.
fn agreement(this: &[f64], other: &[f64], by: Match, other_by: Match) -> serde_json::Value {
    let mut d: Vec<f64> = this.iter().zip(other).map(|(a, b)| b - a).filter(|v| v.is_finite()).collect();
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        if v.is_empty() {
            f64::NAN
        } else {
            v[v.len() / 2]
        }
    };
    let m = median(&mut d);
    let mut dev: Vec<f64> = d.iter().map(|v| (v - m).abs()).collect();
    let mad = median(&mut dev);
    let name = |b: Match| if b == Match::ScanCounter { "scan-counter" } else { "syscount" };
    serde_json::json!({
        "by": name(by), "other": name(other_by), "scans_compared": d.len(),
        "median_difference_mm": m, "mad_difference_mm": mad,
    })
}
