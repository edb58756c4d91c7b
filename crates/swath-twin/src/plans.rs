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
//!
//! [`marker_touch_tcp_path`] is the TCP calibration by a reflective marker (the built-in scene
//! `tcp-marker`, [`crate::scenes::tcp_marker`]): [`MARKER_TOUCH_VIEWS`] — six orientations,
//! one looking straight down and five tilted by 25–35° towards four sides and a corner, with
//! yaws spread over 270° — each touching the marker with the TCP (the line middle at 380 mm)
//! imperfectly, jogged by a few tenths of a mm ([`MarkerTouches`]), and crossing it by a short
//! straight move along the sensor Y.

use swath_geom::{Iso3, UnitQuat, Vector3};

use crate::error::Result;
use crate::motion::{looking_down, LinearPath};
use crate::scenes::tcp_marker::MARKER_TOP_MM;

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

/// The views of the marker touches: (tilt, towards, yaw) in degrees, as in [`Pass`].
pub const MARKER_TOUCH_VIEWS: [(f64, f64, f64); 6] =
    [(0.0, 0.0, 0.0), (25.0, 0.0, 30.0), (25.0, 90.0, 80.0), (25.0, 180.0, 150.0), (25.0, 270.0, -60.0), (35.0, 45.0, -120.0)];

/// Travel of the sensor along its Y in one marker pass, mm (centred on the touch).
pub const MARKER_PASS_LENGTH_MM: f64 = 14.0;

/// Distance of the TCP along the sensor Z (the line middle at the reference distance), mm.
pub const MARKER_TCP_DISTANCE_MM: f64 = 380.0;

/// How the marker touches are jogged: touch `i` uses the phase `k = i + phase`; its towards
/// and yaw angles are jittered by `view_jitter_deg.0 · sin(0.7 k)` and
/// `view_jitter_deg.1 · cos(1.1 k)` degrees; its sweep is seeded with `seed_base + i` (the
/// seed is for the caller's sweep configuration).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarkerTouches {
    /// Added to the touch index in every jog, radians of the jog's sines.
    pub phase: f64,
    /// Amplitudes of the towards and yaw jitter, degrees.
    pub view_jitter_deg: (f64, f64),
    /// Seed of the first pass's sweep.
    pub seed_base: u64,
}

impl Default for MarkerTouches {
    /// Jogs by the touch index alone, views as planned, sweeps seeded from 40.
    fn default() -> Self {
        Self { phase: 0.0, view_jitter_deg: (0.0, 0.0), seed_base: 40 }
    }
}

/// Sensor orientation looking down, yawed by `yaw_deg` about the vertical and tilted by
/// `tilt_deg` from vertical towards the horizontal direction `towards_deg` (from base X).
pub fn tilted_view(tilt_deg: f64, towards_deg: f64, yaw_deg: f64) -> UnitQuat {
    let horizontal = Vector3::new(towards_deg.to_radians().cos(), towards_deg.to_radians().sin(), 0.0);
    let axis = nalgebra::Unit::new_normalize(Vector3::z().cross(&horizontal));
    UnitQuat::from_axis_angle(&axis, tilt_deg.to_radians())
        * UnitQuat::from_axis_angle(&Vector3::z_axis(), yaw_deg.to_radians())
        * looking_down()
}

/// `base_from_sensor` of touch `index` (0‥6, see [`MARKER_TOUCH_VIEWS`]; taken modulo 6): the
/// view jittered per `touches`, placed so that the marker top centre lies at
/// `(0.6 sin 1.7k, 0.8 cos 2.3k, 380 + 1.2 sin 0.9k)` mm in the sensor frame — up to ~1.5 mm
/// off the TCP, as a jog by hand leaves it.
pub fn marker_touch_pose(index: usize, touches: &MarkerTouches) -> Iso3 {
    let (tilt, towards, yaw) = MARKER_TOUCH_VIEWS[index % MARKER_TOUCH_VIEWS.len()];
    let k = index as f64 + touches.phase;
    let (towards_jitter, yaw_jitter) = touches.view_jitter_deg;
    let jog = Vector3::new(0.6 * (1.7 * k).sin(), 0.8 * (2.3 * k).cos(), MARKER_TCP_DISTANCE_MM + 1.2 * (0.9 * k).sin());
    let rotation = tilted_view(tilt, towards + towards_jitter * (0.7 * k).sin(), yaw + yaw_jitter * (1.1 * k).cos());
    Iso3::from_parts((Vector3::from(MARKER_TOP_MM) - rotation * jog).into(), rotation)
}

