//! The robot's true motion as data: a start pose and time and a list of straight segments,
//! so that the TCP pose at any instant is a pure function of the plan.
//!
//! ## Motion
//! Segment `k` moves `base_from_tcp` from the previous segment's target (the plan's `start`
//! for the first) to its own `target`: the position along the straight line with the twin's
//! speed profile ([`swath_twin::MotionProfile`]: accelerate at `accel_mm_s2`, cruise at
//! `speed_mm_s`, decelerate; `accel_mm_s2 = 0` is constant speed), the orientation by SLERP
//! (the shorter way) in proportion to the travelled distance. A segment takes
//! the linear time, or longer when turning would then exceed `max_angular_speed_rad_s`: the
//! tool turns in proportion to the distance, so its angular speed peaks at
//! `angle · peak speed / length`, and the whole speed profile is stretched in time until that
//! peak is the limit (position and orientation still arrive together). A pure rotation (no translation) turns at `max_angular_speed_rad_s`
//! constantly. Segments follow one another without a pause; durations are rounded to whole ns.
//! Before `start_nanos` the robot stands at `start`, after the last segment at its target.
//! A plan without segments is a standstill ([`MotionPlan::standstill`]).
//!
//! ## JSON (the `<robot>/sim/motion` payload)
//! | key | type | unit | meaning |
//! |---|---|---|---|
//! | `start_nanos` | integer | ns, Unix epoch | when the first segment starts |
//! | `start` | pose | | `base_from_tcp` at the start |
//! | `accel_mm_s2` | number ≥ 0 | mm/s² | acceleration and deceleration of every segment (0 = constant speed) |
//! | `max_angular_speed_rad_s` | number > 0 | rad/s | the fastest the tool turns |
//! | `segments` | array | | `{"target": pose, "speed_mm_s": number > 0}` each |
//!
//! A pose is `{"xyz_mm": [x, y, z], "q_wxyz": [w, x, y, z]}`: `base_from_tcp`, translation in
//! mm, rotation as a unit quaternion (exact, unlike Euler angles; a norm off 1 by more than
//! 1e-6 is an error, smaller deviations are normalised). Unknown keys are errors.
//!
//! ```
//! use swath_simcell::MotionPlan;
//! let json = br#"{
//!   "start_nanos": 1000000000,
//!   "start": {"xyz_mm": [770, 0, 670], "q_wxyz": [1, 0, 0, 0]},
//!   "accel_mm_s2": 0,
//!   "max_angular_speed_rad_s": 1.0,
//!   "segments": [{"target": {"xyz_mm": [830, 0, 670], "q_wxyz": [1, 0, 0, 0]}, "speed_mm_s": 60}]
//! }"#;
//! let plan = MotionPlan::from_json(json).unwrap();
//! assert_eq!(plan.end_nanos(), 2_000_000_000); // 60 mm at 60 mm/s
//! let halfway = plan.pose_at(1_500_000_000);
//! assert!((halfway.translation.vector.x - 800.0).abs() < 1e-9);
//! ```

use nalgebra::Quaternion;
use serde::{Deserialize, Serialize};
use swath_geom::{Iso3, UnitQuat, Vector3};
use swath_twin::motion::{slerp, MotionProfile};

use crate::error::{Error, Result};

/// A pose on the wire: translation (mm) and unit quaternion `[w, x, y, z]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PoseJson {
    xyz_mm: [f64; 3],
    q_wxyz: [f64; 4],
}

impl PoseJson {
    fn from_iso(pose: &Iso3) -> Self {
        let t = pose.translation.vector;
        let q = pose.rotation.quaternion();
        Self { xyz_mm: [t.x, t.y, t.z], q_wxyz: [q.w, q.i, q.j, q.k] }
    }

