//! The consistency engine behind [`crate::scene_consistency`] (mount only) and
//! [`crate::time_offset`] (mount and clock offset δ): the unknowns that make sweeps of a static
//! scene with planar faces agree, point-to-plane.
//!
//! ## Model
//! A profile stamped `t` (profiler clock) takes the flange pose the robot stream reports at
//! `t + δ` (the sign of `swath-acquire`): positive δ means the pose stamps lag the motion. A
//! sample `s = (x, 0, z)` of that profile lies at
//!
//! ```text
//!   p(θ) = B(t + δ) · M · s,   B = base_from_flange (interpolated), M = flange_from_sensor   (1)
//! ```
//!
//! θ = (δt, δφ, δ): the mount step of [`crate::mount`] (tx, ty, tz mm; rx, ry, rz rad about
//! flange axes through the sensor origin) plus δ in ms.
//!
//! ## Why the scene itself is enough
//! A wrong δ moves every point of a sweep along the robot's velocity `v`: `Δp ≈ v·Δδ`.
//! Two sweeps in OPPOSITE directions are displaced by `2·v·Δδ` relative to each other, which
//! faces with a normal along the motion (the walls of a box) see. A wrong mount shifts a sweep
//! by `R_B·Δt` (and tilts it): sweeps with DIFFERENT orientations `R_B` disagree. The scene's
//! planes are nuisance parameters: they are never fitted explicitly but represented locally by
//! the other sweeps' points, as in ICP (Chen & Medioni 1992, point-to-plane).
//!
//! ## Steps (ICP-style: Chen & Medioni 1992; Rusinkiewicz & Levoy 2001 for the filters)
//! 1. Every profile's flange pose and its time derivative at `t + δ`: linear translation and
//!    SLERP between the bracketing stream samples `k, k+1` (Δτ apart), so
//!    `∂T/∂δ = (T_{k+1} − T_k)/Δτ`, `∂R/∂δ = [ω]× R` with `ω = R_k · log(R_kᵀ R_{k+1}) / Δτ`.  (2)
//! 2. Correspondences: source points of sweep `a` (a strided subset), their `k` nearest
//!    neighbours in every other sweep `b` (kiddo k-d tree), the local plane of those
//!    neighbours by PCA (centroid `c`, normal `n`, smallest eigenvector); pairs are kept when
//!    the nearest neighbour lies within the gate, both neighbourhoods are planar (surface
//!    variation `λ₀/(λ₀+λ₁+λ₂)` small) and the two normals agree.                             (3)
//! 3. Residual of a pair: `r = n · (p_a(θ) − q_b(θ) − (c − q_b(θ₀)))`, `q_b` the nearest
//!    neighbour: the plane moves with the point it was anchored to. Its gradient
//!    `∂r/∂θ = n · (∂p_a/∂θ − ∂q_b/∂θ)` with, per point (`q = R_M s`, pose `(R_B, T_B)`),
//!    `∂p/∂δt = R_B`, `∂p/∂δφ = −R_B [q]×`, `∂p/∂δ = ∂T/∂δ + ω × (p − T_B)`.                 (4)
//! 4. Robust Levenberg–Marquardt ([`swath_solve::lm`], Cauchy loss, scale `k · 1.4826 · MAD`) with the
//!    pairs fixed; then new pairs at the new θ with a halved gate (down to a floor), until the
//!    step is below a tolerance (ICP's alternation of data association and solve).            (5)
//! 5. Uncertainty: Jacobian σ of the final weighted system, and a delete-a-block jackknife
//!    over blocks of consecutive profiles of each sweep — deleting a block removes every pair
//!    whose source OR anchor lies in it (linearised: one Gauss–Newton step without the block,
//!    Efron & Tibshirani §11.5) — which sees the robot pose error shared by neighbouring
//!    profiles.                                                                                  (6)
//!
//! Δabs and Δrms (mean |r| and RMS of r, mm) are measured before and after with the same
//! filters and a fixed gate (`stats_gate_mm`), with no weights, so the two figures compare.
//! The sweeps and pose streams it takes are [`crate::sweep`]'s.

use std::num::NonZero;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use nalgebra::{DMatrix, DVector, Matrix3, SymmetricEigen};
use rayon::prelude::*;
use swath_geom::{Iso3, Vector3};

use crate::error::{Error, Result};
use crate::mount::{mount_difference, retract_mount};
use crate::observability::{analyze, sensor_axis_candidates};
use crate::plausibility::{FitFigures, FitVerdict, LikelyCause, PlausibilityLimits};
use crate::report::median;
use crate::sweep::{FlangeMotion, FlangeTrajectory, SweepData};
use crate::uncertainty::{jacobian_covariance, ParameterSigma};
use swath_solve::lm::{evaluate_full, minimize, LeastSquares, LmOptions, Loss};

