//! The two surfaces meeting at an edge, fitted locally: around a node of an edge cluster, the
//! surface points (low surface variation) of a strip across the edge are split by their normals
//! into two groups (2-means on the unit sphere), a plane is fitted to each (total least
//! squares, one pass dropping outliers), and the edge point is the point of the planes'
//! intersection line nearest the node. A strip a few voxels wide along the edge keeps a curved
//! wall (the round tube) flat enough for a plane: its curvature across the strip is what
//! matters, not along the tube.
//!
//! Concave (a seam: the inside corner a weld fills) vs convex (a rim, an outer corner): with
//! the normals oriented toward the sensor, each patch's centroid lies in front of the other
//! plane at an inside corner, behind it at an outer one.

use nalgebra::Vector3;
use swath_filter::CellGrid;
use swath_solve::plane::fit_plane;

use crate::options::SeamOptions;

/// Fewest surface points on each side of an edge.
const MIN_SIDE_POINTS: usize = 8;
/// Mean resultant length of a side's normals below which it is not one surface.
const MIN_NORMAL_CONCENTRATION: f64 = 0.9;

/// The surface points the patches are drawn from, searchable by position.
pub struct Surfaces<'a> {
    /// Positions of the surface points, mm.
    pub positions: &'a [[f32; 3]],
    /// Their oriented unit normals.
    pub normals: &'a [[f32; 3]],
    /// Grid over `positions` with cells `patch_radius_mm` wide.
    pub grid: CellGrid,
    /// Grid over every finite point of the cloud with cells `max_gap_to_line_mm` wide.
    pub all: CellGrid,
}

/// An edge located at the intersection of its two fitted surfaces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Junction {
    /// On the intersection line, nearest the node, mm.
    pub point: Vector3<f64>,
    /// Unit direction of the intersection line, on the side of the guess tangent.
    pub tangent: Vector3<f64>,
    /// Unit normals of the two surfaces, toward the sensor; the more upward (+z) first.
    pub normals: [Vector3<f64>; 2],
    /// An inside corner (a seam) rather than an outer edge.
    pub concave: bool,
}

/// The junction at `node` (mm) of an edge running along `tangent` (unit), or `None` where the
/// strip does not hold two flat, distinct surfaces meeting in a sharp edge near the node.
pub fn fit_junction(surfaces: &Surfaces, node: Vector3<f64>, tangent: Vector3<f64>, options: &SeamOptions) -> Option<Junction> {
    fit(surfaces, node, tangent, options, Fit::Sharp)
}

/// The junction at `node` completed from the two fitted surfaces where the cloud does not show
/// it: as [`fit_junction`] but neither side need reach the intersection line within
/// `patch_radius_mm / 2` (one of them may be unseen there, e.g. the flange in a tube's shadow),
/// nor the cloud come within `max_gap_to_line_mm` of it; one side must still reach within
/// `patch_radius_mm / 2`, and the line must still lie within `patch_radius_mm / 2` of the node.
pub fn fit_extrapolated(surfaces: &Surfaces, node: Vector3<f64>, tangent: Vector3<f64>, options: &SeamOptions) -> Option<Junction> {
    fit(surfaces, node, tangent, options, Fit::Extrapolated)
}

/// Which checks a fit must pass.
#[derive(Clone, Copy, PartialEq)]
enum Fit {
    /// Both sides reach the line and the cloud meets it: a seen, sharp edge.
    Sharp,
    /// One side may stop short of the line.
    Extrapolated,
}

fn fit(surfaces: &Surfaces, node: Vector3<f64>, tangent: Vector3<f64>, options: &SeamOptions, mode: Fit) -> Option<Junction> {
    let r = options.patch_radius_mm;
    let w = options.strip_half_width_mm;
    let probe = node.map(|v| v as f32);
    let mut strip = Vec::new();
    surfaces.grid.within(&[probe.x, probe.y, probe.z], (r * r) as f32, |_, i| {
        let q = to_f64(&surfaces.positions[i]);
        if (q - node).dot(&tangent).abs() <= w {
            strip.push(i);
        }
    });
    if strip.len() < 2 * MIN_SIDE_POINTS {
        return None;
    }
    let [side_a, side_b] = split_by_normal(&strip, surfaces.normals)?;
    let a = fit_side(surfaces, &side_a, options)?;
    let b = fit_side(surfaces, &side_b, options)?;
    if a.normal.dot(&b.normal) > options.min_angle_rad.cos() {
        return None;
    }
    let point = nearest_on_line(node, &a, &b);
    if (point - node).norm() > 0.5 * r {
        return None;
    }
    let direction = a.normal.cross(&b.normal).normalize();
    let near_line =
        |side: &[usize], reach: f64| side.iter().any(|&i| distance_to_line(&to_f64(&surfaces.positions[i]), &point, &direction) <= reach);
    match mode {
        Fit::Sharp => {
            // Both sides reach the line, and the cloud itself comes close to it (a sharp edge).
            if !near_line(&side_a, 0.5 * r) || !near_line(&side_b, 0.5 * r) {
                return None;
            }
            let gap = options.max_gap_to_line_mm;
            let at = point.map(|v| v as f32);
            surfaces.all.nearest_within(&[at.x, at.y, at.z], (gap * gap) as f32)?;
        }
        Fit::Extrapolated => {
            if !near_line(&side_a, 0.5 * r) && !near_line(&side_b, 0.5 * r) {
                return None;
            }
        }
    }
    let concave = (b.centroid - a.centroid).dot(&a.normal) + (a.centroid - b.centroid).dot(&b.normal) > 0.0;
    let tangent = if direction.dot(&tangent) < 0.0 { -direction } else { direction };
    let normals = if a.normal.z >= b.normal.z { [a.normal, b.normal] } else { [b.normal, a.normal] };
    Some(Junction { point, tangent, normals, concave })
}

