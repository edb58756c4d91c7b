//! Where `swath serve`'s profiles come from: the real-time simulated profiler (seeing the
//! robot's true motion), the synthetic one, or a recorded session replayed at its pace.

use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{SyncSender, TrySendError};
use std::sync::Arc;
use std::time::Duration;

use serde_json::{json, Value};
use swath_cell::CellConfig;
use swath_cloud::Profile;
use swath_simcell::{ProfilerConfig, RealTimeProfiler, SharedPlan, SyntheticConfig, SyntheticProfiler};

use super::ProcessError;

/// A running profile source; dropping it stops its thread.
pub enum ProfileSource {
    /// The twin's profiler ray casting the scene at the true pose.
    Simulated(RealTimeProfiler),
    /// The synthetic profiler (no ray casting).
    Synthetic(SyntheticProfiler),
    /// A recorded session's profiles.
    Replay(Replay),
}

impl ProfileSource {
    /// Profiles dropped because the source fell behind or the device was full.
    pub fn dropped(&self) -> u64 {
        match self {
            ProfileSource::Simulated(p) => p.dropped(),
            ProfileSource::Synthetic(p) => p.dropped(),
            ProfileSource::Replay(r) => r.dropped.load(Ordering::Relaxed),
        }
    }
}

/// The simulated profiler over the steel node placed by `cell`, following `truth`.
pub fn simulated(
    cell: &CellConfig,
    rate_hz: f64,
    samples: usize,
    seed: u64,
    truth: SharedPlan,
    sink: SyncSender<Profile>,
) -> Result<ProfileSource, ProcessError> {
    let scene = swath_simcell::steel_node_scene(cell).map_err(|e| ProcessError::Failed(format!("steel-node scene: {e}")))?;
    let config = ProfilerConfig { rate_hz, samples, seed, ..ProfilerConfig::new(scene, cell.clone()) };
    let profiler = RealTimeProfiler::spawn(config, truth, sink).map_err(|e| ProcessError::Failed(format!("simulated profiler: {e}")))?;
    Ok(ProfileSource::Simulated(profiler))
}

/// The synthetic profiler at `rate_hz` × `samples`.
pub fn synthetic(rate_hz: f64, samples: usize, sink: SyncSender<Profile>) -> Result<ProfileSource, ProcessError> {
    let p = SyntheticProfiler::spawn(SyntheticConfig { rate_hz, samples }, sink)
        .map_err(|e| ProcessError::Failed(format!("synthetic profiler: {e}")))?;
    Ok(ProfileSource::Synthetic(p))
}

/// A session's profiles replayed once, restamped so the first is now, at the recorded pace.
pub struct Replay {
    dropped: Arc<AtomicU64>,
    stop: Arc<AtomicBool>,
}

impl Drop for Replay {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
    }
}

/// Replays `profiles` (a session's, in order) into `sink`.
pub fn replay(profiles: Vec<Profile>, sink: SyncSender<Profile>) -> Result<ProfileSource, ProcessError> {
    let dropped = Arc::new(AtomicU64::new(0));
    let stop = Arc::new(AtomicBool::new(false));
    let (d, s) = (dropped.clone(), stop.clone());
    std::thread::Builder::new()
        .name("swath-replay".to_string())
        .spawn(move || {
            let Some(first) = profiles.first().map(|p| p.stamp_nanos) else { return };
            let start = swath_mqtt::now_nanos();
            for mut p in profiles {
                if s.load(Ordering::Relaxed) {
                    return;
                }
                let at = start + (p.stamp_nanos - first);
                let wait = at - swath_mqtt::now_nanos();
                if wait > 0 {
                    std::thread::sleep(Duration::from_nanos(wait as u64));
                }
                p.stamp_nanos = at;
                match sink.try_send(p) {
                    Ok(()) => {}
                    Err(TrySendError::Full(_)) => {
                        d.fetch_add(1, Ordering::Relaxed);
                    }
                    Err(TrySendError::Disconnected(_)) => return,
                }
            }
        })
        .map_err(|e| ProcessError::Failed(format!("replay thread: {e}")))?;
    Ok(ProfileSource::Replay(Replay { dropped, stop }))
}

/// A session file's profiles and cell (TOML, empty for the default cell).
pub fn read_replay(path: &Path) -> Result<(Vec<Profile>, String), ProcessError> {
    let session =
        swath_acquire::session::read_session(path).map_err(|e| ProcessError::Failed(format!("--replay {}: {e}", path.display())))?;
    if session.profiles.is_empty() {
        return Err(ProcessError::Failed(format!("--replay {}: the session holds no profiles", path.display())));
    }
    Ok((session.profiles, session.cell_toml))
}

/// What `Status` says about a source.
pub fn describe(kind: &str, rate_hz: f64, samples: usize) -> Value {
    json!({"kind": kind, "rate_hz": rate_hz, "samples": samples})
}