/// Settings of the consistency engine (shared by
/// [`crate::scene_consistency::calibrate_scene_consistency`] and
/// [`crate::time_offset::calibrate_time_and_mount`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ConsistencyOptions {
    /// Most point pairs per outer iteration (sources are strided evenly over all sweeps).
    pub max_pairs: usize,
    /// Neighbours of a local PCA plane.
    pub neighbours: usize,
    /// Nearest-neighbour gate of the first outer iteration, mm (cover the initial error).
    pub initial_gate_mm: f64,
    /// Smallest gate, mm (about 3 × the sample spacing).
    pub min_gate_mm: f64,
    /// Largest surface variation `λ₀/(λ₀+λ₁+λ₂)` of a neighbourhood still called planar.
    pub max_surface_variation: f64,
    /// Largest angle between the two sweeps' normals of a pair, degrees.
    pub max_normal_angle_deg: f64,
    /// Most outer iterations (pair updates).
    pub outer_iterations: usize,
    /// Inner solver settings (pairs fixed).
    pub lm: LmOptions,
    /// Cauchy scale in robust σ (1.4826 · MAD of the residuals at the start of each solve).
    pub cauchy_k_sigma: f64,
    /// Stop when a step moves the reference point by less than this, mm.
    pub step_tolerance_mm: f64,
    /// Gate of the before / after figures, mm.
    pub stats_gate_mm: f64,
    /// Jackknife blocks per sweep (consecutive profiles).
    pub jackknife_blocks_per_sweep: usize,
    /// Distance along the sensor Z at which rotation steps are measured, mm.
    pub reference_distance_mm: f64,
    /// Profiles whose pose is not inside the stream at the initial δ ± this are dropped, ms.
    pub time_window_ms: f64,
    /// Relative singular value below which a mount direction is reported unobservable.
    pub degeneracy_threshold: f64,
    /// When the fit is judged implausible (the RMS is `after.rms_mm`, the jackknife the
    /// largest delete-a-block shift).
    pub plausibility: PlausibilityLimits,
}

impl Default for ConsistencyOptions {
    fn default() -> Self {
        Self {
            max_pairs: 30_000,
            neighbours: 12,
            initial_gate_mm: 10.0,
            min_gate_mm: 1.5,
            max_surface_variation: 0.008,
            max_normal_angle_deg: 20.0,
            outer_iterations: 30,
            lm: LmOptions { max_iterations: 10, cost_tolerance: 1e-10, ..LmOptions::default() },
            cauchy_k_sigma: 3.0,
            step_tolerance_mm: 1e-3,
            stats_gate_mm: 10.0,
            jackknife_blocks_per_sweep: 8,
            reference_distance_mm: 380.0,
            time_window_ms: 50.0,
            degeneracy_threshold: 1e-4,
            plausibility: PlausibilityLimits::default(),
        }
    }
}

impl ConsistencyOptions {
    /// Checks every option's range.
    pub fn validate(&self) -> Result<()> {
        let positive = |name: &'static str, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(Error::BadOption { name, value, expected: "finite and > 0" })
            }
        };
        positive("initial_gate_mm", self.initial_gate_mm)?;
        positive("min_gate_mm", self.min_gate_mm)?;
        positive("max_surface_variation", self.max_surface_variation)?;
        positive("max_normal_angle_deg", self.max_normal_angle_deg)?;
        positive("cauchy_k_sigma", self.cauchy_k_sigma)?;
        positive("step_tolerance_mm", self.step_tolerance_mm)?;
        positive("stats_gate_mm", self.stats_gate_mm)?;
        positive("reference_distance_mm", self.reference_distance_mm)?;
        positive("time_window_ms", self.time_window_ms)?;
        for (name, value, least) in [
            ("max_pairs", self.max_pairs, 100),
            ("neighbours", self.neighbours, 4),
            ("outer_iterations", self.outer_iterations, 1),
            ("jackknife_blocks_per_sweep", self.jackknife_blocks_per_sweep, 1),
        ] {
            if value < least {
                return Err(Error::BadOption { name, value: value as f64, expected: "a larger count (see the option's doc)" });
            }
        }
        Ok(())
    }
}

/// Agreement of the sweeps: point-to-plane distances of the pairs, mm.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ConsistencyStats {
    /// Δabs: mean |point-to-plane distance|, mm.
    pub mean_abs_mm: f64,
    /// Δrms: RMS point-to-plane distance, mm.
    pub rms_mm: f64,
    /// Pairs measured.
    pub pairs: usize,
}

/// What the engine found (both public calibrations wrap it).
#[derive(Debug, Clone)]
pub(crate) struct EngineOutcome {
    pub flange_from_sensor: Iso3,
    pub time_offset_ms: f64,
    pub sigma: Vec<ParameterSigma>,
    pub before: ConsistencyStats,
    pub after: ConsistencyStats,
    pub iterations: usize,
    pub converged: bool,
    pub verdict: FitVerdict,
    pub notes: Vec<String>,
}

/// The unknowns: mount and clock offset (ms).
#[derive(Debug, Clone, Copy)]
pub(crate) struct MountTime {
    flange_from_sensor: Iso3,
    offset_ms: f64,
}

