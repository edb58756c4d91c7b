//! The scanner device's logic as a pure state machine: commands, robot states, profiles and
//! clock ticks in; replies and device states out. No broker, no threads, no clock of its own
//! (every input carries `now`, Unix epoch ns), so every path is unit-tested with plain values.
//!
//! Modes and the rules (docs/mqtt.md, "Scanner commands"):
//! - `Idle` → `CapturePointCloud {"action":"start"}` → `Capturing`: every profile stamped at or
//!   after the start goes into the capture, with the robot states of the second before it and
//!   all that follow. A capture already held is **continued** (rows appended): captures
//!   accumulate until `ClearPointCloud`, as the command's name says.
//! - `Capturing` → `{"action":"stop"}` → `Stopping`: no profile exposed after the stop is
//!   taken (those exposed before it and still on their way are); the reply waits until a robot
//!   state at or after the stop's time + δ has arrived (at most `stop_wait_nanos`, default 2 s),
//!   so the last profiles get their poses; then `Idle`. The reply's `last_profile_posed` says
//!   whether that state came.
//!   Robot states that arrive later (after a reconnect) but fall inside the capture's time span
//!   are still added, so `ExportPointCloud` poses what they cover.
//! - `Idle` → `ExportPointCloud` → `Exporting`, `Idle` → `DetectEdge` → `Detecting` (and a stop
//!   with `--record` whose capture changed: `Exporting` while the session is written): the work
//!   runs off the command loop as a [`Job`] that owns the store meanwhile (`job.rs` says why);
//!   the reply comes when it has finished, then `Idle`. Meanwhile `Status` answers, the state is
//!   published (mode `exporting` / `detecting`), profiles and robot states keep arriving (the
//!   capture's late robot states are queued and added afterwards), and `CaptureSingleLine` waits
//!   for the store.
//! - Wrong uses reply `wrong_state`: start while capturing, stop while not capturing,
//!   `ExportPointCloud` / `DetectEdge` / `ClearPointCloud` while capturing or stopping (stop
//!   first), capture start / `ExportPointCloud` / `DetectEdge` / `ClearPointCloud` while an
//!   export or a detection runs, `ExportPointCloud` / `DetectEdge` with nothing captured, a
//!   second `CaptureSingleLine` while one waits.
//! - The disk cap reached stops the capture (mode `Idle`, `last_error` says why, the capture is
//!   kept); a later stop replies `wrong_state` naming that reason.

mod capture_store;
mod detect_args;
mod job;
mod latency;
mod state;
mod store;

use std::collections::VecDeque;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use serde_json::{json, Value};
use swath_cloud::Profile;
use swath_geom::{PoseBuffer, PoseBufferConfig};

pub use job::{Finished, Job, JobKind};
pub use latency::{LatencyWindow, SyncQuality};
pub use state::{ExternalCounters, ModeName};
pub use store::{ExportFormat, ExportSummary, PoseSample, Store, StoreError, StoreStats};
pub use swath_mqtt::protocol::{DeviceMode, DeviceState, SyncSource, SyncState};

use crate::wire::{args, Command, ErrorCode, Reply};

/// The commands the scanner knows.
pub const COMMANDS: [&str; 6] = ["CapturePointCloud", "ExportPointCloud", "ClearPointCloud", "CaptureSingleLine", "DetectEdge", "Status"];

/// Robot states kept before a capture starts (ns): the first profiles need a pose before them.
const LEAD_NANOS: i64 = 1_000_000_000;

/// Settings of the scanner device.
#[derive(Debug, Clone)]
pub struct ScannerConfig {
    /// Scanner id (topic prefix `<scanner>/`).
    pub scanner_id: String,
    /// Robot id whose `<robot>/state` poses the profiles.
    pub robot_id: String,
    /// Latency (ns) taken off the arrival time of robot states without a source stamp.
    pub latency_nanos: i64,
    /// The cell's clock offset δ (ns): the profile stamped t takes the pose at t + δ.
    pub time_offset_nanos: i64,
    /// Longest wait (ns) of a stop for the robot states that pose the last profiles.
    pub stop_wait_nanos: i64,
    /// Longest wait (ns) of `CaptureSingleLine` for a profile and its pose.
    pub single_line_wait_nanos: i64,
    /// Period (ns) of the device state.
    pub state_period_nanos: i64,
    /// Where each capture is saved as an MCAP session (`--record DIR`), if anywhere.
    pub record_dir: Option<PathBuf>,
    /// What `Status` reports as the cell configuration in force (JSON).
    pub cell: Value,
    /// What `Status` reports about the profile source (scene, rate, samples, or the replay).
    pub source: Value,
}

