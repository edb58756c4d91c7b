//! `swath serve`: the scanner device's process. One loop feeds the [`ScannerDevice`]:
//! profiles from the source (drained first, so none exposed before a command is missed),
//! then the link's messages (`<scanner>/cmd`, `<robot>/state`, and for the simulated profiler
//! `<robot>/sim/motion`), then the clock; what the device wants sent goes out on the link.
//! An export or a detection runs on a worker thread that owns the capture meanwhile
//! (scanner/job.rs); the loop keeps going and hands the result back when the worker is done.
//! Poses come from `<robot>/state` only: the true motion feeds the simulated profiler, never
//! the cloud, so sync errors stay visible.

use std::sync::mpsc::{channel, sync_channel, Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::time::Duration;

use serde_json::json;
use swath_capture::{Capture, CaptureConfig, PoseTime};
use swath_cell::CellConfig;
use swath_cloud::Profile;
use swath_mqtt::protocol::{parse_command, RobotState};
use swath_mqtt::{now_nanos, topics, EmbeddedBroker, Link, LinkEvent, QoS};
use swath_simcell::{MotionPlan, SharedPlan};

use super::connect::join;
use super::source::{self, ProfileSource};
use super::{Announcement, BrokerChoice, ProcessError, ServeOptions, SourceChoice};
use crate::scanner::{Effect, ExternalCounters, Finished, Job, PoseSample, ScannerConfig, ScannerDevice};

/// Runs the scanner device until the process is killed.
pub fn serve(options: &ServeOptions, announce: &mut dyn FnMut(&Announcement)) -> Result<(), ProcessError> {
    for id in [&options.scanner_id, &options.robot_id] {
        topics::check_device_id(id).map_err(|e| ProcessError::Failed(format!("device id {id:?}: {e}")))?;
    }
    let replay = match &options.source {
        SourceChoice::Replay(path) => Some(source::read_replay(path)?),
        _ => None,
    };
    let cell = cell_in_force(options, replay.as_ref().map(|(_, toml)| toml.as_str()))?;
    // The embedded broker lives as long as the process (rumqttd has no shutdown).
    let (_broker, url, embedded) = match &options.broker {
        BrokerChoice::Embedded { listen } => {
            let broker = EmbeddedBroker::start(*listen)
                .map_err(|e| ProcessError::Broker { url: format!("mqtt://{listen}"), reason: e.to_string() })?;
            let url = broker.url();
            (Some(broker), url, true)
        }
        BrokerChoice::External { url } => (None, url.clone(), false),
    };
    let scanner = &options.scanner_id;
    let robot = &options.robot_id;
    let cmd_topic = topics::cmd(scanner);
    let state_topic = topics::state(robot);
    let motion_topic = topics::sim_motion(robot);
    let mut subscriptions = vec![(cmd_topic.clone(), QoS::AtLeastOnce), (state_topic.clone(), QoS::AtLeastOnce)];
    let simulated = options.source == SourceChoice::SteelNode;
    if simulated {
        subscriptions.push((motion_topic.clone(), QoS::AtLeastOnce));
    }
    let (link, events) = join(&url, &format!("swath-serve-{scanner}"), &subscriptions, &options.credentials)?;

    // The profile source; its channel holds about half a second of profiles, at most ~64 MB
    // (a profile is ~12 bytes a sample); beyond that the source drops and counts.
    let by_bytes = (64 << 20) / (options.samples.max(1) * 12);
    let capacity = ((options.profile_rate_hz * 0.5) as usize).min(by_bytes).clamp(16, 65_536);
    let (sink, profiles) = sync_channel::<Profile>(capacity);
    let truth =
        SharedPlan::new(MotionPlan::standstill(cell.home_base_from_tcp, 0).map_err(|e| ProcessError::Failed(format!("home pose: {e}")))?);
    let (source, source_json) = match (&options.source, replay) {
        (SourceChoice::Replay(path), Some((profiles, _))) => {
            let samples = profiles.first().map_or(0, |p| p.len());
            let described = json!({"kind": "replay", "session": path, "profiles": profiles.len(), "samples": samples});
            (source::replay(profiles, sink)?, described)
        }
        (SourceChoice::Synthetic, _) => (
            source::synthetic(options.profile_rate_hz, options.samples, sink)?,
            source::describe("synthetic", options.profile_rate_hz, options.samples),
        ),
        _ => (
            source::simulated(&cell, options.profile_rate_hz, options.samples, options.seed, truth.clone(), sink)?,
            source::describe("steel-node", options.profile_rate_hz, options.samples),
        ),
    };

    let spill_dir = match &options.spill_dir {
        Some(dir) => dir.clone(),
        None => std::env::temp_dir().join(format!("swath-serve-{scanner}-{}", std::process::id())),
    };
    std::fs::create_dir_all(&spill_dir).map_err(|e| ProcessError::Failed(format!("spill dir {}: {e}", spill_dir.display())))?;
    let latency_nanos = (options.latency_ms * 1e6).round() as i64;
    let capture = Capture::new(CaptureConfig {
        cell: cell.clone(),
        time: PoseTime::Source,
        fallback_latency_ns: latency_nanos,
        spill_dir,
        disk_cap_bytes: options.disk_cap_bytes,
        ..CaptureConfig::default()
    })
    .map_err(|e| ProcessError::Failed(format!("capture: {e}")))?;
    let mut config = ScannerConfig::new(scanner, robot);
    config.latency_nanos = latency_nanos;
    config.time_offset_nanos = cell.time_offset_nanos();
    config.record_dir = options.record_dir.clone();
    config.cell = crate::cell_json::cell_json(&cell);
    config.source = source_json;
    let mut device = ScannerDevice::new(config, capture);

    announce(&Announcement { process: "serve", id: scanner.clone(), broker: url.clone(), embedded });
    let outlets = Outlets { reply: topics::reply(scanner), state: topics::state(scanner) };
    let inlets = Inlets { cmd: cmd_topic, robot_state: state_topic, motion: simulated.then_some(motion_topic) };
    run_loop(&mut device, &link, &events, &profiles, &source, &truth, &inlets, &outlets)
}

/// The cell in force: `--cell`, else the replayed session's, else `cells/steel-node.toml`.
fn cell_in_force(options: &ServeOptions, session_cell: Option<&str>) -> Result<CellConfig, ProcessError> {
    if let Some(cell) = &options.cell {
        return Ok(cell.clone());
    }
    if let Some(toml) = session_cell.filter(|t| !t.trim().is_empty()) {
        return CellConfig::from_toml_str(toml, "the replayed session").map_err(|e| ProcessError::Failed(e.to_string()));
    }
    swath_simcell::steel_node_cell().map_err(|e| ProcessError::Failed(format!("cells/steel-node.toml: {e}")))
}

struct Inlets {
    cmd: String,
    robot_state: String,
    motion: Option<String>,
}

struct Outlets {
    reply: String,
    state: String,
}

#[allow(clippy::too_many_arguments)]
fn run_loop(
    device: &mut ScannerDevice<Capture>,
    link: &Link,
    events: &Receiver<LinkEvent>,
    profiles: &Receiver<Profile>,
    source: &ProfileSource,
    truth: &SharedPlan,
    inlets: &Inlets,
    outlets: &Outlets,
) -> Result<(), ProcessError> {
    let mut publish_errors = 0u64;
    let (done_tx, done_rx) = channel::<Finished<Capture>>();
    let mut worker: Option<std::thread::JoinHandle<()>> = None;
    loop {
        while let Ok(profile) = profiles.try_recv() {
            device.on_profile(profile, now_nanos());
        }
        match done_rx.try_recv() {
            Ok(finished) => {
                if let Some(handle) = worker.take() {
                    let _ = handle.join();
                }
                device.on_job_done(finished, now_nanos());
            }
            // A worker that ended without a result panicked: the capture it owned is gone.
            Err(TryRecvError::Empty) if worker.as_ref().is_some_and(|h| h.is_finished()) => {
                if let Ok(finished) = done_rx.try_recv() {
                    worker = None;
                    device.on_job_done(finished, now_nanos());
                } else {
                    return Err(ProcessError::Failed("the export/detection worker failed; the capture it held is lost".to_string()));
                }
            }
            // The sender lives in this loop, so it never disconnects.
            Err(TryRecvError::Empty | TryRecvError::Disconnected) => {}
        }
        match events.recv_timeout(Duration::from_millis(2)) {
            Ok(event) => {
                handle(device, event, truth, inlets);
                while let Ok(event) = events.try_recv() {
                    handle(device, event, truth, inlets);
                }
            }
            Err(RecvTimeoutError::Timeout) => {}
            Err(RecvTimeoutError::Disconnected) => return Err(ProcessError::Failed("the link's thread stopped".to_string())),
        }
        let stats = link.stats();
        device.set_external(ExternalCounters {
            profiler_dropped: source.dropped(),
            link_connected: stats.connected,
            link_reconnects: stats.reconnects,
        });
        device.tick(now_nanos());
        if let Some(job) = device.take_job() {
            worker = Some(spawn_job(job, done_tx.clone())?);
        }
        for effect in device.drain() {
            let sent = match effect {
                Effect::Reply(reply) => link.publish(&outlets.reply, reply.to_json(), QoS::AtLeastOnce, false),
                Effect::State(state) => link.publish(&outlets.state, state.to_json(), QoS::AtLeastOnce, true),
            };
            if let Err(e) = sent {
                publish_errors += 1;
                if publish_errors.is_power_of_two() {
                    eprintln!("swath serve: publish failed ({publish_errors} so far): {e}");
                }
            }
        }
    }
}

/// Runs `job` on its own thread; its result comes back on `done`. A worker that panics loses
/// the capture it owned, so the device would stay busy: the loop sees the thread end without
/// a result and stops the process with the reason instead of hanging.
fn spawn_job(job: Job<Capture>, done: Sender<Finished<Capture>>) -> Result<std::thread::JoinHandle<()>, ProcessError> {
    std::thread::Builder::new()
        .name(format!("swath-serve-{}", job.id()))
        .spawn(move || {
            let finished = job.run();
            let _ = done.send(finished);
        })
        .map_err(|e| ProcessError::Failed(format!("cannot start the export/detection worker: {e}")))
}

fn handle(device: &mut ScannerDevice<Capture>, event: LinkEvent, truth: &SharedPlan, inlets: &Inlets) {
    let LinkEvent::Message { topic, payload, arrival_nanos } = event else {
        return;
    };
    if topic == inlets.robot_state {
        match RobotState::parse(&payload) {
            Ok(s) => device.on_pose(
                PoseSample { base_from_tcp: s.base_from_tcp(), source_nanos: s.t_nanos, seq: s.seq, arrival_nanos },
                arrival_nanos,
            ),
            Err(e) => device.on_bad_robot_state(&e.to_string()),
        }
    } else if topic == inlets.cmd {
        match parse_command(&payload) {
            Ok(command) => device.on_command(&command, arrival_nanos),
            Err(reply) => device.on_bad_command(reply),
        }
    } else if inlets.motion.as_deref() == Some(topic.as_str()) {
        match MotionPlan::from_json(&payload) {
            Ok(plan) => truth.replace(plan),
            Err(e) => device.on_bad_robot_state(&format!("motion plan on {topic}: {e}")),
        }
    }
}
