//! Reachability of a plan: for every target, the joint solution the robot would take, or why
//! there is none (out of reach, a joint limit, the wrist singularity). Nothing is clipped: a
//! target is reachable with a configuration inside every limit and outside the singularity
//! margin, or it is listed. Along the path the configuration is kept continuous: each target
//! takes the admissible solution nearest (Euclidean, in joint space) to the one before; a
//! change of wrist sign (θ5 through 0) or a joint jump larger than the allowed one is reported
//! as a flip.

use serde::Serialize;
use swath_geom::Iso3;

use super::Arm;
use crate::plan::ResolvedTarget;

/// How the check judges.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachOptions {
    /// `base_from_robot`: where the robot's base frame sits in the plan's base frame (mm).
    pub base_from_robot: Iso3,
    /// A target whose θ5 is within this of 0 or ±π is at the wrist singularity, rad.
    pub wrist_margin_rad: f64,
    /// A joint moving more than this between two targets is a flip, rad.
    pub max_jump_rad: f64,
}

impl Default for ReachOptions {
    /// Robot at the plan's base, 5° wrist margin, 90° largest joint move.
    fn default() -> Self {
        Self { base_from_robot: Iso3::identity(), wrist_margin_rad: 5f64.to_radians(), max_jump_rad: 90f64.to_radians() }
    }
}

/// Why a target cannot be reached.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Unreachable {
    /// No joint solution puts the flange there.
    OutOfReach,
    /// Every solution has a joint outside its range; the one nearest to its range is named
    /// (1-based), with its angle and range in degrees.
    JointLimit {
        /// The joint, 1-based (j1 … j6).
        joint: usize,
        /// Its angle in the nearest solution, degrees.
        angle_deg: f64,
        /// Its range `[min, max]`, degrees.
        range_deg: [f64; 2],
    },
    /// Every solution inside the limits has θ5 within the margin of 0 or ±π (degrees).
    WristSingularity {
        /// θ5 of the solution nearest to leaving the margin, degrees.
        j5_deg: f64,
        /// The margin, degrees.
        margin_deg: f64,
    },
    /// A carried body (tool, sensor) meets an obstacle (the part, a fixture) or comes nearer
    /// than the margin, at the target or on the move into it (crate::collision).
    Collision(Box<CollisionAt>),
}

/// Where and how a carried body collides (the fields of [`Unreachable::Collision`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CollisionAt {
    /// The carried body, e.g. `sensor`.
    pub body: String,
    /// The obstacle, e.g. `part`.
    pub obstacle: String,
    /// Where, on the obstacle: its point nearest the body (meeting: nearest the body's
    /// centre), base frame, mm.
    pub point: [f64; 3],
    /// Signed distance, mm: > 0 a clearance below the margin, ≤ 0 they meet (−depth).
    pub distance_mm: f64,
    /// The margin, mm.
    pub margin_mm: f64,
    /// On a move: the targets it joins; absent at a target.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub between: Option<[usize; 2]>,
    /// On a move: how far along it (0..1) the worst pose lies.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fraction: Option<f64>,
}

impl Unreachable {
    /// A one-line reason: `out of reach`, `joint limit j3 (170.0° outside -120..158°)`,
    /// `wrist singularity (j5 2.0°, margin 5°)`, `collision: sensor with part at (800.0, 0.0,
    /// 190.0), 3.00 mm deep` (on a move: `… on the move 3→4 at 50 %, …`).
    pub fn describe(&self) -> String {
        match self {
            Self::OutOfReach => "out of reach".to_string(),
            Self::JointLimit { joint, angle_deg, range_deg } => {
                format!("joint limit j{joint} ({angle_deg:.1}° outside {}..{}°)", range_deg[0], range_deg[1])
            }
            Self::WristSingularity { j5_deg, margin_deg } => format!("wrist singularity (j5 {j5_deg:.1}°, margin {margin_deg}°)"),
            Self::Collision(c) => {
                let CollisionAt { body, obstacle, point, distance_mm, margin_mm, between, fraction } = c.as_ref();
                let [x, y, z] = point;
                let how = if *distance_mm <= 0.0 {
                    format!("{:.2} mm deep", -distance_mm)
                } else {
                    format!("{distance_mm:.2} mm clearance < {margin_mm} mm margin")
                };
                let place = match (between, fraction) {
                    (Some([a, b]), Some(f)) => format!(" on the move {a}→{b} at {:.0} %", f * 100.0),
                    _ => String::new(),
                };
                format!("collision: {body} with {obstacle} at ({x:.1}, {y:.1}, {z:.1}){place}, {how}")
            }
        }
    }
}