impl ScannerConfig {
    /// Defaults for the given ids: no latency, δ 0, stop wait 2 s, single line 1 s, state 1 s.
    pub fn new(scanner_id: &str, robot_id: &str) -> Self {
        ScannerConfig {
            scanner_id: scanner_id.to_string(),
            robot_id: robot_id.to_string(),
            latency_nanos: 0,
            time_offset_nanos: 0,
            stop_wait_nanos: 2_000_000_000,
            single_line_wait_nanos: 1_000_000_000,
            state_period_nanos: 1_000_000_000,
            record_dir: None,
            cell: Value::Null,
            source: Value::Null,
        }
    }
}

/// What the device wants sent.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    /// A reply on `<scanner>/reply`.
    Reply(Reply),
    /// The device state on `<scanner>/state` (retained).
    State(Box<DeviceState>),
}

#[derive(Debug, Clone, PartialEq)]
enum Mode {
    Idle,
    Capturing { since_nanos: i64 },
    Stopping { id: String, since_nanos: i64, until_nanos: i64, deadline_nanos: i64, need_pose_at_nanos: i64 },
}

#[derive(Debug, Clone)]
struct SingleLine {
    id: String,
    requested_nanos: i64,
    deadline_nanos: i64,
    profile: Option<Profile>,
}

/// A job handed out and not yet finished.
#[derive(Debug, Clone)]
struct Busy {
    kind: JobKind,
    id: String,
    since_nanos: i64,
}

/// The scanner device over a capture store `S`.
pub struct ScannerDevice<S: Store> {
    config: ScannerConfig,
    /// The store; `None` while a job owns it (see `job.rs`).
    store: Option<S>,
    /// The store's counters when it was handed to the job (they do not change meanwhile).
    held: StoreStats,
    /// The job running, and the job handed out but not yet taken by the process.
    busy: Option<Busy>,
    job: Option<Job<S>>,
    /// Robot states for the held capture that arrived while a job owned the store.
    queued_poses: Vec<PoseSample>,
    mode: Mode,
    recent: VecDeque<PoseSample>,
    poses: PoseBuffer,
    /// Time span of the capture's profiles (first, last stamp ns) and the latest pose time pushed.
    span: Option<(i64, i64)>,
    last_pushed_pose: Option<i64>,
    single: Option<SingleLine>,
    profile_rate: crate::rate::RateMeter,
    pose_rate: crate::rate::RateMeter,
    last_pose_arrival: Option<i64>,
    latency: LatencyWindow,
    bad_states: u64,
    last_error: Option<String>,
    stopped_because: Option<String>,
    last_state_nanos: Option<i64>,
    external: ExternalCounters,
    captures: u64,
    recorded: Option<(PathBuf, u64, u64)>,
    out: Vec<Effect>,
}

/// Arguments of `CapturePointCloud`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CaptureArgs {
    action: String,
}

/// Arguments of `ExportPointCloud`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ExportArgs {
    dir: String,
    #[serde(default)]
    formats: Option<Vec<String>>,
}

impl<S: Store> ScannerDevice<S> {
    /// A device in `Idle` over an empty store.
    pub fn new(config: ScannerConfig, store: S) -> Self {
        let poses = PoseBuffer::new(PoseBufferConfig { capacity: 4096, ..PoseBufferConfig::default() });
        ScannerDevice {
            config,
            store: Some(store),
            held: StoreStats::default(),
            busy: None,
            job: None,
            queued_poses: Vec::new(),
            mode: Mode::Idle,
            recent: VecDeque::new(),
            poses,
            span: None,
            last_pushed_pose: None,
            single: None,
            profile_rate: Default::default(),
            pose_rate: Default::default(),
            last_pose_arrival: None,
            latency: LatencyWindow::default(),
            bad_states: 0,
            last_error: None,
            stopped_because: None,
            last_state_nanos: None,
            external: ExternalCounters::default(),
            captures: 0,
            recorded: None,
            out: Vec::new(),
        }
    }

