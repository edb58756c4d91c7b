//! `steel-node`: a welded steel node — an HEA 200 beam segment with an SHS 40×40×3 post
//! standing on its top flange and an RO 42.5×2.5 round tube welded on at 45°.
//!
//! Placement (base frame): the beam lies along y, centred at x = 800, y = 0, from y = −200 to
//! y = +200, its bottom flange on z = 0, top flange top face at z = 190.
//!
//! * "hea200" — h = 190, b = 200, t_w = 6.5, t_f = 10, root radius r = 18 mm, each root fillet
//!   tessellated with [`FILLET_SEGMENTS`] chords (the chords add 4·n·r²/2·(φ − sin φ),
//!   φ = π/(2n), ≈ 6.5 mm² to the 53.83 cm² section). Part frame: the section's bottom centre
//!   at the beam end y = +200, x across the flanges, y up the web, z along the beam towards −y
//!   (`base_from_part` = translation (800, 200, 0) · Rx(+90°)).
//! * "shs40x40x3" — EN 10219 cold-formed square hollow section, 40 × 40 × 3 mm, outer corner
//!   radius 2·t = 6 mm, inner 3 mm (area 4.21 cm²), 150 mm high, open top (the hollow shows),
//!   standing on the top flange at (800, −100, 190). Part frame at its foot centre, axes as base.
//! * "ro42.5x2.5" — round tube, outer Ø 42.5, wall 2.5, its axis through (800, 60, 190) leaning
//!   45° from vertical towards +y. Its lower end is cut exactly by the flange plane z = 190 (an
//!   elliptical annulus lying on the flange, semi-axes 21.25 and 30.05 mm — the weld seam is not
//!   modelled), its upper end is square to the axis 150 mm along it. Part frame at the axis
//!   foot on the flange, axes as base.
//!
//! Every part is a closed, outward-oriented mesh; parts touch but are not merged.
//! Scan centre: the top-flange centre (800, 0, 190).

use super::at;
use crate::error::Result;
use crate::primitives::{extruded_polygon, leaning_tube, rounded_rect_tube};
use crate::scene::{Scene, SceneBuilder};
use crate::seam_truth::TrueJunction;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
use swath_geom::{Iso3, Vector3};

/// HEA 200 section: height, flange width, web thickness, flange thickness, root radius (mm).
pub const HEA200_MM: [f64; 5] = [190.0, 200.0, 6.5, 10.0, 18.0];
/// Beam length, mm.
pub const BEAM_LENGTH_MM: f64 = 400.0;
/// Chords per root fillet.
pub const FILLET_SEGMENTS: u32 = 8;
/// SHS: outer size, wall, outer corner radius, height (mm).
pub const SHS_MM: [f64; 4] = [40.0, 3.0, 6.0, 150.0];
/// RO tube: outer diameter, wall, axis length above the flange (mm).
pub const RO_MM: [f64; 3] = [42.5, 2.5, 150.0];
/// Lean of the RO tube from vertical, rad.
pub const RO_LEAN_RAD: f64 = FRAC_PI_4;
/// Where the SHS stands on the top flange: its foot centre (x, y), mm, base frame.
pub const SHS_FOOT_XY: [f64; 2] = [800.0, -100.0];
/// Where the RO tube's axis meets the top flange (x, y), mm, base frame.
pub const RO_FOOT_XY: [f64; 2] = [800.0, 60.0];
/// Chords per corner of the SHS's rounded outline.
const SHS_CORNER_SEGMENTS: u32 = 4;

/// The node's true concave junctions on the top flange (z = h = 190), from the dimensions
/// above: the SHS's outer outline (corner radius 6 mm, tessellated as the mesh is) and the RO
/// tube's elliptical foot (semi-axes r and r / cos 45°, sampled every 0.5°) — the two welds —
/// and the inner outlines inside each hollow section (junctions, not welds).
pub fn weld_junctions() -> Vec<TrueJunction> {
    let z = HEA200_MM[0];
    let [size, wall, corner, _] = SHS_MM;
    let [diameter, ro_wall, _] = RO_MM;
    let (shs, ro) = (SHS_FOOT_XY, RO_FOOT_XY);
    let junction = |name, polygon, weld| TrueJunction { name, polygon, plane_z: z, weld };
    vec![
        junction("shs outer", rounded_square(shs, 0.5 * size, corner), true),
        junction("shs inner", rounded_square(shs, 0.5 * size - wall, corner - wall), false),
        junction("ro outer", leaning_tube_foot(ro, 0.5 * diameter), true),
        junction("ro inner", leaning_tube_foot(ro, 0.5 * diameter - ro_wall), false),
    ]
}

