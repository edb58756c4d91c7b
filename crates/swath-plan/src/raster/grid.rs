//! The raster grid before projection: lines of rays in serpentine order (every other line
//! reversed), each ray with the travel direction of its line (base frame, mm).
//!
//! Plane and mesh: a W × H grid on the plane through the centre perpendicular to the ray
//! direction (a plane's −n), W along the travel direction, lines `spacing` apart across it,
//! points `step` apart along them, both centred. Cylinder: the surface unrolled — axial travel
//! (default) runs lines along the axis, `step` apart over the length, lines around the
//! circumference at equal angles no more than `spacing` of arc apart; `around` swaps the two.
//! Angle 0 is base x (base y when x is along the axis) made perpendicular to the axis.

use swath_geom::Vector3;

use super::surface::{show, Surface};
use super::RasterSpec;
use crate::error::{Error, Result};

/// Where the raster lines run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Direction {
    /// Plane / mesh: base x projected onto the grid plane (base y when x is along its normal);
    /// cylinder: along the axis.
    Default,
    /// Plane / mesh: this base-frame vector projected onto the grid plane.
    Vector(Vector3),
    /// Cylinder: lines along the axis.
    Axial,
    /// Cylinder: lines around the circumference.
    Around,
}

/// One grid ray: where it starts, where it points, the grid point it stands for and the travel
/// direction of its line (base frame, mm; `dir` and `travel` unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridRay {
    /// Ray origin, mm (on the tool's side of the surface).
    pub origin: Vector3,
    /// Unit ray direction.
    pub dir: Vector3,
    /// The grid point (on the grid plane, or on the cylinder), mm.
    pub grid_point: Vector3,
    /// Unit travel direction of the line at this point.
    pub travel: Vector3,
}

/// Most grid points a raster may have.
const MAX_POINTS: usize = 10_000_000;

/// The grid lines of `surface`, serpentine, first line first.
///
/// # Errors
/// [`Error::Raster`] for a margin that leaves nothing, a direction that does not fit the
/// surface, or too many points.
pub fn grid(surface: &Surface, spec: &RasterSpec) -> Result<Vec<Vec<GridRay>>> {
    let step = spec.step_mm.unwrap_or(spec.spacing_mm);
    match surface {
        Surface::Plane { normal, center, size_mm, d } => {
            let on_plane = center - normal * (normal.dot(center) + d);
            planar(&on_plane, &(-normal), *size_mm, 100.0, spec, step)
        }
        Surface::Mesh { view, center, size_mm, reach_mm, .. } => planar(center, view, *size_mm, *reach_mm, spec, step),
        Surface::Cylinder { axis_point, axis_dir, radius_mm, length_mm } => {
            cylindrical(axis_point, axis_dir, *radius_mm, *length_mm, spec, step)
        }
    }
}

/// Grid axes on the plane perpendicular to `view`: u along the travel direction, w = view × u.
///
/// # Errors
/// [`Error::Raster`] naming `direction` when it is along `view`, or axial / around.
pub fn plane_axes(view: &Vector3, direction: &Direction) -> Result<(Vector3, Vector3)> {
    let flat = |v: &Vector3| (v - view * view.dot(v)).try_normalize(1e-6);
    let u = match direction {
        Direction::Default => flat(&Vector3::x()).or_else(|| flat(&Vector3::y())),
        Direction::Vector(v) => Some(flat(v).ok_or_else(|| {
            Error::raster("direction", format!("{} is along the surface normal / view, so it has no direction on the surface", show(v)))
        })?),
        Direction::Axial | Direction::Around => {
            return Err(Error::raster("direction", "axial and around are for a cylinder; give a plane or mesh a vector X,Y,Z"))
        }
    }
    .ok_or_else(|| Error::raster("direction", "no travel direction"))?;
    Ok((u, view.cross(&u)))
}

