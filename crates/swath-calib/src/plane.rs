//! Mount calibration from profiles of a flat plate of unknown position, with degeneracy
//! detection.
//!
//! Each profile of a plane is a straight line in the laser plane. With the plane
//! `n·(p − p₀) = d` (unit normal `n` in base, anchor `p₀` the centroid of the points mapped
//! through the nominal mount) the residual of a sample is `n·(p − p₀) − d`; the unknowns are
//! the 6 mount parameters (see [`crate::mount`]), 2 for the normal direction
//! (`n ← normalize(n + α·b₁ + β·b₂)` with `b₁, b₂` a tangent basis) and the offset `d` (mm).
//!
//! A plate constrains the mount only through how its normal looks from the flange: poses that
//! only translate (or rotate about the plate normal) leave the three mount translations and
//! the rotation about the plate normal unobservable. [`crate::observability`] finds such
//! directions from the Jacobian and names them with the poses to add.
//!
//! A start is needed: [`PlaneProblem::nominal_flange_from_sensor`] (from the drawing of the
//! bracket, or a sphere calibration); the solver refines it.

use rayon::prelude::*;
use swath_cloud::Profile;
use swath_geom::{Iso3, Vector3};

use crate::error::{Error, Result};
use crate::mount::{collect_points, retract_mount, PosedPoints, MOUNT_PARAMETER_NAMES};
use crate::mount_calibration::{MountCalibration, SolvedMount, TargetKind};
use crate::observability::{analyze, sensor_axis_candidates, Candidate, Observability};
use crate::plausibility::PlausibilityLimits;
use crate::report::{flag_outliers, residual_stats, PoseResidual};
use crate::sphere::{length_scale, point_budget, robust_loss, sample_centroid, RobustLoss};
use crate::uncertainty::{jackknife_covariance, jacobian_covariance, leave_one_out, parameter_sigmas, Uncertainty};
use swath_solve::lm::{evaluate_full, minimize, normal_equations, LeastSquares, LmOptions, Loss};
use swath_solve::plane::fit_plane;

/// Profiles of a flat plate, each with its robot pose, and a nominal mount to start from.
#[derive(Debug, Clone)]
pub struct PlaneProblem {
    /// One profile per pose, samples in the sensor X–Z plane (mm); NaN samples are skipped.
    pub profiles: Vec<Profile>,
    /// `base_from_flange` of each profile (mm).
    pub base_from_flange: Vec<Iso3>,
    /// Starting guess of the mount (mm).
    pub nominal_flange_from_sensor: Iso3,
}

/// Settings of [`calibrate_plane`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PlaneOptions {
    /// Robust loss of the final stage.
    pub loss: RobustLoss,
    /// Solver stopping rules.
    pub lm: LmOptions,
    /// Run the leave-one-pose-out jackknife.
    pub jackknife: bool,
    /// Distance along the sensor Z of the point whose uncertainty is predicted, mm.
    pub reference_distance_mm: f64,
    /// Modified z-score above which a pose is flagged.
    pub outlier_z: f64,
    /// Relative singular value below which a mount direction is unobservable.
    pub degeneracy_threshold: f64,
    /// When the fit is judged implausible.
    pub plausibility: PlausibilityLimits,
}

impl Default for PlaneOptions {
    fn default() -> Self {
        Self {
            loss: RobustLoss::Huber { k_sigma: 3.0 },
            lm: LmOptions::default(),
            jackknife: true,
            reference_distance_mm: 380.0,
            outlier_z: 3.5,
            degeneracy_threshold: 1e-4,
            plausibility: PlausibilityLimits::default(),
        }
    }
}

/// The calibrated mount with the plate it was fitted to.
#[derive(Debug, Clone, serde::Serialize)]
pub struct PlaneCalibration {
    /// The mount and its quality (`rms_mm`: point-to-plane, one plane; `circle_rms_mm` of
    /// `per_pose` is each profile's own straight-line fit).
    #[serde(flatten)]
    pub mount: MountCalibration,
    /// Unit normal of the plate in base (of the plain fit behind `rms_mm`).
    pub plane_normal_in_base: [f64; 3],
    /// Plate offset: points satisfy `n·p = offset`, mm.
    pub plane_offset_mm: f64,
}

