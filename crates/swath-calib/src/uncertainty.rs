//! Honest uncertainty of a calibration: Jacobian σ, leave-one-pose-out jackknife σ, and the
//! predicted point uncertainty budget.
//!
//! * Jacobian σ: `Σ = (JᵀJ)⁻¹ · s²`, `s² = Σ rᵢ² / (m − n)` (Hartley & Zisserman, "Multiple
//!   view geometry", §5.2). It treats every point as an independent measurement, so when the
//!   error is per pose (robot pose error) rather than per point it is far too optimistic.
//! * Jackknife σ over poses (Efron & Tibshirani, "An introduction to the bootstrap", §11.2):
//!   re-fit with pose `i` left out, `θᵢ`; `σ² = (n−1)/n · Σ (θᵢ − θ̄)²`. It sees the pose error.
//! * Budget at a reference distance `d` along the sensor Z: `ΔP = ΔM + ΔS + ΔC` with
//!   M the robot (manipulator) pose error, S the sensor noise, C the calibration error
//!   propagated to the point `(0, 0, d)` in the sensor frame.
//!
//! Translations are reported in mm (flange frame), rotations in degrees (about flange axes),
//! following the mount parametrisation of `mount`.

use nalgebra::{DMatrix, Matrix3, Matrix3x6, Matrix6};
use swath_geom::{Iso3, Vector3};

use crate::mount::mount_difference;

/// σ of one parameter.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ParameterSigma {
    /// Parameter name (`tx`, `ty`, `tz`, `rx`, `ry`, `rz`, `center_x`, …).
    pub name: String,
    /// Unit of the σ values (`mm` or `deg`).
    pub unit: &'static str,
    /// σ from the Jacobian, `sqrt(diag((JᵀJ)⁻¹ s²))`.
    pub jacobian_sigma: f64,
    /// σ from the leave-one-pose-out jackknife, when computed (mount parameters only).
    pub jackknife_sigma: Option<f64>,
    /// The σ this calibration reports (CLI, files, coverage): the larger of the two above —
    /// the Jacobian alone misses per-pose errors, the jackknife alone can be short of a
    /// well-determined parameter's noise floor.
    pub sigma: f64,
}

impl ParameterSigma {
    /// A parameter's σ with the reported `sigma` = max(Jacobian, jackknife) (NaN Jacobian σ:
    /// the jackknife's; neither: NaN).
    pub fn new(name: &str, unit: &'static str, jacobian_sigma: f64, jackknife_sigma: Option<f64>) -> Self {
        let sigma = reported_sigma(jacobian_sigma, jackknife_sigma);
        Self { name: name.to_string(), unit, jacobian_sigma, jackknife_sigma, sigma }
    }
}

/// max(Jacobian σ, jackknife σ), ignoring a missing or NaN one (NaN when both are).
pub fn reported_sigma(jacobian_sigma: f64, jackknife_sigma: Option<f64>) -> f64 {
    match jackknife_sigma.filter(|s| !s.is_nan()) {
        Some(j) if jacobian_sigma.is_nan() => j,
        Some(j) => jacobian_sigma.max(j),
        None => jacobian_sigma,
    }
}

/// How far the mount moves when a single pose is left out.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LeaveOneOut {
    /// Largest translation of the mount, mm.
    pub max_translation_mm: f64,
    /// The pose whose removal gives it.
    pub max_translation_pose: usize,
    /// Largest rotation of the mount, degrees.
    pub max_rotation_deg: f64,
    /// The pose whose removal gives it.
    pub max_rotation_pose: usize,
    /// Mount change `(tx, ty, tz mm, rx, ry, rz deg)` for each left-out pose.
    pub shifts: Vec<[f64; 6]>,
}

/// Predicted uncertainty of a measured point at the reference distance, mm.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PointBudget {
    /// Reference distance along the sensor Z, mm.
    pub reference_distance_mm: f64,
    /// ΔM: robot pose error, from the residual not explained by sensor noise, mm.
    pub manipulator_mm: f64,
    /// ΔS: sensor noise, RMS of the per-profile circle/line fits, mm.
    pub sensor_mm: f64,
    /// ΔC: calibration σ at the reference point (jackknife when available, else Jacobian), mm.
    pub calibration_mm: f64,
    /// ΔC from the Jacobian covariance alone, mm (for comparison).
    pub calibration_jacobian_mm: f64,
    /// ΔC (same covariance as `calibration_mm`) at the centroid of the measured samples instead
    /// of the reference point, mm: the lever arm of the rotation σ is what separates the two.
    pub calibration_at_data_mm: f64,
    /// ΔP = ΔM + ΔS + ΔC, mm (linear sum: a conservative bound).
    pub total_mm: f64,
    /// Root of the sum of squares of the three, mm (if they are independent).
    pub root_sum_square_mm: f64,
}

/// The uncertainty section of a calibration result.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Uncertainty {
    /// σ per parameter.
    pub parameters: Vec<ParameterSigma>,
    /// Leave-one-pose-out displacement, when the jackknife ran.
    pub leave_one_out: Option<LeaveOneOut>,
    /// Predicted point uncertainty.
    pub budget: PointBudget,
}

pub use swath_solve::covariance::jacobian_covariance;

