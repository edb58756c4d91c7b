//! The device's long work — `ExportPointCloud`, `DetectEdge`, and the session a stop saves with
//! `--record` — as a [`Job`] that runs off the command loop, so the loop keeps answering `Status`, publishing the state and taking profiles
//! and robot states meanwhile.
//!
//! **The job owns the store while it runs** (moved out of the device, moved back with the
//! [`Finished`] result): no copy of a capture that may be gigabytes, and no lock. That is safe
//! because a job starts only in `Idle`, and while it runs the device refuses everything that
//! would write the store (capture start, clear, a second export or detection → `wrong_state`);
//! profiles arriving meanwhile are not captured in `Idle` anyway (they are counted in the profile
//! rate and serve `CaptureSingleLine`), and robot states that belong to the held capture (late
//! arrivals after a reconnect) are queued by the device and added when the store is back. The
//! device stays a pure state machine: it hands the job out ([`super::ScannerDevice::take_job`])
//! and the process runs it on a thread ([`Job::run`]); tests hold it to make an export "slow".

use std::path::PathBuf;
use std::time::Instant;

use serde_json::{json, Value};
use swath_seams::{detect_seams, seams_cloud, seams_json, SeamOptions};

use super::store::{ExportFormat, Store, StoreError};
use crate::wire::ErrorCode;

/// What a job does.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Work {
    /// `ExportPointCloud` into `dir`; then the capture saved as a session at `record.0` when
    /// `--record` is on (`record.1`: it changed since it was last saved, so write it).
    Export { dir: PathBuf, formats: Vec<ExportFormat>, record: Option<(PathBuf, bool)> },
    /// `DetectEdge` with these options; `dir` gets `seams.json` and `seams.ply` when given.
    Detect { options: SeamOptions, dir: Option<PathBuf> },
    /// The end of `CapturePointCloud stop` with `--record`: the capture saved at `path`, then
    /// the stop's `result` replied with `"session"` (or `"session_error"`) added.
    Record { path: PathBuf, result: Value },
}

/// Which kind of job, for the published mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JobKind {
    /// `ExportPointCloud`: mode `exporting`.
    Export,
    /// `DetectEdge`: mode `detecting`.
    Detect,
    /// Saving a stopped capture as a session (`--record`): mode `exporting`.
    Record,
}

/// Work handed out by the device together with its store; run it anywhere ([`Job::run`]) and
/// give the [`Finished`] back to [`super::ScannerDevice::on_job_done`].
pub struct Job<S> {
    pub(crate) id: String,
    pub(crate) store: S,
    pub(crate) work: Work,
}

/// A command's result, or the error code and message of its reply.
pub(crate) type Outcome = Result<Value, (ErrorCode, String)>;

/// A job's outcome and the store it borrowed.
pub struct Finished<S> {
    pub(crate) id: String,
    pub(crate) store: S,
    pub(crate) reply: Outcome,
    /// The session written by an export (`--record`): its path, or why it failed.
    pub(crate) recorded: Option<Result<PathBuf, String>>,
}

impl<S: Store> Job<S> {
    /// The command id the job will reply to.
    pub fn id(&self) -> &str {
        &self.id
    }

    /// Export or detection.
    pub fn kind(&self) -> JobKind {
        match self.work {
            Work::Export { .. } => JobKind::Export,
            Work::Detect { .. } => JobKind::Detect,
            Work::Record { .. } => JobKind::Record,
        }
    }

    /// Does the work (seconds to minutes for a large capture) and returns the store with the
    /// outcome.
    pub fn run(self) -> Finished<S> {
        let Job { id, mut store, work } = self;
        let (reply, recorded) = match work {
            Work::Export { dir, formats, record } => export(&mut store, dir, &formats, record),
            Work::Detect { options, dir } => (detect(&store, &options, dir), None),
            Work::Record { path, mut result } => {
                let recorded = match store.record(&path) {
                    Ok(()) => Ok(path),
                    Err(e) => Err(format!("recording {} failed: {e}", path.display())),
                };
                match &recorded {
                    Ok(path) => result["session"] = json!(path),
                    Err(message) => result["session_error"] = json!(message),
                }
                (Ok(result), Some(recorded))
            }
        };
        Finished { id, store, reply, recorded }
    }
}

fn export<S: Store>(
    store: &mut S,
    dir: PathBuf,
    formats: &[ExportFormat],
    record: Option<(PathBuf, bool)>,
) -> (Outcome, Option<Result<PathBuf, String>>) {
    let summary = match store.export(&dir, formats) {
        Ok(summary) => summary,
        Err(err) => return (Err((ErrorCode::Internal, format!("ExportPointCloud into {} failed: {err}", dir.display()))), None),
    };
    let mut result = json!({
        "dir": dir,
        "files": summary.files,
        "profiles": summary.profiles,
        "unposed_profiles": summary.unposed_profiles,
        "seq_gaps": summary.seq_gaps,
        "points": summary.points,
    });
    let recorded = record.map(|(path, write)| {
        let written = if write { store.record(&path).map_err(|e| format!("recording {} failed: {e}", path.display())) } else { Ok(()) };
        written.map(|()| path)
    });
    match &recorded {
        Some(Ok(path)) => result["session"] = json!(path),
        Some(Err(message)) => result["session_error"] = json!(message),
        None => {}
    }
    (Ok(result), recorded)
}

/// `DetectEdge`: the capture posed and voxelled, normals toward each point's sensor position,
/// `detect_seams`; the reply is swath-seams' `seams_json` (what `swath seams --json` prints)
/// plus `points` (voxelled points analysed), `seconds`, and `files` when `dir` was given.
fn detect<S: Store>(store: &S, options: &SeamOptions, dir: Option<PathBuf>) -> Outcome {
    let started = Instant::now();
    let internal = |e: StoreError| (ErrorCode::Internal, format!("DetectEdge: posing the capture failed: {e}"));
    let cloud = store.voxelled_cloud(options.voxel_mm).map_err(internal)?;
    let seams = detect_seams(&cloud, options).map_err(|e| match e {
        e @ swath_seams::Error::TooFewPoints { .. } => {
            (ErrorCode::WrongState, format!("DetectEdge: the capture holds too few posed points: {e}"))
        }
        e => (ErrorCode::Internal, format!("DetectEdge: {e}")),
    })?;
    let mut value = seams_json(&seams, options.all_edges);
    if let Some(dir) = dir {
        let json_path = dir.join("seams.json");
        let ply_path = dir.join("seams.ply");
        let text = serde_json::to_string_pretty(&value).map_err(|e| (ErrorCode::Internal, format!("DetectEdge: {e}")))?;
        std::fs::write(&json_path, text).map_err(|e| (ErrorCode::Internal, format!("DetectEdge: writing {}: {e}", json_path.display())))?;
        swath_io::write_cloud_file(&ply_path, &seams_cloud(&seams), &swath_io::WriteOptions::default())
            .map_err(|e| (ErrorCode::Internal, format!("DetectEdge: writing {}: {e}", ply_path.display())))?;
        value["files"] = json!([json_path, ply_path]);
    }
    value["points"] = json!(cloud.len());
    value["voxel_mm"] = json!(options.voxel_mm);
    value["seconds"] = json!(started.elapsed().as_secs_f64());
    Ok(value)
}
