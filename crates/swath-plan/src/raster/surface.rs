//! The surfaces a raster is projected onto (base frame, mm) and their ray casts: a plane
//! n·p + d = 0, a cylinder (axis point, axis direction, radius — swath-shapes' conventions), or a
//! triangle mesh (swath-mesh's watertight BVH ray cast; the normal is the hit facet's).

use swath_geom::Vector3;
use swath_mesh::{Raycaster, TriMesh};

use super::grid::GridRay;
use crate::error::{Error, Result};

/// A surface to raster over, with the area the grid covers.
#[derive(Debug, Clone)]
pub enum Surface {
    /// The plane n·p + d = 0 (n unit, d mm); the tool stays on the side n points to. The grid,
    /// `size_mm` = [along the travel direction, across it], is centred where `center` projects
    /// onto the plane.
    Plane {
        /// Unit normal, base frame.
        normal: Vector3,
        /// Offset, mm.
        d: f64,
        /// A point whose projection onto the plane is the grid's centre, base, mm.
        center: Vector3,
        /// Grid extent [along the travel direction, across it], mm.
        size_mm: [f64; 2],
    },
    /// A cylinder scanned from outside: the grid is unrolled over its full circumference and
    /// `length_mm` along the axis, centred at `axis_point`.
    Cylinder {
        /// A point on the axis (the grid's axial centre), base, mm.
        axis_point: Vector3,
        /// Unit axis direction.
        axis_dir: Vector3,
        /// Radius, mm.
        radius_mm: f64,
        /// Rastered length along the axis, mm.
        length_mm: f64,
    },
    /// A triangle mesh (base frame, mm), rays cast along `view` from a grid on the plane through
    /// `center` perpendicular to `view`.
    Mesh {
        /// The ray caster over the mesh.
        caster: Box<Raycaster>,
        /// Unit ray direction (where the tool looks).
        view: Vector3,
        /// Grid centre, base, mm.
        center: Vector3,
        /// Grid extent [along the travel direction, across it], mm.
        size_mm: [f64; 2],
        /// Distance along −view from the grid plane to the ray origins, and the ray length, mm
        /// (all of the mesh lies between the origins and the ends).
        reach_mm: f64,
    },
}

/// A ray's hit: the point (base, mm) and the unit surface normal facing the ray's origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceHit {
    /// Hit point, base, mm.
    pub point: Vector3,
    /// Unit normal on the tool's side (against the ray).
    pub normal: Vector3,
}

impl Surface {
    /// A plane from n·p + d = 0 (n any non-zero length: both are scaled to unit n).
    ///
    /// # Errors
    /// [`Error::Raster`] naming `plane`, `center` or `size` when not finite, n is zero or a size
    /// is not > 0.
    pub fn plane(normal: Vector3, d: f64, center: Vector3, size_mm: [f64; 2]) -> Result<Self> {
        let length = normal.norm();
        if !(length.is_finite() && length > 1e-12 && d.is_finite()) {
            return Err(Error::raster("plane", format!("n = {}, d = {d}: n must be finite and non-zero, d finite", show(&normal))));
        }
        finite_point("center", &center)?;
        sizes("size", size_mm)?;
        Ok(Surface::Plane { normal: normal / length, d: d / length, center, size_mm })
    }

    /// A cylinder from its axis point, axis direction (any non-zero length), radius and the
    /// length to raster, mm.
    ///
    /// # Errors
    /// [`Error::Raster`] naming `cylinder` or `length` when not finite or not > 0.
    pub fn cylinder(axis_point: Vector3, axis_dir: Vector3, radius_mm: f64, length_mm: f64) -> Result<Self> {
        finite_point("cylinder", &axis_point)?;
        let axis_dir = axis_dir
            .try_normalize(1e-12)
            .filter(|a| a.iter().all(|c| c.is_finite()))
            .ok_or_else(|| Error::raster("cylinder", format!("axis direction {} must be finite and non-zero", show(&axis_dir))))?;
        if !(radius_mm.is_finite() && radius_mm > 0.0) {
            return Err(Error::raster("cylinder", format!("radius {radius_mm} mm must be finite and > 0")));
        }
        if !(length_mm.is_finite() && length_mm > 0.0) {
            return Err(Error::raster("length", format!("{length_mm} mm must be finite and > 0")));
        }
        Ok(Surface::Cylinder { axis_point, axis_dir, radius_mm, length_mm })
    }

