//! The simulated robot controller: where the TCP is, and the straight moves it accepts.
//!
//! A [`RobotEngine`] owns the current [`MotionPlan`]. It starts standing at its home pose;
//! [`RobotEngine::move_linear`] and [`RobotEngine::run_path`] validate a request and, when the
//! robot is idle, replace the plan by one starting at the given time from where the robot
//! stands. Errors are typed ([`Error::kind`]): bad speeds, non-finite or out-of-workspace
//! targets and empty paths are `BadArgs`; a motion while the robot still moves is `WrongState`.
//! Times are Unix-epoch ns; poses `base_from_tcp`, mm.
//!
//! A move may start in the future: a robot simulator that publishes the new plan to a
//! simulated profiler elsewhere (`<robot>/sim/motion`) should start it a little later than
//! now (say 50 ms, more than the broker's delivery time), so the profiler holds the plan
//! before the motion begins and never renders the robot standing while it moves.

use swath_geom::Iso3;

use crate::error::{Error, Result};
use crate::plan::{MotionPlan, Segment};

/// What the simulated robot can do.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EngineLimits {
    /// Highest TCP speed accepted, mm/s (default 2000, an industrial arm's linear limit).
    pub max_speed_mm_s: f64,
    /// Acceleration and deceleration of every move, mm/s² (default 1000; 0 = constant speed).
    pub accel_mm_s2: f64,
    /// The fastest the tool turns, rad/s (default 1.0 ≈ 57°/s).
    pub max_angular_speed_rad_s: f64,
    /// Reach: the TCP stays within this distance of the base origin, mm (default 2500).
    pub reach_mm: f64,
    /// Floor: the TCP stays at or above this base Z, mm (default −500).
    pub min_z_mm: f64,
}

impl Default for EngineLimits {
    fn default() -> Self {
        Self { max_speed_mm_s: 2000.0, accel_mm_s2: 1000.0, max_angular_speed_rad_s: 1.0, reach_mm: 2500.0, min_z_mm: -500.0 }
    }
}

impl EngineLimits {
    fn validate(&self) -> Result<()> {
        let positive = [
            ("max speed (mm/s)", self.max_speed_mm_s),
            ("max angular speed (rad/s)", self.max_angular_speed_rad_s),
            ("reach (mm)", self.reach_mm),
        ];
        for (what, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::bad_config(what, v, "must be finite and > 0"));
            }
        }
        if !(self.accel_mm_s2.is_finite() && self.accel_mm_s2 >= 0.0) {
            return Err(Error::bad_config("acceleration (mm/s²)", self.accel_mm_s2, "must be finite and ≥ 0"));
        }
        if !self.min_z_mm.is_finite() {
            return Err(Error::bad_config("floor (mm)", self.min_z_mm, "must be finite"));
        }
        Ok(())
    }

    /// Checks one target pose (`what` names it in the error).
    fn check_target(&self, what: &str, target: &Iso3) -> Result<()> {
        if !swath_geom::pose_is_finite(target) {
            return Err(Error::NotFinite { what: what.into() });
        }
        let p = target.translation.vector;
        let outside = |why: String| Error::OutsideWorkspace { what: what.into(), x: p.x, y: p.y, z: p.z, why };
        if p.norm() > self.reach_mm {
            return Err(outside(format!("{:.1} mm from the base origin, reach {} mm", p.norm(), self.reach_mm)));
        }
        if p.z < self.min_z_mm {
            return Err(outside(format!("below the floor at z = {} mm", self.min_z_mm)));
        }
        Ok(())
    }

    fn check_speed(&self, speed_mm_s: f64) -> Result<()> {
        if speed_mm_s.is_finite() && speed_mm_s > 0.0 && speed_mm_s <= self.max_speed_mm_s {
            Ok(())
        } else {
            Err(Error::BadSpeed { speed_mm_s, max_mm_s: self.max_speed_mm_s })
        }
    }
}

/// The simulated robot: its limits and its current true motion.
#[derive(Debug, Clone)]
pub struct RobotEngine {
    limits: EngineLimits,
    plan: MotionPlan,
}

impl RobotEngine {
    /// A robot standing at `home` (`base_from_tcp`, mm) with the default limits; errors when
    /// `home` is not finite or outside the workspace.
    pub fn new(home: Iso3) -> Result<Self> {
        Self::with_limits(home, EngineLimits::default())
    }

    /// A robot standing at `home` with `limits`; errors on bad limits or a bad home pose.
    pub fn with_limits(home: Iso3, limits: EngineLimits) -> Result<Self> {
        limits.validate()?;
        limits.check_target("home pose", &home)?;
        Ok(Self { limits, plan: MotionPlan::standstill(home, 0)? })
    }

    /// The limits in force.
    pub fn limits(&self) -> &EngineLimits {
        &self.limits
    }

    /// The current true motion (what `<robot>/sim/motion` carries).
    pub fn plan(&self) -> &MotionPlan {
        &self.plan
    }

    /// The true `base_from_tcp` (mm) at `t_nanos`.
    pub fn pose_at(&self, t_nanos: i64) -> Iso3 {
        self.plan.pose_at(t_nanos)
    }

