//! OPW arms (spherical wrist) through rs-opw-kinematics: forward and inverse kinematics in mm,
//! the manufacturer's joint angles in radians. rs-opw works in metres on glam poses; this file
//! is the only place that converts.

use nalgebra::{Quaternion, Translation3, UnitQuaternion};
use rs_opw_kinematics::kinematic_traits::Kinematics;
use rs_opw_kinematics::kinematics_impl::OPWKinematics;
use rs_opw_kinematics::parameters::opw_kinematics::Parameters;
use rs_opw_kinematics::pose::Pose;
use swath_geom::Iso3;

use super::table::OpwMm;

const M_PER_MM: f64 = 1e-3;

/// The rs-opw solver for an OPW arm (its parameters converted from mm to m).
pub fn solver(p: &OpwMm) -> OPWKinematics {
    OPWKinematics::new(Parameters {
        a1: p.a1 * M_PER_MM,
        a2: p.a2 * M_PER_MM,
        b: p.b * M_PER_MM,
        c1: p.c1 * M_PER_MM,
        c2: p.c2 * M_PER_MM,
        c3: p.c3 * M_PER_MM,
        c4: p.c4 * M_PER_MM,
        offsets: p.offsets,
        sign_corrections: p.signs,
        dof: 6,
    })
}

/// `robot_from_flange` (mm) for joint angles `q` (rad); `None` when a joint is not finite.
pub fn forward(solver: &OPWKinematics, q: &[f64; 6]) -> Option<Iso3> {
    solver.try_forward(q).ok().map(|p| iso_from_pose(&p))
}

/// Every joint solution (rad, as rs-opw gives them) that puts the flange at
/// `robot_from_flange` (mm); empty when out of reach.
pub fn inverse(solver: &OPWKinematics, robot_from_flange: &Iso3) -> Vec<[f64; 6]> {
    match pose_from_iso(robot_from_flange) {
        Some(pose) => solver.inverse(&pose),
        None => Vec::new(),
    }
}

fn iso_from_pose(p: &Pose) -> Iso3 {
    let t = p.translation / M_PER_MM;
    let r = p.rotation;
    let q = UnitQuaternion::from_quaternion(Quaternion::new(r.w, r.x, r.y, r.z));
    Iso3::from_parts(Translation3::new(t.x, t.y, t.z), q)
}

fn pose_from_iso(iso: &Iso3) -> Option<Pose> {
    let t = iso.translation.vector * M_PER_MM;
    let q = iso.rotation.quaternion();
    let translation = rs_opw_kinematics::glam::DVec3::new(t.x, t.y, t.z);
    let rotation = rs_opw_kinematics::glam::DQuat::from_xyzw(q.i, q.j, q.k, q.w);
    Pose::try_from_parts(translation, rotation).ok()
}