/// One sweep's valid samples with the profile each belongs to.
struct PreparedSweep {
    trajectory: FlangeTrajectory,
    stamps_nanos: Vec<i64>,
    samples: Vec<[f64; 2]>,
    profile_of: Vec<u32>,
}

/// A point of a sweep: (sweep, index into its samples).
#[derive(Debug, Clone, Copy)]
struct PointRef {
    sweep: u32,
    point: u32,
}

/// A source point with its own sweep's normal (base frame, at selection) and jackknife block.
#[derive(Debug, Clone, Copy)]
struct Source {
    at: PointRef,
    normal: Vector3,
    block: u32,
}

/// A source point and the local plane of another sweep it should lie on.
#[derive(Debug, Clone, Copy)]
struct Pair {
    source: PointRef,
    anchor: PointRef,
    normal: Vector3,
    /// Plane centroid minus the anchor point at the state the pair was made, mm.
    offset: Vector3,
    /// Jackknife blocks of the source and of the anchor.
    block: u32,
    anchor_block: u32,
}

/// A local PCA plane.
struct LocalPlane {
    centroid: Vector3,
    normal: Vector3,
    variation: f64,
    /// λ₁/λ₂ of the covariance: near 0 when the neighbours lie on a line.
    spread: f64,
}

type Tree = ImmutableKdTree<f32, 3>;

struct Engine {
    sweeps: Vec<PreparedSweep>,
    dropped_profiles: usize,
    max_speed_mm_per_ms: f64,
    blocks_per_sweep: usize,
}

/// Runs the outer iterations (see the module doc) and the uncertainty of the result.
pub(crate) fn solve_consistency(
    sweeps: &[SweepData],
    initial: &Iso3,
    initial_offset_ms: f64,
    estimate_time: bool,
    options: &ConsistencyOptions,
) -> Result<EngineOutcome> {
    options.validate()?;
    if sweeps.len() < 2 {
        return Err(Error::TooFewPoses { method: "scene-consistency (sweeps)", needed: 2, got: sweeps.len() });
    }
    if !swath_geom::pose_is_finite(initial) {
        return Err(Error::BadOption { name: "initial_flange_from_sensor", value: f64::NAN, expected: "a finite rigid transform" });
    }
    let engine = Engine::prepare(sweeps, initial_offset_ms, options)?;
    let n = if estimate_time { 7 } else { 6 };
    let mut state = MountTime { flange_from_sensor: *initial, offset_ms: initial_offset_ms };
    let sources = engine.select_sources(&state, options)?;
    let before = engine.stats(&state, &sources, estimate_time, options)?;
    let (mut gate, mut iterations, mut converged) = (options.initial_gate_mm, 0, false);
    for outer in 1..=options.outer_iterations {
        iterations = outer;
        let problem = engine.problem(&state, &sources, gate, estimate_time, options)?;
        let loss = robust_loss(&problem, &state, options);
        let solved = minimize(&problem, state, loss, &options.lm).state;
        let step = engine.step_mm(&state, &solved, options);
        state = solved;
        let at_floor = gate <= options.min_gate_mm;
        gate = (gate * 0.5).max(options.min_gate_mm);
        if at_floor && step < options.step_tolerance_mm {
            converged = true;
            break;
        }
    }
    let problem = engine.problem(&state, &sources, options.min_gate_mm, estimate_time, options)?;
    let loss = robust_loss(&problem, &state, options);
    let (sigma, information, shift) = uncertainty(&problem, &state, loss, n, engine.block_count());
    let after = engine.stats(&state, &sources, estimate_time, options)?;
    let mut notes = engine.notes(&state, &information, problem.pairs.len(), converged, options);
    let figures = FitFigures {
        rms_mm: after.rms_mm,
        measured_sensor_mm: None,
        jackknife_translation_mm: shift.map(|s| s.0),
        jackknife_rotation_deg: shift.map(|s| s.1),
    };
    let causes = vec![LikelyCause::InitialGuess, LikelyCause::TargetType, LikelyCause::PoseConvention];
    let verdict = FitVerdict::judge(&figures, &options.plausibility, causes);
    if !verdict.plausible {
        notes.insert(0, verdict.message());
    }
    Ok(EngineOutcome {
        flange_from_sensor: state.flange_from_sensor,
        time_offset_ms: state.offset_ms,
        sigma,
        before,
        after,
        iterations,
        converged,
        verdict,
        notes,
    })
}

/// Cauchy loss with scale `k · 1.4826 · MAD` of the residuals at `state` (floor 1 µm).
fn robust_loss(problem: &PairProblem<'_>, state: &MountTime, options: &ConsistencyOptions) -> Loss {
    let mut r = vec![0.0; problem.residual_count()];
    problem.evaluate(state, &mut r, None);
    let abs: Vec<f64> = r.iter().map(|v| v.abs()).collect();
    Loss::Cauchy { scale: (options.cauchy_k_sigma * 1.4826 * median(&abs)).max(1e-3) }
}