    fn to_iso(self, what: &str) -> Result<Iso3> {
        if !self.xyz_mm.iter().chain(&self.q_wxyz).all(|v| v.is_finite()) {
            return Err(Error::BadPlan(format!("{what} has a non-finite value")));
        }
        let [w, x, y, z] = self.q_wxyz;
        let q = Quaternion::new(w, x, y, z);
        if (q.norm() - 1.0).abs() > 1e-6 {
            return Err(Error::BadPlan(format!("{what}: q_wxyz has norm {} (must be a unit quaternion)", q.norm())));
        }
        let [tx, ty, tz] = self.xyz_mm;
        // A quaternion written by `to_json` is unit to the last bits: keep it exactly so the
        // round trip is exact; renormalise anything farther off.
        let rotation = if (q.norm() - 1.0).abs() < 1e-12 { UnitQuat::new_unchecked(q) } else { UnitQuat::new_normalize(q) };
        Ok(Iso3::from_parts(Vector3::new(tx, ty, tz).into(), rotation))
    }
}

/// One segment on the wire.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SegmentJson {
    target: PoseJson,
    speed_mm_s: f64,
}

/// A plan on the wire (see the module docs).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PlanJson {
    start_nanos: i64,
    start: PoseJson,
    accel_mm_s2: f64,
    max_angular_speed_rad_s: f64,
    segments: Vec<SegmentJson>,
}

/// One straight move of a [`MotionPlan`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// `base_from_tcp` at the end of the segment, mm.
    pub target: Iso3,
    /// Cruise speed of the TCP along the line, mm/s (> 0).
    pub speed_mm_s: f64,
}

/// The robot's true motion (see the module docs): `base_from_tcp` as a pure function of time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "PlanJson", into = "PlanJson")]
pub struct MotionPlan {
    start_nanos: i64,
    start: Iso3,
    accel_mm_s2: f64,
    max_angular_speed_rad_s: f64,
    segments: Vec<Segment>,
    /// Duration of every segment, ns (derived, not serialised).
    durations_nanos: Vec<i64>,
}

impl TryFrom<PlanJson> for MotionPlan {
    type Error = Error;

    fn try_from(raw: PlanJson) -> Result<Self> {
        let start = raw.start.to_iso("start")?;
        let segments = raw
            .segments
            .iter()
            .enumerate()
            .map(|(k, s)| Ok(Segment { target: s.target.to_iso(&format!("segments[{k}].target"))?, speed_mm_s: s.speed_mm_s }))
            .collect::<Result<Vec<_>>>()?;
        MotionPlan::new(raw.start_nanos, start, segments, raw.accel_mm_s2, raw.max_angular_speed_rad_s)
    }
}

impl From<MotionPlan> for PlanJson {
    fn from(plan: MotionPlan) -> Self {
        PlanJson {
            start_nanos: plan.start_nanos,
            start: PoseJson::from_iso(&plan.start),
            accel_mm_s2: plan.accel_mm_s2,
            max_angular_speed_rad_s: plan.max_angular_speed_rad_s,
            segments: plan
                .segments
                .iter()
                .map(|s| SegmentJson { target: PoseJson::from_iso(&s.target), speed_mm_s: s.speed_mm_s })
                .collect(),
        }
    }
}

/// Default highest angular speed of a standstill plan, rad/s (irrelevant: nothing turns).
const STANDSTILL_ANGULAR_RAD_S: f64 = 1.0;

impl MotionPlan {
    /// A plan from `start` (`base_from_tcp`, mm) at `start_nanos` (Unix-epoch ns) through
    /// `segments`, every one accelerating at `accel_mm_s2` (mm/s², 0 = constant speed) and
    /// turning at most `max_angular_speed_rad_s` (rad/s). Errors on non-finite poses, speeds
    /// ≤ 0 or non-finite, a negative or non-finite acceleration, an angular speed ≤ 0.
    pub fn new(start_nanos: i64, start: Iso3, segments: Vec<Segment>, accel_mm_s2: f64, max_angular_speed_rad_s: f64) -> Result<Self> {
        if !swath_geom::pose_is_finite(&start) {
            return Err(Error::BadPlan("start pose is not finite".into()));
        }
        if !(accel_mm_s2.is_finite() && accel_mm_s2 >= 0.0) {
            return Err(Error::BadPlan(format!("accel_mm_s2 = {accel_mm_s2} must be finite and ≥ 0 (0 = constant speed)")));
        }
        if !(max_angular_speed_rad_s.is_finite() && max_angular_speed_rad_s > 0.0) {
            return Err(Error::BadPlan(format!("max_angular_speed_rad_s = {max_angular_speed_rad_s} must be finite and > 0")));
        }
        let mut durations_nanos = Vec::with_capacity(segments.len());
        let mut from = start;
        for (k, s) in segments.iter().enumerate() {
            if !swath_geom::pose_is_finite(&s.target) {
                return Err(Error::BadPlan(format!("segments[{k}].target is not finite")));
            }
            if !(s.speed_mm_s.is_finite() && s.speed_mm_s > 0.0) {
                return Err(Error::BadPlan(format!("segments[{k}].speed_mm_s = {} must be finite and > 0", s.speed_mm_s)));
            }
            let timing = SegmentTiming::of(&from, s, accel_mm_s2, max_angular_speed_rad_s);
            durations_nanos.push((timing.duration_s * 1e9).round() as i64);
            from = s.target;
        }
        Ok(Self { start_nanos, start, accel_mm_s2, max_angular_speed_rad_s, segments, durations_nanos })
    }

