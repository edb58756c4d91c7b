//! The tool frame at a projected raster point: z = −n into the surface, x the travel direction
//! projected onto the tangent plane, y = z × x, the TCP `standoff_mm` off the surface along n.

use nalgebra::{Rotation3, UnitQuaternion};
use swath_geom::{Iso3, Vector3};

use super::surface::SurfaceHit;

/// `base_from_tcp` (mm) at `hit` for travel along `travel` (base frame; any length), or `None`
/// when the travel direction is (nearly) along the normal, so no x axis can be drawn.
pub fn tool_pose(hit: &SurfaceHit, travel: &Vector3, standoff_mm: f64) -> Option<Iso3> {
    let n = hit.normal;
    let z = -n;
    let x = (travel - n * n.dot(travel)).try_normalize(1e-9)?;
    let y = z.cross(&x);
    let rotation = Rotation3::from_basis_unchecked(&[x, y, z]);
    let origin = hit.point + n * standoff_mm;
    Some(Iso3::from_parts(origin.into(), UnitQuaternion::from_rotation_matrix(&rotation)))
}