impl Engine {
    fn prepare(sweeps: &[SweepData], initial_offset_ms: f64, options: &ConsistencyOptions) -> Result<Self> {
        let mut prepared = Vec::with_capacity(sweeps.len());
        let mut dropped_profiles = 0;
        let window_nanos = options.time_window_ms * 1e6;
        let offset_nanos = initial_offset_ms * 1e6;
        for (index, sweep) in sweeps.iter().enumerate() {
            let trajectory = FlangeTrajectory::new(&sweep.base_from_tcp, &sweep.flange_from_tcp)?;
            let mut out = PreparedSweep { trajectory, stamps_nanos: Vec::new(), samples: Vec::new(), profile_of: Vec::new() };
            for profile in &sweep.profiles {
                let t = profile.stamp_nanos;
                if !(out.trajectory.covers(t, offset_nanos - window_nanos) && out.trajectory.covers(t, offset_nanos + window_nanos)) {
                    dropped_profiles += 1;
                    continue;
                }
                let row = out.stamps_nanos.len() as u32;
                out.stamps_nanos.push(t);
                let count = profile.x_mm.len().min(profile.z_mm.len());
                for k in (0..count).filter(|&k| profile.x_mm[k].is_finite() && profile.z_mm[k].is_finite()) {
                    out.samples.push([f64::from(profile.x_mm[k]), f64::from(profile.z_mm[k])]);
                    out.profile_of.push(row);
                }
            }
            let needed = 10 * options.neighbours;
            if out.samples.len() < needed {
                return Err(Error::TooFewSamples { index, valid: out.samples.len(), needed });
            }
            prepared.push(out);
        }
        let max_speed_mm_per_ms = prepared
            .iter()
            .flat_map(|s| s.motions(initial_offset_ms).into_iter().map(|m| m.velocity_mm_per_ms.norm()))
            .fold(0.0f64, f64::max);
        Ok(Self { sweeps: prepared, dropped_profiles, max_speed_mm_per_ms, blocks_per_sweep: options.jackknife_blocks_per_sweep })
    }

    fn block_count(&self) -> usize {
        self.sweeps.len() * self.blocks_per_sweep
    }

    /// Per-sweep, per-profile flange motion at the state's offset.
    fn motions(&self, offset_ms: f64) -> Vec<Vec<FlangeMotion>> {
        self.sweeps.par_iter().map(|s| s.motions(offset_ms)).collect()
    }

    /// Every sweep mapped into base at `state`, f32 for the k-d trees.
    fn clouds(&self, state: &MountTime) -> Vec<Vec<[f32; 3]>> {
        let motions = self.motions(state.offset_ms);
        let mount = mount_parts(&state.flange_from_sensor);
        self.sweeps
            .iter()
            .zip(&motions)
            .map(|(s, m)| (0..s.samples.len()).into_par_iter().map(|k| s.point(m, k, &mount).map(|v| v as f32).into()).collect())
            .collect()
    }