    /// The store (for tests and the process's shutdown); `None` while a job owns it.
    pub fn store(&self) -> Option<&S> {
        self.store.as_ref()
    }

    /// The job to run, once, right after the command that started it (an export or a
    /// detection): the process runs [`Job::run`] off its loop and hands the result to
    /// [`ScannerDevice::on_job_done`].
    pub fn take_job(&mut self) -> Option<Job<S>> {
        self.job.take()
    }

    /// A job's result: the store is back, the queued robot states are added, the command's
    /// reply is queued, mode `Idle` again.
    pub fn on_job_done(&mut self, finished: Finished<S>, now: i64) {
        let Finished { id, store, reply, recorded } = finished;
        self.store = Some(store);
        self.busy = None;
        for pose in std::mem::take(&mut self.queued_poses) {
            self.push_pose(&pose, pose.time_nanos(self.config.latency_nanos));
        }
        match recorded {
            Some(Ok(path)) => self.recorded = Some((path, self.held.profiles, self.held.poses)),
            Some(Err(message)) => self.last_error = Some(message),
            None => {}
        }
        let reply = match reply {
            Ok(result) => Reply::ok(id, result),
            Err((code, message)) => {
                self.last_error = Some(message.clone());
                Reply::error(Some(id), code, message)
            }
        };
        self.out.push(Effect::Reply(reply));
        self.publish_state(now);
        self.try_single_line();
    }

    /// The current mode.
    pub fn mode(&self) -> ModeName {
        if let Some(busy) = &self.busy {
            return match busy.kind {
                JobKind::Export | JobKind::Record => ModeName::Exporting,
                JobKind::Detect => ModeName::Detecting,
            };
        }
        match self.mode {
            Mode::Idle => ModeName::Idle,
            Mode::Capturing { .. } => ModeName::Capturing,
            Mode::Stopping { .. } => ModeName::Stopping,
        }
    }

    /// Takes what the device wants sent, in order.
    pub fn drain(&mut self) -> Vec<Effect> {
        std::mem::take(&mut self.out)
    }

    /// Updates the counters the device reports but does not own.
    pub fn set_external(&mut self, external: ExternalCounters) {
        self.external = external;
    }

    /// A command read from `<scanner>/cmd`. Its reply is queued now, or later for a stop and
    /// `CaptureSingleLine`, which reply when they have finished.
    pub fn on_command(&mut self, command: &Command, now: i64) {
        let reply = match command.name.as_str() {
            "CapturePointCloud" | "ExportPointCloud" | "ClearPointCloud" | "DetectEdge" if self.busy.is_some() => {
                Some(self.refuse_busy(command, now))
            }
            "CapturePointCloud" => self.capture(command, now),
            "ExportPointCloud" => self.export(command, now),
            "ClearPointCloud" => self.clear(command),
            "CaptureSingleLine" => self.request_single_line(command, now),
            "DetectEdge" => self.detect(command, now),
            "Status" => Some(Reply::ok(command.id.clone(), self.status(now))),
            other => Some(Reply::error(
                Some(command.id.clone()),
                ErrorCode::UnknownCommand,
                format!("unknown command {other:?}; the scanner knows {}", COMMANDS.join(", ")),
            )),
        };
        if let Some(reply) = reply {
            self.out.push(Effect::Reply(reply));
        }
    }