    /// A mesh rastered along `view` (any non-zero length); the grid centre and size default to
    /// the middle and the extent of the mesh's bounding box seen along `view`.
    ///
    /// # Errors
    /// [`Error::Raster`] naming `mesh`, `view`, `center` or `size` for an empty or non-finite
    /// mesh, a zero view direction, a non-finite centre or a size not > 0.
    pub fn mesh(
        mesh: &TriMesh,
        view: Vector3,
        center: Option<Vector3>,
        size_mm: Option<[f64; 2]>,
        travel: &super::Direction,
    ) -> Result<Self> {
        let caster = Raycaster::new(mesh).map_err(|e| Error::raster("mesh", e.to_string()))?;
        let view = view
            .try_normalize(1e-12)
            .filter(|v| v.iter().all(|c| c.is_finite()))
            .ok_or_else(|| Error::raster("view", format!("{} must be finite and non-zero", show(&view))))?;
        let (lo, hi) = mesh.bounds().ok_or_else(|| Error::raster("mesh", "the mesh has no vertices"))?;
        let (lo, hi) = (Vector3::from(lo.map(f64::from)), Vector3::from(hi.map(f64::from)));
        let center = center.unwrap_or((lo + hi) * 0.5);
        finite_point("center", &center)?;
        let (u, w) = super::grid::plane_axes(&view, travel)?;
        let corners = (0..8).map(|k| Vector3::new([lo.x, hi.x][k & 1], [lo.y, hi.y][(k >> 1) & 1], [lo.z, hi.z][k >> 2]));
        let extent = |axis: &Vector3| corners.clone().map(|c| 2.0 * (c - center).dot(axis).abs()).fold(0.0, f64::max);
        let size_mm = size_mm.unwrap_or([extent(&u), extent(&w)]);
        sizes("size", size_mm)?;
        let reach_mm = (hi - lo).norm() + (center - (lo + hi) * 0.5).norm() + 1.0;
        Ok(Surface::Mesh { caster: Box::new(caster), view, center, size_mm, reach_mm })
    }

    /// The first hit of `ray` with the surface, `None` for a miss.
    pub fn cast(&self, ray: &GridRay) -> Option<SurfaceHit> {
        let hit = match self {
            Surface::Plane { normal, d, .. } => cast_plane(normal, *d, ray),
            Surface::Cylinder { axis_point, axis_dir, radius_mm, .. } => cast_cylinder(axis_point, axis_dir, *radius_mm, ray),
            Surface::Mesh { caster, reach_mm, .. } => {
                let h = caster.cast(ray.origin.into(), ray.dir.into(), 2.0 * reach_mm)?;
                Some(SurfaceHit { point: h.point.into(), normal: h.normal.into() })
            }
        }?;
        Some(SurfaceHit { normal: if hit.normal.dot(&ray.dir) > 0.0 { -hit.normal } else { hit.normal }, ..hit })
    }
}

fn cast_plane(n: &Vector3, d: f64, ray: &GridRay) -> Option<SurfaceHit> {
    let along = n.dot(&ray.dir);
    if along.abs() < 1e-12 {
        return None;
    }
    let t = -(n.dot(&ray.origin) + d) / along;
    (t > 0.0).then(|| SurfaceHit { point: ray.origin + ray.dir * t, normal: *n })
}

/// The nearest positive root of |(o + t·dir − p)⊥|² = r², ⊥ removing the axial component.
fn cast_cylinder(p: &Vector3, a: &Vector3, r: f64, ray: &GridRay) -> Option<SurfaceHit> {
    let perp = |v: Vector3| v - a * a.dot(&v);
    let (oc, dc) = (perp(ray.origin - p), perp(ray.dir));
    let (qa, qb, qc) = (dc.dot(&dc), 2.0 * oc.dot(&dc), oc.dot(&oc) - r * r);
    let disc = qb * qb - 4.0 * qa * qc;
    if qa < 1e-18 || disc < 0.0 {
        return None;
    }
    let sq = disc.sqrt();
    let t = [(-qb - sq) / (2.0 * qa), (-qb + sq) / (2.0 * qa)].into_iter().find(|t| *t > 0.0)?;
    let point = ray.origin + ray.dir * t;
    Some(SurfaceHit { point, normal: perp(point - p) / r })
}

/// A vector as "(x, y, z)" for messages.
pub(crate) fn show(v: &Vector3) -> String {
    format!("({}, {}, {})", v.x, v.y, v.z)
}

fn finite_point(field: &str, v: &Vector3) -> Result<()> {
    if v.iter().all(|c| c.is_finite()) {
        Ok(())
    } else {
        Err(Error::raster(field, format!("{} must be finite", show(v))))
    }
}

fn sizes(field: &str, size: [f64; 2]) -> Result<()> {
    if size.iter().all(|s| s.is_finite() && *s > 0.0) {
        Ok(())
    } else {
        Err(Error::raster(field, format!("{size:?} mm: both must be finite and > 0")))
    }
}