    /// Pairs at `state` within `gate_mm` (see the module doc), as a least-squares problem.
    fn problem(
        &self,
        state: &MountTime,
        sources: &[Source],
        gate_mm: f64,
        estimate_time: bool,
        options: &ConsistencyOptions,
    ) -> Result<PairProblem<'_>> {
        let clouds = self.clouds(state);
        let trees = build_trees(&clouds)?;
        let pairs = self.pairs(&clouds, &trees, sources, gate_mm, options);
        let needed = 50 * (if estimate_time { 7 } else { 6 });
        if pairs.len() < needed {
            return Err(Error::Singular {
                stage: "scene-consistency correspondences",
                detail: format!(
                    "{} planar pairs within the {gate_mm:.2} mm gate, at least {needed} needed: do the sweeps overlap?",
                    pairs.len()
                ),
            });
        }
        Ok(PairProblem { engine: self, pairs, estimate_time })
    }

    /// Source points for every outer iteration, chosen once at `state` by normal-space
    /// sampling (Rusinkiewicz & Levoy 2001): planar candidates of each sweep are bucketed by
    /// the base axis their normal is closest to and the per-sweep budget is shared evenly
    /// between the buckets, so the few wall points that fix the motion direction are not
    /// outvoted by a large floor or top face.
    fn select_sources(&self, state: &MountTime, options: &ConsistencyOptions) -> Result<Vec<Source>> {
        let clouds = self.clouds(state);
        let trees = build_trees(&clouds)?;
        let n_sweeps = self.sweeps.len();
        let per_sweep = (options.max_pairs / (n_sweeps - 1)).div_ceil(n_sweeps).max(1);
        let k = NonZero::new(options.neighbours).unwrap_or(NonZero::<usize>::MIN);
        let mut sources = Vec::new();
        for (a, cloud) in clouds.iter().enumerate() {
            let stride = cloud.len().div_ceil(4 * per_sweep).max(1);
            let candidates: Vec<Source> = (0..cloud.len())
                .into_par_iter()
                .step_by(stride)
                .filter_map(|point| {
                    let plane = local_plane(&trees[a], cloud, &cloud[point], k).filter(|pl| pl.is_planar(options))?;
                    let at = PointRef { sweep: a as u32, point: point as u32 };
                    Some(Source { at, normal: plane.normal, block: self.block_of(&at) })
                })
                .collect();
            let mut buckets: [Vec<Source>; 3] = Default::default();
            for c in candidates {
                let axis = c.normal.iamax();
                buckets[axis].push(c);
            }
            buckets.sort_by_key(Vec::len);
            let mut remaining = per_sweep;
            for (i, bucket) in buckets.iter().enumerate() {
                let take = bucket.len().min(remaining / (3 - i));
                remaining -= take;
                sources.extend((0..take).map(|j| bucket[j * bucket.len() / take.max(1)]));
            }
        }
        Ok(sources)
    }

    /// Pairs of every source with the local planes of the other sweeps (module doc, step 2).
    fn pairs(&self, clouds: &[Vec<[f32; 3]>], trees: &[Tree], sources: &[Source], gate_mm: f64, options: &ConsistencyOptions) -> Vec<Pair> {
        let n_sweeps = self.sweeps.len();
        let k = NonZero::new(options.neighbours).unwrap_or(NonZero::<usize>::MIN);
        let gate2 = (gate_mm * gate_mm) as f32;
        let cos_max = options.max_normal_angle_deg.to_radians().cos();
        sources
            .par_iter()
            .flat_map_iter(|src| {
                let a = src.at.sweep as usize;
                let p = clouds[a][src.at.point as usize];
                (0..n_sweeps).filter(move |&b| b != a).filter_map(move |b| {
                    let nearest = trees[b].query(&p).nearest_n::<SquaredEuclidean<f32>>(k).execute();
                    let first = nearest.first()?;
                    if first.distance > gate2 {
                        return None;
                    }
                    let plane = plane_of(&clouds[b], nearest.iter().map(|h| h.item as usize))?;
                    if !plane.is_planar(options) || plane.normal.dot(&src.normal).abs() < cos_max {
                        return None;
                    }
                    let anchor = PointRef { sweep: b as u32, point: first.item };
                    let q = clouds[b][first.item as usize].map(f64::from);
                    let anchor_block = self.block_of(&anchor);
                    Some(Pair {
                        source: src.at,
                        anchor,
                        normal: plane.normal,
                        offset: plane.centroid - Vector3::from(q),
                        block: src.block,
                        anchor_block,
                    })
                })
            })
            .collect()
    }

    /// Jackknife block of a source point: its sweep and a run of consecutive profiles.
    fn block_of(&self, src: &PointRef) -> u32 {
        let s = &self.sweeps[src.sweep as usize];
        let rows = s.stamps_nanos.len().max(1);
        let row = s.profile_of[src.point as usize] as usize;
        let b = (row * self.blocks_per_sweep / rows).min(self.blocks_per_sweep - 1);
        (src.sweep as usize * self.blocks_per_sweep + b) as u32
    }

    /// Δabs / Δrms at `state` with the fixed stats gate and no weights.
    fn stats(&self, state: &MountTime, sources: &[Source], estimate_time: bool, options: &ConsistencyOptions) -> Result<ConsistencyStats> {
        let problem = self.problem(state, sources, options.stats_gate_mm, estimate_time, options)?;
        let mut r = vec![0.0; problem.residual_count()];
        problem.evaluate(state, &mut r, None);
        let count = r.len().max(1) as f64;
        Ok(ConsistencyStats {
            mean_abs_mm: r.iter().map(|v| v.abs()).sum::<f64>() / count,
            rms_mm: (r.iter().map(|v| v * v).sum::<f64>() / count).sqrt(),
            pairs: r.len(),
        })
    }

    /// How far a step moves things: translation + rotation at the reference distance + δ at
    /// the fastest robot speed, mm.
    fn step_mm(&self, from: &MountTime, to: &MountTime, options: &ConsistencyOptions) -> f64 {
        let d = mount_difference(&to.flange_from_sensor, &from.flange_from_sensor);
        let translation = Vector3::new(d[0], d[1], d[2]).norm();
        let rotation = Vector3::new(d[3], d[4], d[5]).norm() * options.reference_distance_mm;
        translation + rotation + (to.offset_ms - from.offset_ms).abs() * self.max_speed_mm_per_ms
    }

    fn notes(
        &self,
        state: &MountTime,
        information: &Option<DMatrix<f64>>,
        pairs: usize,
        converged: bool,
        options: &ConsistencyOptions,
    ) -> Vec<String> {
        let mut notes = vec![format!(
            "{pairs} point-to-plane pairs between {} sweeps at the final gate of {:.2} mm.",
            self.sweeps.len(),
            options.min_gate_mm
        )];
        if self.dropped_profiles > 0 {
            notes.push(format!(
                "{} profiles were not used: their pose lies outside the robot stream at δ ± {:.0} ms.",
                self.dropped_profiles, options.time_window_ms
            ));
        }
        if !converged {
            notes.push(format!("Stopped after {} outer iterations without meeting the step tolerance.", options.outer_iterations));
        }
        if let Some(h) = information {
            let r = state.flange_from_sensor.rotation.to_rotation_matrix();
            let axes = [0, 1, 2].map(|k| [r[(0, k)], r[(1, k)], r[(2, k)]]);
            let hint = |_: bool, _: usize| "add sweeps with other orientations (tilts about two axes, a turn about the view)".to_string();
            let o = analyze(h, options.reference_distance_mm, options.degeneracy_threshold, &sensor_axis_candidates(axes, hint));
            for d in &o.unobservable {
                notes.push(format!("DEGENERATE: {} is not observable from these sweeps; {}.", d.name, d.hint));
            }
        }
        notes
    }
}

