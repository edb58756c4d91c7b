//! Simulating a whole capture: a sensor on a robot driven along a path.
//!
//! ## Timeline (TRUE time, ns)
//! The robot starts the path at `start_time_nanos` and drives it with the [`MotionProfile`]
//! `(speed_mm_s, accel_mm_s2)`. The sensor exposes at a fixed rate `speed_mm_s /
//! profile_spacing_mm` (so profiles are `profile_spacing_mm` apart at cruise speed), from the
//! start of the move until its end: profile k is exposed at `t_k = start + round(k · 1e9 / rate)`.
//! The rate must not exceed the sensor's maximum.
//!
//! ## Poses
//! `true_base_from_sensor[k] = base_from_tcp(t_k) · tcp_from_flange · flange_from_sensor`
//! (`tcp_from_flange = flange_from_tcp⁻¹`), the pose the profile was measured from. The robot's
//! reported stream ([`RobotStreamModel::stream`]) covers true times
//! `[t_first − pose_margin_nanos, t_last + pose_margin_nanos]` (the robot stands still outside
//! the move). With the default margin (100 ms, several pose periods) every profile lies between
//! two poses and can be interpolated; a NEGATIVE margin makes the stream NOT extend: it stops
//! short of the first and last profiles by that much (for error-path tests).
//!
//! ## Stamps and seeds
//! Profiles are stamped per [`Stamping`]. The sensor's noise is seeded with
//! `mix64(sensor seed ^ mix64(config seed))`, the robot stream with `mix64(config seed ^ 1)`, the
//! arrival jitter with `mix64(config seed ^ 2)`: one sweep is reproducible bit for bit, and
//! sweeps with different config seeds get independent noise from the same sensor model.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use swath_cloud::Profile;
use swath_geom::Iso3;

use crate::error::{Error, Result};
use crate::motion::{MotionProfile, Path, Trajectory};
use crate::noise::{gauss, mix64};
use crate::profiler::ProfilerModel;
use crate::robot::{PoseSample, RobotStreamModel};
use crate::scanner::{SimulatedSensor, Surface};
use crate::scene::Scene;
use swath_mesh::Raycaster;

/// Which clock a profile's stamp is on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stamping {
    /// The sensor stamps the exposure itself, on true time.
    SensorClock,
    /// The host stamps the profile when it arrives: true exposure + `latency_nanos` + Gaussian
    /// jitter (σ `jitter_nanos`), never earlier than the previous profile's stamp + 1 ns.
    Arrival {
        /// Constant transport latency, ns.
        latency_nanos: i64,
        /// σ of the Gaussian jitter, ns.
        jitter_nanos: f64,
    },
}

impl Stamping {
    /// Stamps for profiles exposed at `true_exposure_nanos` (in order), using `seed` for jitter.
    pub fn stamps(&self, true_exposure_nanos: &[i64], seed: u64) -> Result<Vec<i64>> {
        match *self {
            Stamping::SensorClock => Ok(true_exposure_nanos.to_vec()),
            Stamping::Arrival { latency_nanos, jitter_nanos } => {
                if !(jitter_nanos.is_finite() && jitter_nanos >= 0.0) {
                    return Err(Error::BadParameter {
                        what: "profile arrival jitter σ (ns)".into(),
                        value: jitter_nanos,
                        why: "must be finite and ≥ 0".into(),
                    });
                }
                let mut rng = ChaCha8Rng::seed_from_u64(seed);
                let mut last = i64::MIN;
                Ok(true_exposure_nanos
                    .iter()
                    .map(|&t| {
                        let stamp = (t + latency_nanos + (jitter_nanos * gauss(&mut rng)).round() as i64).max(last.saturating_add(1));
                        last = stamp;
                        stamp
                    })
                    .collect())
            }
        }
    }
}

/// How to drive and record one robot sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepConfig {
    /// Cruise speed along the path, mm/s.
    pub speed_mm_s: f64,
    /// Acceleration at both ends, mm/s²; 0 = constant speed throughout.
    pub accel_mm_s2: f64,
    /// Distance between profiles at cruise speed, mm (default 0.1).
    pub profile_spacing_mm: f64,
    /// The sensor on the flange (hand-eye), mm.
    pub flange_from_sensor: Iso3,
    /// The active TCP on the flange, mm; the path moves this frame.
    pub flange_from_tcp: Iso3,
    /// The robot controller's pose stream.
    pub robot: RobotStreamModel,
    /// Which clock stamps the profiles.
    pub profile_stamping: Stamping,
    /// True time at which the move starts, ns.
    pub start_time_nanos: i64,
    /// How far the pose stream extends before the first and after the last profile, ns
    /// (default 100 ms; negative = the stream stops short of the first and last profiles).
    pub pose_margin_nanos: i64,
    /// Seed of this sweep's randomness (see the module docs).
    pub seed: u64,
}

impl Default for SweepConfig {
    fn default() -> Self {
        Self {
            speed_mm_s: 100.0,
            accel_mm_s2: 0.0,
            profile_spacing_mm: 0.1,
            flange_from_sensor: Iso3::identity(),
            flange_from_tcp: Iso3::identity(),
            robot: RobotStreamModel::default(),
            profile_stamping: Stamping::SensorClock,
            start_time_nanos: 0,
            pose_margin_nanos: 100_000_000,
            seed: 0,
        }
    }
}

