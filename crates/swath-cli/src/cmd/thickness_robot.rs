//! `swath thickness map --plan RASTER.json --broker URL --robot-id R`: the raster run on the
//! networked cell's robot. The plan's targets are `base_from_tcp` of the probe; the robot moves
//! its own TCP (the cell's `flange_from_tcp`, which its `Status` reports), so each target is
//! sent as `base_from_robot_tcp = base_from_probe · (flange_from_probe)⁻¹ · flange_from_robot_tcp`
//! in one `RunPath`, and every `<R>/state` is turned back into the probe's pose the same way.
//! The probe fires when the reported probe is at a raster target: of the run of states within
//! `--at-target-mm` of the next target, the nearest. The readings are then taken at those
//! reported poses (thickness_probe.rs), so the map is placed by what the robot said, as on a
//! real cell. A target the robot never came near is reported as missed, never invented; a
//! robot that falls silent for `--robot-timeout-s` ends the run with an error naming how far
//! it got.

use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use serde_json::{json, Value};
use swath::plan::ResolvedTarget;
use swath_geom::pose::{iso_from_matrix, kuka_from_iso};
use swath_geom::{Iso3, Matrix4};
use swath_mqtt::protocol::{Command, Reply, RobotState};
use swath_mqtt::{topics, BrokerUrl, Link, LinkConfig, LinkEvent, QoS, Ready};

use crate::cmd::serve::BrokerAuth;

/// How the raster runs on the robot.
#[derive(Debug, clap::Args)]
pub struct RobotArgs {
    /// Run the plan on the robot on this broker (mqtt://[user:pass@]HOST:PORT or mqtts://…)
    /// and read where it reports the probe, instead of at the plan's targets.
    #[arg(long)]
    pub broker: Option<String>,
    /// The robot's id on the broker (`<RID>/cmd`, `<RID>/state`).
    #[arg(long, default_value = "robot1")]
    pub robot_id: String,
    /// TCP speed of the `RunPath`, mm/s (default: the plan's speed, one for every target).
    #[arg(long)]
    pub robot_speed: Option<f64>,
    /// The probe fires when the reported probe is this close to its next target, mm.
    #[arg(long, default_value_t = 0.5)]
    pub at_target_mm: f64,
    /// The robot is lost when no state arrives for this long, s.
    #[arg(long, default_value_t = 5.0)]
    pub robot_timeout_s: f64,
    /// Credentials toward the broker.
    #[command(flatten)]
    pub auth: BrokerAuth,
}

/// What the robot did: the reported probe pose at each target it reached (`None`: missed).
pub struct RobotRun {
    /// Per plan target, `base_from_probe` as the robot reported it when the probe fired.
    pub fired: Vec<Option<Iso3>>,
    /// Robot states received while the path ran.
    pub states: usize,
    /// Largest distance between a firing pose and its target, mm.
    pub max_offset_mm: f64,
    /// Largest angle between a firing pose and its target, degrees.
    pub max_angle_deg: f64,
    /// The robot's `RunPath` reply (`duration_ms`, `length_mm`, the final pose).
    pub reply: Value,
    /// Wall-clock seconds from the command to the end of the recording.
    pub seconds: f64,
}

impl RobotRun {
    /// The run's figures for `--json` and the table.
    pub fn json(&self, robot_id: &str) -> Value {
        let missed: Vec<usize> = self.fired.iter().enumerate().filter(|(_, f)| f.is_none()).map(|(i, _)| i).collect();
        json!({
            "robot_id": robot_id,
            "targets": self.fired.len(),
            "fired": self.fired.len() - missed.len(),
            "missed": missed,
            "states": self.states,
            "max_offset_mm": self.max_offset_mm,
            "max_angle_deg": self.max_angle_deg,
            "path_duration_ms": self.reply["duration_ms"],
            "path_length_mm": self.reply["length_mm"],
            "seconds": self.seconds,
        })
    }
}