impl PreparedSweep {
    fn motions(&self, offset_ms: f64) -> Vec<FlangeMotion> {
        let offset_nanos = offset_ms * 1e6;
        self.stamps_nanos.iter().map(|&t| self.trajectory.motion_at(t, offset_nanos)).collect()
    }

    /// Sample `k` in base at the motion table `motions` and `mount` (equation (1)).
    fn point(&self, motions: &[FlangeMotion], k: usize, mount: &MountParts) -> Vector3 {
        let [x, z] = self.samples[k];
        let m = &motions[self.profile_of[k] as usize];
        m.rotation * (mount.rotation * Vector3::new(x, 0.0, z) + mount.translation) + m.translation
    }

    /// Adds `sign · ∂(n·p)/∂θ` of sample `k` to `row` and returns p (equation (4)).
    fn point_gradient(
        &self,
        motions: &[FlangeMotion],
        k: usize,
        mount: &MountParts,
        normal: &Vector3,
        sign: f64,
        row: &mut [f64],
    ) -> Vector3 {
        let [x, z] = self.samples[k];
        let m = &motions[self.profile_of[k] as usize];
        let q = mount.rotation * Vector3::new(x, 0.0, z);
        let p = m.rotation * (q + mount.translation) + m.translation;
        let local = m.rotation.transpose() * normal;
        let turn = q.cross(&local);
        for i in 0..3 {
            row[i] += sign * local[i];
            row[3 + i] += sign * turn[i];
        }
        if row.len() > 6 {
            let dp = m.velocity_mm_per_ms + m.angular_rad_per_ms.cross(&(p - m.translation));
            row[6] += sign * normal.dot(&dp);
        }
        p
    }
}

/// The mount as a rotation matrix and a translation (mm), for the per-point loops.
struct MountParts {
    rotation: Matrix3<f64>,
    translation: Vector3,
}

fn mount_parts(flange_from_sensor: &Iso3) -> MountParts {
    MountParts { rotation: *flange_from_sensor.rotation.to_rotation_matrix().matrix(), translation: flange_from_sensor.translation.vector }
}

/// One k-d tree per cloud.
fn build_trees(clouds: &[Vec<[f32; 3]>]) -> Result<Vec<Tree>> {
    clouds.iter().map(|c| Tree::new_from_slice(c).map_err(|e| Error::Singular { stage: "k-d tree", detail: format!("{e:?}") })).collect()
}

/// The PCA plane of the `k` nearest points of `tree` around `p`.
fn local_plane(tree: &Tree, cloud: &[[f32; 3]], p: &[f32; 3], k: NonZero<usize>) -> Option<LocalPlane> {
    let nearest = tree.query(p).nearest_n::<SquaredEuclidean<f32>>(k).execute();
    plane_of(cloud, nearest.iter().map(|h| h.item as usize))
}

/// PCA plane of the given points: centroid, smallest-eigenvalue normal, surface variation.
fn plane_of(cloud: &[[f32; 3]], indices: impl Iterator<Item = usize> + Clone) -> Option<LocalPlane> {
    let count = indices.clone().count();
    if count < 3 {
        return None;
    }
    let centroid = indices.clone().fold(Vector3::zeros(), |acc, i| acc + Vector3::from(cloud[i].map(f64::from))) / count as f64;
    let covariance = indices.fold(Matrix3::zeros(), |acc, i| {
        let d = Vector3::from(cloud[i].map(f64::from)) - centroid;
        acc + d * d.transpose()
    }) / count as f64;
    let eigen = SymmetricEigen::new(covariance);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));
    let l = order.map(|i| eigen.eigenvalues[i].max(0.0));
    let total = l[0] + l[1] + l[2];
    if total <= 0.0 || l[2] <= 0.0 {
        return None;
    }
    let normal = eigen.eigenvectors.column(order[0]).into_owned();
    Some(LocalPlane { centroid, normal, variation: l[0] / total, spread: l[1] / l[2] })
}

impl LocalPlane {
    fn is_planar(&self, options: &ConsistencyOptions) -> bool {
        self.variation <= options.max_surface_variation && self.spread >= 0.02
    }
}

/// The pairs of one outer iteration as a least-squares problem in (mount, δ).
struct PairProblem<'e> {
    engine: &'e Engine,
    pairs: Vec<Pair>,
    estimate_time: bool,
}