    /// A robot standing at `pose` (`base_from_tcp`, mm) from `at_nanos` on (and before).
    pub fn standstill(pose: Iso3, at_nanos: i64) -> Result<Self> {
        Self::new(at_nanos, pose, Vec::new(), 0.0, STANDSTILL_ANGULAR_RAD_S)
    }

    /// Parses and validates a plan from its JSON (see the module docs).
    pub fn from_json(bytes: &[u8]) -> Result<Self> {
        serde_json::from_slice(bytes).map_err(|e| Error::BadPlan(e.to_string()))
    }

    /// The plan as JSON (see the module docs).
    pub fn to_json(&self) -> Vec<u8> {
        // A PlanJson of finite numbers always serialises; an empty vector would only hide a bug.
        serde_json::to_vec(&PlanJson::from(self.clone())).unwrap_or_default()
    }

    /// When the first segment starts, Unix-epoch ns.
    pub fn start_nanos(&self) -> i64 {
        self.start_nanos
    }

    /// When the last segment ends (= `start_nanos` for a standstill), Unix-epoch ns.
    pub fn end_nanos(&self) -> i64 {
        self.start_nanos + self.durations_nanos.iter().sum::<i64>()
    }

    /// `base_from_tcp` at the start, mm.
    pub fn start_pose(&self) -> Iso3 {
        self.start
    }

    /// `base_from_tcp` where the plan ends, mm.
    pub fn end_pose(&self) -> Iso3 {
        self.segments.last().map_or(self.start, |s| s.target)
    }

    /// The segments, in order.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// Duration of each segment, ns.
    pub fn segment_durations_nanos(&self) -> &[i64] {
        &self.durations_nanos
    }

    /// Acceleration of every segment, mm/s² (0 = constant speed).
    pub fn accel_mm_s2(&self) -> f64 {
        self.accel_mm_s2
    }

    /// The fastest the tool turns, rad/s.
    pub fn max_angular_speed_rad_s(&self) -> f64 {
        self.max_angular_speed_rad_s
    }

    /// True while a segment is under way at `t_nanos` (start ≤ t < end).
    pub fn is_moving_at(&self, t_nanos: i64) -> bool {
        t_nanos >= self.start_nanos && t_nanos < self.end_nanos()
    }

    /// The true `base_from_tcp` (mm) at `t_nanos` (Unix-epoch ns): a pure function of the plan.
    pub fn pose_at(&self, t_nanos: i64) -> Iso3 {
        let mut from = self.start;
        let mut segment_start = self.start_nanos;
        if t_nanos <= segment_start {
            return from;
        }
        for (s, &duration) in self.segments.iter().zip(&self.durations_nanos) {
            let local = t_nanos - segment_start;
            if local < duration {
                let timing = SegmentTiming::of(&from, s, self.accel_mm_s2, self.max_angular_speed_rad_s);
                return timing.pose(&from, &s.target, local as f64 * 1e-9);
            }
            from = s.target;
            segment_start += duration;
        }
        from
    }
}

/// How one segment is timed.
struct SegmentTiming {
    length_mm: f64,
    profile: MotionProfile,
    /// Duration of the linear motion alone, s.
    linear_s: f64,
    /// Duration of the segment, s.
    duration_s: f64,
}

