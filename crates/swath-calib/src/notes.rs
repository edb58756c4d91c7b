//! Plain-language findings attached to a calibration result.

use crate::observability::Observability;
use crate::report::PoseResidual;
use crate::uncertainty::Uncertainty;

/// Notes on what limits the calibration: robot pose error vs sensor noise, disagreeing poses,
/// unobservable directions, convergence. `fit_kind` names the per-profile fit ("circle", "line").
/// Poses are counted from 1, as the profile files are numbered.
pub fn calibration_notes(
    rms_mm: f64,
    per_pose: &[PoseResidual],
    uncertainty: &Uncertainty,
    observability: &Observability,
    converged: bool,
    fit_kind: &str,
) -> Vec<String> {
    let mut notes = Vec::new();
    let sensor_mm = uncertainty.budget.sensor_mm;
    let (low, high) = per_pose.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| (l.min(p.mean_mm), h.max(p.mean_mm)));
    if rms_mm > 3.0 * sensor_mm {
        notes.push(format!(
            "Each profile's own {fit_kind} fit leaves {sensor_mm:.4} mm RMS, but the calibrated target fit leaves {rms_mm:.4} mm: \
             the sensor is not what limits this. The remaining residual is the robot's pose error (per-pose mean offsets from \
             {low:+.4} to {high:+.4} mm, see per_pose), and it also makes the mount uncertain (jackknife σ below)."
        ));
    } else {
        notes.push(format!("The calibrated target fit leaves {rms_mm:.4} mm RMS, close to the sensor noise of the per-profile {fit_kind} fits ({sensor_mm:.4} mm)."));
    }
    if let Some(loo) = &uncertainty.leave_one_out {
        notes.push(format!(
            "Leaving one pose out moves the mount by up to {:.3} mm (pose {}) and {:.3}° (pose {}).",
            loo.max_translation_mm,
            loo.max_translation_pose + 1,
            loo.max_rotation_deg,
            loo.max_rotation_pose + 1
        ));
    }
    let outliers: Vec<String> = per_pose.iter().filter(|p| p.outlier).map(|p| format!("{} ({:.4} mm)", p.index + 1, p.rms_mm)).collect();
    if !outliers.is_empty() {
        notes.push(format!("Poses disagreeing with the rest (robust z-score of the per-pose RMS): {}.", outliers.join(", ")));
    }
    for d in &observability.unobservable {
        notes.push(format!("DEGENERATE: {} is not observable from these poses; {}.", d.name, d.hint));
    }
    if !observability.unexplained.is_empty() {
        notes.push(format!("DEGENERATE: {} further unobservable combination(s) of the mount parameters.", observability.unexplained.len()));
    }
    if !converged {
        notes.push("The solver stopped at its iteration limit without meeting a tolerance.".to_string());
    }
    let b = &uncertainty.budget;
    notes.push(format!(
        "Predicted point uncertainty at {:.0} mm: ΔP = ΔM {:.3} + ΔS {:.3} + ΔC {:.3} = {:.3} mm (root-sum-square {:.3} mm).",
        b.reference_distance_mm, b.manipulator_mm, b.sensor_mm, b.calibration_mm, b.total_mm, b.root_sum_square_mm
    ));
    notes
}
