//! Scan plans for calibrating a profiler on the twin.
//!
//! [`calibration_plan`] drives the profiler over the built-in `cuboid` (a 200 × 150 × 100 mm
//! box on the ground, top face centre at (800, 0, 100) mm in base) in six straight passes:
//! * pairs in opposite directions at 100–150 mm/s, so a clock offset between the pose stream
//!   and the profiles shows as a disagreement between the two passes of a pair;
//! * four view corners, three yaws of the laser line and two tilt magnitudes (15° and 45°):
//!   every box wall is seen by two passes whose views lean towards it by different amounts,
//!   so every mount direction — including a shift along the sensor Z (a range offset) — is
//!   observable.
//!
//! [`calibration_tcp_path`] turns one [`Pass`] into the straight TCP move that carries the
//! sensor through its view. Base frame, mm; the plan speaks degrees, the maths radians.

use swath_geom::{Iso3, UnitQuat, Vector3};

use crate::error::Result;
use crate::motion::{looking_down, LinearPath};

/// One planned pass over the box: view yaw about base Z, tilt of the view towards the
/// horizontal direction `towards_deg` (from base X), direction and speed of travel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pass {
    /// Rotation of the laser line about the vertical, degrees.
    pub yaw_deg: f64,
    /// Tilt of the view from vertical, degrees.
    pub tilt_deg: f64,
    /// Horizontal direction the view leans towards, degrees from base X.
    pub towards_deg: f64,
    /// Travel along +sensor Y (`true`) or −sensor Y.
    pub forward: bool,
    /// Speed, mm/s.
    pub speed_mm_s: f64,
}

/// The six passes (see the module doc): opposite pairs first, then the two single corners.
pub fn calibration_plan() -> Vec<Pass> {
    let p = |yaw_deg, tilt_deg, towards_deg, forward, speed_mm_s| Pass { yaw_deg, tilt_deg, towards_deg, forward, speed_mm_s };
    vec![
        p(0.0, 45.0, 45.0, true, 100.0),
        p(0.0, 45.0, 45.0, false, 150.0),
        p(90.0, 15.0, 135.0, true, 120.0),
        p(90.0, 15.0, 135.0, false, 100.0),
        p(45.0, 15.0, -45.0, true, 140.0),
        p(-45.0, 45.0, -135.0, false, 110.0),
    ]
}

/// The TCP path that moves the sensor straight along its own Y through the view of `pass`,
/// the box top centre (800, 0, 100) mm on the sensor Z at 360 mm mid-pass, the view tilted so
/// that the two box walls facing `towards_deg` are seen. `length_mm` is the travel of the
/// sensor (and of the TCP, as the orientation is constant); the sensor is carried by
/// `flange_from_sensor`, the path is the one of `flange_from_tcp`. Errors when `length_mm`
/// is zero or not finite.
pub fn calibration_tcp_path(pass: &Pass, length_mm: f64, flange_from_sensor: &Iso3, flange_from_tcp: &Iso3) -> Result<LinearPath> {
    let horizontal = Vector3::new(pass.towards_deg.to_radians().cos(), pass.towards_deg.to_radians().sin(), 0.0);
    let tilt_axis = nalgebra::Unit::new_normalize(Vector3::z().cross(&horizontal));
    let view = UnitQuat::from_axis_angle(&tilt_axis, pass.tilt_deg.to_radians())
        * UnitQuat::from_axis_angle(&Vector3::z_axis(), pass.yaw_deg.to_radians())
        * looking_down();
    let middle = Vector3::new(800.0, 0.0, 100.0) - view * Vector3::z() * 360.0;
    let half = view * Vector3::y() * (0.5 * length_mm * if pass.forward { 1.0 } else { -1.0 });
    let base_from_tcp = |p: Vector3| Iso3::from_parts(p.into(), view) * flange_from_sensor.inverse() * flange_from_tcp;
    LinearPath::new(base_from_tcp(middle - half), base_from_tcp(middle + half))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::Path;

    fn mount() -> Iso3 {
        Iso3::new(Vector3::new(40.0, -25.0, 180.0), Vector3::new(0.03, -0.05, 1.2))
    }

    fn tool() -> Iso3 {
        Iso3::translation(0.0, 0.0, 250.0)
    }

    /// The sensor pose carried by a TCP pose: `base_from_tcp · tcp_from_flange · flange_from_sensor`.
    fn sensor_at(base_from_tcp: &Iso3) -> Iso3 {
        base_from_tcp * tool().inverse() * mount()
    }

    #[test]
    fn every_pass_sees_the_box_top_centre_at_360_mm_and_travels_along_sensor_y() {
        for pass in calibration_plan() {
            let path = calibration_tcp_path(&pass, 280.0, &mount(), &tool()).expect("a 280 mm pass is a valid path");
            assert!((path.length_mm() - 280.0).abs() < 1e-9, "{pass:?}: length {} mm", path.length_mm());
            let (start, end) = (sensor_at(&path.pose_at(0.0)), sensor_at(&path.pose_at(280.0)));
            let middle = sensor_at(&path.pose_at(140.0));
            let top_in_sensor = middle.inverse_transform_point(&[800.0, 0.0, 100.0].into());
            assert!((top_in_sensor.coords - Vector3::new(0.0, 0.0, 360.0)).norm() < 1e-9, "{pass:?}: {top_in_sensor}");
            let travel_in_sensor = start.inverse_transform_vector(&(end.translation.vector - start.translation.vector));
            let sign = if pass.forward { 1.0 } else { -1.0 };
            assert!((travel_in_sensor - Vector3::new(0.0, sign * 280.0, 0.0)).norm() < 1e-9, "{pass:?}: {travel_in_sensor}");
            // The tilt of the view (sensor Z against base −Z) is the planned one.
            let tilt_deg = (middle.rotation * Vector3::z()).dot(&-Vector3::z()).acos().to_degrees();
            assert!((tilt_deg - pass.tilt_deg).abs() < 1e-9, "{pass:?}: tilt {tilt_deg}°");
        }
    }

    #[test]
    fn a_zero_length_pass_is_an_error() {
        assert!(calibration_tcp_path(&calibration_plan()[0], 0.0, &mount(), &tool()).is_err());
        assert!(calibration_tcp_path(&calibration_plan()[0], f64::NAN, &mount(), &tool()).is_err());
    }
}