impl SegmentTiming {
    fn of(from: &Iso3, s: &Segment, accel_mm_s2: f64, max_angular_rad_s: f64) -> Self {
        let length_mm = (s.target.translation.vector - from.translation.vector).norm();
        let profile = MotionProfile { speed_mm_s: s.speed_mm_s, accel_mm_s2 };
        let linear_s = if length_mm > 0.0 { profile.duration_s(length_mm) } else { 0.0 };
        // The tool turns in proportion to the distance travelled, so its angular speed peaks
        // where the TCP's speed does: θ · peak / L (for a pure rotation, θ / T constantly).
        let angle = from.rotation.angle_to(&s.target.rotation);
        let rotation_s = if length_mm > 0.0 {
            let peak_mm_s = if accel_mm_s2 > 0.0 { s.speed_mm_s.min((accel_mm_s2 * length_mm).sqrt()) } else { s.speed_mm_s };
            angle * peak_mm_s * linear_s / (length_mm * max_angular_rad_s)
        } else {
            angle / max_angular_rad_s
        };
        Self { length_mm, profile, linear_s, duration_s: linear_s.max(rotation_s) }
    }

    /// Fraction 0…1 of the segment done `local_s` seconds after its start.
    fn fraction(&self, local_s: f64) -> f64 {
        if self.duration_s <= 0.0 {
            return 1.0;
        }
        if self.length_mm <= 0.0 {
            return (local_s / self.duration_s).clamp(0.0, 1.0);
        }
        let stretched_s = local_s * self.linear_s / self.duration_s;
        (self.profile.s_at(self.length_mm, stretched_s) / self.length_mm).clamp(0.0, 1.0)
    }