impl LeastSquares for PairProblem<'_> {
    type State = MountTime;

    fn parameter_count(&self) -> usize {
        if self.estimate_time {
            7
        } else {
            6
        }
    }

    fn residual_count(&self) -> usize {
        self.pairs.len()
    }

    fn evaluate(&self, state: &MountTime, residuals: &mut [f64], jacobian: Option<&mut [f64]>) {
        let motions = self.engine.motions(state.offset_ms);
        let mount = mount_parts(&state.flange_from_sensor);
        let sweeps = &self.engine.sweeps;
        let n = self.parameter_count();
        let residual_of = |pair: &Pair, row: &mut [f64]| {
            let (a, b) = (pair.source.sweep as usize, pair.anchor.sweep as usize);
            let p = sweeps[a].point_gradient(&motions[a], pair.source.point as usize, &mount, &pair.normal, 1.0, row);
            let q = sweeps[b].point_gradient(&motions[b], pair.anchor.point as usize, &mount, &pair.normal, -1.0, row);
            pair.normal.dot(&(p - q - pair.offset))
        };
        match jacobian {
            Some(j) => residuals.par_iter_mut().zip(j.par_chunks_mut(n)).zip(self.pairs.par_iter()).for_each(|((r, row), pair)| {
                row.fill(0.0);
                *r = residual_of(pair, row);
            }),
            None => residuals.par_iter_mut().zip(self.pairs.par_iter()).for_each(|(r, pair)| {
                let mut row = [0.0; 7];
                *r = residual_of(pair, &mut row[..n]);
            }),
        }
    }

    fn retract(&self, state: &MountTime, delta: &[f64]) -> MountTime {
        let offset_ms = if self.estimate_time { state.offset_ms + delta[6] } else { state.offset_ms };
        MountTime { flange_from_sensor: retract_mount(&state.flange_from_sensor, delta), offset_ms }
    }
}

/// Names and units of the parameters, step order.
const NAMES: [(&str, &str); 7] = [("tx", "mm"), ("ty", "mm"), ("tz", "mm"), ("rx", "deg"), ("ry", "deg"), ("rz", "deg"), ("dt", "ns")];

/// An offset in ns as the engine's internal ms (its δ unknown is scaled in ms).
pub(crate) fn nanos_to_ms(nanos: i64) -> f64 {
    nanos as f64 * 1e-6
}

/// Largest shift a deleted jackknife block causes: (translation mm, rotation degrees).
type BlockShift = (f64, f64);

