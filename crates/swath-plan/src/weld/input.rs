//! Reading the seams of `swath seams --json` (docs/seams.md): per path its points (mm),
//! tangents, the two surfaces' normals and the extrapolated flags, checked field by field.

use serde::Deserialize;
use swath_geom::Vector3;

use crate::error::{Error, Result};

/// One seam point: position (mm), unit tangent along the path, the two joined surfaces' unit
/// normals (toward the open side, the first the more upward), and whether it was extrapolated.
#[derive(Debug, Clone, PartialEq)]
pub struct SeamPoint {
    /// Position, mm, in the seams' frame (the base frame for the demo's seams).
    pub position: Vector3,
    /// Unit tangent, along the path's order.
    pub tangent: Vector3,
    /// The two surfaces' unit normals.
    pub normals: [Vector3; 2],
    /// Not backed by a two-surface fit (bridged or completed).
    pub extrapolated: bool,
}

/// One seam as read: its points in order, closed when the last joins the first.
#[derive(Debug, Clone, PartialEq)]
pub struct WeldSeam {
    /// `concave` for a seam (or `convex` for an edge).
    pub kind: String,
    /// The points, in path order.
    pub points: Vec<SeamPoint>,
    /// The last point joins the first.
    pub closed: bool,
}

#[derive(Deserialize)]
struct SeamsFile {
    seams: Vec<SeamJson>,
}

#[derive(Deserialize)]
struct SeamJson {
    #[serde(default)]
    kind: Option<String>,
    points: Vec<[f64; 3]>,
    tangents: Vec<[f64; 3]>,
    normals: Vec<[[f64; 3]; 2]>,
    extrapolated: Vec<bool>,
    #[serde(default)]
    closed: bool,
}

/// The seams of a `swath seams --json` text (its `seams` list; `edges` are not welds).
///
/// # Errors
/// [`Error::Input`] naming the field: not JSON or not that shape (serde's line and column), no
/// seams, a seam without points, `tangents`/`normals`/`extrapolated` of another length than
/// `points`, a zero tangent or normal.
pub fn read_seams(text: &str) -> Result<Vec<WeldSeam>> {
    let file: SeamsFile = serde_json::from_str(text).map_err(|e| bad("", &e.to_string()))?;
    if file.seams.is_empty() {
        return Err(bad("seams", "the list is empty: no seam to weld"));
    }
    file.seams.into_iter().enumerate().map(|(i, s)| seam(i, s)).collect()
}

fn seam(i: usize, s: SeamJson) -> Result<WeldSeam> {
    let at = |what: &str| format!("seams[{i}].{what}");
    if s.points.is_empty() {
        return Err(bad(&at("points"), "the seam has no points"));
    }
    for (name, len) in [("tangents", s.tangents.len()), ("normals", s.normals.len()), ("extrapolated", s.extrapolated.len())] {
        if len != s.points.len() {
            return Err(bad(&at(name), &format!("{len} entries for {} points", s.points.len())));
        }
    }
    let mut points = Vec::with_capacity(s.points.len());
    for j in 0..s.points.len() {
        let tangent = unit(s.tangents[j], &at(&format!("tangents[{j}]")))?;
        let n1 = unit(s.normals[j][0], &at(&format!("normals[{j}][0]")))?;
        let n2 = unit(s.normals[j][1], &at(&format!("normals[{j}][1]")))?;
        points.push(SeamPoint { position: Vector3::from(s.points[j]), tangent, normals: [n1, n2], extrapolated: s.extrapolated[j] });
    }
    Ok(WeldSeam { kind: s.kind.unwrap_or_else(|| "concave".into()), points, closed: s.closed })
}

fn unit(v: [f64; 3], at: &str) -> Result<Vector3> {
    let v = Vector3::from(v);
    let n = v.norm();
    if n.is_finite() && n > 1e-9 {
        Ok(v / n)
    } else {
        Err(bad(at, &format!("{v:?} has no direction (length {n})")))
    }
}

fn bad(field: &str, message: &str) -> Error {
    Error::Input { input: "seams.json", field: if field.is_empty() { "(file)".into() } else { field.into() }, message: message.into() }
}