/// A rounded square's outline about `centre`: half-size, corner radius, [`SHS_CORNER_SEGMENTS`]
/// chords per corner (as `rounded_rect_tube` tessellates it), counter-clockwise.
fn rounded_square(centre: [f64; 2], half: f64, radius: f64) -> Vec<[f64; 2]> {
    let c = half - radius;
    let n = SHS_CORNER_SEGMENTS;
    let mut out = Vec::new();
    for (q, (sx, sy)) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)].into_iter().enumerate() {
        for k in 0..=n {
            let a = FRAC_PI_2 * (q as f64 + f64::from(k) / f64::from(n));
            out.push([centre[0] + sx * c + radius * a.cos(), centre[1] + sy * c + radius * a.sin()]);
        }
    }
    out
}

/// The ellipse where a tube of `radius` leaning [`RO_LEAN_RAD`] toward +y, its axis through
/// `centre` on the flange, meets the flange plane; every 0.5°.
fn leaning_tube_foot(centre: [f64; 2], radius: f64) -> Vec<[f64; 2]> {
    let b = radius / RO_LEAN_RAD.cos();
    (0..720).map(|k| (f64::from(k) * 0.5).to_radians()).map(|t| [centre[0] + radius * t.cos(), centre[1] + b * t.sin()]).collect()
}

/// Exact cross-section area of an I-section with circular root fillets, mm²:
/// 2·b·t_f + (h − 2·t_f)·t_w + (4 − π)·r².
pub fn i_section_area_mm2([h, b, tw, tf, r]: [f64; 5]) -> f64 {
    2.0 * b * tf + (h - 2.0 * tf) * tw + (4.0 - PI) * r * r
}

/// Counter-clockwise I-section outline (x across, y up, bottom centre at the origin, mm) with
/// each root fillet drawn as `fillet_segments` chords.
pub fn i_section_outline([h, b, tw, tf, r]: [f64; 5], fillet_segments: u32) -> Vec<[f64; 2]> {
    let (hb, hw) = (0.5 * b, 0.5 * tw);
    let arc = |centre: [f64; 2], from_deg: f64, to_deg: f64| -> Vec<[f64; 2]> {
        (0..=fillet_segments)
            .map(|s| {
                let a = (from_deg + (to_deg - from_deg) * f64::from(s) / f64::from(fillet_segments)).to_radians();
                [centre[0] + r * a.cos(), centre[1] + r * a.sin()]
            })
            .collect()
    };
    let mut outline = vec![[-hb, 0.0], [hb, 0.0], [hb, tf]];
    outline.extend(arc([hw + r, tf + r], 270.0, 180.0));
    outline.extend(arc([hw + r, h - tf - r], 180.0, 90.0));
    outline.extend([[hb, h - tf], [hb, h], [-hb, h], [-hb, h - tf]]);
    outline.extend(arc([-hw - r, h - tf - r], 90.0, 0.0));
    outline.extend(arc([-hw - r, tf + r], 0.0, -90.0));
    outline.push([-hb, tf]);
    outline
}

/// Builds the scene (see the module docs).
pub fn build() -> Result<Scene> {
    let mut scene = SceneBuilder::new("steel-node");
    let steel = scene.material("structural-steel", 0.35)?;
    let [h, b, tw, tf, r] = HEA200_MM;
    let beam = extruded_polygon(&i_section_outline(HEA200_MM, FILLET_SEGMENTS), BEAM_LENGTH_MM)?;
    let base_from_beam = Iso3::new(Vector3::new(800.0, 0.5 * BEAM_LENGTH_MM, 0.0), Vector3::x() * FRAC_PI_2);
    scene.part(
        "hea200",
        &beam,
        base_from_beam,
        steel,
        &[
            ("height_mm", h),
            ("flange_width_mm", b),
            ("web_thickness_mm", tw),
            ("flange_thickness_mm", tf),
            ("root_radius_mm", r),
            ("length_mm", BEAM_LENGTH_MM),
            ("section_area_mm2", i_section_area_mm2(HEA200_MM)),
        ],
    )?;
    let [size, wall, corner, height] = SHS_MM;
    scene.part(
        "shs40x40x3",
        &rounded_rect_tube(size, size, wall, corner, height, SHS_CORNER_SEGMENTS)?,
        at(SHS_FOOT_XY[0], SHS_FOOT_XY[1], h),
        steel,
        &[("width_mm", size), ("wall_mm", wall), ("outer_corner_radius_mm", corner), ("height_mm", height)],
    )?;
    let [diameter, ro_wall, length] = RO_MM;
    scene.part(
        "ro42.5x2.5",
        &leaning_tube(0.5 * diameter, 0.5 * diameter - ro_wall, length, RO_LEAN_RAD, 96)?,
        at(RO_FOOT_XY[0], RO_FOOT_XY[1], h),
        steel,
        &[("outer_diameter_mm", diameter), ("wall_mm", ro_wall), ("axis_length_mm", length), ("lean_rad", RO_LEAN_RAD)],
    )?;
    Ok(scene.finish([800.0, 0.0, h]))
}
