//! Weld paths from detected seams (docs/trajectory.md, "Weld paths"): per seam an approach
//! target on the torch axis, the torch at every seam point (its frame from the two surface
//! normals, [`torch`]), back to the first point on a closed seam, and a retreat on the torch
//! axis. Extrapolated seam points are kept and flagged. Base frame (the seams' frame), mm, mm/s.

pub mod input;
pub mod torch;

use nalgebra::Translation3;
use serde::Serialize;
use swath_geom::{Iso3, Vector3};

use crate::error::{Error, Result};
use crate::path_target::{plan_of, PathTarget, Role};
use crate::plan::{Plan, Target, Tool};
use input::WeldSeam;
use torch::{torch_rotation, TorchAngles};

/// How to weld: torch angles (rad), approach/retreat distance along the torch axis (mm; 0: no
/// approach or retreat targets), speeds (mm/s) and the torch.
#[derive(Debug, Clone, PartialEq)]
pub struct WeldOptions {
    /// Work and travel angles.
    pub angles: TorchAngles,
    /// Approach and retreat distance back along the torch axis, mm (≥ 0).
    pub approach_mm: f64,
    /// Welding (travel) speed along the seam, mm/s.
    pub speed_mm_s: f64,
    /// Speed of the approach, the plunge onto the first point and the retreat, mm/s.
    pub approach_speed_mm_s: f64,
    /// The torch (`flange_from_tcp`, mm; the TCP at the wire tip, z along the torch).
    pub tool: Tool,
}

/// A weld plan: the targets of every seam in order, and a summary per seam.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WeldPlan {
    /// All targets, seam after seam (PLAN.json's `targets`, with role, seam and flag).
    pub targets: Vec<PathTarget>,
    /// One per seam welded.
    pub seams: Vec<SeamSummary>,
}

/// What one seam became.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeamSummary {
    /// The seam's number in the input, from 1.
    pub seam: usize,
    /// Its seam points (weld targets, without the closing one).
    pub points: usize,
    /// Of them, extrapolated.
    pub extrapolated: usize,
    /// Length welded, mm (with the closing segment when closed).
    pub length_mm: f64,
    /// Closed seam: welded back to its first point.
    pub closed: bool,
}

impl WeldPlan {
    /// The plan as PLAN.json (for `swath plan export`).
    pub fn plan(&self) -> Plan {
        plan_of(&self.targets)
    }
}

/// The weld plan of `seams` (`numbers[k]`: seam k's number in the input, from 1).
///
/// # Errors
/// [`Error::Input`] naming the option out of range (angles within ±89°, a negative approach,
/// a speed not > 0) or the seam point whose normals give no torch frame.
pub fn weld_plan(seams: &[(usize, WeldSeam)], options: &WeldOptions) -> Result<WeldPlan> {
    check_options(options)?;
    let mut plan = WeldPlan { targets: Vec::new(), seams: Vec::new() };
    for (number, seam) in seams {
        seam_targets(*number, seam, options, &mut plan)?;
    }
    Ok(plan)
}

fn seam_targets(number: usize, seam: &WeldSeam, options: &WeldOptions, plan: &mut WeldPlan) -> Result<()> {
    let mut poses = Vec::with_capacity(seam.points.len());
    for (j, p) in seam.points.iter().enumerate() {
        let rotation = torch_rotation(p, options.angles).map_err(|m| Error::Input {
            input: "seams.json",
            field: format!("seams[{}].normals[{j}]", number - 1),
            message: m,
        })?;
        poses.push(Iso3::from_parts(Translation3::from(p.position), rotation));
    }
    let target = |pose: &Iso3, speed: f64, role: Role, point: Option<usize>| PathTarget {
        target: Target::new(pose, 0, Some(speed), Some(options.tool.clone())),
        role,
        source: number,
        point,
        extrapolated: point.map(|j| seam.points[j].extrapolated),
    };
    let (fast, slow) = (options.approach_speed_mm_s, options.speed_mm_s);
    if options.approach_mm > 0.0 {
        plan.targets.push(target(&off_axis(&poses[0], options.approach_mm), fast, Role::Approach, None));
    }
    for (j, pose) in poses.iter().enumerate() {
        plan.targets.push(target(pose, if j == 0 { fast } else { slow }, Role::Weld, Some(j)));
    }
    let closing = seam.closed && poses.len() > 2;
    if closing {
        plan.targets.push(target(&poses[0], slow, Role::Weld, Some(0)));
    }
    if options.approach_mm > 0.0 {
        let last = if closing { &poses[0] } else { &poses[poses.len() - 1] };
        plan.targets.push(target(&off_axis(last, options.approach_mm), fast, Role::Retreat, None));
    }
    plan.seams.push(SeamSummary {
        seam: number,
        points: seam.points.len(),
        extrapolated: seam.points.iter().filter(|p| p.extrapolated).count(),
        length_mm: seam_length(seam, closing),
        closed: closing,
    });
    Ok(())
}

/// `pose` moved `distance` mm back along its own z axis (the torch axis), same orientation.
fn off_axis(pose: &Iso3, distance: f64) -> Iso3 {
    let z: Vector3 = pose.rotation * Vector3::z();
    Iso3::from_parts(Translation3::from(pose.translation.vector - distance * z), pose.rotation)
}

fn seam_length(seam: &WeldSeam, closing: bool) -> f64 {
    let p: Vec<Vector3> = seam.points.iter().map(|p| p.position).collect();
    let open: f64 = p.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
    if closing {
        open + (p[0] - p[p.len() - 1]).norm()
    } else {
        open
    }
}

fn check_options(o: &WeldOptions) -> Result<()> {
    let limit = 89f64.to_radians();
    let bad = |field: &str, message: String| Err(Error::Input { input: "options", field: field.into(), message });
    for (name, v) in [("work angle", o.angles.work_rad), ("travel angle", o.angles.travel_rad)] {
        if !(v.is_finite() && v.abs() <= limit) {
            return bad(name, format!("{:.3}° must be within ±89°", v.to_degrees()));
        }
    }
    if !(o.approach_mm.is_finite() && o.approach_mm >= 0.0) {
        return bad("approach", format!("{} mm must be finite and ≥ 0", o.approach_mm));
    }
    for (name, v) in [("speed", o.speed_mm_s), ("approach speed", o.approach_speed_mm_s)] {
        if !(v.is_finite() && v > 0.0) {
            return bad(name, format!("{v} mm/s must be finite and > 0"));
        }
    }
    Ok(())
}
