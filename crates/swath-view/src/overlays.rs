//! The JSON outputs of other commands as drawable overlays, all in mm:
//! - `swath seams --json` → `{"kind": "seams", "polylines": [[[x,y,z],…],…], "closed": [bool,…]}`
//!   (the cloud's frame);
//! - `swath obstacles --json` → `{"kind": "boxes", "boxes": [[[x,y,z] × 8],…]}`: each box's
//!   corners in the input cloud's frame (the block-frame box carried back through
//!   `input_from_block`), corner `k` at min/max by bits x = 1, y = 2, z = 4 of `k`;
//! - PLAN.json → `{"kind": "path", "targets": [{"position": [x,y,z], "z_axis": [..], "x_axis": [..],
//!   "profiles": n}]}` (the robot base frame): dots at the TCP, arrows along the TCP's z (where
//!   the scanner looks).

use std::path::Path;

use serde::Deserialize;
use serde_json::{json, Value};

use crate::error::{Error, Result};
use crate::scene::{Bounds, Kind};

/// An overlay read from a JSON file.
#[derive(Debug, Clone, PartialEq)]
pub struct Overlay {
    /// Seams, boxes or path.
    pub kind: Kind,
    /// Seams, boxes or targets.
    pub count: usize,
    /// Bounds of what is drawn, mm.
    pub bounds: Bounds,
    /// What the page gets (module docs).
    pub value: Value,
}

#[derive(Deserialize)]
struct SeamsFile {
    seams: Vec<SeamIn>,
}

#[derive(Deserialize)]
struct SeamIn {
    points: Vec<[f64; 3]>,
    #[serde(default)]
    closed: bool,
}

#[derive(Deserialize)]
struct ObstaclesFile {
    block_from_input: [[f64; 4]; 4],
    obstacles: Vec<BoxIn>,
}

#[derive(Deserialize)]
struct BoxIn {
    min: [f64; 3],
    max: [f64; 3],
}

#[derive(Deserialize)]
struct PlanFile {
    targets: Vec<TargetIn>,
}

#[derive(Deserialize)]
struct TargetIn {
    pose: [[f64; 4]; 4],
    #[serde(default)]
    profiles: u64,
}

/// Reads `path` as seams, obstacles or a plan, told apart by their keys (`seams`,
/// `obstacles` + `block_from_input`, `targets`).
///
/// # Errors
/// Unreadable file, not JSON, none of the three shapes, or nothing in it to draw.
pub fn read_overlay(path: &Path) -> Result<Overlay> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::unusable(path, format!("cannot read: {e}")))?;
    let value: Value = serde_json::from_str(&text).map_err(|e| Error::unusable(path, format!("not JSON: {e}")))?;
    let shape = |e: serde_json::Error| Error::unusable(path, format!("not in the expected shape: {e}"));
    let overlay = if value.get("seams").is_some() {
        seams(serde_json::from_value(value).map_err(shape)?)
    } else if value.get("obstacles").is_some() {
        boxes(serde_json::from_value(value).map_err(shape)?).map_err(|m| Error::unusable(path, m))?
    } else if value.get("targets").is_some() {
        path_of(serde_json::from_value(value).map_err(shape)?)
    } else {
        return Err(Error::unusable(
            path,
            "not seams (`swath seams --json`), obstacles (`swath obstacles --json`) or a plan (PLAN.json): it has no \
             `seams`, `obstacles` or `targets` key",
        ));
    };
    overlay.ok_or_else(|| Error::unusable(path, "nothing to draw (no finite points)"))
}

fn seams(file: SeamsFile) -> Option<Overlay> {
    let bounds = Bounds::of(file.seams.iter().flat_map(|s| s.points.iter().copied()))?;
    let polylines: Vec<&Vec<[f64; 3]>> = file.seams.iter().map(|s| &s.points).collect();
    let closed: Vec<bool> = file.seams.iter().map(|s| s.closed).collect();
    let value = json!({"kind": "seams", "polylines": polylines, "closed": closed});
    Some(Overlay { kind: Kind::Seams, count: file.seams.len(), bounds, value })
}

/// Applies the rigid transform `m` (4×4 rows) to `p`.
fn transform(m: &[[f64; 4]; 4], p: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|r| m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3])
}

