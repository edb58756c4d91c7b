//! The real-time simulated profiler: a thread that exposes profiles on a fixed schedule and
//! ray casts the twin scene at the robot's TRUE pose.
//!
//! Exposure `k` (see the schedule: `rate_hz`, stamps Unix-epoch ns from the system clock, the
//! stamp is the exposure time) is measured by the twin's LJ-X8400-class model
//! ([`swath_twin::ProfilerModel`], resampled to `samples` across the same 210 mm line, its
//! noise model kept, `seq = k`) from
//! `base_from_sensor = plan.pose_at(stamp) · tcp_from_flange · flange_from_sensor
//! (· sensor_from_beam when the cell has one)`, with the plan read from a [`SharedPlan`] that
//! anyone may replace at any time (the robot's `<robot>/sim/motion`). The scene is in the base
//! frame (as twin scenes are; place it with [`crate::steel_node_scene`]), so the world frame
//! never enters the ray casting. The profile goes to a bounded sink with `try_send`.
//!
//! Never blocking the schedule: when the thread wakes up after an exposure's time has passed
//! by a whole period (rendering fell behind), the exposures it missed are dropped and counted
//! ([`RealTimeProfiler::dropped_late`]) and it measures the latest due one; when the sink is
//! full the profile is dropped and counted ([`RealTimeProfiler::dropped_full`]). Dropped
//! exposures leave gaps in `seq`, so a consumer sees them too. The thread stops when the
//! handle is dropped, or when the sink's receiver is gone.

use std::sync::mpsc::{SyncSender, TrySendError};
use std::sync::{Arc, RwLock};

use swath_cell::CellConfig;
use swath_cloud::Profile;
use swath_geom::Iso3;
use swath_twin::{ProfilerModel, Raycaster, Scene, SimulatedSensor, Surface};

use crate::error::Result;
use crate::plan::MotionPlan;
use crate::schedule::{sleep_until, Runner, Schedule, Shared};

/// The robot's true motion, shared between whoever drives the robot and the profiler.
#[derive(Debug, Clone)]
pub struct SharedPlan(Arc<RwLock<MotionPlan>>);

impl SharedPlan {
    /// Shares `plan`.
    pub fn new(plan: MotionPlan) -> Self {
        Self(Arc::new(RwLock::new(plan)))
    }

    /// Replaces the plan (from the next exposure on).
    pub fn replace(&self, plan: MotionPlan) {
        // A writer that panicked left a whole plan behind (assignment is not torn): keep going.
        *self.0.write().unwrap_or_else(|e| e.into_inner()) = plan;
    }

    /// A copy of the plan in force.
    pub fn get(&self) -> MotionPlan {
        self.0.read().unwrap_or_else(|e| e.into_inner()).clone()
    }

    /// The true `base_from_tcp` (mm) at `t_nanos` by the plan in force.
    pub fn pose_at(&self, t_nanos: i64) -> Iso3 {
        self.0.read().unwrap_or_else(|e| e.into_inner()).pose_at(t_nanos)
    }
}

/// How the real-time profiler runs.
#[derive(Debug, Clone)]
pub struct ProfilerConfig {
    /// The scene it sees, base frame, mm.
    pub scene: Scene,
    /// Exposures per second, Hz (default 200; at most the model's `max_rate_hz`).
    pub rate_hz: f64,
    /// Samples per profile (default 800), spread over the model's line width.
    pub samples: usize,
    /// The cell: tool and mount that carry the sensor (`flange_from_tcp`, `flange_from_sensor`).
    pub cell: CellConfig,
    /// Seed of the sensor noise.
    pub seed: u64,
    /// The sensor model before resampling (default the LJ-X8400 class).
    pub model: ProfilerModel,
}

impl ProfilerConfig {
    /// 200 Hz × 800 samples of the LJ-X8400-class model on `scene` in `cell`, seed 0.
    pub fn new(scene: Scene, cell: CellConfig) -> Self {
        Self { scene, rate_hz: 200.0, samples: 800, cell, seed: 0, model: ProfilerModel::lj_x8400() }
    }

    /// The model as it measures: resampled to `samples`, seeded with `seed`.
    pub fn sensor_model(&self) -> ProfilerModel {
        ProfilerModel { samples: self.samples, seed: self.seed, ..self.model.clone() }
    }
}