/// Jackknife covariance `(n−1)/n · Σ (θᵢ − θ̄)(θᵢ − θ̄)ᵀ` of the leave-one-out mounts, in step
/// units (mm, rad), relative to `full` (zero with fewer than two).
pub fn jackknife_covariance(full: &Iso3, left_out: &[Iso3]) -> Matrix6<f64> {
    let thetas: Vec<nalgebra::DVector<f64>> =
        left_out.iter().map(|m| nalgebra::DVector::from_column_slice(&mount_difference(m, full))).collect();
    swath_solve::covariance::jackknife_covariance(&thetas).map_or_else(Matrix6::zeros, |c| Matrix6::from_fn(|r, k| c[(r, k)]))
}

/// Largest mount shifts when one pose is left out (mm, degrees), with every shift listed.
pub fn leave_one_out(full: &Iso3, left_out: &[Iso3]) -> LeaveOneOut {
    let mut out =
        LeaveOneOut { max_translation_mm: 0.0, max_translation_pose: 0, max_rotation_deg: 0.0, max_rotation_pose: 0, shifts: Vec::new() };
    for (i, m) in left_out.iter().enumerate() {
        let d = mount_difference(m, full);
        let dt = Vector3::new(d[0], d[1], d[2]).norm();
        let dr = Vector3::new(d[3], d[4], d[5]).norm().to_degrees();
        if dt > out.max_translation_mm {
            (out.max_translation_mm, out.max_translation_pose) = (dt, i);
        }
        if dr > out.max_rotation_deg {
            (out.max_rotation_deg, out.max_rotation_pose) = (dr, i);
        }
        out.shifts.push([d[0], d[1], d[2], d[3].to_degrees(), d[4].to_degrees(), d[5].to_degrees()]);
    }
    out
}

/// 1σ radius (sqrt of the trace) of the sensor-frame point `point_in_sensor` (mm), mapped into
/// the flange, under the mount covariance `cov` (6×6, step units mm / rad).
pub fn point_sigma_mm(cov: &Matrix6<f64>, flange_from_sensor: &Iso3, point_in_sensor: &Vector3) -> f64 {
    let q = flange_from_sensor.rotation * point_in_sensor;
    // ∂p/∂δt = I, ∂p/∂δφ = −[q]×.
    let mut j = Matrix3x6::<f64>::zeros();
    j.fixed_view_mut::<3, 3>(0, 0).copy_from(&Matrix3::identity());
    j.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-q.cross_matrix()));
    (j * cov * j.transpose()).trace().max(0.0).sqrt()
}

/// The 6×6 mount block of a full covariance.
pub fn mount_block(cov: &DMatrix<f64>) -> Matrix6<f64> {
    Matrix6::from_fn(|r, c| cov[(r, c)])
}

/// σ per parameter: mount first (rotations converted to degrees), then the target's.
pub fn parameter_sigmas(names: &[&str], jacobian_cov: Option<&DMatrix<f64>>, jackknife_cov: Option<&Matrix6<f64>>) -> Vec<ParameterSigma> {
    names
        .iter()
        .enumerate()
        .map(|(k, name)| {
            let is_rotation = (3..6).contains(&k);
            let convert = |v: f64| {
                if is_rotation {
                    v.max(0.0).sqrt().to_degrees()
                } else {
                    v.max(0.0).sqrt()
                }
            };
            ParameterSigma::new(
                name,
                if is_rotation { "deg" } else { "mm" },
                jacobian_cov.map_or(f64::NAN, |c| convert(c[(k, k)])),
                jackknife_cov.filter(|_| k < 6).map(|c| convert(c[(k, k)])),
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jackknife_of_symmetric_shifts_matches_the_formula() {
        // Four leave-one-out mounts shifted ±a along x: θ̄ = 0, Σ(θ−θ̄)² = 4a², σ² = 3/4·4a² = 3a².
        let full = Iso3::identity();
        let a = 0.2;
        let outs: Vec<Iso3> = [a, -a, a, -a].iter().map(|&x| Iso3::translation(x, 0.0, 0.0)).collect();
        let cov = jackknife_covariance(&full, &outs);
        assert!((cov[(0, 0)] - 3.0 * a * a).abs() < 1e-15);
        assert!(cov[(1, 1)].abs() < 1e-30);
        let loo = leave_one_out(&full, &outs);
        assert!((loo.max_translation_mm - a).abs() < 1e-15);
    }

    #[test]
    fn rotation_sigma_grows_with_distance_like_an_arc() {
        // σ(rx) = 1 mrad only: a point 380 mm along Z moves 0.38 mm (perpendicular to X).
        let mut cov = Matrix6::zeros();
        cov[(3, 3)] = 1e-6;
        let s = point_sigma_mm(&cov, &Iso3::identity(), &Vector3::new(0.0, 0.0, 380.0));
        assert!((s - 0.38).abs() < 1e-12);
    }

    #[test]
    fn the_reported_sigma_is_the_larger_one_and_survives_a_missing_one() {
        assert_eq!(ParameterSigma::new("tx", "mm", 0.01, Some(0.2)).sigma, 0.2);
        assert_eq!(ParameterSigma::new("tx", "mm", 0.3, Some(0.2)).sigma, 0.3);
        assert_eq!(ParameterSigma::new("cx", "mm", 0.3, None).sigma, 0.3);
        assert_eq!(ParameterSigma::new("tx", "mm", f64::NAN, Some(0.2)).sigma, 0.2);
        assert!(ParameterSigma::new("tx", "mm", f64::NAN, None).sigma.is_nan());
    }
}