/// Everything one simulated sweep produced, plus its ground truth.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRecording {
    /// The profiles, in exposure order, stamped per [`SweepConfig::profile_stamping`].
    pub profiles: Vec<Profile>,
    /// The robot's pose stream as received.
    pub poses: Vec<PoseSample>,
    /// Ground truth: the sensor pose of every profile at its true exposure, mm.
    pub true_base_from_sensor: Vec<Iso3>,
    /// Ground truth: the true exposure time of every profile, ns.
    pub true_exposure_nanos: Vec<i64>,
}

/// Most profiles one simulated capture may hold (a guard against mistyped speeds or lengths).
pub const MAX_PROFILES: usize = 10_000_000;

/// Exposure times at `rate_hz` from `start_nanos` covering `duration_s` (both ends included);
/// errors beyond [`MAX_PROFILES`].
pub(crate) fn exposure_times(start_nanos: i64, duration_s: f64, rate_hz: f64) -> Result<Vec<i64>> {
    let count = (duration_s * rate_hz + 1e-9).floor() + 1.0;
    if !(count.is_finite() && count <= MAX_PROFILES as f64) {
        return Err(Error::BadParameter {
            what: "profiles in one capture".into(),
            value: count,
            why: format!("must be finite and ≤ {MAX_PROFILES} (duration {duration_s} s at {rate_hz} Hz)"),
        });
    }
    Ok((0..count as usize).map(|k| start_nanos + (k as f64 * 1e9 / rate_hz).round() as i64).collect())
}

/// The sensor with its noise seed mixed with a sweep's seed.
pub(crate) fn reseeded<S: SimulatedSensor>(sensor: &S, sweep_seed: u64) -> S {
    let mut s = sensor.clone();
    s.set_seed(mix64(sensor.seed() ^ mix64(sweep_seed)));
    s
}

/// Measures profile k from `poses[k]` stamped `stamps[k]`, in parallel over profiles.
pub(crate) fn measure_all<S: SimulatedSensor>(sensor: &S, surface: &Surface<'_>, poses: &[Iso3], stamps: &[i64]) -> Result<Vec<Profile>> {
    poses.par_iter().zip(stamps.par_iter()).enumerate().map(|(k, (pose, &stamp))| sensor.measure(surface, pose, stamp, k as u64)).collect()
}

/// Checks that `rate_hz` is finite, > 0 and within the sensor's maximum.
pub(crate) fn check_rate<S: SimulatedSensor>(sensor: &S, rate_hz: f64) -> Result<()> {
    let max_hz = sensor.info().max_rate_hz;
    if rate_hz.is_finite() && rate_hz > 0.0 && rate_hz <= max_hz * (1.0 + 1e-12) {
        Ok(())
    } else {
        Err(Error::BadParameter {
            what: "profile rate (Hz)".into(),
            value: rate_hz,
            why: format!("must be > 0 and ≤ the sensor's maximum {max_hz} Hz"),
        })
    }
}

fn validate(config: &SweepConfig) -> Result<()> {
    let s = config.profile_spacing_mm;
    if !(s.is_finite() && s > 0.0) {
        return Err(Error::BadParameter { what: "profile spacing (mm)".into(), value: s, why: "must be finite and > 0".into() });
    }
    config.robot.validate()
}

/// Simulates one sweep of `sensor` (usually a [`crate::profiler::ProfilerModel`]) along `path`
/// over `surface`; see the module docs for timing, poses, stamps and seeds.
pub fn simulate_sweep_on<S: SimulatedSensor>(
    surface: &Surface<'_>,
    sensor: &S,
    path: &dyn Path,
    config: &SweepConfig,
) -> Result<SweepRecording> {
    validate(config)?;
    let motion = MotionProfile { speed_mm_s: config.speed_mm_s, accel_mm_s2: config.accel_mm_s2 };
    motion.validate()?;
    let rate_hz = config.speed_mm_s / config.profile_spacing_mm;
    check_rate(sensor, rate_hz)?;
    let trajectory = Trajectory { path, motion, start_time_nanos: config.start_time_nanos };
    let duration_s = motion.duration_s(path.length_mm());
    let true_exposure_nanos = exposure_times(config.start_time_nanos, duration_s, rate_hz)?;
    let tcp_from_sensor = config.flange_from_tcp.inverse() * config.flange_from_sensor;
    let true_base_from_sensor: Vec<Iso3> = true_exposure_nanos.iter().map(|&t| trajectory.pose_at_nanos(t) * tcp_from_sensor).collect();
    let stamps = config.profile_stamping.stamps(&true_exposure_nanos, mix64(config.seed ^ 2))?;
    let profiles = measure_all(&reseeded(sensor, config.seed), surface, &true_base_from_sensor, &stamps)?;
    let first = true_exposure_nanos.first().copied().unwrap_or(config.start_time_nanos);
    let last = true_exposure_nanos.last().copied().unwrap_or(first);
    let poses = config.robot.stream(
        |tau| trajectory.pose_at_nanos(tau),
        first - config.pose_margin_nanos,
        last + config.pose_margin_nanos,
        mix64(config.seed ^ 1),
    )?;
    Ok(SweepRecording { profiles, poses, true_base_from_sensor, true_exposure_nanos })
}

/// Simulates one profiler sweep along `path` in `scene` (its materials give the reflectance),
/// ray casting with `scene_raycaster` (built from `scene.mesh`); see the module docs.
pub fn simulate_sweep(
    scene_raycaster: &Raycaster,
    scene: &Scene,
    profiler: &ProfilerModel,
    path: &dyn Path,
    config: &SweepConfig,
) -> Result<SweepRecording> {
    let surface = Surface::from_scene(scene_raycaster, scene)?;
    simulate_sweep_on(&surface, profiler, path, config)
}