    /// `wrong_state` for a command that would touch the store while a job owns it.
    fn refuse_busy(&self, command: &Command, now: i64) -> Reply {
        let (what, id, since) = match &self.busy {
            Some(b) => (
                match b.kind {
                    JobKind::Export => "an ExportPointCloud",
                    JobKind::Record => "saving the stopped capture's session (CapturePointCloud stop",
                    JobKind::Detect => "a DetectEdge",
                },
                b.id.as_str(),
                b.since_nanos,
            ),
            None => ("a job", "", now),
        };
        Reply::error(
            Some(command.id.clone()),
            ErrorCode::WrongState,
            format!("{what} (id {id:?}) is running for {:.0} ms; {} waits for its reply", (now - since) as f64 * 1e-6, command.name),
        )
    }

    /// Hands the store to a job (mode `exporting` / `detecting`, published now).
    fn start_job(&mut self, id: &str, work: job::Work, now: i64) {
        let Some(store) = self.store.take() else {
            return;
        };
        self.held = store.stats();
        let job = Job { id: id.to_string(), store, work };
        self.busy = Some(Busy { kind: job.kind(), id: id.to_string(), since_nanos: now });
        self.job = Some(job);
        self.publish_state(now);
    }

    /// The store's counters (the snapshot while a job owns it).
    fn stats(&self) -> StoreStats {
        self.store.as_ref().map_or_else(|| self.held.clone(), Store::stats)
    }

    /// A payload on `<scanner>/cmd` that is not a command: its ready error reply.
    pub fn on_bad_command(&mut self, reply: Reply) {
        self.out.push(Effect::Reply(reply));
    }

    /// A robot state that could not be read (malformed, non-finite): counted, reported.
    pub fn on_bad_robot_state(&mut self, message: &str) {
        self.bad_states += 1;
        self.last_error = Some(format!("robot state refused on {}/state: {message}", self.config.robot_id));
    }

    /// A robot state from `<robot>/state`.
    pub fn on_pose(&mut self, pose: PoseSample, now: i64) {
        self.pose_rate.record(now);
        self.last_pose_arrival = Some(pose.arrival_nanos);
        if let Some(source) = pose.source_nanos {
            self.latency.record(pose.arrival_nanos - source);
        }
        let t = pose.time_nanos(self.config.latency_nanos);
        self.poses.insert(t, pose.base_from_tcp);
        self.recent.push_back(pose);
        while self.recent.front().is_some_and(|p| p.arrival_nanos < now - LEAD_NANOS) || self.recent.len() > 4096 {
            self.recent.pop_front();
        }
        if self.wants_pose(t) {
            self.push_pose(&pose, t);
        }
        if let Mode::Stopping { need_pose_at_nanos, .. } = self.mode {
            if t >= need_pose_at_nanos {
                self.finish_stop(now, true);
            }
        }
        self.try_single_line();
    }

    /// A profile from the profiler (stamp = exposure time, Unix epoch ns).
    pub fn on_profile(&mut self, profile: Profile, now: i64) {
        self.profile_rate.record(now);
        if let Some(single) = &mut self.single {
            if single.profile.is_none() && profile.stamp_nanos >= single.requested_nanos {
                single.profile = Some(profile.clone());
            }
        }
        // Profiles exposed before the stop but read after it still belong to the capture.
        let window = match self.mode {
            Mode::Capturing { since_nanos } => Some((since_nanos, i64::MAX)),
            Mode::Stopping { since_nanos, until_nanos, .. } => Some((since_nanos, until_nanos)),
            Mode::Idle => None,
        };
        if let Some((since, until)) = window {
            if profile.stamp_nanos >= since && profile.stamp_nanos < until {
                let stamp = profile.stamp_nanos;
                // A job takes the store only in Idle and capture start waits for it, so the
                // store is here whenever a capture window is open.
                let pushed = match self.store.as_mut() {
                    Some(store) => store.push_profile(profile),
                    None => Err(StoreError::Failed("the store is held by a job".to_string())),
                };
                match pushed {
                    Ok(()) => {
                        self.span = Some(self.span.map_or((stamp, stamp), |(a, b)| (a.min(stamp), b.max(stamp))));
                        if let Mode::Stopping { need_pose_at_nanos, .. } = &mut self.mode {
                            *need_pose_at_nanos = (*need_pose_at_nanos).max(stamp + self.config.time_offset_nanos);
                        }
                    }
                    Err(err) => {
                        let why = format!("the capture stopped: {err}");
                        self.last_error = Some(why.clone());
                        self.stopped_because = Some(why);
                        self.mode = Mode::Idle;
                        self.publish_state(now);
                    }
                }
            }
        }
        self.try_single_line();
    }