/// Runs `targets` (the probe's `base_from_tcp`) on the robot and records where it fired.
///
/// # Errors
/// A broker that cannot be reached, a refused command (the robot's message), a robot that
/// stops streaming, bad `--robot-speed` / `--at-target-mm`, or targets too close together for
/// the firing window.
pub fn run_on_robot(url: &str, args: &RobotArgs, targets: &[ResolvedTarget]) -> Result<RobotRun> {
    check_args(args, targets)?;
    let speed = run_speed(args, targets)?;
    let timeout = Duration::from_secs_f64(args.robot_timeout_s);
    let (link, events) = join(url, args)?;
    let started = Instant::now();
    let status = command(&link, &events, &args.robot_id, "Status", json!({}), timeout)?;
    let flange_from_robot_tcp = robot_tool(&status).with_context(|| format!("the Status of robot {:?}", args.robot_id))?;
    let probe_tools: Vec<Iso3> = targets.iter().map(|t| t.tool.as_ref().map_or(flange_from_robot_tcp, |t| t.flange_from_tcp)).collect();
    let sent: Vec<Value> = targets
        .iter()
        .zip(&probe_tools)
        .map(|(t, flange_from_probe)| kuka_json(&(t.base_from_tcp * flange_from_probe.inverse() * flange_from_robot_tcp)))
        .collect();
    let id = format!("thickness-{}", std::process::id());
    let run = Command::new("RunPath", id.clone(), json!({ "targets": sent, "speed_mm_s": speed }));
    link.publish(&topics::cmd(&args.robot_id), run.to_json(), QoS::AtLeastOnce, false)?;
    let mut trigger = Trigger::new(targets, args.at_target_mm);
    let robot_from_probe: Vec<Iso3> = probe_tools.iter().map(|p| flange_from_robot_tcp.inverse() * p).collect();
    let reply = record(&events, args, &id, timeout, &mut |state| {
        let k = trigger.next.min(targets.len() - 1);
        trigger.on_state(&(state.base_from_tcp() * robot_from_probe[k]));
    })?;
    let (fired, max_offset_mm, max_angle_deg) = trigger.finish();
    Ok(RobotRun { fired, states: trigger.states, max_offset_mm, max_angle_deg, reply, seconds: started.elapsed().as_secs_f64() })
}

fn check_args(args: &RobotArgs, targets: &[ResolvedTarget]) -> Result<()> {
    if !(args.robot_timeout_s.is_finite() && args.robot_timeout_s > 0.0) {
        bail!("--robot-timeout-s {}: must be finite and > 0", args.robot_timeout_s);
    }
    if !(args.at_target_mm.is_finite() && args.at_target_mm > 0.0) {
        bail!("--at-target-mm {}: must be finite and > 0", args.at_target_mm);
    }
    let gap = targets
        .windows(2)
        .map(|w| (w[1].base_from_tcp.translation.vector - w[0].base_from_tcp.translation.vector).norm())
        .fold(f64::INFINITY, f64::min);
    if gap <= 2.0 * args.at_target_mm {
        bail!(
            "--at-target-mm {}: two consecutive targets are only {gap:.3} mm apart; the window must be under half of that",
            args.at_target_mm
        );
    }
    Ok(())
}

/// `--robot-speed`, or the plan's one speed.
fn run_speed(args: &RobotArgs, targets: &[ResolvedTarget]) -> Result<f64> {
    if let Some(v) = args.robot_speed {
        anyhow::ensure!(v.is_finite() && v > 0.0, "--robot-speed {v}: must be finite and > 0 mm/s");
        return Ok(v);
    }
    let speeds: Vec<f64> = targets.iter().filter_map(|t| t.speed_mm_s).collect();
    match speeds.first() {
        None => bail!("the plan gives no speed: pass --robot-speed (mm/s) or plan the raster with --speed"),
        Some(&v) if speeds.len() == targets.len() && speeds.iter().all(|s| *s == v) => Ok(v),
        Some(_) => bail!("the plan's targets have different speeds or some none; RunPath takes one: pass --robot-speed"),
    }
}

