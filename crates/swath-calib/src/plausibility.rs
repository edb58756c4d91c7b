//! Is a fit believable? The verdict every calibration carries.
//!
//! A fit is failed when
//! * its RMS exceeds `max(rms_floor_mm, noise_factor × explained)`, where `explained` is the
//!   residual the sensor and robot noise explain, `sqrt(sensor² + robot²)` (the sensor noise
//!   measured by the method's own per-profile fits where it has them, else the nominal one of
//!   the limits), or
//! * its leave-one-out jackknife moves the mount (or the TCP) by more than
//!   `max_jackknife_translation_mm` or `max_jackknife_rotation_deg`.
//!
//! A failed verdict names the checks that failed with their figures and the likely causes,
//! most likely first.

use std::fmt::Write;

/// The limits of [`FitVerdict::judge`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PlausibilityLimits {
    /// The RMS limit never drops below this, mm.
    pub rms_floor_mm: f64,
    /// The RMS limit is this many times the residual the noise explains.
    pub noise_factor: f64,
    /// Largest mount translation a left-out pose (or block, or pass) may cause, mm.
    pub max_jackknife_translation_mm: f64,
    /// Largest mount rotation a left-out pose (or block) may cause, degrees.
    pub max_jackknife_rotation_deg: f64,
    /// Robot pose error per pose (position), mm: part of the explained residual.
    pub robot_pose_noise_mm: f64,
    /// Sensor noise assumed by methods that do not measure their own (scene, time, TCP), mm.
    pub nominal_sensor_noise_mm: f64,
}

impl Default for PlausibilityLimits {
    fn default() -> Self {
        Self {
            rms_floor_mm: 1.0,
            noise_factor: 10.0,
            max_jackknife_translation_mm: 5.0,
            max_jackknife_rotation_deg: 2.0,
            robot_pose_noise_mm: 0.05,
            nominal_sensor_noise_mm: 0.05,
        }
    }
}

/// One check of the verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum FitCheck {
    /// The RMS residual against its limit.
    Rms,
    /// The largest jackknife translation of the mount against its limit.
    JackknifeTranslation,
    /// The largest jackknife rotation of the mount against its limit.
    JackknifeRotation,
}

/// A check that failed, with its figure and limit.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FailedCheck {
    /// Which check.
    pub check: FitCheck,
    /// The measured figure (mm or degrees, see `unit`).
    pub value: f64,
    /// The limit it exceeded (same unit).
    pub limit: f64,
    /// `"mm"` or `"deg"`.
    pub unit: &'static str,
}

/// What most likely made a fit implausible.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum LikelyCause {
    /// The robot poses were read in the wrong convention (`--pose-format`).
    PoseConvention,
    /// The data are not of the target the method assumes (e.g. a sphere fitted as a plane).
    TargetType,
    /// The given sphere radius is not the sphere's.
    Radius,
    /// The starting mount (or clock offset) is too far from the truth for the method.
    InitialGuess,
}

impl LikelyCause {
    /// The cause in plain language, with what to check.
    pub fn describe(self) -> &'static str {
        match self {
            Self::PoseConvention => "wrong pose convention (check --pose-format against the robot's)",
            Self::TargetType => "wrong target type (the profiles do not have the target's shape)",
            Self::Radius => "wrong radius (check --radius against the sphere's)",
            Self::InitialGuess => "a starting mount or clock offset too far from the truth (check --time-offset-ms and the cell's mount)",
        }
    }
}

/// The figures a verdict is judged on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitFigures {
    /// RMS residual of the fit, mm.
    pub rms_mm: f64,
    /// Sensor noise measured by the method's own per-profile fits, mm (`None`: use the nominal).
    pub measured_sensor_mm: Option<f64>,
    /// Largest jackknife translation of the mount (or TCP), mm, when the jackknife ran.
    pub jackknife_translation_mm: Option<f64>,
    /// Largest jackknife rotation of the mount, degrees, when the jackknife ran and it applies.
    pub jackknife_rotation_deg: Option<f64>,
}

