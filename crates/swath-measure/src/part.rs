//! One part's measurement: centre, clockwise border, distances to the centre, border height.
//!
//! * centre — the unweighted centroid of the part's projection: the area centroid of the
//!   polygon through its border points (the sub-cell border, not the cell centres);
//! * border — the row crossings ([`crate::border`]) of the part with its holes filled (empty
//!   cells of a sparse map would otherwise be borders too), ordered clockwise as seen from above
//!   (looking down −z, x to the right, y up) by their angle about the cell centroid, starting
//!   from the first row's first point, duplicates (closer than a thousandth of a cell)
//!   removed. The angle order assumes a part whose border every ray from its centre crosses
//!   once (convex and most ceramic plates);
//! * top height — the 95th percentile of the part's cell heights;
//! * border height — the mean height of the part next to its border points
//!   ([`MeasureOptions::inset_cells`] inside).

use crate::border::{row_crossings, BorderPoint};
use crate::components::{components, fill_holes};
use crate::error::{Error, Result};
use crate::heightmap::HeightMap;

/// Options of part measurement.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasureOptions {
    /// Height threshold that isolates the parts, mm (the seed's 9 mm).
    pub threshold_mm: f64,
    /// Grid cell, mm; `None`: the input's own spacing ([`HeightMap::own_spacing`]).
    pub cell_mm: Option<f64>,
    /// Parts with fewer cells are noise.
    pub min_cells: usize,
    /// Cells inside the border at which the border height is read.
    pub inset_cells: usize,
}

impl Default for MeasureOptions {
    fn default() -> Self {
        Self { threshold_mm: 9.0, cell_mm: None, min_cells: 16, inset_cells: 3 }
    }
}

/// One measured part.
#[derive(Debug, Clone, PartialEq)]
pub struct PartMeasurement {
    /// Centre (centroid of the projection), mm.
    pub center: [f64; 2],
    /// Border points, clockwise from above starting on the first row, mm.
    pub border: Vec<[f64; 2]>,
    /// Distance of each border point to the centre, mm.
    pub border_distances_mm: Vec<f64>,
    /// Smallest distance, mm.
    pub min_distance_mm: f64,
    /// Largest distance, mm.
    pub max_distance_mm: f64,
    /// Mean height of the part next to its border, mm.
    pub border_height_mm: f64,
    /// Projected area (polygon through the border), mm².
    pub area_mm2: f64,
    /// Cells of the part in the height map.
    pub cells: usize,
    /// Height of the part's top: the 95th percentile of its cells' heights, mm.
    pub top_height_mm: f64,
}

/// Measures the parts of a cloud whose z is height: every part with at least
/// `min_cells` cells, largest first.
pub fn measure_parts(positions: &[[f32; 3]], options: &MeasureOptions) -> Result<Vec<PartMeasurement>> {
    if !options.threshold_mm.is_finite() {
        return Err(Error::BadParameter(format!("threshold must be finite, got {}", options.threshold_mm)));
    }
    if positions.is_empty() {
        return Err(Error::BadCloud("the cloud is empty".into()));
    }
    let spacing = HeightMap::own_spacing(positions)?;
    let cell = options.cell_mm.unwrap_or(spacing);
    let map = HeightMap::new(positions, cell)?;
    let threshold = options.threshold_mm as f32;
    let (mut labels, parts) = components(&map, threshold);
    let mut out = Vec::new();
    for (k, cells) in parts.iter().enumerate() {
        if cells.len() < options.min_cells.max(1) {
            break;
        }
        fill_holes(&map, &mut labels, k as u32 + 1);
        let crossings = row_crossings(&map, &labels, k as u32 + 1, threshold, options.inset_cells, 0.5 * spacing);
        if let Some(m) = measure_one(&map, cells, crossings) {
            out.push(m);
        }
    }
    if out.is_empty() {
        let top = map.z.iter().copied().filter(|z| z.is_finite()).fold(f32::MIN, f32::max);
        return Err(Error::NoPart(format!(
            "nothing rises {} mm above z = 0 over {} cells (highest point {top:.3} mm; cell {cell:.3} mm)",
            options.threshold_mm, options.min_cells
        )));
    }
    Ok(out)
}

