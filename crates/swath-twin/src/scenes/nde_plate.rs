//! `nde-plate`: a 600 × 600 × 10 mm steel plate with a 200 × 20 mm slot, 2 mm deep, milled
//! into its back face (a hidden defect for non-destructive testing), top face up.
//!
//! Placement (base frame): plate centred at x = 800, y = 0, back face on z = 0, top face on
//! z = 10. The slot runs along x (200 mm) and across y (20 mm), centred under the plate
//! centre, from z = 0 up to z = 2 (remaining wall above it 8 mm). Built on one rectilinear
//! grid, so it is closed with no T-junctions. Part "plate": frame at the back-face centre
//! (800, 0, 0), axes as base. Scan centre: the top-face centre (800, 0, 10).

use super::at;
use crate::error::Result;
use crate::primitives::rectilinear_solid;
use crate::scene::{Scene, SceneBuilder};

/// Plate edge length, mm.
pub const SIZE_MM: f64 = 600.0;
/// Plate thickness, mm.
pub const THICKNESS_MM: f64 = 10.0;
/// Slot length (x), width (y), depth (z), mm.
pub const SLOT_MM: [f64; 3] = [200.0, 20.0, 2.0];

/// Builds the scene (see the module docs).
pub fn build() -> Result<Scene> {
    let mut scene = SceneBuilder::new("nde-plate");
    let steel = scene.material("steel", 0.35)?;
    let (h, [sl, sw, sd]) = (0.5 * SIZE_MM, SLOT_MM);
    let xs = [-h, -0.5 * sl, 0.5 * sl, h];
    let ys = [-h, -0.5 * sw, 0.5 * sw, h];
    let zs = [0.0, sd, THICKNESS_MM];
    let plate = rectilinear_solid([&xs, &ys, &zs], |[i, j, k]| !(i == 1 && j == 1 && k == 0))?;
    scene.part(
        "plate",
        &plate,
        at(800.0, 0.0, 0.0),
        steel,
        &[
            ("length_mm", SIZE_MM),
            ("width_mm", SIZE_MM),
            ("thickness_mm", THICKNESS_MM),
            ("slot_length_mm", sl),
            ("slot_width_mm", sw),
            ("slot_depth_mm", sd),
        ],
    )?;
    Ok(scene.finish([800.0, 0.0, THICKNESS_MM]))
}
