//! Mount calibration from the consistency of several scans of any static scene (the
//! 3D-modelling system's method): the six constants of `flange_from_sensor` that make scans
//! taken from different directions agree, measured as point-to-plane distances between them,
//! with the clock offset held fixed. The engine and its equations are [`crate::consistency`]'s.

use swath_geom::Iso3;

use crate::consistency::{nanos_to_ms, solve_consistency, ConsistencyOptions, ConsistencyStats};
use crate::error::Result;
use crate::plausibility::FitVerdict;
use crate::sweep::SweepData;
use crate::uncertainty::ParameterSigma;

/// The mount found from scene consistency, with the before / after agreement.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SceneConsistencyCalibration {
    /// The mount, serialised as nested 4×4 rows (mm).
    #[serde(serialize_with = "crate::report::serialize_rows")]
    pub flange_from_sensor: Iso3,
    /// Agreement at the initial mount (Δabs, Δrms), mm.
    pub before: ConsistencyStats,
    /// Agreement at the result, mm.
    pub after: ConsistencyStats,
    /// σ per mount parameter (tx, ty, tz mm; rx, ry, rz deg): Jacobian and delete-a-block jackknife.
    pub sigma: Vec<ParameterSigma>,
    /// Outer iterations (pair updates) run.
    pub iterations: usize,
    /// True when the step tolerance ended the run.
    pub converged: bool,
    /// Whether the fit is plausible (see [`crate::plausibility`]).
    pub verdict: FitVerdict,
    /// Findings in plain language.
    pub notes: Vec<String>,
}

/// Finds the six mount constants that make the sweeps agree (point-to-plane), with the clock
/// offset held at `time_offset_nanos` (the profile stamped t takes the pose at t + δ).
///
/// Needs sweeps from different directions / orientations; `initial_flange_from_sensor` within
/// a few mm / degrees. Errors: fewer than 2 sweeps, bad streams, too few points or pairs.
pub fn calibrate_scene_consistency(
    sweeps: &[SweepData],
    initial_flange_from_sensor: &Iso3,
    time_offset_nanos: i64,
    options: &ConsistencyOptions,
) -> Result<SceneConsistencyCalibration> {
    let out = solve_consistency(sweeps, initial_flange_from_sensor, nanos_to_ms(time_offset_nanos), false, options)?;
    let mut notes = out.notes;
    notes.insert(
        0,
        format!(
            "Scan-to-scan agreement: Δabs {:.4} → {:.4} mm, Δrms {:.4} → {:.4} mm ({} → {} pairs, gate {:.1} mm).",
            out.before.mean_abs_mm,
            out.after.mean_abs_mm,
            out.before.rms_mm,
            out.after.rms_mm,
            out.before.pairs,
            out.after.pairs,
            options.stats_gate_mm
        ),
    );
    Ok(SceneConsistencyCalibration {
        flange_from_sensor: out.flange_from_sensor,
        before: out.before,
        after: out.after,
        sigma: out.sigma,
        iterations: out.iterations,
        converged: out.converged,
        verdict: out.verdict,
        notes,
    })
}
