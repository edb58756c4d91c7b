//! The simulated robot's command logic as a pure state machine: commands and clock ticks in,
//! replies and the new motion plan out (the state stream at 50 Hz is the process's job, from
//! the engine's true pose).
//!
//! `MoveLinear {"target": {X…C}, "speed_mm_s"}` and `RunPath {"targets": [{X…C}, …],
//! "speed_mm_s"}` reply when the motion ends (`tick` at or after its end); a motion command while
//! one runs replies `wrong_state`; bad targets or speeds `bad_args`; `Status` at once.

mod engine;
mod motion;

use serde::Deserialize;
use serde_json::{json, Value};

pub use engine::{SimulatedRobot, MOTION_LEAD_NANOS};
pub use motion::{Motion, MotionRefused, Started};

use crate::kuka::KukaPose;
use crate::wire::{args, Command, ErrorCode, Reply};

/// The commands the robot knows.
pub const COMMANDS: [&str; 3] = ["MoveLinear", "RunPath", "Status"];

/// What the robot device wants sent.
#[derive(Debug, Clone, PartialEq)]
pub enum RobotEffect {
    /// A reply on `<robot>/reply`.
    Reply(Reply),
    /// A new true motion plan, retained on `<robot>/sim/motion`.
    Motion(Vec<u8>),
}

#[derive(Debug, Clone)]
struct Running {
    id: String,
    command: String,
    started_nanos: i64,
    end_nanos: i64,
    length_mm: f64,
}

/// Arguments of `MoveLinear`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct MoveLinearArgs {
    target: KukaPose,
    speed_mm_s: f64,
}

/// Arguments of `RunPath`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RunPathArgs {
    targets: Vec<KukaPose>,
    speed_mm_s: f64,
}

/// The robot device over a motion engine `M`.
pub struct RobotDevice<M: Motion> {
    robot_id: String,
    cell: Value,
    engine: M,
    running: Option<Running>,
    out: Vec<RobotEffect>,
}

impl<M: Motion> RobotDevice<M> {
    /// A robot standing still; `cell` is what `Status` reports as the cell in force.
    pub fn new(robot_id: &str, cell: Value, engine: M) -> Self {
        RobotDevice { robot_id: robot_id.to_string(), cell, engine, running: None, out: Vec::new() }
    }

    /// The engine (the process samples its true pose for the state stream).
    pub fn engine(&self) -> &M {
        &self.engine
    }

    /// True while a motion runs.
    pub fn busy(&self) -> bool {
        self.running.is_some()
    }

    /// Takes what the device wants sent, in order.
    pub fn drain(&mut self) -> Vec<RobotEffect> {
        std::mem::take(&mut self.out)
    }

    /// A payload on `<robot>/cmd` that is not a command: its ready error reply.
    pub fn on_bad_command(&mut self, reply: Reply) {
        self.out.push(RobotEffect::Reply(reply));
    }

    /// A command from `<robot>/cmd`.
    pub fn on_command(&mut self, command: &Command, now: i64) {
        let reply = match command.name.as_str() {
            "MoveLinear" | "RunPath" => self.motion(command, now),
            "Status" => Some(Reply::ok(command.id.clone(), self.status(now))),
            other => Some(Reply::error(
                Some(command.id.clone()),
                ErrorCode::UnknownCommand,
                format!("unknown command {other:?}; the robot knows {}", COMMANDS.join(", ")),
            )),
        };
        if let Some(reply) = reply {
            self.out.push(RobotEffect::Reply(reply));
        }
    }

    /// The clock: replies to a motion that has ended.
    pub fn tick(&mut self, now: i64) {
        if self.running.as_ref().is_some_and(|r| now >= r.end_nanos) {
            if let Some(r) = self.running.take() {
                let end = self.engine.pose_at(r.end_nanos);
                self.out.push(RobotEffect::Reply(Reply::ok(
                    r.id,
                    json!({
                        "command": r.command,
                        "pose": KukaPose::json(&end),
                        "t": r.end_nanos,
                        "duration_ms": (r.end_nanos - r.started_nanos) as f64 * 1e-6,
                        "length_mm": r.length_mm,
                    }),
                )));
            }
        }
    }

    fn motion(&mut self, command: &Command, now: i64) -> Option<Reply> {
        let id = Some(command.id.clone());
        if let Some(r) = &self.running {
            return Some(Reply::error(
                id,
                ErrorCode::WrongState,
                format!("the robot is moving ({} {:?} ends in {:.0} ms)", r.command, r.id, (r.end_nanos - now) as f64 * 1e-6),
            ));
        }
        let started = if command.name == "MoveLinear" {
            let a: MoveLinearArgs = match args(command) {
                Ok(a) => a,
                Err(reply) => return Some(reply),
            };
            let target = match a.target.to_iso() {
                Ok(t) => t,
                Err(m) => return Some(Reply::error(id, ErrorCode::BadArgs, format!("MoveLinear: target {m}"))),
            };
            self.engine.move_linear(target, a.speed_mm_s, now)
        } else {
            let a: RunPathArgs = match args(command) {
                Ok(a) => a,
                Err(reply) => return Some(reply),
            };
            if a.targets.is_empty() {
                return Some(Reply::error(id, ErrorCode::BadArgs, "RunPath: targets is empty"));
            }
            let mut targets = Vec::with_capacity(a.targets.len());
            for (i, t) in a.targets.iter().enumerate() {
                match t.to_iso() {
                    Ok(t) => targets.push(t),
                    Err(m) => return Some(Reply::error(id, ErrorCode::BadArgs, format!("RunPath: targets[{i}] {m}"))),
                }
            }
            self.engine.run_path(&targets, a.speed_mm_s, now)
        };
        match started {
            Ok(s) => {
                self.out.push(RobotEffect::Motion(s.plan_json));
                self.running = Some(Running {
                    id: command.id.clone(),
                    command: command.name.clone(),
                    started_nanos: now,
                    end_nanos: s.end_nanos,
                    length_mm: s.length_mm,
                });
                self.tick(now);
                None
            }
            Err(MotionRefused::Busy(m)) => Some(Reply::error(id, ErrorCode::WrongState, format!("{}: {m}", command.name))),
            Err(MotionRefused::Invalid(m)) => Some(Reply::error(id, ErrorCode::BadArgs, format!("{}: {m}", command.name))),
        }
    }

    fn status(&self, now: i64) -> Value {
        let motion =
            self.running.as_ref().map(|r| json!({"command": r.command, "id": r.id, "ends_in_ms": (r.end_nanos - now) as f64 * 1e-6}));
        json!({
            "robot_id": self.robot_id,
            "busy": self.running.is_some(),
            "pose": KukaPose::json(&self.engine.pose_at(now)),
            "t": now,
            "motion": motion,
            "commands": COMMANDS,
            "cell": self.cell,
        })
    }
}

#[cfg(test)]
mod tests;