fn join(url: &str, args: &RobotArgs) -> Result<(Link, Receiver<LinkEvent>)> {
    let parsed = BrokerUrl::parse(url).with_context(|| format!("--broker {url}"))?;
    let credentials = args.auth.credentials();
    let mut config = LinkConfig::new(parsed, format!("swath-thickness-{}", std::process::id()))
        .subscribe(topics::state(&args.robot_id), QoS::AtMostOnce)
        .subscribe(topics::reply(&args.robot_id), QoS::AtLeastOnce);
    config.username = credentials.username.or(config.username);
    config.password = credentials.password.or(config.password);
    config.tls_ca = credentials.ca.or(config.tls_ca);
    let (link, events) = Link::connect(config).with_context(|| format!("--broker {url}"))?;
    match link.wait_ready(Duration::from_secs(5)) {
        Ready::Connected => Ok((link, events)),
        Ready::Refused(why) => bail!("--broker {url}: refused: {why}"),
        Ready::TimedOut => {
            bail!("--broker {url}: not connected after 5 s: {}", link.stats().last_error.unwrap_or_else(|| "no answer".into()))
        }
    }
}

/// Sends a command and waits (up to `timeout`) for its successful reply's result.
fn command(link: &Link, events: &Receiver<LinkEvent>, robot: &str, name: &str, args: Value, timeout: Duration) -> Result<Value> {
    let id = format!("thickness-{name}-{}", std::process::id());
    link.publish(&topics::cmd(robot), Command::new(name, id.clone(), args).to_json(), QoS::AtLeastOnce, false)?;
    let deadline = Instant::now() + timeout;
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match events.recv_timeout(left) {
            Ok(LinkEvent::Message { topic, payload, .. }) if topic == topics::reply(robot) => {
                if let Some(result) = reply_for(&payload, &id, name)? {
                    return Ok(result);
                }
            }
            Ok(_) => {}
            Err(_) => bail!(
                "robot {robot:?} did not answer {name} within {:.1} s (is `swath robot-sim --robot-id {robot}` on this broker?)",
                timeout.as_secs_f64()
            ),
        }
    }
}

/// The result of the reply to `id`, an error for a failed one, `None` for another's reply.
fn reply_for(payload: &[u8], id: &str, name: &str) -> Result<Option<Value>> {
    let Ok(reply) = Reply::parse(payload) else { return Ok(None) };
    if reply.id.as_deref() != Some(id) {
        return Ok(None);
    }
    match reply.outcome {
        Ok(result) => Ok(Some(result)),
        Err(e) => bail!("the robot refused {name}: {} ({})", e.message, e.code.as_str()),
    }
}

/// The robot's tool, `flange_from_tcp`, from its Status's cell.
fn robot_tool(status: &Value) -> Result<Iso3> {
    let rows = &status["cell"]["frames"]["flange_from_tcp"]["matrix"];
    let m: [[f64; 4]; 4] = serde_json::from_value(rows.clone()).context("no cell.frames.flange_from_tcp.matrix (4×4 rows)")?;
    Ok(iso_from_matrix(&Matrix4::from_fn(|r, c| m[r][c]))?)
}

fn kuka_json(pose: &Iso3) -> Value {
    let [x, y, z, a, b, c] = kuka_from_iso(pose);
    json!({"X": x, "Y": y, "Z": z, "A": a, "B": b, "C": c})
}

