//! Raster tool paths on surfaces (the NDE system): a 2D grid laid over a plane, a cylinder or a
//! mesh, projected onto the surface by ray casting, with a tool frame at every point.
//!
//! At each projected point (base frame, mm): the tool's z axis is −n (into the surface, n the
//! surface normal on the tool's side), x the raster's travel direction projected onto the
//! tangent plane, y = z × x, and the TCP stands `standoff_mm` off the surface along n. Lines are
//! visited in serpentine order (every other line reversed, x along the actual travel). Grid
//! points whose ray misses the surface are skipped and reported as [`SkippedSegment`]s — never
//! invented.
//!
//! ```
//! use swath_plan::raster::{raster, Direction, RasterSpec, Surface};
//! use swath_geom::Vector3;
//! let surface = Surface::Plane { normal: Vector3::z(), d: -10.0, center: Vector3::new(800.0, 0.0, 10.0), size_mm: [40.0, 20.0] };
//! let spec = RasterSpec { spacing_mm: 10.0, step_mm: None, standoff_mm: 5.0, margin_mm: 0.0, direction: Direction::Default, speed_mm_s: None, tool: None };
//! let r = raster(&surface, &spec).unwrap();
//! assert_eq!(r.plan.targets.len(), 5 * 3);
//! assert_eq!(r.plan.targets[0].pose[2][3], 15.0); // 10 mm top face + 5 mm stand-off
//! ```

pub mod frame;
pub mod grid;
pub mod surface;

use swath_geom::Vector3;

use crate::error::{Error, Result};
use crate::plan::{Plan, Target, Tool};
pub use grid::{Direction, GridRay};
pub use surface::Surface;

/// How the grid is laid out and the tool held (mm, mm/s).
#[derive(Debug, Clone, PartialEq)]
pub struct RasterSpec {
    /// Distance between raster lines, mm (> 0).
    pub spacing_mm: f64,
    /// Distance between points along a line, mm (> 0); `None`: `spacing_mm`.
    pub step_mm: Option<f64>,
    /// TCP distance from the surface along its normal, mm (finite, ≥ 0).
    pub standoff_mm: f64,
    /// Border left free on every side of the area (plane, mesh) or at both ends (cylinder), mm.
    pub margin_mm: f64,
    /// The travel direction of the raster lines.
    pub direction: Direction,
    /// TCP speed written on every target, mm/s; `None`: the plan does not say.
    pub speed_mm_s: Option<f64>,
    /// The tool whose TCP the targets place (`flange_from_tcp`), written on every target.
    pub tool: Option<Tool>,
}

/// A run of consecutive grid points on one line whose rays missed the surface.
#[derive(Debug, Clone, PartialEq)]
pub struct SkippedSegment {
    /// Raster line, from 0, in visiting order.
    pub line: usize,
    /// Number of grid points skipped.
    pub points: usize,
    /// The first skipped grid point (on the grid's plane or the cylinder's surface), base, mm.
    pub from: [f64; 3],
    /// The last skipped grid point, base, mm.
    pub to: [f64; 3],
}

/// A raster: the plan (PLAN.json targets, `base_from_tcp`) and what could not be projected.
#[derive(Debug, Clone, PartialEq)]
pub struct Raster {
    /// Targets in serpentine visiting order.
    pub plan: Plan,
    /// Number of raster lines of the grid.
    pub lines: usize,
    /// Grid points in all.
    pub grid_points: usize,
    /// Grid points not projected (the sum of `skipped_segments`' points).
    pub skipped: usize,
    /// Runs of skipped grid points, in visiting order.
    pub skipped_segments: Vec<SkippedSegment>,
}

/// Projects the grid of `spec` onto `surface` and builds the tool frame at every hit.
///
/// # Errors
/// [`Error::Raster`] naming the setting when a spacing, stand-off, margin, size or direction is
/// unusable (not finite, not positive, a margin eating the area, a direction along the normal),
/// when the grid would exceed 10 million points, or when no point projects at all.
pub fn raster(surface: &Surface, spec: &RasterSpec) -> Result<Raster> {
    check_spec(spec)?;
    let lines = grid::grid(surface, spec)?;
    let grid_points = lines.iter().map(Vec::len).sum();
    let (mut targets, mut skipped_segments) = (Vec::new(), Vec::new());
    for (l, line) in lines.iter().enumerate() {
        let mut run: Option<SkippedSegment> = None;
        for ray in line {
            match surface.cast(ray).and_then(|hit| frame::tool_pose(&hit, &ray.travel, spec.standoff_mm)) {
                Some(pose) => {
                    skipped_segments.extend(run.take());
                    targets.push(Target::new(&pose, 0, spec.speed_mm_s, spec.tool.clone()));
                }
                None => {
                    let p = point(&ray.grid_point);
                    let seg = run.get_or_insert(SkippedSegment { line: l, points: 0, from: p, to: p });
                    seg.points += 1;
                    seg.to = p;
                }
            }
        }
        skipped_segments.extend(run.take());
    }
    if targets.is_empty() {
        return Err(Error::raster("surface", format!("none of the {grid_points} grid points projects onto the surface")));
    }
    let skipped = skipped_segments.iter().map(|s| s.points).sum();
    Ok(Raster { plan: Plan { targets }, lines: lines.len(), grid_points, skipped, skipped_segments })
}

fn point(v: &Vector3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn check_spec(spec: &RasterSpec) -> Result<()> {
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !positive(spec.spacing_mm) {
        return Err(Error::raster("spacing", format!("{} mm must be finite and > 0", spec.spacing_mm)));
    }
    if let Some(s) = spec.step_mm.filter(|s| !positive(*s)) {
        return Err(Error::raster("step", format!("{s} mm must be finite and > 0")));
    }
    if !(spec.standoff_mm.is_finite() && spec.standoff_mm >= 0.0) {
        return Err(Error::raster("standoff", format!("{} mm must be finite and ≥ 0", spec.standoff_mm)));
    }
    if !(spec.margin_mm.is_finite() && spec.margin_mm >= 0.0) {
        return Err(Error::raster("margin", format!("{} mm must be finite and ≥ 0", spec.margin_mm)));
    }
    if let Some(v) = spec.speed_mm_s.filter(|v| !positive(*v)) {
        return Err(Error::raster("speed", format!("{v} mm/s must be finite and > 0")));
    }
    Ok(())
}
