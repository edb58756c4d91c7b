//! `tcp-marker`: a small reflective disc on a dark plate, the target of the TCP calibration by
//! marker touches ([`crate::plans::marker_touch_tcp_path`]).
//!
//! Placement (base frame): a 200 × 200 × 5 mm plate of reflectance 0.05 centred at x = 800,
//! y = 0, bottom on z = 0, top at z = 5; on it a disc of radius 4 mm and height 0.05 mm of
//! reflectance 0.95, its top centre at [`MARKER_TOP_MM`] = (800, 0, 5.05). Parts: "plate"
//! (frame at the plate centre, z = 2.5) and "marker" (frame at the disc bottom centre, z = 5,
//! property `radius_mm`), axes as base. Scan centre: the marker top centre.

use super::at;
use crate::error::Result;
use crate::primitives::{box_mesh, cylinder};
use crate::scene::{Scene, SceneBuilder};

/// Top centre of the marker disc, base frame, mm.
pub const MARKER_TOP_MM: [f64; 3] = [800.0, 0.0, 5.05];
/// Radius of the marker disc, mm.
pub const MARKER_RADIUS_MM: f64 = 4.0;
/// Reflectance of the marker disc and of the plate (0–1).
pub const REFLECTANCE: (f32, f32) = (0.95, 0.05);

/// Builds the scene (see the module docs).
pub fn build() -> Result<Scene> {
    let mut b = SceneBuilder::new("tcp-marker");
    let dark = b.material("black plate", REFLECTANCE.1)?;
    let bright = b.material("reflective marker", REFLECTANCE.0)?;
    b.part("plate", &box_mesh([200.0, 200.0, 5.0], 20.0)?, at(800.0, 0.0, 2.5), dark, &[])?;
    let disc = cylinder(MARKER_RADIUS_MM, 0.05, 96)?;
    b.part("marker", &disc, at(800.0, 0.0, 5.0), bright, &[("radius_mm", MARKER_RADIUS_MM)])?;
    Ok(b.finish(MARKER_TOP_MM))
}
