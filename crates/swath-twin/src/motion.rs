//! Tool paths parametrised by arc length, and the motion profile that times them.
//!
//! A [`Path`] maps an arc length `s_mm` (0 … [`Path::length_mm`], measured along the TCP's
//! trajectory) to `base_from_tcp`. A [`MotionProfile`] maps time since the start of the move
//! to arc length (constant speed, or trapezoidal with a finite acceleration), and a
//! [`Trajectory`] joins the two into a pose as a function of TRUE time in nanoseconds.
//! Before its start and after its end a trajectory holds the end pose (the robot stands).
//!
//! Orientation interpolation is the geodesic (slerp) `R(f) = R₀ · exp(f · log(R₀⁻¹ R₁))`,
//! which takes the shorter way and never fails (at exactly 180° it picks one of the two ways).

use swath_geom::{Iso3, Point3, UnitQuat, Vector3};

use crate::error::{Error, Result};

/// A tool path: `base_from_tcp` as a function of arc length along the TCP trajectory (mm).
pub trait Path: Send + Sync {
    /// Length of the TCP trajectory, mm.
    fn length_mm(&self) -> f64;
    /// `base_from_tcp` at arc length `s_mm` from the start; `s_mm` is clamped to
    /// `[0, length_mm]`.
    fn pose_at(&self, s_mm: f64) -> Iso3;
}

/// Geodesic interpolation between two rotations, `f ∈ [0, 1]`.
pub fn slerp(from: &UnitQuat, to: &UnitQuat, f: f64) -> UnitQuat {
    let delta = from.inverse() * to;
    from * UnitQuat::from_scaled_axis(delta.scaled_axis() * f)
}

fn positive_finite(what: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::BadParameter { what: what.to_string(), value, why: "must be finite and > 0".into() })
    }
}

/// A straight TCP move from `start` to `end`: translation interpolated linearly, orientation
/// by slerp, both proportional to the travelled distance.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearPath {
    /// `base_from_tcp` at the start, mm.
    pub start: Iso3,
    /// `base_from_tcp` at the end, mm.
    pub end: Iso3,
    length_mm: f64,
}

impl LinearPath {
    /// A straight move; errors when the two positions coincide (length ≤ 1e-9 mm) or are not
    /// finite — the path is parametrised by the TCP's travelled distance.
    pub fn new(start: Iso3, end: Iso3) -> Result<Self> {
        let length_mm = (end.translation.vector - start.translation.vector).norm();
        if !(length_mm.is_finite() && length_mm > 1e-9) {
            return Err(Error::BadParameter {
                what: "linear path length (mm)".into(),
                value: length_mm,
                why: "start and end positions must differ and be finite".into(),
            });
        }
        Ok(Self { start, end, length_mm })
    }
}

impl Path for LinearPath {
    fn length_mm(&self) -> f64 {
        self.length_mm
    }

    fn pose_at(&self, s_mm: f64) -> Iso3 {
        let f = (s_mm / self.length_mm).clamp(0.0, 1.0);
        let a = self.start.translation.vector;
        let b = self.end.translation.vector;
        let rotation = slerp(&self.start.rotation, &self.end.rotation, f);
        Iso3::from_parts((a + (b - a) * f).into(), rotation)
    }
}

/// How an [`ArcPath`] orients the tool along the arc.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArcOrientation {
    /// Slerp from the start pose's rotation to the end pose's rotation, proportional to arc length.
    Interpolate,
    /// Keep the start pose's rotation all along.
    Fixed,
}

/// A circular TCP move through three points: the start position, a via point and the end
/// position, in that order along the arc (like a robot's `CIRC` command).
#[derive(Debug, Clone, PartialEq)]
pub struct ArcPath {
    start_rotation: UnitQuat,
    end_rotation: UnitQuat,
    orientation: ArcOrientation,
    center: Vector3,
    radius_mm: f64,
    /// Unit vector from the centre to the start point.
    e1: Vector3,
    /// Unit vector in the arc plane, 90° ahead of `e1` in the direction of travel.
    e2: Vector3,
    sweep_rad: f64,
}