    /// The clock: finishes waits that ran out and publishes the periodic device state.
    pub fn tick(&mut self, now: i64) {
        if let Mode::Stopping { deadline_nanos, .. } = self.mode {
            if now >= deadline_nanos {
                self.finish_stop(now, false);
            }
        }
        if let Some(single) = &self.single {
            if now >= single.deadline_nanos {
                let reply = self.single_line_timeout(now);
                self.single = None;
                self.out.push(Effect::Reply(reply));
            }
        }
        if self.last_state_nanos.is_none_or(|last| now - last >= self.config.state_period_nanos) {
            self.publish_state(now);
        }
    }

    /// The device state as published now (`<scanner>/state`).
    pub fn device_state(&mut self, now: i64) -> DeviceState {
        let stats = self.stats();
        let sync = match self.latency.quality() {
            Some(q) => SyncState { source: SyncSource::RobotTime, latency_ms: q.latency_mean_ms, sigma_ms: Some(q.latency_sigma_ms) },
            None => SyncState { source: SyncSource::Arrival, latency_ms: self.config.latency_nanos as f64 * 1e-6, sigma_ms: None },
        };
        let mode = match (&self.busy, &self.mode) {
            (Some(Busy { kind: JobKind::Export | JobKind::Record, .. }), _) => DeviceMode::Exporting,
            (Some(Busy { kind: JobKind::Detect, .. }), _) => DeviceMode::Detecting,
            (None, mode) => match mode {
                Mode::Idle if self.stopped_because.is_some() => DeviceMode::Error,
                Mode::Idle => DeviceMode::Idle,
                Mode::Capturing { .. } | Mode::Stopping { .. } => DeviceMode::Capturing,
            },
        };
        DeviceState {
            t_nanos: now,
            mode,
            profiles: stats.profiles,
            points: stats.points,
            profile_rate_hz: self.profile_rate.rate_hz(now),
            pose_rate_hz: self.pose_rate.rate_hz(now),
            pose_age_ms: self.last_pose_arrival.map(|a| (now - a) as f64 * 1e-6),
            interpolation_gaps: stats.interpolation_gaps,
            seq_gaps: stats.seq_gaps,
            unposed_profiles: stats.unposed_profiles,
            dropped_profiles: self.external.profiler_dropped,
            sync,
            memory_bytes: stats.bytes_in_memory,
            spill_bytes: stats.bytes_on_disk,
            reconnects: self.external.link_reconnects,
            last_error: self.last_error.clone(),
        }
    }

    fn push_pose(&mut self, pose: &PoseSample, t: i64) {
        let Some(store) = self.store.as_mut() else {
            self.queued_poses.push(*pose);
            return;
        };
        match store.push_pose(pose) {
            Ok(()) => self.last_pushed_pose = Some(self.last_pushed_pose.map_or(t, |l| l.max(t))),
            Err(e) => {
                self.bad_states += 1;
                self.last_error = Some(format!("robot state refused by the capture: {e}"));
            }
        }
    }

    fn publish_state(&mut self, now: i64) {
        let state = self.device_state(now);
        self.last_state_nanos = Some(now);
        self.out.push(Effect::State(Box::new(state)));
    }

    /// Is a robot state at time `t` wanted by the capture? While capturing, all; while a capture
    /// is held, those up to its last profile's pose time plus the lead (late arrivals).
    fn wants_pose(&self, t: i64) -> bool {
        match self.mode {
            Mode::Capturing { .. } | Mode::Stopping { .. } => true,
            Mode::Idle => self.span.is_some_and(|(first, last)| {
                t >= first + self.config.time_offset_nanos - LEAD_NANOS && t <= last + self.config.time_offset_nanos + LEAD_NANOS
            }),
        }
    }

