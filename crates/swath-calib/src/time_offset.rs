//! Time offset δ between the profiler clock and the robot's pose stream, estimated jointly
//! with the mount `flange_from_sensor`, from sweeps of any static scene with planar faces in
//! opposite directions. The model, the engine and its equations are [`crate::consistency`]'s.

use swath_geom::Iso3;

use crate::consistency::{nanos_to_ms, solve_consistency, ConsistencyOptions, ConsistencyStats, EngineOutcome};
use crate::error::Result;
use crate::sweep::SweepData;
use crate::uncertainty::ParameterSigma;

/// Settings of [`calibrate_time_and_mount`] (default: δ starts at 0).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct TimeMountOptions {
    /// Start value of δ, ns.
    pub initial_time_offset_nanos: i64,
    /// Correspondences, gates, solver (shared with [`crate::scene_consistency`]).
    pub consistency: ConsistencyOptions,
}

/// The mount and the clock offset found from sweep-to-sweep consistency.
#[derive(Debug, Clone, serde::Serialize)]
pub struct TimeMountCalibration {
    /// The mount, serialised as nested 4×4 rows (mm).
    #[serde(serialize_with = "crate::report::serialize_rows")]
    pub flange_from_sensor: Iso3,
    /// δ, ns: the profile stamped t takes the pose stamped t + δ.
    pub time_offset_nanos: i64,
    /// σ per parameter (tx, ty, tz mm; rx, ry, rz deg; dt ns): `jacobian_sigma` from the
    /// weighted final system, `jackknife_sigma` from the delete-a-block jackknife (step (6)).
    pub sigma: Vec<ParameterSigma>,
    /// RMS point-to-plane distance between the sweeps after calibration, mm (= `after.rms_mm`).
    pub rms_mm: f64,
    /// Consistency at the initial guess, mm.
    pub before: ConsistencyStats,
    /// Consistency at the result, mm.
    pub after: ConsistencyStats,
    /// Outer iterations (correspondence updates) run.
    pub iterations: usize,
    /// True when the step tolerance (not the iteration limit) ended the run.
    pub converged: bool,
    /// Whether the fit is plausible (see [`crate::plausibility`]).
    pub verdict: crate::plausibility::FitVerdict,
    /// Findings in plain language.
    pub notes: Vec<String>,
}

/// Estimates `flange_from_sensor` and the clock offset δ from two or more sweeps of a static
/// scene with planar faces (see the module doc for the formulation).
///
/// Needs sweeps in opposite directions at ≥ ~100 mm/s (δ) and with different orientations
/// (mount); `initial_flange_from_sensor` within a few mm / degrees.
///
/// Errors: fewer than 2 sweeps, bad pose streams, too few valid points or correspondences,
/// bad options.
pub fn calibrate_time_and_mount(
    sweeps: &[SweepData],
    initial_flange_from_sensor: &Iso3,
    options: &TimeMountOptions,
) -> Result<TimeMountCalibration> {
    let out: EngineOutcome =
        solve_consistency(sweeps, initial_flange_from_sensor, nanos_to_ms(options.initial_time_offset_nanos), true, &options.consistency)?;
    let mut notes = out.notes;
    notes.insert(
        0,
        format!(
            "Clock offset δ = {:+.3} ms (the profile stamped t takes the pose stamped t + δ); sweep-to-sweep RMS {:.4} mm → {:.4} mm.",
            out.time_offset_ms, out.before.rms_mm, out.after.rms_mm
        ),
    );
    Ok(TimeMountCalibration {
        flange_from_sensor: out.flange_from_sensor,
        time_offset_nanos: (out.time_offset_ms * 1e6).round() as i64,
        sigma: out.sigma,
        rms_mm: out.after.rms_mm,
        before: out.before,
        after: out.after,
        iterations: out.iterations,
        converged: out.converged,
        verdict: out.verdict,
        notes,
    })
}
