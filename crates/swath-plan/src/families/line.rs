//! `line FROM TO profiles N`: one straight sweep from FROM to TO at FROM's orientation. TO may
//! be a full pose (its orientation must then agree with FROM's) or a position. The view
//! direction must be perpendicular to TO − FROM.

use swath_geom::{Iso3, Point3};

use super::{view_off_perpendicular_deg, FamilyError, Waypoint, ANGLE_TOLERANCE_DEG};
use crate::script::clauses::ProfileCount;
use crate::script::values::PoseOrPosition;

/// Shortest sweep accepted, mm.
pub const MIN_LENGTH_MM: f64 = 1e-6;

/// The two way-points of a line: FROM (0 profiles) and TO (the sweep's profiles).
///
/// # Errors
/// TO at FROM, TO's orientation off FROM's by more than [`ANGLE_TOLERANCE_DEG`], or FROM's
/// view not perpendicular to the motion.
pub fn line_waypoints(from: &Iso3, to: &PoseOrPosition, profiles: ProfileCount) -> Result<[Waypoint; 2], FamilyError> {
    let end_position: Point3 = match to {
        PoseOrPosition::Position(p) => *p,
        PoseOrPosition::Pose(pose) => {
            let off = from.rotation.angle_to(&pose.rotation).to_degrees();
            if off > ANGLE_TOLERANCE_DEG {
                return Err(FamilyError::at(
                    1,
                    format!("TO's orientation is {off:.3}° from FROM's; a line keeps one orientation (give TO as X,Y,Z, or FROM's angles)"),
                ));
            }
            pose.translation.vector.into()
        }
    };
    let motion = end_position.coords - from.translation.vector;
    let length_mm = motion.norm();
    if length_mm < MIN_LENGTH_MM {
        return Err(FamilyError::at(1, format!("TO is where FROM is ({length_mm:.2e} mm apart)")));
    }
    let off = view_off_perpendicular_deg(from, &motion);
    if off > ANGLE_TOLERANCE_DEG {
        return Err(FamilyError::at(
            0,
            format!("the view direction (TCP z) is {off:.3}° off perpendicular to the motion FROM → TO (at most {ANGLE_TOLERANCE_DEG}°)"),
        ));
    }
    let end = Iso3::from_parts(end_position.into(), from.rotation);
    Ok([
        Waypoint { base_from_tcp: *from, profiles: 0, aux_mm: None },
        Waypoint { base_from_tcp: end, profiles: profiles.over(length_mm), aux_mm: None },
    ])
}
