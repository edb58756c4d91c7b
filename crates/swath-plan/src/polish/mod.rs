//! Polishing paths from a part measurement (docs/trajectory.md, "Polishing paths"): a disc or
//! cylinder tool of radius R, its axis vertical, held against the rim at the rim height — its
//! centre R − contact offset outward from the rim along the border's 2D normal ([`offset`]) —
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
use offset::{clean_border, contacts, distance_to_border, Contact};

/// How to polish: the tool's radius and how far it presses into the rim (mm), the largest turn
/// between centres rolling round a corner (rad), approach distance (mm), speeds (mm/s), the tool.
#[derive(Debug, Clone, PartialEq)]
pub struct PolishOptions {
    /// Tool (disc) radius R, mm, > 0.
    pub tool_radius_mm: f64,
    /// Contact offset δ, mm, 0 ≤ δ < R: the tool centre is R − δ from the rim.
    pub contact_offset_mm: f64,
    /// The largest turn of the normal between two centres at a corner, rad (> 0).
    pub max_turn_rad: f64,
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
    /// Contacts whose centre is closer to the border polygon than R − δ by more than 1 µm
    /// (a concave stretch narrower than the tool: it would cut deeper than the offset).
    pub gouging: usize,
    /// The deepest such overcut, mm (0 when none).
    pub worst_overcut_mm: f64,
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
    let list = contacts(&border, d, options.max_turn_rad)?;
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
    let overcuts: Vec<f64> = list.iter().map(|c| d - distance_to_border(c.centre, &border)).filter(|o| *o > 1e-6).collect();
    Ok(PolishPlan {
        targets,
        part: number,
        centre_distance_mm: d,
        rim_height_mm: h,
        border_points: border.len(),
        contacts: list.len(),
        gouging: overcuts.len(),
        worst_overcut_mm: overcuts.iter().copied().fold(0.0, f64::max),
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
    if !(o.max_turn_rad.is_finite() && o.max_turn_rad > 0.0) {
        return bad("max turn", format!("{}° must be finite and > 0", o.max_turn_rad.to_degrees()));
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
