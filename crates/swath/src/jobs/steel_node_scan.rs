//! The steel-node scan job (the first published system, on the digital twin).
//!
//! 0. On the twin's cell ([`ScanJob::on_twin`]) the mount and time offset are first
//!    calibrated ([`crate::jobs::twin_calibration`]); the twin moves the true sensor, the job
//!    poses its profiles with what the calibration found.
//! 1. Six straight sweeps on a spherical family around the part centre: φ ∈ {−40°, 0°, 40°} ×
//!    θ ∈ {−20°, 20°}, 380 mm stand-off, 150 mm each ([`swath_twin::motion::steel_node_sweeps`]).
//! 2. Along each, the profiler takes a profile every 0.1 mm (1500 profiles × 3200 samples) while
//!    the robot streams its TCP pose at 50 Hz with transport latency and jitter.
//! 3. Every profile is posed by interpolating the pose stream at its stamp + the calibrated time
//!    offset, then mapped `base_from_flange · flange_from_sensor` into an organised cloud
//!    ([`swath_acquire::build_cloud`]).
//! 4. Accuracy against the ground truth: the distance of every valid point to the true surface.
//!
//! Frames: everything is in the robot base frame, mm. The robot's TCP is the nominal sensor
//! frame (`flange_from_tcp` = the nominal `flange_from_sensor`), so the sweep paths are where
//! the nominal sensor would be; the true sensor is off by the install error.

use std::time::Instant;

use swath_acquire::{build_cloud, AcquireConfig, AcquireReport};
use swath_cell::CellConfig;
use swath_cloud::PointCloud;
use swath_geom::{Iso3, Point3};
use swath_twin::distance::{distances_to_surface, stats, DistanceStats};
use swath_twin::motion::{steel_node_sweeps, LinearPath, Path};
use swath_twin::profiler::ProfilerModel;
use swath_twin::robot::RobotStreamModel;
use swath_twin::scanner::Surface;
use swath_twin::scene::Scene;
use swath_twin::sweep::{simulate_sweep_on, Stamping, SweepConfig, SweepRecording};
use swath_twin::Raycaster;

use crate::error::{Error, Result};
use crate::jobs::twin_cell::{TwinCell, DEMO_LATENCY_NANOS};

/// Everything that defines one scan job on the twin.
#[derive(Debug, Clone)]
pub struct ScanJob {
    /// The scene, base frame, mm.
    pub scene: Scene,
    /// Centre the sweeps look at, base frame, mm.
    pub center_in_base: Point3,
    /// The sweep paths (`base_from_sensor` along each).
    pub paths: Vec<LinearPath>,
    /// The simulated profiler.
    pub profiler: ProfilerModel,
    /// The twin's side: robot motion and stream, and the mount the simulator moves the sensor
    /// with (the truth); its seed is varied per sweep.
    pub sweep: SweepConfig,
    /// The user's side: how profiles are posed and mapped (the believed mount and time
    /// offset); its scan id is set per sweep.
    pub acquire: AcquireConfig,
}

/// Wall-clock seconds spent in each stage of one sweep.
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct StageSeconds {
    /// Ray casting the profiles and the pose stream.
    pub simulate: f64,
    /// Pose interpolation and mapping.
    pub acquire: f64,
    /// Point-to-true-surface distances.
    pub accuracy: f64,
    /// The reference acquisition and its distances (0 without one).
    pub reference: f64,
}

/// What one sweep produced.
#[derive(Debug, Clone)]
pub struct SweepResult {
    /// Index of the sweep (its scan id).
    pub index: usize,
    /// Organised cloud, base frame, mm, with sensor positions, intensity, width and scan id.
    pub cloud: PointCloud,
    /// Posed / unposed rows, sequence gaps, valid points.
    pub report: AcquireReport,
    /// Poses the robot streamed.
    pub pose_samples: usize,
    /// Distance of every point of `cloud` to the true surface, mm (NaN for invalid points).
    pub distances_mm: Vec<f32>,
    /// Summary of `distances_mm`.
    pub accuracy: DistanceStats,
    /// Accuracy of the same sweep acquired with a reference configuration (e.g. the nominal
    /// cell), on every `step`-th profile, when asked for.
    pub reference_accuracy: Option<(DistanceStats, Vec<f32>)>,
    /// Time per stage.
    pub seconds: StageSeconds,
}

