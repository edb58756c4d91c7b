//! `sphere`: an R 40 mm reference sphere on a Ø 20 mm post on a base plate.
//!
//! Placement (base frame): sphere centre at (800, 0, 100); post: a cylinder of radius 10 mm
//! from z = 0 up to z = 65, whose top disc lies inside the sphere (it touches no visible
//! surface); base plate 200 × 200 × 10 mm centred at x = 800, y = 0, top on z = 0.
//! The sphere is an icosphere with chordal error ≤ 0.005 mm: 6 subdivisions, 81 920
//! triangles. Parts: "sphere" (frame at the centre), "post" (frame at its foot), "base"
//! (frame at the plate centre), axes as base. Scan centre: the sphere centre.

use super::at;
use crate::error::Result;
use crate::primitives::{box_mesh, cylinder, sphere};
use crate::scene::{Scene, SceneBuilder};

/// Sphere radius, mm.
pub const RADIUS_MM: f64 = 40.0;
/// Sphere centre, base frame, mm.
pub const CENTER_MM: [f64; 3] = [800.0, 0.0, 100.0];
/// Largest distance between the tessellated and the true sphere, mm.
pub const CHORDAL_ERROR_MM: f64 = 0.005;
/// Post radius, mm.
pub const POST_RADIUS_MM: f64 = 10.0;

/// Builds the scene (see the module docs).
pub fn build() -> Result<Scene> {
    let mut scene = SceneBuilder::new("sphere");
    let ceramic = scene.material("matte-ceramic", 0.8)?;
    let steel = scene.material("steel", 0.35)?;
    let [cx, cy, cz] = CENTER_MM;
    scene.part(
        "sphere",
        &sphere(RADIUS_MM, CHORDAL_ERROR_MM)?,
        at(cx, cy, cz),
        ceramic,
        &[("radius_mm", RADIUS_MM), ("center_x_mm", cx), ("center_y_mm", cy), ("center_z_mm", cz)],
    )?;
    let post_height = cz - 35.0;
    scene.part(
        "post",
        &cylinder(POST_RADIUS_MM, post_height, 48)?,
        at(cx, cy, 0.0),
        steel,
        &[("radius_mm", POST_RADIUS_MM), ("height_mm", post_height)],
    )?;
    scene.part(
        "base",
        &box_mesh([200.0, 200.0, 10.0], f64::INFINITY)?,
        at(cx, cy, -5.0),
        steel,
        &[("size_mm", 200.0), ("thickness_mm", 10.0)],
    )?;
    Ok(scene.finish(CENTER_MM))
}