/// One side's plane `normal·p = offset` and its points' centroid, mm.
struct Side {
    normal: Vector3<f64>,
    offset: f64,
    centroid: Vector3<f64>,
}

fn to_f64(p: &[f32; 3]) -> Vector3<f64> {
    Vector3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2]))
}

/// 2-means of the strip's normals (seeded with the first normal and the one least like it).
fn split_by_normal(strip: &[usize], normals: &[[f32; 3]]) -> Option<[Vec<usize>; 2]> {
    let n = |i: usize| to_f64(&normals[i]);
    let first = n(strip[0]);
    let far = strip.iter().copied().min_by(|&x, &y| n(x).dot(&first).total_cmp(&n(y).dot(&first)))?;
    let mut centres = [first, n(far)];
    let mut sides: [Vec<usize>; 2] = [Vec::new(), Vec::new()];
    for _ in 0..4 {
        sides = [Vec::new(), Vec::new()];
        for &i in strip {
            let v = n(i);
            sides[usize::from(v.dot(&centres[1]) > v.dot(&centres[0]))].push(i);
        }
        for (c, side) in centres.iter_mut().zip(&sides) {
            let sum = side.iter().fold(Vector3::zeros(), |s, &i| s + n(i));
            if sum.norm() > 0.0 {
                *c = sum.normalize();
            }
        }
    }
    let concentrated = |side: &[usize]| {
        side.len() >= MIN_SIDE_POINTS
            && side.iter().fold(Vector3::zeros(), |s, &i| s + n(i)).norm() / side.len() as f64 >= MIN_NORMAL_CONCENTRATION
    };
    (concentrated(&sides[0]) && concentrated(&sides[1])).then_some(sides)
}

/// The plane of one side (refitted once without points beyond 3 RMS), refused when it is not
/// flat within a few noise levels.
fn fit_side(surfaces: &Surfaces, side: &[usize], options: &SeamOptions) -> Option<Side> {
    let mut points: Vec<Vector3<f64>> = side.iter().map(|&i| to_f64(&surfaces.positions[i])).collect();
    let mean_normal = side.iter().fold(Vector3::zeros(), |s, &i| s + to_f64(&surfaces.normals[i]));
    let max_rms = (0.4 * options.voxel_mm).max(0.15);
    for pass in 0..2 {
        let (normal, offset, residuals) = fit_plane(&points)?;
        let rms = (residuals.iter().map(|r| r * r).sum::<f64>() / residuals.len() as f64).sqrt();
        if pass == 1 || rms == 0.0 {
            if rms > max_rms || points.len() < MIN_SIDE_POINTS {
                return None;
            }
            let sign = if normal.dot(&mean_normal) < 0.0 { -1.0 } else { 1.0 };
            let centroid = points.iter().fold(Vector3::zeros(), |s, p| s + p) / points.len() as f64;
            return Some(Side { normal: normal * sign, offset: offset * sign, centroid });
        }
        let keep = (3.0 * rms).max(0.05);
        points = points.iter().zip(&residuals).filter(|(_, r)| r.abs() <= keep).map(|(p, _)| *p).collect();
    }
    None
}

/// The point of the intersection line of the two planes nearest `node`.
fn nearest_on_line(node: Vector3<f64>, a: &Side, b: &Side) -> Vector3<f64> {
    let k = a.normal.dot(&b.normal);
    let (ra, rb) = (a.offset - a.normal.dot(&node), b.offset - b.normal.dot(&node));
    let det = 1.0 - k * k;
    let alpha = (ra - k * rb) / det;
    let beta = (rb - k * ra) / det;
    node + a.normal * alpha + b.normal * beta
}

fn distance_to_line(p: &Vector3<f64>, on: &Vector3<f64>, direction: &Vector3<f64>) -> f64 {
    let d = p - on;
    (d - direction * d.dot(direction)).norm()
}