/// A second acquisition of every sweep to compare with, e.g. with the nominal cell.
#[derive(Debug, Clone)]
pub struct Reference {
    /// How to pose and map the profiles.
    pub acquire: AcquireConfig,
    /// Use every `step`-th profile (≥ 1), to keep the comparison cheap.
    pub step: usize,
}

impl ScanJob {
    /// The steel-node job of the first published system on `scene`, looking at `center_in_base`
    /// (the scene's own centre when `None`), on a cell known exactly: the twin moves the
    /// sensor with the mount of `cell`, its robot streams [`DEMO_LATENCY_NANOS`] late, and
    /// acquisition uses that same mount and latency (what `swath simulate` records).
    pub fn steel_node(scene: Scene, center_in_base: Option<Point3>, cell: &CellConfig, seed: u64) -> Result<Self> {
        let known = CellConfig { time_offset_ms: DEMO_LATENCY_NANOS as f64 * 1e-6, ..cell.clone() };
        let tcp = cell.flange_from_sensor;
        Self::build(scene, center_in_base, (&cell.flange_from_sensor, DEMO_LATENCY_NANOS), &known, &tcp, seed)
    }

    /// The steel-node job on the twin's cell: the twin moves its true sensor along paths
    /// planned for the nominal sensor (the robot's TCP is the nominal sensor frame) with its
    /// true latency, and acquisition uses the mount and time offset of `calibrated` — what a
    /// calibration found, or the nominal cell itself.
    pub fn on_twin(scene: Scene, center_in_base: Option<Point3>, twin: &TwinCell, calibrated: &CellConfig, seed: u64) -> Result<Self> {
        let truth = (&twin.true_flange_from_sensor(), twin.latency_nanos());
        Self::build(scene, center_in_base, truth, calibrated, &twin.nominal().flange_from_sensor, seed)
    }

    /// The job with the twin's `(mount, latency ns)`, acquisition by `believed`, and the TCP
    /// (`flange_from_tcp`, the frame the sweep paths move).
    fn build(
        scene: Scene,
        center_in_base: Option<Point3>,
        truth: (&Iso3, i64),
        believed: &CellConfig,
        flange_from_tcp: &Iso3,
        seed: u64,
    ) -> Result<Self> {
        let center_in_base = center_in_base.unwrap_or_else(|| Point3::from(scene.center()));
        let paths = steel_node_sweeps(center_in_base)?;
        let robot = RobotStreamModel { rate_hz: 50.0, latency_nanos: truth.1, jitter_nanos: 100_000.0, ..RobotStreamModel::default() };
        let sweep = SweepConfig {
            speed_mm_s: 100.0,
            profile_spacing_mm: 0.1,
            flange_from_sensor: *truth.0,
            flange_from_tcp: *flange_from_tcp,
            robot,
            profile_stamping: Stamping::SensorClock,
            seed,
            ..SweepConfig::default()
        };
        let acquire = AcquireConfig {
            flange_from_sensor: believed.flange_from_sensor,
            flange_from_tcp: *flange_from_tcp,
            world_from_base: Iso3::identity(),
            time_offset_nanos: believed.time_offset_nanos(),
            with_sensor_position: true,
            ..AcquireConfig::default()
        };
        Ok(Self { scene, center_in_base, paths, profiler: ProfilerModel::lj_x8400().with_seed(seed), sweep, acquire })
    }

    /// Profiles each sweep will take (path length / spacing + 1).
    pub fn profiles_per_sweep(&self, index: usize) -> usize {
        self.paths.get(index).map_or(0, |p| (p.length_mm() / self.sweep.profile_spacing_mm + 1e-9).floor() as usize + 1)
    }
}

/// The scene prepared for ray casting: BVH and per-triangle reflectance.
pub struct PreparedScene {
    raycaster: Raycaster,
    reflectance: Vec<f32>,
}