    fn capture(&mut self, command: &Command, now: i64) -> Option<Reply> {
        let id = Some(command.id.clone());
        let a: CaptureArgs = match args(command) {
            Ok(a) => a,
            Err(reply) => return Some(reply),
        };
        match (a.action.as_str(), &self.mode) {
            ("start", Mode::Idle) => {
                // The robot states of the last second, not yet in the store, pose the first profiles.
                let pending: Vec<PoseSample> = self
                    .recent
                    .iter()
                    .filter(|p| self.last_pushed_pose.is_none_or(|l| p.time_nanos(self.config.latency_nanos) > l))
                    .copied()
                    .collect();
                for pose in &pending {
                    self.push_pose(pose, pose.time_nanos(self.config.latency_nanos));
                }
                self.mode = Mode::Capturing { since_nanos: now };
                self.stopped_because = None;
                self.captures += 1;
                let held = self.stats().profiles;
                self.publish_state(now);
                Some(Reply::ok(command.id.clone(), json!({"mode": "capturing", "since": now, "continued_profiles": held})))
            }
            ("start", Mode::Capturing { since_nanos }) => Some(Reply::error(
                id,
                ErrorCode::WrongState,
                format!("a capture is already running (since {since_nanos} ns); stop it first"),
            )),
            ("start", Mode::Stopping { .. }) | ("stop", Mode::Stopping { .. }) => {
                Some(Reply::error(id, ErrorCode::WrongState, "the capture is stopping; wait for its reply"))
            }
            ("stop", &Mode::Capturing { since_nanos }) => {
                // Every profile exposed before now is posed once a robot state at now + δ is in.
                let need = self.span.map_or(now, |(_, last)| last.max(now)) + self.config.time_offset_nanos;
                self.mode = Mode::Stopping {
                    id: command.id.clone(),
                    since_nanos,
                    until_nanos: now,
                    deadline_nanos: now + self.config.stop_wait_nanos,
                    need_pose_at_nanos: need,
                };
                if self.span.is_none() || self.last_pushed_pose.is_some_and(|l| l >= need) {
                    self.finish_stop(now, true);
                } else {
                    self.publish_state(now);
                }
                None
            }
            ("stop", Mode::Idle) => {
                let why = match &self.stopped_because {
                    Some(why) => format!("no capture is running ({why})"),
                    None => "no capture is running; start one first".to_string(),
                };
                Some(Reply::error(id, ErrorCode::WrongState, why))
            }
            (other, _) => Some(Reply::error(
                id,
                ErrorCode::BadArgs,
                format!("CapturePointCloud: action must be \"start\" or \"stop\", got {other:?}"),
            )),
        }
    }

    fn finish_stop(&mut self, now: i64, covered: bool) {
        let Mode::Stopping { id, .. } = std::mem::replace(&mut self.mode, Mode::Idle) else {
            return;
        };
        let stats = self.stats();
        let mut result = json!({
            "mode": "idle",
            "profiles": stats.profiles,
            "points": stats.points,
            "poses": stats.poses,
            "unposed_profiles": stats.unposed_profiles,
            "seq_gaps": stats.seq_gaps,
            "last_profile_posed": covered,
        });
        match self.record_target() {
            // Writing the session (every profile) runs on the worker, like an export; the stop
            // replies when it is written.
            Some((path, true)) => self.start_job(&id, job::Work::Record { path, result }, now),
            Some((path, false)) => {
                result["session"] = json!(path);
                self.out.push(Effect::Reply(Reply::ok(id, result)));
                self.publish_state(now);
            }
            None => {
                self.out.push(Effect::Reply(Reply::ok(id, result)));
                self.publish_state(now);
            }
        }
    }

    /// Where `--record` saves the capture now, `<record_dir>/<scanner>-<n>.mcap`, and whether
    /// it changed since it was last saved there (so must be written); `None` without `--record`
    /// or with nothing captured.
    fn record_target(&self) -> Option<(PathBuf, bool)> {
        let dir = self.config.record_dir.as_ref()?;
        let stats = self.stats();
        if stats.profiles == 0 {
            return None;
        }
        let path = dir.join(format!("{}-{}.mcap", self.config.scanner_id, self.captures));
        let unchanged = self.recorded.as_ref().is_some_and(|(p, n, m)| *p == path && *n == stats.profiles && *m == stats.poses);
        Some((path, !unchanged))
    }

