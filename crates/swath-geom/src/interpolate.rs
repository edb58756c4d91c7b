//! Interpolation between rigid transforms: linear in translation, SLERP in rotation.
//!
//! For poses sampled densely along a robot or stage trajectory this is the usual choice: the
//! translation moves on the straight chord between the samples and the rotation turns at
//! constant angular rate about one fixed axis (shortest arc). It is *not* the SE(3) screw
//! interpolation; the two agree to second order for small steps.

use nalgebra::Translation3;

use crate::{Iso3, UnitQuat};

/// The pose a fraction `t` of the way from `a` to `b`, both in the same frame pair
/// (e.g. two `base_from_flange` samples); translation in mm.
///
/// Translation is `a + t·(b − a)`; rotation is `a·(a⁻¹·b)^t` along the shortest arc (the
/// relative quaternion is taken with w ≥ 0). `t = 0` gives `a`, `t = 1` gives `b`, and `t`
/// outside [0, 1] extrapolates along the same line and the same rotation axis at the same
/// rate. When `a` and `b` differ by exactly 180° the arc is ambiguous; the one given by the
/// quaternions' signs is used (never a panic).
///
/// ```
/// use swath_geom::{interpolate::interpolate, Iso3, Vector3};
/// let a = Iso3::identity();
/// let b = Iso3::new(Vector3::new(10.0, 0.0, 0.0), Vector3::z() * std::f64::consts::FRAC_PI_2);
/// let mid = interpolate(&a, &b, 0.5);
/// assert!((mid.translation.x - 5.0).abs() < 1e-12);
/// assert!((mid.rotation.angle() - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
/// ```
pub fn interpolate(a: &Iso3, b: &Iso3, t: f64) -> Iso3 {
    let ta = a.translation.vector;
    let tb = b.translation.vector;
    let translation = Translation3::from(ta + (tb - ta) * t);
    Iso3::from_parts(translation, slerp(&a.rotation, &b.rotation, t))
}

/// Spherical linear interpolation `a·(a⁻¹·b)^t` along the shortest arc; any real `t`.
pub fn slerp(a: &UnitQuat, b: &UnitQuat, t: f64) -> UnitQuat {
    let mut relative = *(a.inverse() * b).quaternion();
    if relative.w < 0.0 {
        relative = -relative;
    }
    let axis_times_sin = relative.imag();
    let sin_half = axis_times_sin.norm();
    if sin_half == 0.0 {
        return *a;
    }
    let angle = 2.0 * sin_half.atan2(relative.w);
    let scaled_axis = axis_times_sin * (angle * t / sin_half);
    a * UnitQuat::from_scaled_axis(scaled_axis)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Vector3;
    use approx::assert_relative_eq;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    fn rz(angle: f64) -> UnitQuat {
        UnitQuat::from_axis_angle(&Vector3::z_axis(), angle)
    }

    #[test]
    fn endpoints_are_exact() {
        let a = Iso3::new(Vector3::new(1.0, 2.0, 3.0), Vector3::new(0.1, 0.2, 0.3));
        let b = Iso3::new(Vector3::new(-4.0, 5.0, 6.0), Vector3::new(-0.5, 0.4, 1.0));
        assert_relative_eq!(interpolate(&a, &b, 0.0), a, epsilon = 1e-12);
        assert_relative_eq!(interpolate(&a, &b, 1.0), b, epsilon = 1e-12);
    }

    #[test]
    fn quarter_of_rz_90_is_rz_22_5() {
        let q = slerp(&rz(0.0), &rz(FRAC_PI_2), 0.25);
        assert_relative_eq!(q, rz(FRAC_PI_2 / 4.0), epsilon = 1e-12);
    }

    #[test]
    fn takes_shortest_arc_across_180() {
        // 170° → −170° is a 20° turn through 180°, so the midpoint is 180°, not 0°.
        let deg = PI / 180.0;
        let mid = slerp(&rz(170.0 * deg), &rz(-170.0 * deg), 0.5);
        assert_relative_eq!(mid.angle(), PI, epsilon = 1e-12);
        // Same rotation even when one input quaternion has the opposite sign.
        let negated = UnitQuat::new_unchecked(-*rz(-170.0 * deg).quaternion());
        let mid2 = slerp(&rz(170.0 * deg), &negated, 0.5);
        assert_relative_eq!(mid2.angle_to(&mid), 0.0, epsilon = 1e-12);
    }

    #[test]
    fn extrapolates_at_the_same_rate() {
        let q = slerp(&rz(0.0), &rz(FRAC_PI_4), 2.0);
        assert_relative_eq!(q, rz(FRAC_PI_2), epsilon = 1e-12);
        let back = slerp(&rz(0.0), &rz(FRAC_PI_4), -1.0);
        assert_relative_eq!(back, rz(-FRAC_PI_4), epsilon = 1e-12);
    }

    #[test]
    fn exactly_opposite_rotations_do_not_panic() {
        let q = slerp(&rz(0.0), &rz(PI), 0.5);
        assert_relative_eq!(q.angle(), FRAC_PI_2, epsilon = 1e-12);
    }
}