/// Calibrates `flange_from_sensor` from profiles of a plate (see the module doc).
pub fn calibrate_plane(problem: &PlaneProblem, options: &PlaneOptions) -> Result<PlaneCalibration> {
    if !swath_geom::pose_is_finite(&problem.nominal_flange_from_sensor) {
        return Err(Error::BadNominalMount);
    }
    let data = collect_points("plane", &problem.profiles, &problem.base_from_flange, 3, 3)?;
    let line_rms: Vec<f64> = data.ranges.iter().map(|r| line_fit_rms(&data.samples[r.clone()])).collect();
    let start = initial_plane(&data, &problem.nominal_flange_from_sensor)?;
    let lsq = PlaneLsq { data: &data, anchor: start.1 };
    let plain = minimize(&lsq, start.0, Loss::Squared, &options.lm);
    let (state, iterations, converged, loss) = match robust_loss(&lsq, &plain.state, options.loss) {
        Some(loss) => {
            let robust = minimize(&lsq, plain.state, loss, &options.lm);
            (robust.state, plain.iterations + robust.iterations, robust.converged, loss)
        }
        None => (plain.state, plain.iterations, plain.converged, Loss::Squared),
    };
    let points = mapped(&data, &state.mount);
    let (normal, offset, residuals) =
        fit_plane(&points).ok_or_else(|| Error::Singular { stage: "plane metric fit", detail: "points are collinear".into() })?;
    let mut per_pose = pose_table(&data, &residuals, &line_rms);
    flag_outliers(&mut per_pose, options.outlier_z);
    let observability = plane_observability(&lsq, &state, options.degeneracy_threshold);
    let uncertainty = plane_uncertainty(&lsq, &state, loss, &residuals, &line_rms, options);
    let solved = SolvedMount { flange_from_sensor: state.mount, iterations, converged, loss };
    let target = TargetKind { fit_kind: "line", radius_given: false };
    Ok(PlaneCalibration {
        mount: MountCalibration::assemble(solved, &residuals, per_pose, (uncertainty, observability), target, &options.plausibility),
        plane_normal_in_base: normal.into(),
        plane_offset_mm: offset,
    })
}

/// Unknowns: mount, unit normal, offset along it from the anchor.
#[derive(Debug, Clone)]
struct PlaneState {
    mount: Iso3,
    normal: Vector3,
    offset: f64,
}

/// Point-to-plane residuals of all samples; parameters `δt, δφ, α, β, δd`.
struct PlaneLsq<'a> {
    data: &'a PosedPoints,
    anchor: Vector3,
}

/// Orthonormal tangent basis of a unit vector (deterministic).
fn tangent_basis(n: &Vector3) -> (Vector3, Vector3) {
    let helper = if n.x.abs() < 0.6 { Vector3::x() } else { Vector3::y() };
    let b1 = helper.cross(n).normalize();
    (b1, n.cross(&b1))
}

impl LeastSquares for PlaneLsq<'_> {
    type State = PlaneState;

    fn parameter_count(&self) -> usize {
        9
    }

    fn residual_count(&self) -> usize {
        self.data.samples.len()
    }

    fn evaluate(&self, s: &PlaneState, residuals: &mut [f64], jacobian: Option<&mut [f64]>) {
        let rotation = *s.mount.rotation.to_rotation_matrix().matrix();
        let t = s.mount.translation.vector;
        let (b1, b2) = tangent_basis(&s.normal);
        let point = |k: usize| {
            let [x, z] = self.data.samples[k];
            let pose = &self.data.poses[self.data.pose_of[k]];
            let q = rotation * Vector3::new(x, 0.0, z);
            (q, pose.rotation * (q + t) + pose.translation - self.anchor, &pose.rotation)
        };
        match jacobian {
            None => residuals.par_iter_mut().enumerate().for_each(|(k, r)| *r = s.normal.dot(&point(k).1) - s.offset),
            Some(jac) => residuals.par_iter_mut().zip(jac.par_chunks_mut(9)).enumerate().for_each(|(k, (r, row))| {
                let (q, p, rb) = point(k);
                *r = s.normal.dot(&p) - s.offset;
                let g = rb.transpose() * s.normal;
                row[..3].copy_from_slice(g.as_slice());
                row[3..6].copy_from_slice(q.cross(&g).as_slice());
                row[6] = b1.dot(&p);
                row[7] = b2.dot(&p);
                row[8] = -1.0;
            }),
        }
    }

    fn retract(&self, s: &PlaneState, d: &[f64]) -> PlaneState {
        let (b1, b2) = tangent_basis(&s.normal);
        PlaneState { mount: retract_mount(&s.mount, d), normal: (s.normal + b1 * d[6] + b2 * d[7]).normalize(), offset: s.offset + d[8] }
    }
}

