//! `ceramic-plates`: three ceramic parts lying on a conveyor belt.
//!
//! Placement (base frame = belt frame): the belt surface is the plane z = 0, running along x;
//! the belt itself is a 1200 × 400 × 10 mm slab (x ∈ [200, 1400], y ∈ [−200, 200],
//! z ∈ [−10, 0]). The parts stand on it, spaced along x, each part frame at the centre of its
//! bottom face (z = 0), axes as base:
//!
//! * "circular" at x = 650: radius 50 mm, height 94.4 mm, [`ROUND_SEGMENTS`] facets around
//!   (chordal error 50·(1 − cos(π/256)) = 0.0038 mm).
//! * "oval" at x = 800: semi-axes 45 mm (along x) and 30 mm (along y), height 19 mm, the
//!   ellipse drawn through [`ROUND_SEGMENTS`] points.
//! * "rectangular" at x = 950: shortest centre-to-border distance 52.5 mm (half side along x)
//!   and longest 85 mm (half diagonal), so the half side along y is √(85² − 52.5²) = 66.849 mm;
//!   sharp corners; height 17 mm.
//!
//! Scan centre: the middle of the belt under the oval (800, 0, 0).

use super::at;
use crate::error::Result;
use crate::primitives::{box_mesh, cylinder, extruded_polygon};
use crate::scene::{Scene, SceneBuilder};
use std::f64::consts::TAU;

/// Facets around the circular and oval parts.
pub const ROUND_SEGMENTS: u32 = 256;
/// Circular part: radius, height (mm).
pub const CIRCULAR_MM: [f64; 2] = [50.0, 94.4];
/// Oval part: semi-axis along x, semi-axis along y, height (mm).
pub const OVAL_MM: [f64; 3] = [45.0, 30.0, 19.0];
/// Rectangular part: shortest and longest centre-to-border distance, height (mm).
pub const RECTANGULAR_MM: [f64; 3] = [52.5, 85.0, 17.0];

/// Half side along y of the rectangular part, mm: √(longest² − shortest²).
pub fn rectangular_half_long_side_mm() -> f64 {
    let [short, long, _] = RECTANGULAR_MM;
    (long * long - short * short).sqrt()
}

/// Builds the scene (see the module docs).
pub fn build() -> Result<Scene> {
    let mut scene = SceneBuilder::new("ceramic-plates");
    let ceramic = scene.material("ceramic", 0.8)?;
    let belt = scene.material("belt-rubber", 0.1)?;
    let [radius, c_height] = CIRCULAR_MM;
    scene.part(
        "circular",
        &cylinder(radius, c_height, ROUND_SEGMENTS)?,
        at(650.0, 0.0, 0.0),
        ceramic,
        &[("radius_mm", radius), ("height_mm", c_height)],
    )?;
    let [ax, ay, o_height] = OVAL_MM;
    let ellipse: Vec<[f64; 2]> = (0..ROUND_SEGMENTS)
        .map(|i| {
            let a = TAU * f64::from(i) / f64::from(ROUND_SEGMENTS);
            [ax * a.cos(), ay * a.sin()]
        })
        .collect();
    scene.part(
        "oval",
        &extruded_polygon(&ellipse, o_height)?,
        at(800.0, 0.0, 0.0),
        ceramic,
        &[("semi_axis_x_mm", ax), ("semi_axis_y_mm", ay), ("height_mm", o_height)],
    )?;
    let [short, long, r_height] = RECTANGULAR_MM;
    let half_y = rectangular_half_long_side_mm();
    scene.part(
        "rectangular",
        &box_mesh([2.0 * short, 2.0 * half_y, r_height], 20.0)?.transformed(&at(0.0, 0.0, 0.5 * r_height)),
        at(950.0, 0.0, 0.0),
        ceramic,
        &[("half_side_x_mm", short), ("half_side_y_mm", half_y), ("half_diagonal_mm", long), ("height_mm", r_height)],
    )?;
    scene.part("belt", &box_mesh([1200.0, 400.0, 10.0], f64::INFINITY)?, at(800.0, 0.0, -5.0), belt, &[("thickness_mm", 10.0)])?;
    Ok(scene.finish([800.0, 0.0, 0.0]))
}