/// Whether a fit is plausible, and if not, why.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FitVerdict {
    /// True when every check passed.
    pub plausible: bool,
    /// The fit's RMS, mm.
    pub rms_mm: f64,
    /// The residual the sensor and robot noise explain, mm.
    pub explained_mm: f64,
    /// The RMS limit `max(floor, factor × explained)`, mm.
    pub rms_limit_mm: f64,
    /// Largest jackknife translation, mm (`None`: the jackknife did not run).
    pub jackknife_translation_mm: Option<f64>,
    /// Largest jackknife rotation, degrees (`None`: not run or not applicable).
    pub jackknife_rotation_deg: Option<f64>,
    /// The checks that failed.
    pub failed: Vec<FailedCheck>,
    /// Likely causes, most likely first (empty when plausible).
    pub likely_causes: Vec<LikelyCause>,
}

impl FitVerdict {
    /// Judges `figures` against `limits`; `causes` (most likely first) are kept when it fails.
    pub fn judge(figures: &FitFigures, limits: &PlausibilityLimits, causes: Vec<LikelyCause>) -> Self {
        let sensor = figures.measured_sensor_mm.unwrap_or(limits.nominal_sensor_noise_mm);
        let explained_mm = sensor.hypot(limits.robot_pose_noise_mm);
        let rms_limit_mm = limits.rms_floor_mm.max(limits.noise_factor * explained_mm);
        let candidates = [
            (FitCheck::Rms, Some(figures.rms_mm), rms_limit_mm, "mm"),
            (FitCheck::JackknifeTranslation, figures.jackknife_translation_mm, limits.max_jackknife_translation_mm, "mm"),
            (FitCheck::JackknifeRotation, figures.jackknife_rotation_deg, limits.max_jackknife_rotation_deg, "deg"),
        ];
        // A NaN figure fails its check: it cannot be shown to be within the limit.
        let failed: Vec<FailedCheck> = candidates
            .iter()
            .filter_map(|&(check, value, limit, unit)| {
                value.filter(|v| v.is_nan() || *v > limit).map(|value| FailedCheck { check, value, limit, unit })
            })
            .collect();
        let plausible = failed.is_empty();
        Self {
            plausible,
            rms_mm: figures.rms_mm,
            explained_mm,
            rms_limit_mm,
            jackknife_translation_mm: figures.jackknife_translation_mm,
            jackknife_rotation_deg: figures.jackknife_rotation_deg,
            failed,
            likely_causes: if plausible { Vec::new() } else { causes },
        }
    }

    /// One paragraph: which checks failed, their figures and the likely causes (empty when
    /// plausible).
    pub fn message(&self) -> String {
        if self.plausible {
            return String::new();
        }
        let mut s = String::from("implausible fit:");
        for f in &self.failed {
            let _ = match f.check {
                FitCheck::Rms => write!(
                    s,
                    " RMS {:.4} mm exceeds the limit {:.3} mm (the larger of 1 mm and 10 × the {:.4} mm that sensor and robot noise explain);",
                    f.value, f.limit, self.explained_mm
                ),
                FitCheck::JackknifeTranslation => {
                    write!(s, " leaving one out moves the mount by {:.3} mm, more than {:.1} mm;", f.value, f.limit)
                }
                FitCheck::JackknifeRotation => {
                    write!(s, " leaving one out turns the mount by {:.3}°, more than {:.1}°;", f.value, f.limit)
                }
            };
        }
        let causes: Vec<&str> = self.likely_causes.iter().map(|c| c.describe()).collect();
        if !causes.is_empty() {
            let _ = write!(s, " likely cause: {}.", causes.join(", or "));
        }
        s
    }
}

