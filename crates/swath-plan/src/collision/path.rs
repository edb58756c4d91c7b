//! The collision check of a plan: every target, and the move into every target sampled as the
//! robot runs it (TCP rotation by slerp; translation linear for a LIN move, along the circle
//! through the auxiliary point for a CIRC move) at steps of at most `step_mm` and `step_rad`. A carried body closer to an obstacle than the margin (or meeting it) is a
//! collision, reported like an unreachable target: at a target with its index, between targets
//! with the later index and the pair.

use serde::Serialize;
use swath_geom::interpolate::interpolate;
use swath_geom::{Iso3, Point3, UnitQuat, Vector3};

use super::obb::{Contact, Obb};
use super::{Attach, Body, Obstacle, Shape};
use crate::families::arc::circle_through;
use crate::plan::ResolvedTarget;
use crate::robot::reach::{CollisionAt, Unreachable, UnreachableTarget};

/// How the collision check judges.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CollisionOptions {
    /// A body nearer than this to an obstacle collides, mm (0: only touching or meeting).
    pub margin_mm: f64,
    /// Largest TCP translation between two checked poses of a move, mm.
    pub step_mm: f64,
    /// Largest TCP rotation between two checked poses of a move, rad.
    pub step_rad: f64,
    /// Clearances up to this are measured and reported, mm (farther obstacles are not looked at).
    pub report_within_mm: f64,
}

impl Default for CollisionOptions {
    /// No margin, 2 mm / 1° steps, clearances measured up to 25 mm.
    fn default() -> Self {
        Self { margin_mm: 0.0, step_mm: 2.0, step_rad: 1f64.to_radians(), report_within_mm: 25.0 }
    }
}

/// The collision check of a whole plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CollisionReport {
    /// The carried bodies checked.
    pub bodies: Vec<String>,
    /// The obstacles checked (the part first when given).
    pub obstacles: Vec<String>,
    /// The margin, mm.
    pub margin_mm: f64,
    /// Poses checked: the targets and the samples of the moves between them.
    pub poses_checked: usize,
    /// The smallest body–obstacle distance found over all poses, mm (negative: the deepest
    /// penetration); absent when nothing came within `report_within_mm`.
    pub min_clearance_mm: Option<f64>,
    /// Each target's smallest distance at the target itself, mm (absent: nothing within
    /// `report_within_mm`).
    pub target_clearance_mm: Vec<Option<f64>>,
    /// The collisions, in plan order (a target's own before the move into the next).
    pub collisions: Vec<UnreachableTarget>,
}

/// The worst body–obstacle pair at one pose: (body, obstacle, contact).
type Worst = Option<(usize, usize, Contact)>;

/// Checks `bodies` against `obstacles` at every target and along every move of `targets`.
pub fn check_collisions(
    bodies: &[Body],
    obstacles: &[Obstacle],
    targets: &[ResolvedTarget],
    options: &CollisionOptions,
) -> CollisionReport {
    let radius = options.report_within_mm.max(options.margin_mm).max(0.0);
    let mut report = CollisionReport {
        bodies: bodies.iter().map(|b| b.name.clone()).collect(),
        obstacles: obstacles.iter().map(|o| o.name.clone()).collect(),
        margin_mm: options.margin_mm,
        poses_checked: 0,
        min_clearance_mm: None,
        target_clearance_mm: Vec::new(),
        collisions: Vec::new(),
    };
    let note = |report: &mut CollisionReport, worst: &Worst| {
        report.poses_checked += 1;
        if let Some((_, _, c)) = worst {
            report.min_clearance_mm = Some(report.min_clearance_mm.map_or(c.distance_mm, |m: f64| m.min(c.distance_mm)));
        }
    };
    for (index, target) in targets.iter().enumerate() {
        if index > 0 {
            let worst = check_move(bodies, obstacles, &targets[index - 1], target, options, radius, &mut |w| note(&mut report, w));
            if let Some((fraction, (b, o, c))) = worst.filter(|(_, (_, _, c))| c.distance_mm < options.margin_mm) {
                report.collisions.push(collision(index, bodies, obstacles, (b, o, c), options, Some(([index - 1, index], fraction))));
            }
        }
        let worst = check_pose(bodies, obstacles, &target.base_from_tcp, tool_of(target), radius);
        note(&mut report, &worst);
        report.target_clearance_mm.push(worst.map(|(_, _, c)| c.distance_mm));
        if let Some(hit) = worst.filter(|(_, _, c)| c.distance_mm < options.margin_mm) {
            report.collisions.push(collision(index, bodies, obstacles, hit, options, None));
        }
    }
    report
}