fn planar(center: &Vector3, view: &Vector3, size: [f64; 2], reach: f64, spec: &RasterSpec, step: f64) -> Result<Vec<Vec<GridRay>>> {
    let (u, w) = plane_axes(view, &spec.direction)?;
    let along = positions("size (along)", size[0] - 2.0 * spec.margin_mm, step)?;
    let across = positions("size (across)", size[1] - 2.0 * spec.margin_mm, spec.spacing_mm)?;
    check_count(along.len(), across.len())?;
    let line = |l: usize, b: f64| {
        let travel = if l.is_multiple_of(2) { u } else { -u };
        let ray = |a: &f64| {
            let grid_point = center + u * *a + w * b;
            GridRay { origin: grid_point - view * reach, dir: *view, grid_point, travel }
        };
        serpentine(l, along.iter().map(ray).collect())
    };
    Ok(across.iter().enumerate().map(|(l, b)| line(l, *b)).collect())
}

fn cylindrical(p: &Vector3, a: &Vector3, r: f64, length: f64, spec: &RasterSpec, step: f64) -> Result<Vec<Vec<GridRay>>> {
    let flat = |v: &Vector3| (v - a * a.dot(v)).try_normalize(1e-6);
    let e0 = flat(&Vector3::x()).or_else(|| flat(&Vector3::y())).ok_or_else(|| Error::raster("cylinder", "no radial direction"))?;
    let e1 = a.cross(&e0);
    let radial = |t: f64| e0 * t.cos() + e1 * t.sin();
    let around_count = |arc: f64| ((std::f64::consts::TAU * r / arc) - 1e-9).ceil().max(3.0) as usize;
    let angles = |n: usize| (0..n).map(move |k| std::f64::consts::TAU * k as f64 / n as f64);
    let ray = |s: f64, t: f64, travel: Vector3| {
        let rad = radial(t);
        GridRay { origin: p + a * s + rad * (2.0 * r), dir: -rad, grid_point: p + a * s + rad * r, travel }
    };
    let usable = length - 2.0 * spec.margin_mm;
    match spec.direction {
        Direction::Default | Direction::Axial => {
            let axial = positions("length", usable, step)?;
            let n = around_count(spec.spacing_mm);
            check_count(axial.len(), n)?;
            let line = |l: usize, t: f64| {
                let travel = if l.is_multiple_of(2) { *a } else { -a };
                serpentine(l, axial.iter().map(|s| ray(*s, t, travel)).collect())
            };
            Ok(angles(n).enumerate().map(|(l, t)| line(l, t)).collect())
        }
        Direction::Around => {
            let axial = positions("length", usable, spec.spacing_mm)?;
            let n = around_count(step);
            check_count(axial.len(), n)?;
            let line = |l: usize, s: f64| {
                let sign = if l.is_multiple_of(2) { 1.0 } else { -1.0 };
                let points = angles(n).map(|t| ray(s, t, a.cross(&radial(t)) * sign)).collect();
                serpentine(l, points)
            };
            Ok(axial.iter().enumerate().map(|(l, s)| line(l, *s)).collect())
        }
        Direction::Vector(v) => Err(Error::raster("direction", format!("{}: a cylinder's raster runs axial or around", show(&v)))),
    }
}

/// Every other line reversed (its travel direction already flipped).
fn serpentine(line: usize, mut rays: Vec<GridRay>) -> Vec<GridRay> {
    if !line.is_multiple_of(2) {
        rays.reverse();
    }
    rays
}

/// `floor(length / step) + 1` positions `step` apart, centred on 0, mm.
fn positions(field: &str, length: f64, step: f64) -> Result<Vec<f64>> {
    if !(length.is_finite() && length >= 0.0) {
        return Err(Error::raster(field, format!("{length} mm left after the margins; it must be ≥ 0")));
    }
    let ratio = length / step + 1e-9;
    if ratio > MAX_POINTS as f64 {
        return Err(Error::raster(field, format!("{length} mm / {step} mm: too many grid points")));
    }
    let n = ratio.floor() as usize + 1;
    let first = -0.5 * (n - 1) as f64 * step;
    Ok((0..n).map(|k| first + k as f64 * step).collect())
}

fn check_count(a: usize, b: usize) -> Result<()> {
    if a.saturating_mul(b) > MAX_POINTS {
        return Err(Error::raster("spacing", format!("{a} × {b} grid points is more than {MAX_POINTS}")));
    }
    Ok(())
}