/// Feeds every robot state to `on_state` until the `RunPath` reply `id` has come and the
/// states have run on past it (a state's latency), then returns the reply's result.
fn record(
    events: &Receiver<LinkEvent>,
    args: &RobotArgs,
    id: &str,
    timeout: Duration,
    on_state: &mut dyn FnMut(&RobotState),
) -> Result<Value> {
    let (state_topic, reply_topic) = (topics::state(&args.robot_id), topics::reply(&args.robot_id));
    let (mut states, mut done): (usize, Option<(Value, Instant)>) = (0, None);
    let mut last_state = Instant::now();
    loop {
        if let Some((reply, at)) = &done {
            if at.elapsed() > Duration::from_millis(300) {
                return Ok(reply.clone());
            }
        }
        match events.recv_timeout(Duration::from_millis(50)) {
            Ok(LinkEvent::Message { topic, payload, .. }) if topic == state_topic => {
                if let Ok(state) = RobotState::parse(&payload) {
                    states += 1;
                    last_state = Instant::now();
                    on_state(&state);
                }
            }
            Ok(LinkEvent::Message { topic, payload, .. }) if topic == reply_topic => {
                if let Some(result) = reply_for(&payload, id, "RunPath")? {
                    done = Some((result, Instant::now()));
                }
            }
            Ok(_) | Err(RecvTimeoutError::Timeout) => {}
            Err(RecvTimeoutError::Disconnected) => bail!("the broker link closed while the path ran"),
        }
        if last_state.elapsed() > timeout {
            bail!(
                "robot {:?} stopped streaming: no state on {state_topic} for {:.1} s while the path ran ({states} states before; \
                 no reading is taken from a robot that cannot say where it is)",
                args.robot_id,
                timeout.as_secs_f64()
            );
        }
    }
}

/// Fires the probe at each target in turn: of the run of reported poses within the window of
/// the next target, the nearest. A pose within the window of a later target (up to
/// [`LOOKAHEAD`] on) closes the ones before it, missed if they never fired.
struct Trigger<'a> {
    targets: &'a [ResolvedTarget],
    window_mm: f64,
    next: usize,
    best: Option<(f64, Iso3)>,
    fired: Vec<Option<Iso3>>,
    states: usize,
}

/// How many targets past the next one a reported pose may fire (a target skipped by a lost
/// state is missed, the raster goes on).
const LOOKAHEAD: usize = 3;

impl<'a> Trigger<'a> {
    fn new(targets: &'a [ResolvedTarget], window_mm: f64) -> Self {
        Self { targets, window_mm, next: 0, best: None, fired: vec![None; targets.len()], states: 0 }
    }

    fn distance(&self, k: usize, pose: &Iso3) -> f64 {
        (pose.translation.vector - self.targets[k].base_from_tcp.translation.vector).norm()
    }

    fn on_state(&mut self, pose: &Iso3) {
        self.states += 1;
        let end = (self.next + LOOKAHEAD + 1).min(self.targets.len());
        let Some(k) = (self.next..end).find(|&k| self.distance(k, pose) <= self.window_mm) else {
            self.commit();
            return;
        };
        if k > self.next {
            self.commit();
            self.next = k;
        }
        let d = self.distance(k, pose);
        if self.best.is_none_or(|(b, _)| d < b) {
            self.best = Some((d, *pose));
        }
    }

    /// The nearest pose of the run fires the next target.
    fn commit(&mut self) {
        if let Some((_, pose)) = self.best.take() {
            self.fired[self.next] = Some(pose);
            self.next += 1;
        }
    }

    /// Every target's firing pose, the largest offset (mm) and angle (degrees) to its target.
    fn finish(&mut self) -> (Vec<Option<Iso3>>, f64, f64) {
        if self.next < self.targets.len() {
            self.commit();
        }
        let (mut offset, mut angle) = (0.0_f64, 0.0_f64);
        for (k, pose) in self.fired.iter().enumerate() {
            if let Some(p) = pose {
                offset = offset.max(self.distance(k, p));
                angle = angle.max(p.rotation.angle_to(&self.targets[k].base_from_tcp.rotation).to_degrees());
            }
        }
        (self.fired.clone(), offset, angle)
    }
}