/// The worst pose of the move from `a` to `b` (its fraction and pair), the ends excluded.
fn check_move(
    bodies: &[Body],
    obstacles: &[Obstacle],
    a: &ResolvedTarget,
    b: &ResolvedTarget,
    options: &CollisionOptions,
    radius: f64,
    note: &mut dyn FnMut(&Worst),
) -> Option<(f64, (usize, usize, Contact))> {
    let (pa, pb) = (&a.base_from_tcp, &b.base_from_tcp);
    let arc = b.circ_aux_mm.and_then(|aux| {
        let p = |v: &Vector3| Point3::from(*v);
        circle_through(&p(&pa.translation.vector), &Point3::from(aux), &p(&pb.translation.vector))
    });
    let distance = arc.map_or((pb.translation.vector - pa.translation.vector).norm(), |c| c.radius_mm * c.sweep_rad);
    let angle = pa.rotation.angle_to(&pb.rotation);
    let steps = (distance / options.step_mm.max(1e-3)).max(angle / options.step_rad.max(1e-6)).ceil().clamp(1.0, 1e6) as usize;
    let mut worst: Option<(f64, (usize, usize, Contact))> = None;
    for k in 1..steps {
        let fraction = k as f64 / steps as f64;
        let mut pose = interpolate(pa, pb, fraction);
        if let Some(c) = &arc {
            // A CIRC move: the position on the circle, the same share of the sweep.
            let turn = UnitQuat::from_scaled_axis(c.axis * (c.sweep_rad * fraction));
            pose.translation.vector = c.centre.coords + turn * (pa.translation.vector - c.centre.coords);
        }
        let here = check_pose(bodies, obstacles, &pose, tool_of(b), radius);
        note(&here);
        if let Some(hit) = here {
            if worst.is_none_or(|(_, (_, _, c))| hit.2.distance_mm < c.distance_mm) {
                worst = Some((fraction, hit));
            }
        }
    }
    worst
}

/// The target's `flange_from_tcp` (identity without a tool).
fn tool_of(target: &ResolvedTarget) -> Iso3 {
    target.tool.as_ref().map_or(Iso3::identity(), |t| t.flange_from_tcp)
}

/// The nearest body–obstacle pair within `radius` at one TCP pose.
fn check_pose(bodies: &[Body], obstacles: &[Obstacle], base_from_tcp: &Iso3, flange_from_tcp: Iso3, radius: f64) -> Worst {
    let base_from_flange = base_from_tcp * flange_from_tcp.inverse();
    let mut worst: Worst = None;
    for (bi, body) in bodies.iter().enumerate() {
        let frame = match body.attach {
            Attach::Flange => base_from_flange * body.attach_from_body,
            Attach::Tcp => base_from_tcp * body.attach_from_body,
        };
        let obb = Obb::new(frame, body.half_mm);
        for (oi, obstacle) in obstacles.iter().enumerate() {
            if let Some(c) = nearest(&obb, obstacle, radius) {
                if worst.is_none_or(|(_, _, w)| c.distance_mm < w.distance_mm) {
                    worst = Some((bi, oi, c));
                }
            }
        }
    }
    worst
}

/// The nearest contact of a box with an obstacle within `radius`: for a mesh, over its nearby
/// triangles (meeting: the deepest per-triangle overlap, the depth below the face it crosses);
/// for a box obstacle, the two boxes' own separating-axis depth when they meet (containment
/// included) and the distance to its 12 triangles when apart.
fn nearest(obb: &Obb, obstacle: &Obstacle, radius: f64) -> Option<Contact> {
    let mut best: Option<Contact> = None;
    let from_centre = |c: &Contact| (0..3).map(|k| (c.point[k] - centre(obb)[k]).powi(2)).sum::<f64>();
    let mut keep = |tri: &[[f64; 3]; 3]| {
        let c = obb.contact(tri);
        // The nearer wins; of equals (1e-9 mm), the one whose point is nearer the box centre.
        let better = |b: &Contact| {
            c.distance_mm < b.distance_mm - 1e-9 || (c.distance_mm <= b.distance_mm + 1e-9 && from_centre(&c) < from_centre(b))
        };
        if c.distance_mm <= radius && best.as_ref().is_none_or(better) {
            best = Some(c);
        }
    };
    match &obstacle.shape {
        Shape::Mesh(caster) => {
            let (lo, hi) = obb.bounds(radius);
            caster.for_each_in_box(lo, hi, |_, tri| {
                keep(tri);
                true
            });
            best
        }
        Shape::Solid(solid, triangles) => match obb.overlap_depth(solid) {
            Some(depth) => Some(Contact { distance_mm: -depth, point: solid.nearest_point(centre(obb)) }),
            None => {
                triangles.iter().for_each(&mut keep);
                best
            }
        },
    }
}

fn centre(b: &Obb) -> [f64; 3] {
    let t = b.frame_from_box.translation.vector;
    [t.x, t.y, t.z]
}

/// The report entry of a collision at `index` (or on the move `between`, at `fraction`).
fn collision(
    index: usize,
    bodies: &[Body],
    obstacles: &[Obstacle],
    (b, o, c): (usize, usize, Contact),
    options: &CollisionOptions,
    on_move: Option<([usize; 2], f64)>,
) -> UnreachableTarget {
    let detail = Unreachable::Collision(Box::new(CollisionAt {
        body: bodies[b].name.clone(),
        obstacle: obstacles[o].name.clone(),
        point: c.point.map(|v| (v * 1e3).round() / 1e3 + 0.0), // + 0.0: no "-0.0" in reports
        distance_mm: c.distance_mm,
        margin_mm: options.margin_mm,
        between: on_move.map(|(pair, _)| pair),
        fraction: on_move.map(|(_, f)| f),
    }));
    UnreachableTarget { index, reason: detail.describe(), detail }
}