/// The TCP path of marker pass `index`: the sensor moves straight along its own Y from
/// −7 to +7 mm about [`marker_touch_pose`]; the sensor is carried by `flange_from_sensor`, the
/// path is the one of `flange_from_tcp` (mm). Errors: a degenerate path (non-finite poses).
pub fn marker_touch_tcp_path(
    index: usize,
    touches: &MarkerTouches,
    flange_from_sensor: &Iso3,
    flange_from_tcp: &Iso3,
) -> Result<LinearPath> {
    let touch = marker_touch_pose(index, touches);
    let half = 0.5 * MARKER_PASS_LENGTH_MM;
    let sensor_at = |y: f64| touch * Iso3::translation(0.0, y, 0.0);
    let tcp = |s: Iso3| s * flange_from_sensor.inverse() * flange_from_tcp;
    LinearPath::new(tcp(sensor_at(-half)), tcp(sensor_at(half)))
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
    fn every_marker_pass_crosses_the_marker_mid_pass_near_the_tcp() {
        let tcp = mount() * Iso3::translation(0.0, 0.0, MARKER_TCP_DISTANCE_MM);
        let touches = MarkerTouches { phase: 0.4, view_jitter_deg: (10.0, 20.0), seed_base: 0 };
        for (i, &(tilt, _, _)) in MARKER_TOUCH_VIEWS.iter().enumerate() {
            let path = marker_touch_tcp_path(i, &touches, &mount(), &tcp).expect("a valid path");
            assert!((path.length_mm() - MARKER_PASS_LENGTH_MM).abs() < 1e-9, "pass {i}: {} mm", path.length_mm());
            let at = |s: f64| path.pose_at(s) * tcp.inverse() * mount();
            let marker_in_sensor = at(0.5 * MARKER_PASS_LENGTH_MM).inverse_transform_point(&MARKER_TOP_MM.into());
            // Mid-pass the marker is within the ±0.6 / ±0.8 / ±1.2 mm jog of the TCP (0, 0, 380).
            assert!(marker_in_sensor.y.abs() <= 0.8 + 1e-9, "pass {i}: {marker_in_sensor}");
            assert!(marker_in_sensor.x.abs() <= 0.6 + 1e-9 && (marker_in_sensor.z - 380.0).abs() <= 1.2 + 1e-9, "{marker_in_sensor}");
            let travel = at(0.0).inverse_transform_vector(&(at(MARKER_PASS_LENGTH_MM).translation.vector - at(0.0).translation.vector));
            assert!((travel - Vector3::new(0.0, MARKER_PASS_LENGTH_MM, 0.0)).norm() < 1e-9, "pass {i}: {travel}");
            let tilt_deg = (at(0.0).rotation * Vector3::z()).dot(&-Vector3::z()).clamp(-1.0, 1.0).acos().to_degrees();
            assert!((tilt_deg - tilt).abs() < 1e-4, "pass {i}: tilt {tilt_deg}°");
            // acos near 1 loses digits
        }
    }

    #[test]
    fn a_zero_length_pass_is_an_error() {
        assert!(calibration_tcp_path(&calibration_plan()[0], 0.0, &mount(), &tool()).is_err());
        assert!(calibration_tcp_path(&calibration_plan()[0], f64::NAN, &mount(), &tool()).is_err());
    }
}