/// One target's verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TargetReach {
    /// The target's index in the plan.
    pub index: usize,
    /// The chosen joint angles, degrees; absent when unreachable.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub joints_deg: Option<[f64; 6]>,
    /// Why it is unreachable; absent when reachable.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unreachable: Option<Unreachable>,
    /// Admissible solutions found (inside the limits, outside the singularity margin).
    pub solutions: usize,
}

/// A configuration change between two reachable targets.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Flip {
    /// The earlier target's index.
    pub from: usize,
    /// The later target's index.
    pub to: usize,
    /// The joint that moved most, 1-based.
    pub joint: usize,
    /// How far it moved, degrees.
    pub jump_deg: f64,
    /// Whether θ5 changed sign (a wrist flip).
    pub wrist_flip: bool,
}

/// The check of a whole plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReachReport {
    /// The robot's table name.
    pub robot: String,
    /// True when every target is reachable.
    pub all_reachable: bool,
    /// Every target, in plan order.
    pub targets: Vec<TargetReach>,
    /// The unreachable targets (index and reason), in plan order.
    pub unreachable: Vec<UnreachableTarget>,
    /// Configuration changes along the path.
    pub flips: Vec<Flip>,
}

/// An unreachable target and its reason, as the report lists it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UnreachableTarget {
    /// The target's index in the plan.
    pub index: usize,
    /// The reason in words ([`Unreachable::describe`]).
    pub reason: String,
    /// The reason as data.
    pub detail: Unreachable,
}

/// Checks every target of a plan on `arm`: `robot_from_flange = base_from_robot⁻¹ ·
/// base_from_tcp · (flange_from_tcp)⁻¹` (the target's tool, identity without one).
pub fn check_plan(arm: &Arm, targets: &[ResolvedTarget], options: &ReachOptions) -> ReachReport {
    let robot_from_base = options.base_from_robot.inverse();
    let mut previous: Option<(usize, [f64; 6])> = None;
    let home = arm.spec.home_deg.map(f64::to_radians);
    let mut report = ReachReport {
        robot: arm.spec.name.to_string(),
        all_reachable: true,
        targets: Vec::new(),
        unreachable: Vec::new(),
        flips: Vec::new(),
    };
    for (index, target) in targets.iter().enumerate() {
        let tcp_from_flange = target.tool.as_ref().map_or(Iso3::identity(), |t| t.flange_from_tcp.inverse());
        let robot_from_flange = robot_from_base * target.base_from_tcp * tcp_from_flange;
        let seed = previous.map_or(home, |(_, q)| q);
        match solve(arm, &robot_from_flange, &seed, options.wrist_margin_rad) {
            Ok((q, solutions)) => {
                if let Some((from, p)) = previous {
                    report.flips.extend(flip(from, index, &p, &q, options.max_jump_rad));
                }
                previous = Some((index, q));
                report.targets.push(TargetReach { index, joints_deg: Some(q.map(f64::to_degrees)), unreachable: None, solutions });
            }
            Err(why) => {
                report.all_reachable = false;
                report.unreachable.push(UnreachableTarget { index, reason: why.describe(), detail: why.clone() });
                report.targets.push(TargetReach { index, joints_deg: None, unreachable: Some(why), solutions: 0 });
            }
        }
    }
    report
}

