//! The weld seams of `swath demo`: `seams.json` (the format of `swath seams --json`),
//! `seams.ply` (the path points as a cloud), the summary's `seams` section and the table.

use std::path::Path;

use anyhow::{Context, Result};
use swath::jobs::steel_node_seams::{SeamReport, SEAM_VOXEL_MM};
use swath_io::WriteOptions;
use swath_seams::{seams_cloud, EdgeKind};
use swath_twin::seam_truth::{FALSE_DISTANCE_MM, RECALL_RADIUS_MM};

use crate::output::Table;
use swath_seams::seams_json;

/// Issue 10's targets: recall of each weld (where both surfaces were seen) and false length.
const RECALL_TARGET: f64 = 0.90;
const FALSE_TARGET_MM: f64 = 20.0;

/// Writes `seams.json` and `seams.ply` into `out`.
pub fn write_seams(report: &SeamReport, out: &Path) -> Result<()> {
    let json = serde_json::to_string_pretty(&seams_json(&report.seams, false))?;
    std::fs::write(out.join("seams.json"), json).context("writing seams.json")?;
    swath_io::write_cloud_file(&out.join("seams.ply"), &seams_cloud(&report.seams), &WriteOptions::default())?;
    Ok(())
}

/// The summary's `seams` section: method, every path (kind, length, points, extrapolated
/// points, centre, nearest true junction), the score against the truth and the seconds.
pub fn seams_summary(report: &SeamReport) -> serde_json::Value {
    let paths: Vec<serde_json::Value> = report
        .seams
        .seams
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let n = s.points.len().max(1) as f64;
            let centre = [0, 1, 2].map(|k| s.points.iter().map(|p| p.position[k]).sum::<f64>() / n);
            let (junction, median) =
                report.nearest.get(i).map_or((serde_json::Value::Null, serde_json::Value::Null), |(name, d)| ((*name).into(), (*d).into()));
            serde_json::json!({
                "kind": s.kind,
                "length_mm": s.length_mm,
                "points": s.points.len(),
                "extrapolated_points": s.points.iter().filter(|p| p.extrapolated).count(),
                "closed": s.closed,
                "centre_mm": centre,
                "nearest_true_junction": junction,
                "median_distance_mm": median,
            })
        })
        .collect();
    let score = report.score.as_ref().map_or(serde_json::Value::Null, |s| {
        let mut v = serde_json::to_value(s).unwrap_or(serde_json::Value::Null);
        v["recall_radius_mm"] = RECALL_RADIUS_MM.into();
        v["false_distance_mm"] = FALSE_DISTANCE_MM.into();
        v["targets"] = serde_json::json!({ "recall": RECALL_TARGET, "false_mm": FALSE_TARGET_MM });
        v
    });
    serde_json::json!({
        "method": "the voxelled sweeps merged as the cell posed them, voxel 0.5 mm, normals toward each point's sensor, swath seams' detect_seams",
        "voxel_mm": SEAM_VOXEL_MM,
        "merged_points": report.merged_points,
        "stats": report.seams.stats,
        "paths": paths,
        "score": score,
        "seconds": { "detect": report.seconds.0, "score": report.seconds.1 },
        "files": ["seams.json", "seams.ply"],
    })
}

/// Prints the seams table and the score line from the summary's `seams` section.
pub fn print_seams(section: &serde_json::Value) {
    let f = |v: &serde_json::Value, digits: usize| v.as_f64().map_or(String::new(), |v| format!("{v:.digits$}"));
    let mut t =
        Table::new(&["seam", "kind", "length mm", "points", "extrapolated", "closed", "centre x, y, z mm", "true junction", "median mm"]);
    for (i, p) in section["paths"].as_array().into_iter().flatten().enumerate() {
        let c = &p["centre_mm"];
        let kind = if p["kind"] == serde_json::json!(EdgeKind::Concave) { "concave" } else { "convex" };
        t.row(&[
            i.to_string(),
            kind.to_string(),
            f(&p["length_mm"], 1),
            p["points"].to_string(),
            p["extrapolated_points"].to_string(),
            p["closed"].to_string(),
            format!("{}, {}, {}", f(&c[0], 1), f(&c[1], 1), f(&c[2], 1)),
            p["nearest_true_junction"].as_str().unwrap_or("").to_string(),
            f(&p["median_distance_mm"], 3),
        ]);
    }
    crate::output::emit(&format!("\nweld seams (seams.json, seams.ply): {} found\n", section["paths"].as_array().map_or(0, Vec::len)));
    t.print();
    let s = &section["score"];
    let line = if s.is_null() {
        "no true junctions for this scene: seams not scored".to_string()
    } else {
        let welds: Vec<String> = s["recall"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|r| {
                format!(
                    "{} {:.1} % of {:.0} mm seen",
                    r["name"].as_str().unwrap_or(""),
                    100.0 * r["recall"].as_f64().unwrap_or(f64::NAN),
                    r["seen_mm"].as_f64().unwrap_or(0.0)
                )
            })
            .collect();
        format!(
            "against the twin's true junctions: recall within {RECALL_RADIUS_MM} mm {} (overall {:.1} %, target ≥ {:.0} %); \
             false seams (> {FALSE_DISTANCE_MM} mm off) {} mm (target ≤ {FALSE_TARGET_MM} mm)",
            welds.join(", "),
            100.0 * s["overall_recall"].as_f64().unwrap_or(f64::NAN),
            100.0 * RECALL_TARGET,
            f(&s["false_mm"], 1),
        )
    };
    let secs = &section["seconds"];
    crate::output::emit(&format!("{line}\nseams in {} s (scoring {} s)\n", f(&secs["detect"], 1), f(&secs["score"], 1)));
}
