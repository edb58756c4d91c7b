//! Polishing paths from a part measurement (docs/trajectory.md, "Polishing paths"): a disc or
//! cylinder tool of radius R, its axis vertical, held against the rim at the rim height — its
//! centre R − contact offset outward from the rim along the border's 2D normal, and from the
//! whole rim polygon ([`offset`]) —
//! around the border in its clockwise order, back to the first contact; an approach and a
//! retreat further outward. The measurement's frame (x, y on the support, z height), mm, mm/s.

pub mod input;
pub mod offset;

use nalgebra::{Quaternion, Translation3};
use serde::Serialize;
use swath_geom::{Iso3, UnitQuat};

use crate::error::{Error, Result};
use crate::path_target::{plan_of, PathTarget, Role};
use crate::plan::{Plan, Target, Tool};
use input::PartRim;
use offset::{clean_border, contacts, distance_to_border, Contact, ContactRule};

/// How to polish: the tool's radius and how far it presses into the rim (mm), the largest turn
/// the normal's window and chord tolerance (mm), approach distance (mm), speeds (mm/s), the tool.
#[derive(Debug, Clone, PartialEq)]
pub struct PolishOptions {
    /// Tool (disc) radius R, mm, > 0.
    pub tool_radius_mm: f64,
    /// Contact offset δ, mm, 0 ≤ δ < R: the tool centre is R − δ from the rim.
    pub contact_offset_mm: f64,
    /// Arc length either side of a border point over which its normal is taken, mm (≥ 0; 0:
    /// its two neighbours). A measured rim is jagged at its cell size: a few cells smooth it.
    pub normal_window_mm: f64,
    /// The straight moves between centres stay within this of R − δ from the rim, mm (> 0).
    pub chord_tolerance_mm: f64,
    /// Approach and retreat: this much further outward than the first/last contact, mm (≥ 0).
    pub approach_mm: f64,
    /// Speed along the rim, mm/s.
    pub speed_mm_s: f64,
    /// Speed of the approach, the move onto the rim and the retreat, mm/s.
    pub approach_speed_mm_s: f64,
    /// The tool (`flange_from_tcp`, mm; the TCP at the disc's centre, z along its axis).
    pub tool: Tool,
}

/// A polishing plan: the targets and what they measure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PolishPlan {
    /// Targets in order (PLAN.json's `targets`, with role, part and border point).
    pub targets: Vec<PathTarget>,
    /// The part polished, from 1.
    pub part: usize,
    /// Tool centre distance from the rim, R − δ, mm.
    pub centre_distance_mm: f64,
    /// The rim height the tool works at, mm.
    pub rim_height_mm: f64,
    /// Border points used (repeats dropped).
    pub border_points: usize,
    /// Contacts (targets on the rim, without the closing one).
    pub contacts: usize,
    /// Contacts pushed out more than 1 µm to keep R − δ from the whole rim: their border point
    /// is in a jag or a concave stretch narrower than the tool, which it cannot reach.
    pub pushed: usize,
    /// The largest push, mm (0 when none).
    pub worst_push_mm: f64,
    /// The largest difference between a centre's distance to the rim polygon and R − δ, mm
    /// (≈ 1e-10: the tool never cuts deeper than the offset at a target).
    pub worst_distance_error_mm: f64,
}

impl PolishPlan {
    /// The plan as PLAN.json (for `swath plan export`).
    pub fn plan(&self) -> Plan {
        plan_of(&self.targets)
    }
}