    /// True while a motion is under way at `now_nanos`.
    pub fn busy(&self, now_nanos: i64) -> bool {
        now_nanos < self.plan.end_nanos()
    }

    /// A straight move to `target` (`base_from_tcp`, mm) at `speed_mm_s` starting at
    /// `start_nanos`, which becomes the current plan and is returned. Errors: `Busy` when the
    /// previous motion has not ended by `start_nanos`, `BadSpeed`, `NotFinite`, `OutsideWorkspace`.
    pub fn move_linear(&mut self, target: Iso3, speed_mm_s: f64, start_nanos: i64) -> Result<MotionPlan> {
        self.run_path(&[target], speed_mm_s, start_nanos)
    }

    /// Straight moves through `targets` in turn at `speed_mm_s`, from `start_nanos`; the
    /// errors of [`RobotEngine::move_linear`] (naming the target by index) and `EmptyPath`.
    pub fn run_path(&mut self, targets: &[Iso3], speed_mm_s: f64, start_nanos: i64) -> Result<MotionPlan> {
        if self.busy(start_nanos) {
            return Err(Error::Busy { until_nanos: self.plan.end_nanos() });
        }
        if targets.is_empty() {
            return Err(Error::EmptyPath);
        }
        self.limits.check_speed(speed_mm_s)?;
        for (k, target) in targets.iter().enumerate() {
            let what = if targets.len() == 1 { "target".to_string() } else { format!("target {k}") };
            self.limits.check_target(&what, target)?;
        }
        let segments = targets.iter().map(|&target| Segment { target, speed_mm_s }).collect();
        let from = self.plan.pose_at(start_nanos);
        let plan = MotionPlan::new(start_nanos, from, segments, self.limits.accel_mm_s2, self.limits.max_angular_speed_rad_s)?;
        self.plan = plan.clone();
        Ok(plan)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ErrorKind;
    use approx::assert_relative_eq;

    fn home() -> Iso3 {
        swath_geom::pose::iso_from_kuka([770.0, 0.0, 670.0, 90.0, 0.0, 180.0])
    }

    fn at(x: f64, y: f64, z: f64) -> Iso3 {
        Iso3::from_parts(swath_geom::Vector3::new(x, y, z).into(), home().rotation)
    }

    #[test]
    fn moves_from_home_and_reports_busy_until_the_end() {
        let mut robot = RobotEngine::new(home()).unwrap();
        assert!(!robot.busy(0));
        assert_eq!(robot.pose_at(12345), home());
        let t0 = 1_000_000_000;
        let plan = robot.move_linear(at(830.0, 0.0, 670.0), 60.0, t0).unwrap();
        // 60 mm at 60 mm/s, 1000 mm/s² ramps of 0.06 s (1.8 mm each): 0.12 + 56.4/60 s.
        assert_eq!(plan.end_nanos() - t0, ((0.12 + 56.4 / 60.0) * 1e9_f64).round() as i64);
        assert!(robot.busy(t0) && robot.busy(plan.end_nanos() - 1) && !robot.busy(plan.end_nanos()));
        let e = robot.move_linear(home(), 60.0, t0 + 500_000_000).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::WrongState, "{e}");
        assert_relative_eq!(robot.pose_at(plan.end_nanos()).translation.vector.x, 830.0, epsilon = 1e-9);
        // Idle again: a path back through two targets starts where the robot stands.
        let back = robot.run_path(&[at(800.0, 0.0, 700.0), home()], 100.0, plan.end_nanos() + 1).unwrap();
        assert_eq!(back.start_pose(), plan.end_pose());
        assert_eq!(robot.pose_at(back.end_nanos()), home());
    }

    #[test]
    fn bad_requests_are_bad_args_and_leave_the_plan_alone() {
        let mut robot = RobotEngine::new(home()).unwrap();
        let before = robot.plan().clone();
        let nan = at(f64::NAN, 0.0, 600.0);
        let cases: Vec<(Vec<Iso3>, f64, &str)> = vec![
            (vec![at(830.0, 0.0, 670.0)], 0.0, "speed"),
            (vec![at(830.0, 0.0, 670.0)], -5.0, "speed"),
            (vec![at(830.0, 0.0, 670.0)], f64::NAN, "speed"),
            (vec![at(830.0, 0.0, 670.0)], 2500.0, "≤ 2000"),
            (vec![nan], 50.0, "not finite"),
            (vec![at(830.0, 0.0, 670.0), at(3000.0, 0.0, 0.0)], 50.0, "target 1"),
            (vec![at(800.0, 0.0, -900.0)], 50.0, "floor"),
            (vec![], 50.0, "no targets"),
        ];
        for (targets, speed, needle) in cases {
            let e = robot.run_path(&targets, speed, 0).unwrap_err();
            assert_eq!(e.kind(), ErrorKind::BadArgs, "{e}");
            assert!(e.to_string().contains(needle), "{e} lacks {needle}");
        }
        assert_eq!(robot.plan(), &before);
        assert!(RobotEngine::new(at(f64::INFINITY, 0.0, 0.0)).is_err());
        let bad_limits = EngineLimits { max_speed_mm_s: 0.0, ..EngineLimits::default() };
        assert_eq!(RobotEngine::with_limits(home(), bad_limits).unwrap_err().kind(), ErrorKind::Internal);
    }
}
