//! Every path of the robot device with a constant-speed engine and plain values.

use serde_json::{json, Value};
use swath_geom::Iso3;

use super::*;
use crate::wire::{message, parse_command, result};

const MS: i64 = 1_000_000;

/// Straight lines at constant speed between poses (translation only), a 2 m/s limit.
struct LineEngine {
    from: Iso3,
    to: Iso3,
    start: i64,
    end: i64,
}

impl Motion for LineEngine {
    fn move_linear(&mut self, target: Iso3, speed_mm_s: f64, now: i64) -> Result<Started, MotionRefused> {
        self.run_path(&[target], speed_mm_s, now)
    }
    fn run_path(&mut self, targets: &[Iso3], speed_mm_s: f64, now: i64) -> Result<Started, MotionRefused> {
        if !(speed_mm_s > 0.0 && speed_mm_s <= 2000.0) {
            return Err(MotionRefused::Invalid(format!("speed_mm_s {speed_mm_s} is not in (0, 2000]")));
        }
        let from = self.pose_at(now);
        let to = *targets.last().unwrap();
        let length = (to.translation.vector - from.translation.vector).norm();
        *self = LineEngine { from, to, start: now, end: now + (length / speed_mm_s * 1e9) as i64 };
        Ok(Started { end_nanos: self.end, length_mm: length, plan_json: format!("{{\"end\":{}}}", self.end).into_bytes() })
    }
    fn pose_at(&self, t: i64) -> Iso3 {
        let s = if self.end > self.start { ((t - self.start) as f64 / (self.end - self.start) as f64).clamp(0.0, 1.0) } else { 1.0 };
        Iso3::translation(0.0, 0.0, 0.0)
            * Iso3::from_parts((self.from.translation.vector.lerp(&self.to.translation.vector, s)).into(), self.to.rotation)
    }
    fn plan_json(&self) -> Vec<u8> {
        b"{}".to_vec()
    }
}

fn robot() -> RobotDevice<LineEngine> {
    let home = Iso3::translation(1000.0, 0.0, 600.0);
    RobotDevice::new("robot1", json!({"name": "test"}), LineEngine { from: home, to: home, start: 0, end: 0 })
}

fn send(d: &mut RobotDevice<LineEngine>, name: &str, id: &str, args: Value, now: i64) {
    let c = parse_command(json!({"command": name, "id": id, "args": args}).to_string().as_bytes()).unwrap();
    d.on_command(&c, now);
}

fn replies(d: &mut RobotDevice<LineEngine>) -> Vec<Reply> {
    d.drain().into_iter().filter_map(|e| if let RobotEffect::Reply(r) = e { Some(r) } else { None }).collect()
}

fn target(x: f64) -> Value {
    json!({"X": x, "Y": 0.0, "Z": 600.0, "A": 0.0, "B": 0.0, "C": 0.0})
}

#[test]
fn move_linear_replies_when_the_motion_ends() {
    let mut d = robot();
    send(&mut d, "MoveLinear", "m1", json!({"target": target(1060.0), "speed_mm_s": 30.0}), 0);
    let effects = d.drain();
    assert_eq!(effects, vec![RobotEffect::Motion(b"{\"end\":2000000000}".to_vec())], "the plan, no reply yet");
    assert!(d.busy());
    d.tick(1999 * MS);
    assert!(replies(&mut d).is_empty());
    send(&mut d, "MoveLinear", "m2", json!({"target": target(1000.0), "speed_mm_s": 30.0}), 1000 * MS);
    let r = replies(&mut d);
    assert_eq!((r[0].id.as_deref(), r[0].code()), (Some("m2"), Some(ErrorCode::WrongState)), "busy");
    assert!(message(&r[0]).contains("ends in 1000 ms"));
    send(&mut d, "Status", "s", json!({}), 1000 * MS);
    let status = result(&replies(&mut d).remove(0));
    assert_eq!(status["busy"], true);
    assert!((status["pose"]["X"].as_f64().unwrap() - 1030.0).abs() < 1e-6);
    d.tick(2000 * MS);
    let r = replies(&mut d);
    assert_eq!(r.len(), 1);
    let result = result(&r[0]);
    assert_eq!((r[0].id.as_deref(), &result["t"], &result["duration_ms"]), (Some("m1"), &json!(2_000_000_000i64), &json!(2000.0)));
    assert!((result["pose"]["X"].as_f64().unwrap() - 1060.0).abs() < 1e-6);
    assert!(!d.busy());
}

#[test]
fn run_path_and_bad_arguments() {
    let mut d = robot();
    let cases = [
        ("MoveLinear", json!({"target": target(1.0)}), "missing field `speed_mm_s`"),
        ("MoveLinear", json!({"target": {"X": 1.0}, "speed_mm_s": 5.0}), "missing field `Y`"),
        ("MoveLinear", json!({"target": target(1.0), "speed_mm_s": "fast"}), "invalid type"),
        ("MoveLinear", json!({"target": target(1.0), "speed_mm_s": -1.0}), "speed_mm_s -1"),
        ("MoveLinear", json!({"target": target(1.0), "speed_mm_s": 5.0, "blend": 1}), "unknown field `blend`"),
        ("RunPath", json!({"targets": [], "speed_mm_s": 5.0}), "targets is empty"),
        ("RunPath", json!({"targets": target(1.0), "speed_mm_s": 5.0}), "invalid type"),
    ];
    for (name, args, wanted) in cases {
        send(&mut d, name, "x", args.clone(), 0);
        let r = replies(&mut d);
        assert_eq!(r[0].code(), Some(ErrorCode::BadArgs), "{args}");
        let message = &message(&r[0]);
        assert!(message.contains(wanted), "{args}: {message}");
    }
    send(&mut d, "Jump", "j", json!({}), 0);
    assert_eq!(replies(&mut d)[0].code(), Some(ErrorCode::UnknownCommand));
    assert!(!d.busy(), "no refused command moved the robot");
    send(&mut d, "RunPath", "p", json!({"targets": [target(1010.0), target(1020.0)], "speed_mm_s": 100.0}), 0);
    assert!(d.busy());
    d.tick(200 * MS);
    let r = replies(&mut d);
    assert_eq!(result(&r[0])["command"], "RunPath");
}

#[test]
fn a_zero_length_move_replies_at_once() {
    let mut d = robot();
    send(&mut d, "MoveLinear", "z", json!({"target": target(1000.0), "speed_mm_s": 10.0}), 5 * MS);
    let r = replies(&mut d);
    assert_eq!(r.len(), 1);
    assert!(r[0].is_ok());
}
