//! `arc P1 P2 P3 profiles N [segments K]`: a circular sweep from P1 through P2 to P3. The
//! orientation is P1's, turned with the motion about the circle's axis, so a view direction
//! perpendicular to the motion at P1 stays perpendicular all the way. The arc is written as K
//! straight chords (robot programs move LIN); by default K is the least whose chords stay
//! within [`CHORD_TOLERANCE_MM`] of the circle. At every way-point the view is perpendicular
//! to the circle; on the straight move along a chord it is within half the chord's turn of
//! perpendicular to the chord (exactly at its middle): 1.1° for a 120° arc of 250 mm in 53
//! chords; give `segments K` for finer. Each chord's end carries the circle's point halfway
//! along it, so a robot language with circular moves (KRL's CIRC) follows the circle itself.
//! P2 and P3 may be full poses (their orientations must then agree with the carried one) or
//! positions.

use swath_geom::{Iso3, Point3, UnitQuat, Vector3};

use super::{view_off_perpendicular_deg, FamilyError, Waypoint, ANGLE_TOLERANCE_DEG};
use crate::script::clauses::ProfileCount;
use crate::script::values::PoseOrPosition;

/// Largest distance of a chord's middle from the circle (its sagitta) when the chord count is
/// chosen automatically, mm.
pub const CHORD_TOLERANCE_MM: f64 = 0.05;

/// Smallest |(P2 − P1) × (P3 − P2)| / (|P2 − P1| |P3 − P2|) accepted: below it the three
/// points are (nearly) on one line.
const MIN_SINE: f64 = 1e-9;

/// The circle through three points: centre (mm), radius (mm), unit axis (the motion turns
/// positively about it), and the angle from P1 to P3 (radians, in (0, 2π)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    /// Centre, mm.
    pub centre: Point3,
    /// Radius, mm.
    pub radius_mm: f64,
    /// Unit axis; P1 → P2 → P3 turns positively about it.
    pub axis: Vector3,
    /// Angle swept from P1 to P3 through P2, radians.
    pub sweep_rad: f64,
}

/// The way-points of an arc: P1 (0 profiles), then the end of each chord with its share of the
/// profiles (the shares add up to the sweep's profiles).
///
/// # Errors
/// The three points on one line, P1's view not perpendicular to the motion, or P2's / P3's
/// orientation off the carried one by more than [`ANGLE_TOLERANCE_DEG`].
pub fn arc_waypoints(
    p1: &Iso3,
    p2: &PoseOrPosition,
    p3: &PoseOrPosition,
    profiles: ProfileCount,
    segments: Option<u64>,
) -> Result<Vec<Waypoint>, FamilyError> {
    let start: Point3 = p1.translation.vector.into();
    let circle = circle_through(&start, &position(p2), &position(p3)).ok_or_else(|| FamilyError::at(1, "P1, P2 and P3 lie on one line"))?;
    let e1 = (start - circle.centre) / circle.radius_mm;
    let tangent = circle.axis.cross(&e1);
    let off = view_off_perpendicular_deg(p1, &tangent);
    if off > ANGLE_TOLERANCE_DEG {
        return Err(FamilyError::at(
            0,
            format!("the view direction (TCP z) is {off:.3}° off perpendicular to the arc at P1 (at most {ANGLE_TOLERANCE_DEG}°)"),
        ));
    }
    let carried = |angle: f64| UnitQuat::from_scaled_axis(circle.axis * angle) * p1.rotation;
    let angle_of = |p: &Point3| signed_angle(&e1, &((p - circle.centre) / circle.radius_mm), &circle.axis);
    for (word, given) in [(1, p2), (2, p3)] {
        if let PoseOrPosition::Pose(pose) = given {
            let expected = carried(angle_of(&pose.translation.vector.into()));
            let off = expected.angle_to(&pose.rotation).to_degrees();
            if off > ANGLE_TOLERANCE_DEG {
                return Err(FamilyError::at(
                    word,
                    format!("this orientation is {off:.3}° from P1's turned with the arc; give a position X,Y,Z to let the arc carry it"),
                ));
            }
        }
    }
    let k = segments.unwrap_or_else(|| auto_segments(&circle));
    let total = profiles.over(circle.radius_mm * circle.sweep_rad);
    let e2 = circle.axis.cross(&e1);
    let point = |angle: f64| circle.centre + (e1 * angle.cos() + e2 * angle.sin()) * circle.radius_mm;
    let share = |j: u64| j * total / k;
    Ok((0..=k)
        .map(|j| {
            let angle = circle.sweep_rad * j as f64 / k as f64;
            let profiles = if j == 0 { 0 } else { share(j) - share(j - 1) };
            let middle = point(circle.sweep_rad * (j as f64 - 0.5) / k as f64);
            let aux_mm = (j > 0).then(|| [middle.x, middle.y, middle.z]);
            Waypoint { base_from_tcp: Iso3::from_parts(point(angle).into(), carried(angle)), profiles, aux_mm }
        })
        .collect())
}

/// The circle through `a`, `b`, `c` (in that order of travel), or `None` when they are on one
/// line.
pub fn circle_through(a: &Point3, b: &Point3, c: &Point3) -> Option<Circle> {
    let (u, v) = (b - a, c - a);
    let normal = (b - a).cross(&(c - b));
    if normal.norm() <= MIN_SINE * (b - a).norm() * (c - b).norm() || normal.norm() == 0.0 {
        return None;
    }
    let axis = normal.normalize();
    // Circumcentre: a + (|u|² (v × n) + |v|² (n × u)) / (2 |n|²) with n = u × v.
    let n = u.cross(&v);
    let centre = a + (v.cross(&n) * u.norm_squared() + n.cross(&u) * v.norm_squared()) / (2.0 * n.norm_squared());
    let radius_mm = (a - centre).norm();
    let e1 = (a - centre) / radius_mm;
    let mut sweep_rad = signed_angle(&e1, &((c - centre) / radius_mm), &axis);
    if sweep_rad <= 0.0 {
        sweep_rad += std::f64::consts::TAU;
    }
    Some(Circle { centre, radius_mm, axis, sweep_rad })
}

/// The angle from unit `from` to unit `to` about `axis`, radians in (−π, π].
fn signed_angle(from: &Vector3, to: &Vector3, axis: &Vector3) -> f64 {
    axis.dot(&from.cross(to)).atan2(from.dot(to))
}

/// The fewest chords whose sagitta r (1 − cos(θ / 2K)) stays within [`CHORD_TOLERANCE_MM`].
fn auto_segments(circle: &Circle) -> u64 {
    let ratio = (1.0 - CHORD_TOLERANCE_MM / circle.radius_mm).clamp(-1.0, 1.0);
    let max_chord_angle = 2.0 * ratio.acos();
    ((circle.sweep_rad / max_chord_angle).ceil() as u64).max(1)
}

fn position(p: &PoseOrPosition) -> Point3 {
    match p {
        PoseOrPosition::Pose(pose) => pose.translation.vector.into(),
        PoseOrPosition::Position(p) => *p,
    }
}