/// The inverse of a rigid transform (4×4 rows): transposed rotation, −Rᵀt.
fn rigid_inverse(m: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut inv = [[0.0; 4]; 4];
    for r in 0..3 {
        for c in 0..3 {
            inv[r][c] = m[c][r];
        }
        inv[r][3] = -(0..3).map(|c| m[c][r] * m[c][3]).sum::<f64>();
    }
    inv[3][3] = 1.0;
    inv
}

fn boxes(file: ObstaclesFile) -> std::result::Result<Option<Overlay>, String> {
    let m = &file.block_from_input;
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (det - 1.0).abs() > 1e-6 {
        return Err(format!("block_from_input is not a rigid transform (rotation determinant {det})"));
    }
    let input_from_block = rigid_inverse(m);
    let corners: Vec<Vec<[f64; 3]>> = file
        .obstacles
        .iter()
        .map(|b| {
            (0..8)
                .map(|k| {
                    let pick = |axis: usize| if k >> axis & 1 == 1 { b.max[axis] } else { b.min[axis] };
                    transform(&input_from_block, [pick(0), pick(1), pick(2)])
                })
                .collect()
        })
        .collect();
    let Some(bounds) = Bounds::of(corners.iter().flatten().copied()) else { return Ok(None) };
    let value = json!({"kind": "boxes", "boxes": corners});
    Ok(Some(Overlay { kind: Kind::Boxes, count: file.obstacles.len(), bounds, value }))
}

fn path_of(file: PlanFile) -> Option<Overlay> {
    let column = |m: &[[f64; 4]; 4], c: usize| [m[0][c], m[1][c], m[2][c]];
    let bounds = Bounds::of(file.targets.iter().map(|t| column(&t.pose, 3)))?;
    let targets: Vec<Value> = file
        .targets
        .iter()
        .map(
            |t| json!({"position": column(&t.pose, 3), "x_axis": column(&t.pose, 0), "z_axis": column(&t.pose, 2), "profiles": t.profiles}),
        )
        .collect();
    Some(Overlay { kind: Kind::Path, count: file.targets.len(), bounds, value: json!({"kind": "path", "targets": targets}) })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn overlay_of(text: &str) -> Result<Overlay> {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = dir.path().join("x.json");
        std::fs::write(&path, text).expect("write");
        read_overlay(&path)
    }

    #[test]
    fn box_corners_go_back_to_the_input_frame() {
        // block_from_input: a quarter turn about z and a shift of 100 in x. A block-frame point
        // (1, 0, 0) is input (0, -1, 0) + R^T(-100, 0, 0) = (0, -1, 0) + (0, 100, 0).
        let text = r#"{"block_from_input": [[0,-1,0,100],[1,0,0,0],[0,0,1,0],[0,0,0,1]],
                       "obstacles": [{"min": [1,0,0], "max": [2,3,4], "points": 9}]}"#;
        let o = overlay_of(text).expect("boxes");
        assert_eq!(o.kind, Kind::Boxes);
        let first = &o.value["boxes"][0][0];
        let got: Vec<f64> = (0..3).map(|k| first[k].as_f64().expect("number")).collect();
        assert_eq!(got, vec![0.0, 99.0, 0.0]);
        assert_eq!(o.bounds.max[2], 4.0);
    }

    #[test]
    fn seams_and_plans_are_told_apart() {
        let seams = overlay_of(r#"{"seams": [{"points": [[0,0,0],[10,0,5]], "closed": false}], "stats": {}}"#).expect("seams");
        assert_eq!((seams.kind, seams.count, seams.bounds.max), (Kind::Seams, 1, [10.0, 0.0, 5.0]));
        let plan = overlay_of(r#"{"targets": [{"pose": [[1,0,0,10],[0,1,0,20],[0,0,1,30],[0,0,0,1]]}]}"#).expect("plan");
        assert_eq!((plan.kind, plan.count, plan.bounds.min), (Kind::Path, 1, [10.0, 20.0, 30.0]));
    }

    #[test]
    fn other_json_is_a_clear_error() {
        let message = overlay_of(r#"{"points": 3}"#).expect_err("unknown shape").to_string();
        assert!(message.contains("no `seams`, `obstacles` or `targets` key"), "{message}");
        assert!(overlay_of("{").expect_err("bad JSON").to_string().contains("not JSON"));
    }
}