/// All samples mapped into base, mm.
fn mapped(data: &PosedPoints, mount: &Iso3) -> Vec<Vector3> {
    let rotation = *mount.rotation.to_rotation_matrix().matrix();
    let t = mount.translation.vector;
    (0..data.samples.len()).into_par_iter().map(|k| data.point_in_base(k, &rotation, &t)).collect()
}

/// Start: plane through the points mapped with the nominal mount; returns the state and anchor.
fn initial_plane(data: &PosedPoints, nominal: &Iso3) -> Result<(PlaneState, Vector3)> {
    let points = mapped(data, nominal);
    let (normal, offset, _) = fit_plane(&points)
        .ok_or_else(|| Error::Singular { stage: "plane start", detail: "points mapped with the nominal mount are collinear".into() })?;
    let anchor = normal * offset;
    Ok((PlaneState { mount: *nominal, normal, offset: 0.0 }, anchor))
}

/// RMS distance of 2D samples from their total-least-squares line, mm.
fn line_fit_rms(samples: &[[f64; 2]]) -> f64 {
    let n = samples.len().max(1) as f64;
    let (mx, mz) = samples.iter().fold((0.0, 0.0), |(a, b), [x, z]| (a + x / n, b + z / n));
    let (sxx, sxz, szz) = samples.iter().fold((0.0, 0.0, 0.0), |(a, b, c), [x, z]| {
        let (dx, dz) = (x - mx, z - mz);
        (a + dx * dx, b + dx * dz, c + dz * dz)
    });
    // Smallest eigenvalue of the 2×2 scatter is the sum of squared perpendicular distances.
    let half_trace = 0.5 * (sxx + szz);
    let smallest = half_trace - (0.25 * (sxx - szz).powi(2) + sxz * sxz).sqrt();
    (smallest.max(0.0) / n).sqrt()
}

/// One row per pose.
fn pose_table(data: &PosedPoints, residuals: &[f64], line_rms: &[f64]) -> Vec<PoseResidual> {
    data.ranges
        .iter()
        .enumerate()
        .map(|(index, range)| {
            let (rms_mm, mean_mm, max_mm) = residual_stats(&residuals[range.clone()]);
            PoseResidual { index, points: range.len(), rms_mm, mean_mm, max_mm, circle_rms_mm: line_rms[index], outlier: false }
        })
        .collect()
}

/// The plate normal as seen from the flange, averaged over poses (unit).
fn normal_in_flange(data: &PosedPoints, normal: &Vector3) -> Vector3 {
    let sum = data.poses.iter().fold(Vector3::zeros(), |a, p| a + p.rotation.transpose() * normal);
    sum.try_normalize(1e-12).unwrap_or_else(Vector3::z)
}

/// Named plate directions first, then the sensor axes.
fn plane_candidates(data: &PosedPoints, state: &PlaneState) -> Vec<Candidate> {
    let n_f = normal_in_flange(data, &state.normal);
    let axes = state.mount.rotation.to_rotation_matrix().into_inner();
    let sensor_x = axes.column(0).into_owned();
    let in_plane_1 = (sensor_x - n_f * n_f.dot(&sensor_x)).try_normalize(1e-9).unwrap_or_else(|| tangent_basis(&n_f).0);
    let in_plane_2 = n_f.cross(&in_plane_1);
    let tilt = "tilt the sensor relative to the plate: add poses with the flange rotated by ≥ 15° about two different axes parallel to the plate, so the plate normal seen from the flange changes";
    let t = |v: Vector3| [v.x, v.y, v.z, 0.0, 0.0, 0.0];
    let mut out = vec![
        Candidate { name: "translation along the plate normal".into(), hint: tilt.into(), step: t(n_f) },
        Candidate { name: "translation along the plate (along the laser line)".into(), hint: tilt.into(), step: t(in_plane_1) },
        Candidate { name: "translation along the plate (across the laser line)".into(), hint: tilt.into(), step: t(in_plane_2) },
        Candidate {
            name: "rotation about the plate normal".into(),
            hint: "add poses tilted by ≥ 15° about an axis parallel to the plate (rotations about the plate normal itself do not help)"
                .into(),
            step: [0.0, 0.0, 0.0, n_f.x, n_f.y, n_f.z],
        },
    ];
    let columns = [0, 1, 2].map(|k| [axes[(0, k)], axes[(1, k)], axes[(2, k)]]);
    let names = ["X", "Y", "Z"];
    out.extend(sensor_axis_candidates(columns, |translation, k| {
        if translation {
            tilt.to_string()
        } else {
            format!("add poses tilted by ≥ 15° about an axis other than the sensor {} and the plate normal", names[k])
        }
    }));
    out
}