impl PreparedScene {
    /// Builds the BVH of `scene`.
    pub fn new(scene: &Scene) -> Result<Self> {
        Ok(Self { raycaster: scene.raycaster()?, reflectance: scene.triangle_reflectance() })
    }

    /// The ray caster over the scene (base frame, mm).
    pub fn raycaster(&self) -> &Raycaster {
        &self.raycaster
    }
}

/// Simulates sweep `index` of `job`: the profiles, the robot's pose stream and the truth.
pub fn simulate(job: &ScanJob, prepared: &PreparedScene, index: usize) -> Result<SweepRecording> {
    let path =
        job.paths.get(index).ok_or_else(|| Error::BadJob(format!("sweep {index} does not exist (the job has {})", job.paths.len())))?;
    let surface = Surface::new(&prepared.raycaster, prepared.reflectance.clone())?;
    let sweep_config = SweepConfig {
        seed: job.sweep.seed.wrapping_add(index as u64 * 7919),
        start_time_nanos: SWEEP_START_SPACING_NANOS / 10 + index as i64 * SWEEP_START_SPACING_NANOS,
        ..job.sweep.clone()
    };
    Ok(simulate_sweep_on(&surface, &job.profiler, path, &sweep_config)?)
}

/// Sweep `index` starts at `(index + 0.1) ×` this true time, ns: far enough apart that no
/// profile of one sweep can be posed from another sweep's poses, and late enough that every
/// stamp (the pose stream starts before the first profile) is positive, as Foxglove expects.
pub const SWEEP_START_SPACING_NANOS: i64 = 10_000_000_000;

/// The robot stream of a recording as `(stamp_nanos, base_from_tcp)`.
pub fn stamped_poses(recording: &SweepRecording) -> Vec<(i64, Iso3)> {
    recording.poses.iter().map(|p| (p.stamp_nanos, p.base_from_tcp)).collect()
}

/// Runs sweep `index` of `job`: simulate, acquire, measure accuracy — and, with a
/// `reference`, the accuracy of that acquisition too.
pub fn run_sweep(job: &ScanJob, prepared: &PreparedScene, index: usize, reference: Option<&Reference>) -> Result<SweepResult> {
    let mut seconds = StageSeconds::default();
    let t = Instant::now();
    let recording = simulate(job, prepared, index)?;
    seconds.simulate = t.elapsed().as_secs_f64();

    let t = Instant::now();
    let poses = stamped_poses(&recording);
    let acquire = AcquireConfig { scan_id: Some(index as u16), ..job.acquire.clone() };
    let (cloud, report) = build_cloud(&recording.profiles, &poses, &acquire)?;
    seconds.acquire = t.elapsed().as_secs_f64();

    let t = Instant::now();
    let distances_mm = distances_to_surface(&prepared.raycaster, &cloud.positions);
    let accuracy = stats(&distances_mm);
    seconds.accuracy = t.elapsed().as_secs_f64();

    let t = Instant::now();
    let reference_accuracy = reference.map(|r| reference_distances(prepared, &recording, &poses, r)).transpose()?;
    seconds.reference = t.elapsed().as_secs_f64();

    Ok(SweepResult { index, cloud, report, pose_samples: poses.len(), distances_mm, accuracy, reference_accuracy, seconds })
}

/// Distances to the true surface of every `reference.step`-th profile of `recording` acquired
/// by `reference.acquire` (valid points only), and their summary.
fn reference_distances(
    prepared: &PreparedScene,
    recording: &SweepRecording,
    poses: &[(i64, Iso3)],
    reference: &Reference,
) -> Result<(DistanceStats, Vec<f32>)> {
    let profiles: Vec<_> = recording.profiles.iter().step_by(reference.step.max(1)).cloned().collect();
    let config = AcquireConfig { with_sensor_position: false, ..reference.acquire.clone() };
    let (cloud, _) = build_cloud(&profiles, poses, &config)?;
    let mut distances = distances_to_surface(&prepared.raycaster, &cloud.positions);
    distances.retain(|d| !d.is_nan());
    Ok((stats(&distances), distances))
}
