//! `flat-plate`: a 300 × 300 × 5 mm steel plate lying flat, nothing else.
//!
//! Placement (base frame): centred at x = 800, y = 0, bottom face on z = 0, top face z = 5.
//! Part "plate": frame at the plate's centre (x = 800, y = 0, z = 2.5), axes as base.
//! Scan centre: the top-face centre (800, 0, 5).

use super::at;
use crate::error::Result;
use crate::primitives::box_mesh;
use crate::scene::{Scene, SceneBuilder};

/// Plate edge length, mm.
pub const SIZE_MM: f64 = 300.0;
/// Plate thickness, mm.
pub const THICKNESS_MM: f64 = 5.0;

/// Builds the scene (see the module docs).
pub fn build() -> Result<Scene> {
    let mut scene = SceneBuilder::new("flat-plate");
    let steel = scene.material("steel", 0.35)?;
    let plate = box_mesh([SIZE_MM, SIZE_MM, THICKNESS_MM], 50.0)?;
    scene.part(
        "plate",
        &plate,
        at(800.0, 0.0, 0.5 * THICKNESS_MM),
        steel,
        &[("length_mm", SIZE_MM), ("width_mm", SIZE_MM), ("thickness_mm", THICKNESS_MM)],
    )?;
    Ok(scene.finish([800.0, 0.0, THICKNESS_MM]))
}