/// Observability of the mount with the plate marginalised.
fn plane_observability(lsq: &PlaneLsq, state: &PlaneState, threshold: f64) -> Observability {
    let (r, j) = evaluate_full(lsq, state);
    let (h, _) = normal_equations(&r, &j, 9, Loss::Squared);
    analyze(&h, length_scale(lsq.data), threshold, &plane_candidates(lsq.data, state))
}

/// Jacobian σ, jackknife over poses, point budget.
fn plane_uncertainty(
    lsq: &PlaneLsq,
    state: &PlaneState,
    loss: Loss,
    residuals: &[f64],
    line_rms: &[f64],
    options: &PlaneOptions,
) -> Uncertainty {
    let (r, j) = evaluate_full(lsq, state);
    let jac_cov = jacobian_covariance(&r, &j, 9);
    let data = lsq.data;
    let left_out: Option<Vec<Iso3>> = (options.jackknife && data.pose_count() >= 4).then(|| {
        (0..data.pose_count())
            .into_par_iter()
            .map(|i| {
                let subset = data.without_pose(i);
                let sub = PlaneLsq { data: &subset, anchor: lsq.anchor };
                minimize(&sub, state.clone(), loss, &options.lm).state.mount
            })
            .collect()
    });
    let jk_cov = left_out.as_ref().map(|l| jackknife_covariance(&state.mount, l));
    let mut names: Vec<&str> = MOUNT_PARAMETER_NAMES.to_vec();
    names.extend(["normal_a", "normal_b", "offset"]);
    let counts: Vec<usize> = data.ranges.iter().map(|r| r.len()).collect();
    let pooled = line_rms.iter().zip(&counts).map(|(r, &c)| r * r * c as f64).sum::<f64>() / counts.iter().sum::<usize>().max(1) as f64;
    let budget = point_budget(
        residual_stats(residuals).0,
        pooled.sqrt(),
        &state.mount,
        (jac_cov.as_ref(), jk_cov.as_ref()),
        sample_centroid(data),
        options.reference_distance_mm,
    );
    Uncertainty {
        parameters: parameter_sigmas(&names, jac_cov.as_ref(), jk_cov.as_ref()),
        leave_one_out: left_out.map(|l| leave_one_out(&state.mount, &l)),
        budget,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_fit_rms_of_points_off_a_line() {
        // Pairs of points ±0.1 mm from the line z = x (perpendicular), at the same place along it.
        let s = 0.1 / 2f64.sqrt();
        let pts: Vec<[f64; 2]> = (0..10).flat_map(|i| [[i as f64 - s, i as f64 + s], [i as f64 + s, i as f64 - s]]).collect();
        assert!((line_fit_rms(&pts) - 0.1).abs() < 1e-9, "{}", line_fit_rms(&pts));
    }

    #[test]
    fn plane_fit_of_a_tilted_square() {
        let n = Vector3::new(1.0, 2.0, 2.0) / 3.0;
        let (b1, b2) = tangent_basis(&n);
        let pts: Vec<Vector3> = (0..25).map(|k| n * 7.0 + b1 * (k % 5) as f64 + b2 * (k / 5) as f64).collect();
        let (normal, offset, res) = fit_plane(&pts).unwrap();
        assert!((normal.dot(&n).abs() - 1.0).abs() < 1e-12);
        assert!((offset * normal.dot(&n).signum() - 7.0).abs() < 1e-9);
        assert!(res.iter().all(|r| r.abs() < 1e-9));
    }
}