/// Measures one component from its cells and border crossings (None with < 3 border points).
fn measure_one(map: &HeightMap, cells: &[usize], crossings: Vec<BorderPoint>) -> Option<PartMeasurement> {
    let n = cells.len() as f64;
    let centroid = cells.iter().fold([0.0, 0.0], |s, &i| {
        let c = map.centre(i / map.cols, i % map.cols);
        [s[0] + c[0] / n, s[1] + c[1] / n]
    });
    let ordered = clockwise(crossings, centroid, 1e-3 * map.cell);
    if ordered.len() < 3 {
        return None;
    }
    let border: Vec<[f64; 2]> = ordered.iter().map(|b| b.xy).collect();
    let (area, center) = polygon_centroid(&border)?;
    let border_distances_mm: Vec<f64> = border.iter().map(|p| (p[0] - center[0]).hypot(p[1] - center[1])).collect();
    let mut cell_heights: Vec<f64> = cells.iter().map(|&i| f64::from(map.z[i])).filter(|h| h.is_finite()).collect();
    cell_heights.sort_by(f64::total_cmp);
    let top_height_mm =
        cell_heights.get((cell_heights.len() * 95 / 100).min(cell_heights.len().saturating_sub(1))).copied().unwrap_or(f64::NAN);
    let heights: Vec<f64> = ordered.iter().map(|b| b.height).filter(|h| h.is_finite()).collect();
    let border_height_mm = if heights.is_empty() { f64::NAN } else { heights.iter().sum::<f64>() / heights.len() as f64 };
    Some(PartMeasurement {
        center,
        min_distance_mm: border_distances_mm.iter().copied().fold(f64::INFINITY, f64::min),
        max_distance_mm: border_distances_mm.iter().copied().fold(0.0, f64::max),
        border,
        border_distances_mm,
        border_height_mm,
        area_mm2: area,
        cells: cells.len(),
        top_height_mm,
    })
}

/// Sorts border points clockwise about `about` (angle decreasing), rotated to start at the
/// first row's first point, and drops points within `tolerance` of their predecessor.
fn clockwise(mut points: Vec<BorderPoint>, about: [f64; 2], tolerance: f64) -> Vec<BorderPoint> {
    let Some(start) = points.iter().min_by(|a, b| a.row.cmp(&b.row).then(a.xy[0].total_cmp(&b.xy[0]))).copied() else {
        return points;
    };
    let angle = |p: &BorderPoint| (p.xy[1] - about[1]).atan2(p.xy[0] - about[0]);
    points.sort_by(|a, b| angle(b).total_cmp(&angle(a)));
    if let Some(at) = points.iter().position(|p| *p == start) {
        points.rotate_left(at);
    }
    let mut out: Vec<BorderPoint> = Vec::with_capacity(points.len());
    for p in points {
        let duplicate = out.last().is_some_and(|q| (q.xy[0] - p.xy[0]).hypot(q.xy[1] - p.xy[1]) <= tolerance);
        if !duplicate {
            out.push(p);
        }
    }
    while out.len() > 1 && (out[0].xy[0] - out[out.len() - 1].xy[0]).hypot(out[0].xy[1] - out[out.len() - 1].xy[1]) <= tolerance {
        out.pop();
    }
    out
}

/// Area (mm², > 0) and area centroid of a simple polygon (either orientation).
pub fn polygon_centroid(poly: &[[f64; 2]]) -> Option<(f64, [f64; 2])> {
    let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
    let o = poly.first()?;
    for (i, p) in poly.iter().enumerate() {
        let q = poly[(i + 1) % poly.len()];
        let (px, py, qx, qy) = (p[0] - o[0], p[1] - o[1], q[0] - o[0], q[1] - o[1]);
        let cross = px * qy - qx * py;
        a2 += cross;
        cx += (px + qx) * cross;
        cy += (py + qy) * cross;
    }
    if a2.abs() < 1e-12 {
        return None;
    }
    Some((0.5 * a2.abs(), [o[0] + cx / (3.0 * a2), o[1] + cy / (3.0 * a2)]))
}