impl ArcPath {
    /// The circle through `start`, `via` and `end` positions (mm); errors when they are
    /// (nearly) collinear or not finite.
    pub fn new(start: Iso3, via: Point3, end: Iso3, orientation: ArcOrientation) -> Result<Self> {
        let p0 = start.translation.vector;
        let u = via.coords - p0;
        let v = end.translation.vector - p0;
        let w = u.cross(&v);
        let w2 = w.norm_squared();
        let scale2 = u.norm_squared() * v.norm_squared();
        if !(w2.is_finite() && w2 > 1e-18 * scale2 && scale2 > 0.0) {
            return Err(Error::BadParameter {
                what: "arc |(via − start) × (end − start)| (mm²)".into(),
                value: w2.sqrt(),
                why: "the three arc points must be finite and not collinear".into(),
            });
        }
        // Circumcentre of the triangle (p0, via, end).
        let center = p0 + (v.cross(&w) * u.norm_squared() + w.cross(&u) * v.norm_squared()) / (2.0 * w2);
        let radius_mm = (p0 - center).norm();
        let e1 = (p0 - center) / radius_mm;
        let e2 = (w / w2.sqrt()).cross(&e1);
        let to_end = end.translation.vector - center;
        let mut sweep_rad = to_end.dot(&e2).atan2(to_end.dot(&e1));
        if sweep_rad <= 0.0 {
            sweep_rad += std::f64::consts::TAU;
        }
        Ok(Self { start_rotation: start.rotation, end_rotation: end.rotation, orientation, center, radius_mm, e1, e2, sweep_rad })
    }

    /// Centre of the circle, base frame, mm.
    pub fn center(&self) -> Point3 {
        self.center.into()
    }

    /// Radius of the circle, mm.
    pub fn radius_mm(&self) -> f64 {
        self.radius_mm
    }
}

impl Path for ArcPath {
    fn length_mm(&self) -> f64 {
        self.radius_mm * self.sweep_rad
    }

    fn pose_at(&self, s_mm: f64) -> Iso3 {
        let f = (s_mm / self.length_mm()).clamp(0.0, 1.0);
        let angle = f * self.sweep_rad;
        let position = self.center + (self.e1 * angle.cos() + self.e2 * angle.sin()) * self.radius_mm;
        let rotation = match self.orientation {
            ArcOrientation::Interpolate => slerp(&self.start_rotation, &self.end_rotation, f),
            ArcOrientation::Fixed => self.start_rotation,
        };
        Iso3::from_parts(position.into(), rotation)
    }
}

/// Orientation of a sensor looking straight down the base −Z axis with its laser line (X)
/// along base +X: `Rx(π)`, so sensor Y = base −Y and sensor Z = base −Z.
pub fn looking_down() -> UnitQuat {
    UnitQuat::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
}

/// Straight passes around a centre point, each viewing it from a direction on a sphere.
///
/// For every `(φ, θ)` of the Cartesian product `phi_deg × theta_deg` (φ-major order) the view
/// direction from the centre to the sensor is `d = Ry(φ)·Rx(θ)·(0, 0, 1)`
/// = `(sin φ cos θ, −sin θ, cos φ cos θ)` in the base frame: φ tilts the view about base Y
/// (towards +X for φ > 0), θ about base X (towards −Y for θ > 0). The sensor's orientation is
/// `Ry(φ)·Rx(θ)·Rx(π)` for the whole pass: its Z axis (measuring direction) is `−d`, pointing
/// at the centre, and its laser line X is `Ry(φ)·(1, 0, 0)`. Each pass is a straight
/// `length_mm` move along the sensor's own Y axis (perpendicular to the laser line), centred
/// on `centre + standoff_mm · d`, so at the middle of the pass the centre lies on the sensor's
/// Z axis at exactly `standoff_mm`; at the ends it is `sqrt(standoff² + (length/2)²)` away.
///
/// The poses are `base_from_sensor`; use them as `base_from_tcp` with the TCP defined at the
/// sensor origin (`flange_from_tcp = flange_from_sensor`). Angles are in degrees here because
/// scan plans speak them; everything else is mm.
pub fn spherical_sweeps(center: Point3, standoff_mm: f64, phi_deg: &[f64], theta_deg: &[f64], length_mm: f64) -> Result<Vec<LinearPath>> {
    positive_finite("spherical sweep stand-off (mm)", standoff_mm)?;
    positive_finite("spherical sweep length (mm)", length_mm)?;
    let mut paths = Vec::with_capacity(phi_deg.len() * theta_deg.len());
    for &phi in phi_deg {
        for &theta in theta_deg {
            paths.push(sweep_pass(center, standoff_mm, phi, theta, length_mm)?);
        }
    }
    Ok(paths)
}