/// The running profiler; dropping it stops the thread.
#[derive(Debug)]
pub struct RealTimeProfiler {
    runner: Runner,
    truth: SharedPlan,
    period_nanos: f64,
}

impl RealTimeProfiler {
    /// Starts exposing now. Errors (before any thread starts) on a bad model, a rate ≤ 0 or
    /// above the model's `max_rate_hz`, or a scene without triangles.
    pub fn spawn(config: ProfilerConfig, truth: SharedPlan, sink: SyncSender<Profile>) -> Result<Self> {
        let model = config.sensor_model();
        model.validate()?;
        let caster = config.scene.raycaster()?;
        let reflectance = Surface::from_scene(&caster, &config.scene)?;
        let reflectance: Vec<f32> = (0..caster.triangle_count() as u32).map(|t| reflectance.reflectance(t)).collect();
        let schedule = Schedule::starting_now(config.rate_hz, model.max_rate_hz)?;
        let shared = Arc::new(Shared::default());
        let job = Job { model, caster, reflectance, cell: config.cell, truth: truth.clone(), sink, schedule, shared: shared.clone() };
        let runner = Runner::spawn("swath-sim-profiler", shared, move || job.run())?;
        Ok(Self { runner, truth, period_nanos: schedule.period_nanos() })
    }

    /// The plan the profiler follows (replace it to move the robot).
    pub fn truth(&self) -> &SharedPlan {
        &self.truth
    }

    /// Exposure period, ns.
    pub fn period_nanos(&self) -> f64 {
        self.period_nanos
    }

    /// Profiles handed to the sink.
    pub fn delivered(&self) -> u64 {
        self.runner.shared.delivered.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// Exposures dropped, for any reason: [`Self::dropped_late`] + [`Self::dropped_full`] + [`Self::failed`].
    pub fn dropped(&self) -> u64 {
        self.dropped_late() + self.dropped_full() + self.failed()
    }

    /// Exposures dropped because rendering fell behind the schedule.
    pub fn dropped_late(&self) -> u64 {
        self.runner.shared.dropped_late.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// Profiles dropped because the sink was full.
    pub fn dropped_full(&self) -> u64 {
        self.runner.shared.dropped_full.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// Exposures whose measurement failed (none once the model validated; counted, not hidden).
    pub fn failed(&self) -> u64 {
        self.runner.shared.failed.load(std::sync::atomic::Ordering::Relaxed)
    }
}

/// What the profiler thread owns.
struct Job {
    model: ProfilerModel,
    caster: Raycaster,
    reflectance: Vec<f32>,
    cell: CellConfig,
    truth: SharedPlan,
    sink: SyncSender<Profile>,
    schedule: Schedule,
    shared: Arc<Shared>,
}

impl Job {
    fn run(self) {
        let Ok(surface) = Surface::new(&self.caster, self.reflectance.clone()) else {
            Shared::count(&self.shared.failed, 1);
            return;
        };
        let beam = self.cell.sensor_from_beam.unwrap_or_else(Iso3::identity);
        let mut k = 0u64;
        while !self.shared.stopped() {
            let due = self.schedule.instant(k);
            let now = std::time::Instant::now();
            if now < due {
                sleep_until(due, &self.shared);
                if self.shared.stopped() {
                    break;
                }
            } else {
                let latest = self.schedule.first_after(now).saturating_sub(1).max(k);
                Shared::count(&self.shared.dropped_late, latest - k);
                k = latest;
            }
            let stamp = self.schedule.stamp_nanos(k);
            let base_from_sensor = self.cell.base_from_sensor(&self.truth.pose_at(stamp)) * beam;
            match self.model.measure(&surface, &base_from_sensor, stamp, k) {
                Ok(profile) => match self.sink.try_send(profile) {
                    Ok(()) => Shared::count(&self.shared.delivered, 1),
                    Err(TrySendError::Full(_)) => Shared::count(&self.shared.dropped_full, 1),
                    Err(TrySendError::Disconnected(_)) => break,
                },
                Err(_) => Shared::count(&self.shared.failed, 1),
            }
            k += 1;
        }
    }
}