    fn export(&mut self, command: &Command, now: i64) -> Option<Reply> {
        let id = Some(command.id.clone());
        if !matches!(self.mode, Mode::Idle) {
            return Some(Reply::error(id, ErrorCode::WrongState, "a capture is running; stop it before ExportPointCloud"));
        }
        let a: ExportArgs = match args(command) {
            Ok(a) => a,
            Err(reply) => return Some(reply),
        };
        let formats = match parse_formats(a.formats.as_deref()) {
            Ok(f) => f,
            Err(message) => return Some(Reply::error(id, ErrorCode::BadArgs, message)),
        };
        if self.stats().profiles == 0 {
            return Some(Reply::error(id, ErrorCode::WrongState, "nothing captured: CapturePointCloud start, then stop, first"));
        }
        let dir = PathBuf::from(&a.dir);
        if let Err(message) = writable_dir(&dir, "ExportPointCloud") {
            return Some(Reply::error(id, ErrorCode::BadArgs, message));
        }
        let record = self.record_target();
        self.start_job(&command.id, job::Work::Export { dir, formats, record }, now);
        None
    }

    fn detect(&mut self, command: &Command, now: i64) -> Option<Reply> {
        let id = Some(command.id.clone());
        if !matches!(self.mode, Mode::Idle) {
            return Some(Reply::error(id, ErrorCode::WrongState, "a capture is running; stop it before DetectEdge"));
        }
        let (options, dir) = match detect_args::parse(command) {
            Ok(parsed) => parsed,
            Err(reply) => return Some(reply),
        };
        if self.stats().profiles == 0 {
            return Some(Reply::error(
                id,
                ErrorCode::WrongState,
                "nothing captured: DetectEdge analyses the capture held (CapturePointCloud start, then stop, first)",
            ));
        }
        if let Some(dir) = &dir {
            if let Err(message) = writable_dir(dir, "DetectEdge") {
                return Some(Reply::error(id, ErrorCode::BadArgs, message));
            }
        }
        self.start_job(&command.id, job::Work::Detect { options, dir }, now);
        None
    }

    fn clear(&mut self, command: &Command) -> Option<Reply> {
        if !matches!(self.mode, Mode::Idle) {
            return Some(Reply::error(
                Some(command.id.clone()),
                ErrorCode::WrongState,
                "a capture is running; stop it before ClearPointCloud",
            ));
        }
        let cleared = self.stats().profiles;
        if let Some(store) = self.store.as_mut() {
            store.clear();
        }
        self.span = None;
        self.last_pushed_pose = None;
        self.stopped_because = None;
        self.recorded = None;
        Some(Reply::ok(command.id.clone(), json!({"cleared_profiles": cleared})))
    }

    fn request_single_line(&mut self, command: &Command, now: i64) -> Option<Reply> {
        if self.single.is_some() {
            return Some(Reply::error(Some(command.id.clone()), ErrorCode::WrongState, "a CaptureSingleLine is already waiting"));
        }
        self.single = Some(SingleLine {
            id: command.id.clone(),
            requested_nanos: now,
            deadline_nanos: now + self.config.single_line_wait_nanos,
            profile: None,
        });
        None
    }

    /// Answers a waiting `CaptureSingleLine` once its profile and a pose at its time are there.
    fn try_single_line(&mut self) {
        let Some(SingleLine { profile: Some(profile), id, .. }) = &self.single else {
            return;
        };
        let at = profile.stamp_nanos + self.config.time_offset_nanos;
        let Ok(pose) = self.poses.query(at) else {
            return;
        };
        // While a job owns the store (it holds the cell's frames) the single line waits for it.
        let Some(store) = self.store.as_ref() else {
            return;
        };
        let reply = match store.single_line(profile, &pose) {
            Ok(points) => Reply::ok(
                id.clone(),
                json!({
                    "t": profile.stamp_nanos,
                    "seq": profile.seq,
                    "pose": crate::kuka::KukaPose::json(&pose),
                    "count": points.len(),
                    "points": points,
                }),
            ),
            Err(e) => Reply::error(Some(id.clone()), ErrorCode::Internal, format!("CaptureSingleLine: {e}")),
        };
        self.single = None;
        self.out.push(Effect::Reply(reply));
    }

