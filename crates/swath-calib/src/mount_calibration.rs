//! What every target calibration (sphere, plane) reports about the mount: one type, with a
//! target-specific part beside it in [`crate::SphereCalibration`] / [`crate::PlaneCalibration`].

use swath_geom::Iso3;

use crate::observability::Observability;
use crate::plausibility::{target_fit_causes, FitFigures, FitVerdict, PlausibilityLimits};
use crate::report::{outlier_indices, residual_stats, serialize_rows, PoseResidual};
use crate::uncertainty::Uncertainty;
use swath_solve::lm::Loss;

/// The calibrated mount and everything known about its quality.
#[derive(Debug, Clone, serde::Serialize)]
pub struct MountCalibration {
    /// The mount, serialised as nested 4×4 rows (mm).
    #[serde(serialize_with = "serialize_rows")]
    pub flange_from_sensor: Iso3,
    /// RMS distance of ALL valid points mapped through the mount to ONE target (sphere or
    /// plane) fitted to them by plain least squares, mm.
    pub rms_mm: f64,
    /// Valid points used.
    pub points: usize,
    /// Residuals per pose (`circle_rms_mm`: the profile's own circle or line fit).
    pub per_pose: Vec<PoseResidual>,
    /// Poses flagged as disagreeing with the rest.
    pub outlier_poses: Vec<usize>,
    /// Jacobian and jackknife σ, the reported σ, leave-one-out shifts, point budget.
    pub uncertainty: Uncertainty,
    /// Which mount directions this pose set determines.
    pub observability: Observability,
    /// Solver iterations of the full-data fit.
    pub iterations: usize,
    /// True when the solver met a tolerance.
    pub converged: bool,
    /// The robust loss actually used (with its scale in mm).
    pub loss: Loss,
    /// Whether the fit is plausible (see [`crate::plausibility`]).
    pub verdict: FitVerdict,
    /// Plain-language findings: what limits the fit (or why it is implausible), outliers,
    /// degeneracy.
    pub notes: Vec<String>,
}

/// The solver's side of a target fit, before the report is assembled.
pub(crate) struct SolvedMount {
    pub flange_from_sensor: Iso3,
    pub iterations: usize,
    pub converged: bool,
    pub loss: Loss,
}

/// The target the profiles were fitted to: its per-profile fit ("circle", "line") and whether
/// a radius was given (a likely cause when the fit fails).
pub(crate) struct TargetKind {
    pub fit_kind: &'static str,
    pub radius_given: bool,
}

impl MountCalibration {
    /// Assembles the report from the solved mount, the signed residuals of every point (one
    /// plain target fit), the per-pose table (outliers flagged) and the uncertainty.
    pub(crate) fn assemble(
        solved: SolvedMount,
        residuals: &[f64],
        per_pose: Vec<PoseResidual>,
        (uncertainty, observability): (Uncertainty, Observability),
        target: TargetKind,
        limits: &PlausibilityLimits,
    ) -> Self {
        let rms_mm = residual_stats(residuals).0;
        let own_fit_mm = uncertainty.budget.sensor_mm;
        let loo = uncertainty.leave_one_out.as_ref();
        let figures = FitFigures {
            rms_mm,
            measured_sensor_mm: Some(own_fit_mm),
            jackknife_translation_mm: loo.map(|l| l.max_translation_mm),
            jackknife_rotation_deg: loo.map(|l| l.max_rotation_deg),
        };
        let verdict = FitVerdict::judge(&figures, limits, target_fit_causes(own_fit_mm, limits, target.radius_given));
        let mut notes = crate::notes::calibration_notes(rms_mm, &per_pose, &uncertainty, &observability, solved.converged, target.fit_kind);
        if !verdict.plausible {
            // The first note attributes the residual to the robot or the sensor: wrong for an
            // implausible fit, so the verdict replaces it.
            notes[0] = verdict.message();
        }
        Self {
            flange_from_sensor: solved.flange_from_sensor,
            rms_mm,
            points: residuals.len(),
            outlier_poses: outlier_indices(&per_pose),
            per_pose,
            uncertainty,
            observability,
            iterations: solved.iterations,
            converged: solved.converged,
            loss: solved.loss,
            verdict,
            notes,
        }
    }
}
