//! `cuboid`: a 200 × 150 × 100 mm box standing on a ground slab.
//!
//! Placement (base frame): box centred at x = 800, y = 0 (200 mm along x, 150 mm along y),
//! bottom on z = 0, top at z = 100. Ground: a 2000 × 2000 × 20 mm slab centred at x = 800,
//! y = 0 with its top face on z = 0. Parts: "cuboid" (frame at the box centre, z = 50) and
//! "ground" (frame at the slab centre, z = −10), axes as base. Scan centre: the box top
//! (800, 0, 100).

use super::at;
use crate::error::Result;
use crate::primitives::box_mesh;
use crate::scene::{Scene, SceneBuilder};

/// Box edge lengths along x, y, z, mm.
pub const SIZE_MM: [f64; 3] = [200.0, 150.0, 100.0];
/// Ground slab: edge length and thickness, mm.
pub const GROUND_MM: [f64; 2] = [2000.0, 20.0];

/// Builds the scene (see the module docs).
pub fn build() -> Result<Scene> {
    let mut scene = SceneBuilder::new("cuboid");
    let painted = scene.material("painted-grey", 0.5)?;
    let concrete = scene.material("concrete", 0.3)?;
    let [lx, ly, lz] = SIZE_MM;
    scene.part(
        "cuboid",
        &box_mesh(SIZE_MM, 50.0)?,
        at(800.0, 0.0, 0.5 * lz),
        painted,
        &[("length_mm", lx), ("width_mm", ly), ("height_mm", lz)],
    )?;
    let [g, gt] = GROUND_MM;
    scene.part(
        "ground",
        &box_mesh([g, g, gt], f64::INFINITY)?,
        at(800.0, 0.0, -0.5 * gt),
        concrete,
        &[("size_mm", g), ("thickness_mm", gt)],
    )?;
    Ok(scene.finish([800.0, 0.0, lz]))
}