    fn single_line_timeout(&self, now: i64) -> Reply {
        let Some(single) = &self.single else {
            return Reply::error(None, ErrorCode::Internal, "no CaptureSingleLine waiting");
        };
        let id = Some(single.id.clone());
        let wait_ms = self.config.single_line_wait_nanos as f64 * 1e-6;
        match &single.profile {
            None => Reply::error(id, ErrorCode::NotAvailable, format!("no profile arrived from the profiler within {wait_ms} ms")),
            Some(_) if self.store.is_none() => Reply::error(
                id,
                ErrorCode::WrongState,
                format!(
                    "an export or detection held the capture (and its frames) for all of the {wait_ms} ms; ask again when it has replied"
                ),
            ),
            Some(profile) => {
                let age = self
                    .last_pose_arrival
                    .map_or("none ever arrived".to_string(), |a| format!("the last arrived {:.0} ms ago", (now - a) as f64 * 1e-6));
                Reply::error(
                    id,
                    ErrorCode::WrongState,
                    format!(
                        "no robot pose at the profile's time {} ns within {wait_ms} ms ({}/state: {age})",
                        profile.stamp_nanos + self.config.time_offset_nanos,
                        self.config.robot_id
                    ),
                )
            }
        }
    }

    fn status(&mut self, now: i64) -> Value {
        let state = self.device_state(now);
        let stats = self.stats();
        let busy = self.busy.as_ref().map(|b| json!({"command_id": b.id, "since": b.since_nanos}));
        json!({
            "scanner_id": self.config.scanner_id,
            "robot_id": self.config.robot_id,
            "mode": self.mode(),
            "state": state,
            "poses_held": stats.poses,
            "job": busy,
            "queued_poses": self.queued_poses.len(),
            "bad_robot_states": self.bad_states,
            "link_connected": self.external.link_connected,
            "commands": COMMANDS,
            "cell": self.config.cell,
            "source": self.config.source,
            "time_offset_ms": self.config.time_offset_nanos as f64 * 1e-6,
            "record_dir": self.config.record_dir,
        })
    }
}

/// The formats asked for (all four when absent); an unknown or empty list is a message.
fn parse_formats(names: Option<&[String]>) -> Result<Vec<ExportFormat>, String> {
    let Some(names) = names else {
        return Ok(ExportFormat::ALL.to_vec());
    };
    if names.is_empty() {
        return Err("ExportPointCloud: formats is empty; give some of \"txt\", \"pcd\", \"ply\", \"stl\"".to_string());
    }
    let mut out = Vec::new();
    for name in names {
        let format = ExportFormat::parse(name)
            .ok_or_else(|| format!("ExportPointCloud: unknown format {name:?}; formats are \"txt\", \"pcd\", \"ply\", \"stl\""))?;
        if !out.contains(&format) {
            out.push(format);
        }
    }
    Ok(out)
}

/// Creates `dir` when missing and checks a file can be written in it (`command` names the
/// command in the message).
fn writable_dir(dir: &Path, command: &str) -> Result<(), String> {
    if dir.as_os_str().is_empty() {
        return Err(format!("{command}: dir is empty"));
    }
    std::fs::create_dir_all(dir).map_err(|e| format!("{command}: cannot create dir {}: {e}", dir.display()))?;
    let probe = dir.join(".swath-export-probe");
    std::fs::write(&probe, b"").map_err(|e| format!("{command}: dir {} is not writable: {e}", dir.display()))?;
    let _ = std::fs::remove_file(probe);
    Ok(())
}

#[cfg(test)]
mod job_tests;
#[cfg(test)]
mod tests;
