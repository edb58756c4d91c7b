//! The one pose-validity check every crate uses on poses it is handed.

use crate::Iso3;

/// True when every number of the pose (translation mm, quaternion) is finite and its rotation
/// is a unit quaternion (|q| within 1e-6 of 1).
pub fn pose_is_finite(pose: &Iso3) -> bool {
    let q = pose.rotation.coords;
    pose.translation.vector.iter().chain(q.iter()).all(|v| v.is_finite()) && (q.norm() - 1.0).abs() < 1e-6
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Quaternion, Translation3, UnitQuaternion};

    #[test]
    fn finite_unit_poses_pass_and_nan_infinite_or_unnormalised_ones_fail() {
        assert!(pose_is_finite(&Iso3::translation(1.0, -2.0, 3.0)));
        assert!(!pose_is_finite(&Iso3::translation(f64::NAN, 0.0, 0.0)));
        assert!(!pose_is_finite(&Iso3::translation(0.0, f64::INFINITY, 0.0)));
        let nan_rotation = UnitQuaternion::new_unchecked(Quaternion::new(f64::NAN, 0.0, 0.0, 0.0));
        assert!(!pose_is_finite(&Iso3::from_parts(Translation3::identity(), nan_rotation)));
        let long = UnitQuaternion::new_unchecked(Quaternion::new(1.001, 0.0, 0.0, 0.0));
        assert!(!pose_is_finite(&Iso3::from_parts(Translation3::identity(), long)));
    }
}