/// The polishing plan of part `number` (from 1), `rim` as measured.
///
/// # Errors
/// [`Error::Input`] naming the option out of range or the border at fault (fewer than three
/// distinct points, not clockwise, turning back on itself).
pub fn polish_plan(number: usize, rim: &PartRim, options: &PolishOptions) -> Result<PolishPlan> {
    check_options(options, rim)?;
    let d = options.tool_radius_mm - options.contact_offset_mm;
    let border = clean_border(&rim.border)?;
    let rule = ContactRule { distance_mm: d, window_mm: options.normal_window_mm, chord_tolerance_mm: options.chord_tolerance_mm };
    let list = contacts(&border, &rule)?;
    let h = rim.border_height_mm;
    let target = |c: [f64; 2], speed: f64, role: Role, point: Option<usize>| PathTarget {
        target: Target::new(&tool_pose(c, h), 0, Some(speed), Some(options.tool.clone())),
        role,
        source: number,
        point,
        extrapolated: None,
    };
    let (fast, slow) = (options.approach_speed_mm_s, options.speed_mm_s);
    let outward = |c: &Contact| [c.centre[0] + options.approach_mm * c.normal[0], c.centre[1] + options.approach_mm * c.normal[1]];
    let mut targets = Vec::with_capacity(list.len() + 3);
    if options.approach_mm > 0.0 {
        targets.push(target(outward(&list[0]), fast, Role::Approach, None));
    }
    for (k, c) in list.iter().enumerate() {
        targets.push(target(c.centre, if k == 0 { fast } else { slow }, Role::Polish, Some(c.point)));
    }
    targets.push(target(list[0].centre, slow, Role::Polish, Some(list[0].point)));
    if options.approach_mm > 0.0 {
        targets.push(target(outward(&list[0]), fast, Role::Retreat, None));
    }
    let pushes: Vec<f64> = list.iter().map(|c| c.pushed_mm).filter(|p| *p > 1e-3).collect();
    let error = list.iter().map(|c| (distance_to_border(c.centre, &border) - d).abs()).fold(0.0, f64::max);
    Ok(PolishPlan {
        targets,
        part: number,
        centre_distance_mm: d,
        rim_height_mm: h,
        border_points: border.len(),
        contacts: list.len(),
        pushed: pushes.len(),
        worst_push_mm: pushes.iter().copied().fold(0.0, f64::max),
        worst_distance_error_mm: error,
    })
}

/// The tool at centre `c` (mm) and height `h` (mm): axis vertical pointing down (z = −z of the
/// frame), x along +x, y = z × x = −y — one orientation all round, so the wrist never winds up.
fn tool_pose(c: [f64; 2], h: f64) -> Iso3 {
    let down = UnitQuat::new_unchecked(Quaternion::new(0.0, 1.0, 0.0, 0.0)); // Rx(180°), exactly
    Iso3::from_parts(Translation3::new(c[0], c[1], h), down)
}

fn check_options(o: &PolishOptions, rim: &PartRim) -> Result<()> {
    let bad = |field: &str, message: String| Err(Error::Input { input: "options", field: field.into(), message });
    if !(o.tool_radius_mm.is_finite() && o.tool_radius_mm > 0.0) {
        return bad("tool radius", format!("{} mm must be finite and > 0", o.tool_radius_mm));
    }
    if !(o.contact_offset_mm.is_finite() && o.contact_offset_mm >= 0.0 && o.contact_offset_mm < o.tool_radius_mm) {
        return bad("contact offset", format!("{} mm must be ≥ 0 and < the tool radius {} mm", o.contact_offset_mm, o.tool_radius_mm));
    }
    if !(o.normal_window_mm.is_finite() && o.normal_window_mm >= 0.0) {
        return bad("normal window", format!("{} mm must be finite and ≥ 0", o.normal_window_mm));
    }
    if !(o.chord_tolerance_mm.is_finite() && o.chord_tolerance_mm > 0.0) {
        return bad("chord tolerance", format!("{} mm must be finite and > 0", o.chord_tolerance_mm));
    }
    if !(o.approach_mm.is_finite() && o.approach_mm >= 0.0) {
        return bad("approach", format!("{} mm must be finite and ≥ 0", o.approach_mm));
    }
    for (name, v) in [("speed", o.speed_mm_s), ("approach speed", o.approach_speed_mm_s)] {
        if !(v.is_finite() && v > 0.0) {
            return bad(name, format!("{v} mm/s must be finite and > 0"));
        }
    }
    if !rim.border_height_mm.is_finite() {
        return Err(Error::Input { input: "measurement", field: "border_height_mm".into(), message: "is not finite".into() });
    }
    Ok(())
}