/// The admissible solution nearest to `seed` and the number of admissible solutions, or why
/// there is none.
pub fn solve(arm: &Arm, robot_from_flange: &Iso3, seed: &[f64; 6], wrist_margin_rad: f64) -> Result<([f64; 6], usize), Unreachable> {
    let raw = arm.inverse(robot_from_flange);
    if raw.is_empty() {
        return Err(Unreachable::OutOfReach);
    }
    let limits = arm.limits_rad();
    let in_limits: Vec<[f64; 6]> = raw.iter().flat_map(|q| turns_within(q, &limits)).collect();
    if in_limits.is_empty() {
        return Err(nearest_limit(&raw, &limits));
    }
    let clear: Vec<[f64; 6]> = in_limits.iter().copied().filter(|q| q[4].sin().abs() >= wrist_margin_rad.sin()).collect();
    let Some(best) = clear.iter().copied().min_by(|a, b| distance(a, seed).total_cmp(&distance(b, seed))) else {
        let j5 = in_limits.iter().map(|q| q[4]).max_by(|a, b| a.sin().abs().total_cmp(&b.sin().abs())).unwrap_or(0.0);
        return Err(Unreachable::WristSingularity { j5_deg: j5.to_degrees(), margin_deg: wrist_margin_rad.to_degrees() });
    };
    Ok((best, clear.len()))
}

/// Every variant of `q` with joints shifted by whole turns (±2π) that lies inside the limits.
fn turns_within(q: &[f64; 6], limits: &[[f64; 2]; 6]) -> Vec<[f64; 6]> {
    let tau = std::f64::consts::TAU;
    let mut out = vec![[0.0; 6]];
    for (j, [lo, hi]) in limits.iter().enumerate() {
        let options: Vec<f64> = [-2.0, -1.0, 0.0, 1.0, 2.0].iter().map(|k| q[j] + k * tau).filter(|v| *v >= *lo && *v <= *hi).collect();
        out = out.iter().flat_map(|partial| options.iter().map(move |v| with(partial, j, *v))).collect();
    }
    out
}

fn with(q: &[f64; 6], j: usize, v: f64) -> [f64; 6] {
    let mut r = *q;
    r[j] = v;
    r
}

/// The joint of the solution that misses its range by the least (over all solutions): the
/// limit that stands in the way.
fn nearest_limit(raw: &[[f64; 6]], limits: &[[f64; 2]; 6]) -> Unreachable {
    let mut best = (f64::INFINITY, 0, 0.0);
    for q in raw {
        let (total, worst_joint, worst_angle) = violation(q, limits);
        if total < best.0 {
            best = (total, worst_joint, worst_angle);
        }
    }
    let (_, joint, angle) = best;
    let [lo, hi] = limits[joint];
    Unreachable::JointLimit { joint: joint + 1, angle_deg: angle.to_degrees(), range_deg: [micro(lo.to_degrees()), micro(hi.to_degrees())] }
}

/// `v` rounded to 1e-6 (a limit back from radians prints as the table wrote it).
fn micro(v: f64) -> f64 {
    (v * 1e6).round() / 1e6
}

/// Total violation of a solution (rad, after the best whole-turn shift of each joint) and its
/// worst joint with that joint's angle.
fn violation(q: &[f64; 6], limits: &[[f64; 2]; 6]) -> (f64, usize, f64) {
    let tau = std::f64::consts::TAU;
    let mut total = 0.0;
    let mut worst = (0.0, 0, q[0]);
    for (j, [lo, hi]) in limits.iter().enumerate() {
        let (miss, angle) = [-1.0, 0.0, 1.0]
            .iter()
            .map(|k| q[j] + k * tau)
            .map(|v| ((lo - v).max(v - hi).max(0.0), v))
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap_or((0.0, q[j]));
        total += miss;
        if miss > worst.0 {
            worst = (miss, j, angle);
        }
    }
    (total, worst.1, worst.2)
}

fn distance(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt()
}

fn flip(from: usize, to: usize, p: &[f64; 6], q: &[f64; 6], max_jump: f64) -> Option<Flip> {
    let (joint, jump) = (0..6).map(|j| (j, (q[j] - p[j]).abs())).max_by(|a, b| a.1.total_cmp(&b.1)).unwrap_or((0, 0.0));
    let wrist_flip = p[4].sin().signum() != q[4].sin().signum();
    (wrist_flip || jump > max_jump).then(|| Flip { from, to, joint: joint + 1, jump_deg: jump.to_degrees(), wrist_flip })
}