fn sweep_pass(center: Point3, standoff_mm: f64, phi_deg: f64, theta_deg: f64, length_mm: f64) -> Result<LinearPath> {
    for (what, value) in [("sweep φ (deg)", phi_deg), ("sweep θ (deg)", theta_deg)] {
        if !(value.is_finite() && value.abs() < 90.0) {
            return Err(Error::BadParameter { what: what.into(), value, why: "must be finite and within ±90°".into() });
        }
    }
    let view = UnitQuat::from_axis_angle(&Vector3::y_axis(), phi_deg.to_radians())
        * UnitQuat::from_axis_angle(&Vector3::x_axis(), theta_deg.to_radians());
    let rotation = view * looking_down();
    let middle = center.coords + view * Vector3::z() * standoff_mm;
    let half_step = rotation * Vector3::y() * (length_mm / 2.0);
    let start = Iso3::from_parts((middle - half_step).into(), rotation);
    let end = Iso3::from_parts((middle + half_step).into(), rotation);
    LinearPath::new(start, end)
}

/// The steel-node scan plan: six passes of 150 mm at 380 mm stand-off, φ ∈ {−40°, 0°, 40°} ×
/// θ ∈ {−20°, 20°} about `center` (see [`spherical_sweeps`] for the layout).
pub fn steel_node_sweeps(center: Point3) -> Result<Vec<LinearPath>> {
    spherical_sweeps(center, 380.0, &[-40.0, 0.0, 40.0], &[-20.0, 20.0], 150.0)
}

/// Speed along a path as a function of time: constant speed, or a trapezoid (accelerate at
/// `accel_mm_s2`, cruise at `speed_mm_s`, decelerate symmetrically; a triangle when the path
/// is too short to reach full speed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionProfile {
    /// Cruise speed along the path, mm/s.
    pub speed_mm_s: f64,
    /// Acceleration and deceleration, mm/s²; `0` (or infinite) means constant speed from the
    /// first instant.
    pub accel_mm_s2: f64,
}

impl MotionProfile {
    /// Constant speed `speed_mm_s` (mm/s).
    pub fn constant(speed_mm_s: f64) -> Self {
        Self { speed_mm_s, accel_mm_s2: 0.0 }
    }

    /// Checks that speed is finite and > 0 and acceleration finite-or-infinite and ≥ 0.
    pub fn validate(&self) -> Result<()> {
        positive_finite("motion speed (mm/s)", self.speed_mm_s)?;
        if self.accel_mm_s2.is_nan() || self.accel_mm_s2 < 0.0 {
            return Err(Error::BadParameter {
                what: "motion acceleration (mm/s²)".into(),
                value: self.accel_mm_s2,
                why: "must be ≥ 0 (0 = constant speed)".into(),
            });
        }
        Ok(())
    }

    fn has_ramps(&self) -> bool {
        self.accel_mm_s2 > 0.0 && self.accel_mm_s2.is_finite()
    }

    /// Peak speed (mm/s) and ramp duration (s) on a path of `length_mm`.
    fn peak_and_ramp(&self, length_mm: f64) -> (f64, f64) {
        if !self.has_ramps() {
            return (self.speed_mm_s, 0.0);
        }
        let a = self.accel_mm_s2;
        let peak = self.speed_mm_s.min((a * length_mm).sqrt());
        (peak, peak / a)
    }

