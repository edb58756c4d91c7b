//! The one JSON form of a detection: what `swath seams --json` prints and `seams.json` holds,
//! and what the scanner device's `DetectEdge` replies.

use serde_json::{json, Value};

use crate::seam::{Seam, Seams};

/// One path: `kind`, `points` (`[[x,y,z],…]` mm), `length_mm`, `closed`, `tangents` (unit),
/// `normals` (per point the two joined surfaces' unit normals, toward the sensor) and
/// `extrapolated` (per point: bridged across a gap or completed past an end from the fitted
/// surfaces, not backed by a two-surface fit; docs/seams.md).
pub fn seam_json(seam: &Seam) -> Value {
    json!({
        "kind": seam.kind,
        "points": seam.points.iter().map(|p| p.position).collect::<Vec<_>>(),
        "length_mm": seam.length_mm,
        "closed": seam.closed,
        "tangents": seam.points.iter().map(|p| p.tangent).collect::<Vec<_>>(),
        "normals": seam.points.iter().map(|p| p.normals).collect::<Vec<_>>(),
        "extrapolated": seam.points.iter().map(|p| p.extrapolated).collect::<Vec<_>>(),
    })
}

/// The whole result: `{"seams": [path…], "stats": {…}}`, with `"edges": [path…]` (the convex
/// edges) when `all_edges`.
pub fn seams_json(seams: &Seams, all_edges: bool) -> Value {
    let mut value = json!({
        "seams": seams.seams.iter().map(seam_json).collect::<Vec<_>>(),
        "stats": seams.stats,
    });
    if all_edges {
        value["edges"] = seams.edges.iter().map(seam_json).collect();
    }
    value
}
