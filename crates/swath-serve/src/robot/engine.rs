//! swath-simcell's [`RobotEngine`] as the robot device's [`Motion`].

use swath_geom::Iso3;
use swath_simcell::{ErrorKind, RobotEngine};

use super::motion::{Motion, MotionRefused, Started};

/// How far ahead of the command a motion starts, ns (50 ms): a simulated profiler elsewhere
/// gets the new plan on `<robot>/sim/motion` before the robot moves, so it never renders the
/// robot standing while it moves (see swath-simcell's engine docs).
pub const MOTION_LEAD_NANOS: i64 = 50_000_000;

/// The simulated robot controller, starting every motion [`MOTION_LEAD_NANOS`] after its command.
#[derive(Debug, Clone)]
pub struct SimulatedRobot {
    /// The engine.
    pub engine: RobotEngine,
}

fn refused(e: swath_simcell::Error) -> MotionRefused {
    match e.kind() {
        ErrorKind::WrongState => MotionRefused::Busy(e.to_string()),
        ErrorKind::BadArgs | ErrorKind::Internal => MotionRefused::Invalid(e.to_string()),
    }
}

impl SimulatedRobot {
    fn started(&self, start: Iso3) -> Started {
        let plan = self.engine.plan();
        let mut length = 0.0;
        let mut from = start.translation.vector;
        for s in plan.segments() {
            length += (s.target.translation.vector - from).norm();
            from = s.target.translation.vector;
        }
        Started { end_nanos: plan.end_nanos(), length_mm: length, plan_json: plan.to_json() }
    }
}

impl Motion for SimulatedRobot {
    fn move_linear(&mut self, target: Iso3, speed_mm_s: f64, now: i64) -> Result<Started, MotionRefused> {
        self.run_path(&[target], speed_mm_s, now)
    }

    fn run_path(&mut self, targets: &[Iso3], speed_mm_s: f64, now: i64) -> Result<Started, MotionRefused> {
        let start = now + MOTION_LEAD_NANOS;
        let from = self.engine.pose_at(start);
        self.engine.run_path(targets, speed_mm_s, start).map_err(refused)?;
        Ok(self.started(from))
    }

    fn pose_at(&self, t: i64) -> Iso3 {
        self.engine.pose_at(t)
    }

    fn plan_json(&self) -> Vec<u8> {
        self.engine.plan().to_json()
    }
}