/// Jacobian σ (IRLS-weighted final system) and the linearised delete-a-block jackknife σ;
/// also returns the weighted information matrix `JᵀWJ` for the observability check and the
/// largest shift a deleted block causes (translation mm, rotation degrees).
fn uncertainty(
    problem: &PairProblem<'_>,
    state: &MountTime,
    loss: Loss,
    n: usize,
    blocks: usize,
) -> (Vec<ParameterSigma>, Option<DMatrix<f64>>, Option<BlockShift>) {
    let (r, j) = evaluate_full(problem, state);
    let root_w: Vec<f64> = r.iter().map(|&v| loss.weight(v).sqrt()).collect();
    let rw: Vec<f64> = r.iter().zip(&root_w).map(|(v, w)| v * w).collect();
    let jw: Vec<f64> = j.chunks(n).zip(&root_w).flat_map(|(row, w)| row.iter().map(move |v| v * w)).collect();
    let jacobian_cov = jacobian_covariance(&rw, &jw, n);
    // A block holds every pair with its source OR its anchor in it: deleting a block removes
    // all the information that its profiles' (shared) robot pose errors touched.
    let mut per_block = vec![(DMatrix::<f64>::zeros(n, n), DVector::<f64>::zeros(n), 0usize); blocks];
    let (mut h, mut g) = (DMatrix::<f64>::zeros(n, n), DVector::<f64>::zeros(n));
    for ((pair, v), row) in problem.pairs.iter().zip(&rw).zip(jw.chunks(n)) {
        let row = DVector::from_column_slice(row);
        let (hp, gp) = (&row * row.transpose(), &row * *v);
        h += &hp;
        g += &gp;
        let anchor = (pair.anchor_block != pair.block).then_some(pair.anchor_block);
        for b in std::iter::once(pair.block).chain(anchor) {
            let (hb, gb, count) = &mut per_block[b as usize];
            *hb += &hp;
            *gb += &gp;
            *count += 1;
        }
    }
    let thetas: Vec<DVector<f64>> = per_block
        .iter()
        .filter(|(_, _, count)| *count > 0)
        .filter_map(|(hb, gb, _)| (&h - hb).try_inverse().map(|inv| -(inv * (&g - gb))))
        .collect();
    let shift = (thetas.len() >= 2).then(|| {
        thetas.iter().fold((0.0f64, 0.0f64), |(t, r), v| {
            (t.max(Vector3::new(v[0], v[1], v[2]).norm()), r.max(Vector3::new(v[3], v[4], v[5]).norm().to_degrees()))
        })
    });
    let jackknife_cov = (thetas.len() >= 2).then(|| {
        let m = thetas.len() as f64;
        let mean = thetas.iter().fold(DVector::zeros(n), |acc, t| acc + t) / m;
        thetas.iter().fold(DMatrix::zeros(n, n), |acc, t| acc + (t - &mean) * (t - &mean).transpose()) * ((m - 1.0) / m)
    });
    let sigma = NAMES[..n]
        .iter()
        .enumerate()
        .map(|(k, &(name, unit))| {
            // The δ unknown is in ms inside the engine; σ are reported in ns.
            let convert = |v: f64| match unit {
                "deg" => v.max(0.0).sqrt().to_degrees(),
                "ns" => v.max(0.0).sqrt() * 1e6,
                _ => v.max(0.0).sqrt(),
            };
            ParameterSigma::new(
                name,
                unit,
                jacobian_cov.as_ref().map_or(f64::NAN, |c| convert(c[(k, k)])),
                jackknife_cov.as_ref().map(|c| convert(c[(k, k)])),
            )
        })
        .collect();
    (sigma, Some(h), shift)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sweep on a curved, turning trajectory (so every term of equation (4) matters).
    fn synthetic_sweep(phase: f64) -> SweepData {
        let pose = |t: f64| {
            Iso3::new(
                Vector3::new(100.0 * t, 20.0 * (3.0 * t + phase).sin(), 400.0 + 5.0 * t),
                Vector3::new(0.1 * t + phase, -0.2 * t, 0.3 * t),
            )
        };
        let base_from_tcp = (0..50).map(|k| (k * 10_000_000, pose(k as f64 * 0.01))).collect();
        let profiles = (0..20)
            .map(|k| {
                let x: Vec<f32> = (0..10).map(|i| -20.0 + 4.0 * i as f32).collect();
                let z = x.iter().map(|x| 380.0 + x / 10.0).collect();
                swath_cloud::Profile::new(100_000_000 + k * 10_370_000, k as u64, x, z).unwrap()
            })
            .collect();
        SweepData { profiles, base_from_tcp, flange_from_tcp: Iso3::translation(0.0, 0.0, 150.0) }
    }

    #[test]
    fn analytic_jacobian_matches_central_differences_for_mount_and_time() {
        let sweeps = [synthetic_sweep(0.0), synthetic_sweep(0.7)];
        let options = ConsistencyOptions::default();
        let engine = Engine::prepare(&sweeps, 3.0, &options).unwrap();
        let pairs: Vec<Pair> = (0..40)
            .map(|i| Pair {
                source: PointRef { sweep: 0, point: (i * 7 % 200) as u32 },
                anchor: PointRef { sweep: 1, point: (i * 11 % 200) as u32 },
                normal: Vector3::new(0.3, -0.5, 1.0 + i as f64 * 0.01).normalize(),
                offset: Vector3::new(0.1, 0.2, -0.3),
                block: 0,
                anchor_block: 0,
            })
            .collect();
        let problem = PairProblem { engine: &engine, pairs, estimate_time: true };
        let state =
            MountTime { flange_from_sensor: Iso3::new(Vector3::new(10.0, -5.0, 100.0), Vector3::new(0.2, 0.1, 1.0)), offset_ms: 3.0 };
        let (_, jacobian) = evaluate_full(&problem, &state);
        let h = 1e-5; // mm, rad, ms
        for k in 0..7 {
            let mut step = [0.0; 7];
            step[k] = h;
            let mut plus = vec![0.0; 40];
            problem.evaluate(&problem.retract(&state, &step), &mut plus, None);
            step[k] = -h;
            let mut minus = vec![0.0; 40];
            problem.evaluate(&problem.retract(&state, &step), &mut minus, None);
            for i in 0..40 {
                let numeric = (plus[i] - minus[i]) / (2.0 * h);
                let analytic = jacobian[i * 7 + k];
                assert!(
                    (numeric - analytic).abs() <= 1e-5 * (1.0 + analytic.abs()),
                    "parameter {k}, pair {i}: numeric {numeric}, analytic {analytic}"
                );
            }
        }
    }

    #[test]
    fn pca_plane_of_a_tilted_grid_has_its_normal_and_no_variation() {
        // Points on z = 0.5·x (normal ∝ (−0.5, 0, 1)), a 4 × 4 grid.
        let cloud: Vec<[f32; 3]> = (0..16).map(|i| [(i % 4) as f32, (i / 4) as f32, 0.5 * (i % 4) as f32]).collect();
        let plane = plane_of(&cloud, 0..16).unwrap();
        let expected = Vector3::new(-0.5, 0.0, 1.0).normalize();
        assert!((plane.normal.dot(&expected).abs() - 1.0).abs() < 1e-9);
        assert!(plane.variation < 1e-12 && plane.spread > 0.1);
        // Collinear points: no plane spread.
        let line: Vec<[f32; 3]> = (0..5).map(|i| [i as f32, 0.0, 0.0]).collect();
        assert!(plane_of(&line, 0..5).is_none_or(|p| p.spread < 1e-9));
    }
}