/// Likely causes of a failed target fit (sphere or plane), most likely first: profiles that do
/// not fit their own shape (own-fit RMS above `5 ×` the nominal sensor noise, at least 0.2 mm)
/// point at the target type; else the pose convention, then the radius when one was given.
pub fn target_fit_causes(own_fit_mm: f64, limits: &PlausibilityLimits, radius_given: bool) -> Vec<LikelyCause> {
    let shape_limit = (5.0 * limits.nominal_sensor_noise_mm).max(0.2);
    let shape_wrong = own_fit_mm.is_nan() || own_fit_mm > shape_limit;
    let mut causes = if shape_wrong {
        vec![LikelyCause::TargetType, LikelyCause::PoseConvention]
    } else {
        vec![LikelyCause::PoseConvention, LikelyCause::TargetType]
    };
    if radius_given {
        causes.insert(1, LikelyCause::Radius);
    }
    causes
}

#[cfg(test)]
mod tests {
    use super::*;

    fn figures(rms_mm: f64, sensor: f64, jk: Option<(f64, f64)>) -> FitFigures {
        FitFigures {
            rms_mm,
            measured_sensor_mm: Some(sensor),
            jackknife_translation_mm: jk.map(|j| j.0),
            jackknife_rotation_deg: jk.map(|j| j.1),
        }
    }

    #[test]
    fn the_rms_limit_is_the_larger_of_the_floor_and_ten_times_the_explained_noise() {
        let limits = PlausibilityLimits::default();
        // sqrt(0.03² + 0.04²) = 0.05 → 10 × 0.05 = 0.5 < 1 mm: the floor holds.
        let limits = PlausibilityLimits { robot_pose_noise_mm: 0.04, ..limits };
        let v = FitVerdict::judge(&figures(0.99, 0.03, None), &limits, vec![LikelyCause::PoseConvention]);
        assert!(v.plausible && (v.explained_mm - 0.05).abs() < 1e-12 && v.rms_limit_mm == 1.0, "{v:?}");
        assert!(v.likely_causes.is_empty() && v.message().is_empty());
        // sqrt(0.3² + 0.4²) = 0.5 → the limit is 5 mm.
        let noisy = PlausibilityLimits { robot_pose_noise_mm: 0.4, ..limits };
        let v = FitVerdict::judge(&figures(5.01, 0.3, None), &noisy, vec![LikelyCause::Radius]);
        assert!(!v.plausible && (v.rms_limit_mm - 5.0).abs() < 1e-12, "{v:?}");
        assert_eq!(v.failed.len(), 1);
        assert_eq!(v.failed[0].check, FitCheck::Rms);
        assert!(
            v.message().contains("RMS 5.0100 mm exceeds the limit 5.000 mm") && v.message().contains("wrong radius"),
            "{}",
            v.message()
        );
    }

    #[test]
    fn jackknife_shifts_past_five_mm_or_two_degrees_fail_each_on_its_own() {
        let limits = PlausibilityLimits::default();
        let judge = |t, r| FitVerdict::judge(&figures(0.1, 0.02, Some((t, r))), &limits, vec![LikelyCause::TargetType]);
        assert!(judge(5.0, 2.0).plausible);
        let v = judge(5.01, 0.1);
        assert_eq!(v.failed.iter().map(|f| f.check).collect::<Vec<_>>(), vec![FitCheck::JackknifeTranslation]);
        let v = judge(0.1, 2.01);
        assert_eq!(v.failed.iter().map(|f| f.check).collect::<Vec<_>>(), vec![FitCheck::JackknifeRotation]);
        assert!(v.message().contains("turns the mount by 2.010°") && v.message().contains("wrong target type"), "{}", v.message());
        // A NaN figure is not within its limit.
        assert!(!judge(f64::NAN, 0.1).plausible);
    }

    #[test]
    fn profiles_off_their_own_shape_blame_the_target_type_first() {
        let limits = PlausibilityLimits::default();
        assert_eq!(target_fit_causes(2.0, &limits, false), vec![LikelyCause::TargetType, LikelyCause::PoseConvention]);
        assert_eq!(target_fit_causes(0.02, &limits, true), vec![LikelyCause::PoseConvention, LikelyCause::Radius, LikelyCause::TargetType]);
    }
}
