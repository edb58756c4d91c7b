//! A thickness map: readings fused with the probe's poses along a raster path, meshed by a
//! Delaunay triangulation of the surface points (spade), coloured blue (nominal) → red.
//!
//! Frames: `world_from_probe` puts the probe's contact point at its origin, its z axis into
//! the material (the beam's direction). A reading of thickness d gives the surface point
//! (the origin) and the far-side point d along the beam.

use spade::{DelaunayTriangulation, Point2, Triangulation};
use swath_geom::{Iso3, Point3, Vector3};

use crate::error::{Error, Result};

/// One fused reading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapPoint {
    /// Probe contact point on the surface, world frame, mm.
    pub surface: [f64; 3],
    /// The far-side (back-wall) point the echo came from, world frame, mm.
    pub far_side: [f64; 3],
    /// Thickness, mm.
    pub thickness_mm: f64,
}

/// Readings fused with poses, and their triangulation.
#[derive(Debug, Clone, PartialEq)]
pub struct ThicknessMap {
    /// The fused readings, in raster order.
    pub points: Vec<MapPoint>,
    /// Triangles over [`ThicknessMap::points`] (Delaunay in the surface's x–y), indices.
    pub triangles: Vec<[usize; 3]>,
}

/// Probe poses along a serpentine over the rectangle `x` × `y` (world, mm) on the plane
/// z = `z_mm`, beam pointing −z: lines along x spaced `line_mm` in y, a reading every
/// `step_mm`, every other line reversed.
pub fn serpentine(x: [f64; 2], y: [f64; 2], z_mm: f64, step_mm: f64, line_mm: f64) -> Result<Vec<Iso3>> {
    let ok = |v: f64| v.is_finite() && v > 0.0;
    if !(ok(step_mm) && ok(line_mm) && x[1] > x[0] && y[1] > y[0] && z_mm.is_finite()) {
        return Err(Error::BadParameter(format!(
            "serpentine needs x0 < x1, y0 < y1 and steps > 0 mm, got x {x:?}, y {y:?}, step {step_mm}, line {line_mm}"
        )));
    }
    let along = ((x[1] - x[0]) / step_mm + 1e-9).floor() as usize + 1;
    let lines = ((y[1] - y[0]) / line_mm + 1e-9).floor() as usize + 1;
    if along.saturating_mul(lines) > 10_000_000 {
        return Err(Error::BadParameter(format!("{along} × {lines} readings is too many")));
    }
    let down = swath_geom::UnitQuat::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    let mut poses = Vec::with_capacity(along * lines);
    for l in 0..lines {
        let yl = y[0] + l as f64 * line_mm;
        for k in 0..along {
            let k = if l % 2 == 0 { k } else { along - 1 - k };
            poses.push(Iso3::from_parts(Vector3::new(x[0] + k as f64 * step_mm, yl, z_mm).into(), down));
        }
    }
    Ok(poses)
}

/// Fuses readings (`thickness_mm[i]` taken at `world_from_probe[i]`) into a map and
/// triangulates it. Non-finite readings are dropped; at least three must remain.
pub fn fuse(world_from_probe: &[Iso3], thickness_mm: &[f64]) -> Result<ThicknessMap> {
    if world_from_probe.len() != thickness_mm.len() {
        return Err(Error::BadParameter(format!("{} poses for {} readings", world_from_probe.len(), thickness_mm.len())));
    }
    let points: Vec<MapPoint> = world_from_probe
        .iter()
        .zip(thickness_mm)
        .filter(|(pose, d)| d.is_finite() && pose.translation.vector.iter().all(|v| v.is_finite()))
        .map(|(pose, &d)| {
            let surface = pose * Point3::origin();
            let far = pose * Point3::new(0.0, 0.0, d);
            MapPoint { surface: [surface.x, surface.y, surface.z], far_side: [far.x, far.y, far.z], thickness_mm: d }
        })
        .collect();
    if points.len() < 3 {
        return Err(Error::BadParameter(format!("{} finite readings; a map needs at least 3", points.len())));
    }
    let mut dt: DelaunayTriangulation<Point2<f64>> = DelaunayTriangulation::new();
    let mut index_of = Vec::with_capacity(points.len());
    for (i, p) in points.iter().enumerate() {
        let handle = dt.insert(Point2::new(p.surface[0], p.surface[1])).map_err(|e| Error::BadParameter(format!("reading {i}: {e:?}")))?;
        index_of.push((handle.index(), i));
    }
    let mut vertex_to_point = vec![usize::MAX; dt.num_vertices()];
    for (v, i) in index_of {
        vertex_to_point[v] = i; // a repeated position keeps its last reading
    }
    let triangles = dt
        .inner_faces()
        .map(|f| f.vertices().map(|v| vertex_to_point[v.fix().index()]))
        .filter(|t| t.iter().all(|i| *i != usize::MAX))
        .collect();
    Ok(ThicknessMap { points, triangles })
}

/// Colour of a thickness: blue at `nominal_mm`, through green and yellow, red at a deviation
/// of `tolerance_mm` or more (either way). 8-bit RGB.
///
/// The scale: s = |thickness − nominal| / tolerance, clamped to [0, 1], is the hue
/// 240° · (1 − s) at full saturation and value — s = 0 blue (0, 0, 255), ¼ cyan (0, 255, 255),
/// ½ green (0, 255, 0), ¾ yellow (255, 255, 0), 1 red (255, 0, 0); a non-finite thickness or a
/// tolerance ≤ 0 is red. (The rainbow ramp of `swath render`, so a picture's colour bar over
/// |deviation| from 0 to the tolerance reads the same colours.)
pub fn colour(thickness_mm: f64, nominal_mm: f64, tolerance_mm: f64) -> [u8; 3] {
    let s = if tolerance_mm > 0.0 { ((thickness_mm - nominal_mm).abs() / tolerance_mm).clamp(0.0, 1.0) } else { 1.0 };
    let s = if s.is_nan() { 1.0 } else { s };
    // blue (0,0,255) → cyan → green → yellow → red along the hue circle 240° → 0°
    let hue = 240.0 * (1.0 - s);
    let x = 1.0 - ((hue / 60.0) % 2.0 - 1.0).abs();
    let (r, g, b) = match (hue / 60.0) as u32 {
        0 => (1.0, x, 0.0),
        1 => (x, 1.0, 0.0),
        2 => (0.0, 1.0, x),
        _ => (0.0, x, 1.0),
    };
    [(r * 255.0_f64).round() as u8, (g * 255.0_f64).round() as u8, (b * 255.0_f64).round() as u8]
}
