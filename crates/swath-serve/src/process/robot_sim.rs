//! `swath robot-sim`: the simulated robot's process. The [`RobotDevice`] takes the commands;
//! the [`StateSampler`] says which true pose to publish when (50 Hz, latency, jitter, `t` the
//! true sample time, `seq`); every new motion plan is published retained on
//! `<robot>/sim/motion` (what a simulated profiler sees). States are QoS 1: while the broker is
//! away the robot keeps moving and the link queues them, and they go out in order, with their
//! `t` and `seq`, after the reconnect.
//!
//! A broker that restarts without persistence keeps no subscriptions: whichever client
//! reconnects first may publish before the other has subscribed again, so a scanner could miss
//! the queued states. The robot therefore sends the states of the outage (from 1 s before the
//! disconnect) once more, [`RESEND_DELAY`] after it is back; receivers drop duplicates by
//! `seq` (QoS 1 is at-least-once anyway).

use std::collections::VecDeque;
use std::sync::mpsc::RecvTimeoutError;
use std::time::Duration;

use swath_mqtt::protocol::{parse_command, RobotState};
use swath_mqtt::{now_nanos, topics, LinkEvent, QoS};
use swath_simcell::{RobotEngine, SampledState, SamplerConfig, StateSampler};

use super::connect::join;
use super::{Announcement, ProcessError, RobotSimOptions};
use crate::robot::{Motion, RobotDevice, RobotEffect, SimulatedRobot};

/// How long after a reconnect the states of the outage are sent again (the other clients have
/// rejoined by then: the links retry at least every second).
pub const RESEND_DELAY: Duration = Duration::from_millis(2500);

/// How much state history is kept for that (s).
const HISTORY_NANOS: i64 = 60_000_000_000;

/// Runs the simulated robot until the process is killed.
pub fn robot_sim(options: &RobotSimOptions, announce: &mut dyn FnMut(&Announcement)) -> Result<(), ProcessError> {
    let robot = &options.robot_id;
    topics::check_device_id(robot).map_err(|e| ProcessError::Failed(format!("device id {robot:?}: {e}")))?;
    let cell = match &options.cell {
        Some(cell) => cell.clone(),
        None => swath_simcell::steel_node_cell().map_err(|e| ProcessError::Failed(format!("cells/steel-node.toml: {e}")))?,
    };
    let engine = RobotEngine::new(cell.home_base_from_tcp).map_err(|e| ProcessError::Failed(format!("home pose of the cell: {e}")))?;
    let cmd_topic = topics::cmd(robot);
    let (link, events) =
        join(&options.url, &format!("swath-robot-sim-{robot}"), &[(cmd_topic.clone(), QoS::AtLeastOnce)], &options.credentials)?;
    let reply_topic = topics::reply(robot);
    let state_topic = topics::state(robot);
    let motion_topic = topics::sim_motion(robot);

    let mut device = RobotDevice::new(robot, crate::cell_json::cell_json(&cell), SimulatedRobot { engine });
    let publish = |topic: &str, payload: Vec<u8>, retain: bool, errors: &mut u64| {
        if let Err(e) = link.publish(topic, payload, QoS::AtLeastOnce, retain) {
            *errors += 1;
            if errors.is_power_of_two() {
                eprintln!("swath robot-sim: publish failed ({errors} so far): {e}");
            }
        }
    };
    let mut errors = 0u64;
    publish(&motion_topic, device.engine().plan_json(), true, &mut errors);
    let sampler_config = SamplerConfig {
        rate_hz: options.rate_hz,
        latency_ns: (options.latency_ms * 1e6).round() as i64,
        jitter_ns: (options.jitter_ms * 1e6).round() as i64,
        seed: options.seed,
    };
    let mut sampler = StateSampler::new(sampler_config, now_nanos()).map_err(|e| ProcessError::Failed(e.to_string()))?;
    let mut next: SampledState = sampler.next_state(device.engine().engine.plan());
    announce(&Announcement { process: "robot-sim", id: robot.clone(), broker: options.url.clone(), embedded: false });
    let state_json = |s: &SampledState| {
        let (t, seq) = if options.source_time { (Some(s.t_nanos), Some(s.seq)) } else { (None, None) };
        RobotState::from_pose(&s.base_from_tcp, t, seq).to_json()
    };
    let mut history: VecDeque<SampledState> = VecDeque::new();
    let mut offline_since: Option<i64> = None;
    let mut resend: Option<(i64, i64)> = None; // (when, states published from)
    loop {
        let now = now_nanos();
        while next.publish_at_nanos <= now {
            publish(&state_topic, state_json(&next), false, &mut errors);
            history.push_back(next);
            while history.front().is_some_and(|h| h.publish_at_nanos < now - HISTORY_NANOS) {
                history.pop_front();
            }
            next = sampler.next_state(device.engine().engine.plan());
        }
        if let Some((when, from)) = resend {
            if now >= when && link.is_connected() {
                for s in history.iter().filter(|h| h.publish_at_nanos >= from) {
                    publish(&state_topic, state_json(s), false, &mut errors);
                }
                resend = None;
            }
        }
        let wait = (next.publish_at_nanos - now_nanos()).clamp(0, 5_000_000);
        let first = match events.recv_timeout(Duration::from_nanos(wait as u64)) {
            Ok(event) => Some(event),
            Err(RecvTimeoutError::Timeout) => None,
            Err(RecvTimeoutError::Disconnected) => return Err(ProcessError::Failed("the link's thread stopped".to_string())),
        };
        if let Some(event) = first {
            let mut event = Some(event);
            while let Some(e) = event {
                match e {
                    LinkEvent::Message { topic, payload, arrival_nanos } if topic == cmd_topic => match parse_command(&payload) {
                        Ok(command) => device.on_command(&command, arrival_nanos),
                        Err(reply) => device.on_bad_command(reply),
                    },
                    LinkEvent::Message { .. } => {}
                    LinkEvent::Disconnected { .. } => {
                        offline_since.get_or_insert(now_nanos());
                    }
                    LinkEvent::Connected => {
                        if let Some(since) = offline_since.take() {
                            resend = Some((now_nanos() + RESEND_DELAY.as_nanos() as i64, since - 1_000_000_000));
                        }
                    }
                }
                event = events.try_recv().ok();
            }
        }
        device.tick(now_nanos());
        for effect in device.drain() {
            match effect {
                RobotEffect::Reply(reply) => publish(&reply_topic, reply.to_json(), false, &mut errors),
                RobotEffect::Motion(plan) => publish(&motion_topic, plan, true, &mut errors),
            }
        }
    }
}