    /// Time to travel `length_mm`, seconds.
    pub fn duration_s(&self, length_mm: f64) -> f64 {
        let (peak, ramp_s) = self.peak_and_ramp(length_mm);
        let ramp_mm = 0.5 * peak * ramp_s;
        2.0 * ramp_s + (length_mm - 2.0 * ramp_mm).max(0.0) / peak
    }

    /// Arc length (mm) reached `t_s` seconds after the start, clamped to `[0, length_mm]`.
    pub fn s_at(&self, length_mm: f64, t_s: f64) -> f64 {
        let total_s = self.duration_s(length_mm);
        let t = t_s.clamp(0.0, total_s);
        let (peak, ramp_s) = self.peak_and_ramp(length_mm);
        let a = self.accel_mm_s2;
        let s = if t < ramp_s {
            0.5 * a * t * t
        } else if t <= total_s - ramp_s {
            0.5 * peak * ramp_s + peak * (t - ramp_s)
        } else {
            let left = total_s - t;
            length_mm - 0.5 * a * left * left
        };
        s.clamp(0.0, length_mm)
    }
}

/// A path driven with a motion profile from a start time: `base_from_tcp` at TRUE time.
#[derive(Clone, Copy)]
pub struct Trajectory<'a> {
    /// The geometric path.
    pub path: &'a dyn Path,
    /// Speed along it.
    pub motion: MotionProfile,
    /// True time at which the move starts (s = 0), ns.
    pub start_time_nanos: i64,
}

impl Trajectory<'_> {
    /// Arc length (mm) at true time `t_nanos`; 0 before the start, the path length after the end.
    pub fn s_at_nanos(&self, t_nanos: i64) -> f64 {
        let t_s = (t_nanos - self.start_time_nanos) as f64 * 1e-9;
        self.motion.s_at(self.path.length_mm(), t_s)
    }

    /// `base_from_tcp` at true time `t_nanos` (the end poses are held outside the move).
    pub fn pose_at_nanos(&self, t_nanos: i64) -> Iso3 {
        self.path.pose_at(self.s_at_nanos(t_nanos))
    }

    /// True time at which the move ends, ns.
    pub fn end_time_nanos(&self) -> i64 {
        self.start_time_nanos + (self.motion.duration_s(self.path.length_mm()) * 1e9).round() as i64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn trapezoid_reaches_length_and_is_symmetric() {
        let m = MotionProfile { speed_mm_s: 100.0, accel_mm_s2: 1000.0 };
        // ramp 0.1 s covering 5 mm each, cruise 90 mm in 0.9 s → 1.1 s total.
        assert_relative_eq!(m.duration_s(100.0), 1.1, epsilon = 1e-12); // s
        assert_relative_eq!(m.s_at(100.0, 0.05), 0.5 * 1000.0 * 0.05 * 0.05, epsilon = 1e-12); // mm
        assert_relative_eq!(m.s_at(100.0, 0.6), 5.0 + 50.0, epsilon = 1e-9); // mm
        assert_relative_eq!(m.s_at(100.0, 1.1 - 0.05), 100.0 - 1.25, epsilon = 1e-9); // mm
        assert_relative_eq!(m.s_at(100.0, 5.0), 100.0, epsilon = 1e-12); // mm
    }

    #[test]
    fn short_trapezoid_becomes_triangle() {
        let m = MotionProfile { speed_mm_s: 100.0, accel_mm_s2: 100.0 };
        // 4 mm at 100 mm/s²: peak 20 mm/s after 0.2 s, total 0.4 s.
        assert_relative_eq!(m.duration_s(4.0), 0.4, epsilon = 1e-12); // s
        assert_relative_eq!(m.s_at(4.0, 0.2), 2.0, epsilon = 1e-12); // mm
    }

    #[test]
    fn slerp_halfway_is_half_angle() {
        let a = UnitQuat::identity();
        let b = UnitQuat::from_axis_angle(&Vector3::z_axis(), 1.0);
        assert_relative_eq!(slerp(&a, &b, 0.5).angle(), 0.5, epsilon = 1e-12); // rad
    }
}
