//! `swath info FILE`: format, counts, bounds, attributes and organised dimensions.

use std::path::PathBuf;

use anyhow::Result;
use swath_io::Loaded;

use crate::output::{print_json, Table};

/// Arguments of `swath info`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A cloud or mesh file (.ply .pcd .xyz .txt .csv .stl .obj .xml).
    file: PathBuf,
}

/// Runs `swath info`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    let loaded = crate::cmd::inputs::read_with_progress(&args.file, json)?;
    let summary = summarise(&args.file, &loaded);
    if json {
        print_json(&summary);
    } else {
        print_table(&summary);
    }
    Ok(())
}

/// The facts `swath info` reports, as JSON.
fn summarise(path: &std::path::Path, loaded: &Loaded) -> serde_json::Value {
    let cloud = &loaded.cloud;
    let bounds = cloud.bounds().map(|b| serde_json::json!({ "min": b.min, "max": b.max }));
    let organised = cloud.grid.map(|g| serde_json::json!({ "rows": g.rows, "cols": g.cols }));
    serde_json::json!({
        "file": path.display().to_string(),
        "format": format!("{:?}", loaded.format).to_lowercase(),
        "detail": loaded.detail,
        "points": cloud.len(),
        "valid_points": cloud.valid_count(),
        "triangles": loaded.mesh.as_ref().map_or(0, |m| m.triangle_count()),
        "attributes": cloud.attribute_names(),
        "organised": organised,
        "trajectory_poses": loaded.trajectory.len(),
        "metadata_entries": loaded.metadata.len(),
        "bounds_mm": bounds,
    })
}

fn print_table(summary: &serde_json::Value) {
    let mut t = Table::new(&["property", "value"]);
    let text = |v: &serde_json::Value| match v {
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Null => "—".to_string(),
        other => other.to_string(),
    };
    for key in ["file", "format", "detail", "points", "valid_points", "triangles"] {
        t.row(&[key.to_string(), text(&summary[key])]);
    }
    let attributes = summary["attributes"].as_array().map(|a| a.iter().map(text).collect::<Vec<_>>().join(", ")).unwrap_or_default();
    t.row(&["attributes".to_string(), if attributes.is_empty() { "—".to_string() } else { attributes }]);
    let organised = &summary["organised"];
    let grid = if organised.is_null() { "no".to_string() } else { format!("{} rows × {} cols", organised["rows"], organised["cols"]) };
    t.row(&["organised".to_string(), grid]);
    if let Some(b) = summary["bounds_mm"].as_object() {
        t.row(&["bounds min mm".to_string(), format_xyz(&b["min"])]);
        t.row(&["bounds max mm".to_string(), format_xyz(&b["max"])]);
    }
    t.print();
}

fn format_xyz(v: &serde_json::Value) -> String {
    v.as_array()
        .map(|a| a.iter().map(|x| format!("{:.3}", x.as_f64().unwrap_or(f64::NAN))).collect::<Vec<_>>().join(" "))
        .unwrap_or_default()
}