    fn pose(&self, from: &Iso3, to: &Iso3, local_s: f64) -> Iso3 {
        let f = self.fraction(local_s);
        let a = from.translation.vector;
        let b = to.translation.vector;
        Iso3::from_parts((a + (b - a) * f).into(), slerp(&from.rotation, &to.rotation, f))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn down(yaw_rad: f64) -> UnitQuat {
        UnitQuat::from_axis_angle(&Vector3::z_axis(), yaw_rad) * UnitQuat::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
    }

    fn pose(x: f64, y: f64, z: f64, yaw: f64) -> Iso3 {
        Iso3::from_parts(Vector3::new(x, y, z).into(), down(yaw))
    }

    fn sample_plan() -> MotionPlan {
        let segments = vec![
            Segment { target: pose(830.0, 0.0, 670.0, 0.0), speed_mm_s: 60.0 },
            Segment { target: pose(830.0, 0.0, 670.0, 0.5), speed_mm_s: 60.0 }, // pure rotation
            Segment { target: pose(800.0, 40.0, 650.0, -0.3), speed_mm_s: 100.0 },
        ];
        MotionPlan::new(1_765_800_000_000_000_000, pose(770.0, 0.0, 670.0, 0.0), segments, 500.0, 0.5).unwrap()
    }

    #[test]
    fn json_round_trip_is_exact() {
        let plan = sample_plan();
        let again = MotionPlan::from_json(&plan.to_json()).unwrap();
        assert_eq!(again, plan);
        for k in 0..50 {
            let t = plan.start_nanos() + k * 100_000_000;
            assert_eq!(again.pose_at(t), plan.pose_at(t));
        }
    }

    #[test]
    fn durations_follow_independent_kinematics() {
        let plan = sample_plan();
        let d = plan.segment_durations_nanos();
        // 60 mm at 60 mm/s with 500 mm/s² ramps: 0.12 s ramps covering 3.6 mm each, 52.8 mm
        // cruising in 0.88 s → 1.12 s.
        assert_eq!(d[0], 1_120_000_000);
        // 0.5 rad at 0.5 rad/s, no translation: 1 s.
        assert_eq!(d[1], 1_000_000_000);
        // √(30²+40²+20²) mm at 100 mm/s (peak √(500·L) = 164 > 100: 0.2 s ramps of 10 mm,
        // then cruise) takes 0.4 + (L − 20)/100 s; turning 0.8 rad with the angular speed
        // peaking at 0.8·100/L rad/s must be stretched by that peak / 0.5 rad/s.
        let length = 2900f64.sqrt();
        let linear_s = 0.4 + (length - 20.0) / 100.0;
        let third = linear_s * (0.8 * 100.0 / length) / 0.5;
        assert!(third > linear_s);
        assert_eq!(d[2], (third * 1e9).round() as i64);
        assert_eq!(plan.end_nanos(), plan.start_nanos() + 2_120_000_000 + d[2]);
    }

    #[test]
    fn pose_at_holds_the_ends_and_passes_every_target() {
        let plan = sample_plan();
        let t0 = plan.start_nanos();
        assert_eq!(plan.pose_at(t0 - 1_000_000_000), plan.start_pose());
        assert_eq!(plan.pose_at(plan.end_nanos() + 5), plan.end_pose());
        let mut t = t0;
        for (s, d) in plan.segments().iter().zip(plan.segment_durations_nanos()) {
            t += d;
            let p = plan.pose_at(t);
            assert_relative_eq!(p.translation.vector, s.target.translation.vector, epsilon = 1e-9);
            assert!(p.rotation.angle_to(&s.target.rotation) < 1e-9);
        }
        // Halfway along the rotation-limited third segment (time-stretched trapezoid: by
        // symmetry half the time is half the distance and half the angle).
        let third = t0 + 2_120_000_000 + plan.segment_durations_nanos()[2] / 2;
        let mid = plan.pose_at(third);
        // (the duration is rounded to whole ns: 1e-6 mm / 1e-8 rad.)
        assert_relative_eq!(mid.translation.vector, Vector3::new(815.0, 20.0, 660.0), epsilon = 1e-6);
        assert_relative_eq!(mid.rotation.angle_to(&down(0.5)), 0.4, epsilon = 1e-8);
    }

    #[test]
    fn pose_at_is_continuous_and_respects_the_limits() {
        let plan = sample_plan();
        let dt = 1_000_000; // 1 ms
        let mut last = plan.pose_at(plan.start_nanos() - dt);
        let mut t = plan.start_nanos();
        while t <= plan.end_nanos() + dt {
            let p = plan.pose_at(t);
            let step_mm = (p.translation.vector - last.translation.vector).norm();
            let turn = p.rotation.angle_to(&last.rotation);
            assert!(step_mm <= 100.0 * 1e-3 + 1e-9, "{step_mm} mm in 1 ms at t = {t}");
            assert!(turn <= 0.5 * 1e-3 + 1e-9, "{turn} rad in 1 ms at t = {t}");
            last = p;
            t += dt;
        }
    }

    #[test]
    fn standstill_stands() {
        let home = pose(770.0, 0.0, 670.0, 0.0);
        let plan = MotionPlan::standstill(home, 42).unwrap();
        assert_eq!(plan.end_nanos(), 42);
        assert!(!plan.is_moving_at(42));
        assert_eq!(plan.pose_at(i64::MIN), home);
        assert_eq!(plan.pose_at(i64::MAX), home);
        assert_eq!(MotionPlan::from_json(&plan.to_json()).unwrap(), plan);
    }

    #[test]
    fn bad_json_is_an_error_naming_the_problem() {
        let ok = String::from_utf8(sample_plan().to_json()).unwrap();
        for (text, needle) in [
            ("{", "EOF"),
            (&ok.replacen("\"speed_mm_s\":60.0", "\"speed_mm_s\":-1.0", 1) as &str, "speed_mm_s"),
            (&ok.replacen("\"accel_mm_s2\":500.0", "\"accel_mm_s2\":500.0,\"extra\":1", 1), "extra"),
            (&ok.replacen("\"accel_mm_s2\":500.0", "\"accel_mm_s2\":-5.0", 1), "accel_mm_s2"),
            (
                r#"{"start_nanos":0,"start":{"xyz_mm":[0,0,0],"q_wxyz":[2,0,0,0]},"accel_mm_s2":0,"max_angular_speed_rad_s":1,"segments":[]}"#,
                "q_wxyz",
            ),
            (&ok.replacen("\"start_nanos\"", "\"begin\"", 1), "begin"),
        ] {
            let e = MotionPlan::from_json(text.as_bytes()).unwrap_err();
            assert!(e.to_string().contains(needle), "{text} → {e}");
            assert_eq!(e.kind(), crate::ErrorKind::BadArgs);
        }
    }
}
