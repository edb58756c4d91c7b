//! Mount calibration from profiles of a sphere: `flange_from_sensor` (+ sphere centre, and
//! the radius when unknown).
//!
//! Pipeline (one step per function below):
//! 1. per profile, a robust circle fit in the laser plane ([`crate::circle`]): centre
//!    `(cx, cz)` and radius `r`;
//! 2. the sphere centre in the sensor frame is `cᵢ = (cx, ±sqrt(R² − r²), cz)`, the sign from
//!    [`CenterSide`];
//! 3. a closed-form hand-eye start: `R_Bᵢ·(M·cᵢ + t) + t_Bᵢ = C` for all poses is linear in
//!    the 9 entries of `M`, `t` and `C` (15 unknowns, 3 equations per pose); `M` is then
//!    projected onto SO(3) and `t`, `C` re-solved with the rotation fixed. An unknown radius is
//!    scanned over `[r_max, 3·r_max]` for the smallest hand-eye residual;
//! 4. Levenberg–Marquardt on the point-to-sphere residuals `‖p − C‖ − R` of ALL valid points
//!    (first plain least squares, then the robust loss of the options, scale from the data);
//! 5. the reported `rms_mm`: with the mount fixed, ONE sphere of the (given or fitted) radius
//!    is fitted to all mapped points by plain least squares, and the RMS of the distances of
//!    every valid point to it is taken — no point excluded, no weights;
//! 6. per-pose residual table, outlier poses, Jacobian and jackknife uncertainty,
//!    observability of the mount, and notes.

use nalgebra::{DMatrix, DVector, Matrix3};
use rayon::prelude::*;
use swath_cloud::Profile;
use swath_geom::{Iso3, Vector3};

use crate::error::{Error, Result};
use crate::mount::{collect_points, nearest_rotation, retract_mount, PosedPoints, MOUNT_PARAMETER_NAMES};
use crate::mount_calibration::{MountCalibration, SolvedMount, TargetKind};
use crate::observability::{analyze, sensor_axis_candidates, Observability};
use crate::plausibility::PlausibilityLimits;
use crate::report::{flag_outliers, median, residual_stats, PoseResidual};
use crate::uncertainty::{
    jackknife_covariance, jacobian_covariance, leave_one_out, mount_block, parameter_sigmas, point_sigma_mm, PointBudget, Uncertainty,
};
use swath_solve::circle::{fit_circle, Circle, CircleOptions};
use swath_solve::lm::{evaluate_full, minimize, LeastSquares, LmOptions, Loss};
use swath_solve::sphere::{algebraic_sphere_center, centroid, fit_sphere_center};

/// Which side of the laser plane (sensor X–Z) the sphere centre lies on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum CenterSide {
    /// The centre has negative sensor Y.
    NegativeY,
    /// The centre has positive sensor Y.
    PositiveY,
}

/// Profiles of a fixed sphere, each with the robot pose it was taken at.
#[derive(Debug, Clone)]
pub struct SphereProblem {
    /// One profile per pose, samples in the sensor X–Z plane (mm); NaN samples are skipped.
    pub profiles: Vec<Profile>,
    /// `base_from_flange` of each profile (mm).
    pub base_from_flange: Vec<Iso3>,
    /// Sphere radius (mm) when known (held fixed); `None` to estimate it.
    pub radius_mm: Option<f64>,
    /// Side of the laser plane the centre lies on.
    pub center_side: CenterSide,
}

/// Robust loss of the final fit, its scale derived from the data: `k_sigma · 1.4826 · MAD`
/// of the plain-least-squares residuals.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum RobustLoss {
    /// Plain least squares only.
    None,
    /// Huber loss.
    Huber {
        /// Scale in robust σ.
        k_sigma: f64,
    },
    /// Cauchy loss.
    Cauchy {
        /// Scale in robust σ.
        k_sigma: f64,
    },
}

/// Settings of [`calibrate_sphere`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SphereOptions {
    /// Per-profile circle fit.
    pub circle: CircleOptions,
    /// Robust loss of the final stage.
    pub loss: RobustLoss,
    /// Solver stopping rules.
    pub lm: LmOptions,
    /// Run the leave-one-pose-out jackknife (n extra fits).
    pub jackknife: bool,
    /// Distance along the sensor Z of the point whose uncertainty is predicted, mm.
    pub reference_distance_mm: f64,
    /// Modified z-score above which a pose is flagged as disagreeing.
    pub outlier_z: f64,
    /// Relative singular value below which a mount direction is reported unobservable.
    pub degeneracy_threshold: f64,
    /// When the fit is judged implausible.
    pub plausibility: PlausibilityLimits,
}

impl Default for SphereOptions {
    fn default() -> Self {
        Self {
            circle: CircleOptions::default(),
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

/// The calibrated mount with the sphere it was fitted to.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SphereCalibration {
    /// The mount and its quality (`rms_mm`: point-to-sphere, one sphere of `radius_mm`).
    #[serde(flatten)]
    pub mount: MountCalibration,
    /// Sphere centre in the robot base frame, mm (of the plain fit behind `rms_mm`).
    pub sphere_center_in_base: [f64; 3],
    /// Sphere radius, mm (given, or estimated when `radius_estimated`).
    pub radius_mm: f64,
    /// True when the radius was estimated.
    pub radius_estimated: bool,
}

/// The quality metric of a given mount (see [`sphere_metric`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SphereMetric {
    /// Best sphere centre in base, mm.
    pub center_in_base: [f64; 3],
    /// RMS of |‖p − c‖ − R| over every valid point, mm.
    pub rms_mm: f64,
    /// Valid points.
    pub points: usize,
}

/// Maps all valid samples through `base_from_flange · flange_from_sensor`, fits ONE sphere of
/// radius `radius_mm` (best centre, plain least squares) and returns the RMS point-to-sphere
/// distance: the figure by which any mount (ours or another tool's) is judged.
pub fn sphere_metric(profiles: &[Profile], base_from_flange: &[Iso3], flange_from_sensor: &Iso3, radius_mm: f64) -> Result<SphereMetric> {
    if !(radius_mm.is_finite() && radius_mm > 0.0) {
        return Err(Error::BadRadius { radius_mm });
    }
    let data = collect_points("sphere", profiles, base_from_flange, 1, 1)?;
    let points = mapped_points(&data, flange_from_sensor);
    let start = algebraic_sphere_center(&points).unwrap_or_else(|| centroid(&points));
    let (center, residuals) = fit_sphere_center(&points, radius_mm, start);
    Ok(SphereMetric { center_in_base: center.into(), rms_mm: residual_stats(&residuals).0, points: points.len() })
}

/// Calibrates `flange_from_sensor` from profiles of a sphere (see the module doc).
pub fn calibrate_sphere(problem: &SphereProblem, options: &SphereOptions) -> Result<SphereCalibration> {
    if let Some(radius_mm) = problem.radius_mm.filter(|r| !(r.is_finite() && *r > 0.0)) {
        return Err(Error::BadRadius { radius_mm });
    }
    let data = collect_points("sphere", &problem.profiles, &problem.base_from_flange, 3, 3)?;
    let circles = fit_circles(&data, &options.circle)?;
    let start = initial_guess(&data, &circles, problem.radius_mm, problem.center_side)?;
    let fit_radius = problem.radius_mm.is_none();
    let fitted = solve(&data, start, fit_radius, options);
    let points = mapped_points(&data, &fitted.state.mount);
    let (center, residuals) = fit_sphere_center(&points, fitted.state.radius, fitted.state.center);
    let mut per_pose = pose_table(&data, &residuals, &circles);
    flag_outliers(&mut per_pose, options.outlier_z);
    let uncertainty = sphere_uncertainty(&data, &fitted, fit_radius, &circles, &residuals, options);
    let observability = sphere_observability(&data, &fitted.state, fit_radius, options.degeneracy_threshold);
    let solved = SolvedMount {
        flange_from_sensor: fitted.state.mount,
        iterations: fitted.iterations,
        converged: fitted.converged,
        loss: fitted.loss,
    };
    let target = TargetKind { fit_kind: "circle", radius_given: !fit_radius };
    Ok(SphereCalibration {
        mount: MountCalibration::assemble(solved, &residuals, per_pose, (uncertainty, observability), target, &options.plausibility),
        sphere_center_in_base: center.into(),
        radius_mm: fitted.state.radius,
        radius_estimated: fit_radius,
    })
}

/// Unknowns of the full fit.
#[derive(Debug, Clone)]
struct SphereState {
    mount: Iso3,
    center: Vector3,
    radius: f64,
}

/// Point-to-sphere residuals of all samples; parameters `δt, δφ, δC (, δR)`.
struct SphereLsq<'a> {
    data: &'a PosedPoints,
    fit_radius: bool,
}

impl LeastSquares for SphereLsq<'_> {
    type State = SphereState;

    fn parameter_count(&self) -> usize {
        9 + usize::from(self.fit_radius)
    }

    fn residual_count(&self) -> usize {
        self.data.samples.len()
    }

    fn evaluate(&self, s: &SphereState, residuals: &mut [f64], jacobian: Option<&mut [f64]>) {
        let rotation = *s.mount.rotation.to_rotation_matrix().matrix();
        let t = s.mount.translation.vector;
        let n = self.parameter_count();
        let point = |k: usize| {
            let [x, z] = self.data.samples[k];
            let pose = &self.data.poses[self.data.pose_of[k]];
            let q = rotation * Vector3::new(x, 0.0, z);
            let d = pose.rotation * (q + t) + pose.translation - s.center;
            (q, d, &pose.rotation)
        };
        match jacobian {
            None => residuals.par_iter_mut().enumerate().for_each(|(k, r)| *r = point(k).1.norm() - s.radius),
            Some(jac) => residuals.par_iter_mut().zip(jac.par_chunks_mut(n)).enumerate().for_each(|(k, (r, row))| {
                let (q, d, rb) = point(k);
                let dist = d.norm().max(1e-300);
                *r = dist - s.radius;
                let normal = d / dist;
                let g = rb.transpose() * normal;
                let gq = q.cross(&g);
                row[..3].copy_from_slice(g.as_slice());
                row[3..6].copy_from_slice(gq.as_slice());
                row[6..9].copy_from_slice((-normal).as_slice());
                if n == 10 {
                    row[9] = -1.0;
                }
            }),
        }
    }

    fn retract(&self, s: &SphereState, d: &[f64]) -> SphereState {
        SphereState {
            mount: retract_mount(&s.mount, d),
            center: s.center + Vector3::new(d[6], d[7], d[8]),
            radius: if self.fit_radius { s.radius + d[9] } else { s.radius },
        }
    }
}

/// Result of the full-data fit.
struct Fitted {
    state: SphereState,
    iterations: usize,
    converged: bool,
    loss: Loss,
}

/// Circle fit of every profile, in parallel.
fn fit_circles(data: &PosedPoints, options: &CircleOptions) -> Result<Vec<Circle>> {
    data.ranges
        .par_iter()
        .enumerate()
        .map(|(index, r)| fit_circle(&data.samples[r.clone()], options).map_err(|e| profile_error(index, e)))
        .collect()
}

/// A circle-fit error of profile `index` as the calibration's error.
fn profile_error(index: usize, error: swath_solve::Error) -> Error {
    match error {
        swath_solve::Error::TooFewPoints { got, needed } => Error::TooFewSamples { index, valid: got, needed },
        swath_solve::Error::NoCircle { points, reason } => Error::NoCircle { index, points, reason },
        other => Error::NoCircle { index, points: 0, reason: other.to_string() },
    }
}

/// Sphere centres in the sensor frame, one per circle (step 2 of the module doc).
fn centers_in_sensor(circles: &[Circle], radius: f64, side: CenterSide) -> Result<Vec<Vector3>> {
    let sign = match side {
        CenterSide::NegativeY => -1.0,
        CenterSide::PositiveY => 1.0,
    };
    circles
        .iter()
        .enumerate()
        .map(|(index, c)| {
            let slack = (0.02 * radius).max(0.5);
            if c.radius_mm > radius + slack {
                return Err(Error::CircleLargerThanSphere { index, circle_radius_mm: c.radius_mm, sphere_radius_mm: radius });
            }
            let y = (radius * radius - c.radius_mm * c.radius_mm).max(0.0).sqrt();
            Ok(Vector3::new(c.center_x_mm, sign * y, c.center_z_mm))
        })
        .collect()
}

/// Closed-form start (step 3): the mount and centre, and the RMS of the hand-eye equations (mm).
fn hand_eye(data: &PosedPoints, centers: &[Vector3]) -> Result<(Iso3, Vector3, f64)> {
    let n = data.pose_count();
    let mut a = DMatrix::<f64>::zeros(3 * n, 15);
    let mut b = DVector::<f64>::zeros(3 * n);
    for (i, (pose, c)) in data.poses.iter().zip(centers).enumerate() {
        for row in 0..3 {
            let eq = 3 * i + row;
            for col in 0..3 {
                for k in 0..3 {
                    a[(eq, 3 * col + k)] = pose.rotation[(row, col)] * c[k];
                }
                a[(eq, 9 + col)] = pose.rotation[(row, col)];
            }
            a[(eq, 12 + row)] = -1.0;
            b[eq] = -pose.translation[row];
        }
    }
    let u = swath_solve::lm::solve_truncated(&(a.transpose() * &a), &(a.transpose() * &b), 1e-12);
    let m = Matrix3::from_row_slice(&u.as_slice()[..9]);
    let rotation = nearest_rotation(&m)
        .ok_or_else(|| Error::Singular { stage: "sphere hand-eye start", detail: "no rotation fits the circle centres".into() })?;
    // Re-solve t and C with the rotation fixed: R_B t − C = −t_B − R_B R c.
    let mut a2 = DMatrix::<f64>::zeros(3 * n, 6);
    let mut b2 = DVector::<f64>::zeros(3 * n);
    for (i, (pose, c)) in data.poses.iter().zip(centers).enumerate() {
        let rhs = -pose.translation - pose.rotation * (rotation * c);
        for row in 0..3 {
            for col in 0..3 {
                a2[(3 * i + row, col)] = pose.rotation[(row, col)];
            }
            a2[(3 * i + row, 3 + row)] = -1.0;
            b2[3 * i + row] = rhs[row];
        }
    }
    let v = swath_solve::lm::solve_truncated(&(a2.transpose() * &a2), &(a2.transpose() * &b2), 1e-12);
    let residual = (&a2 * &v - &b2).norm() / ((3 * n) as f64).sqrt();
    let mount = Iso3::from_parts(Vector3::new(v[0], v[1], v[2]).into(), nalgebra::UnitQuaternion::from_rotation_matrix(&rotation));
    Ok((mount, Vector3::new(v[3], v[4], v[5]), residual))
}

/// Start for the full fit; scans the radius when it is unknown.
fn initial_guess(data: &PosedPoints, circles: &[Circle], radius: Option<f64>, side: CenterSide) -> Result<SphereState> {
    if let Some(radius) = radius {
        let (mount, center, _) = hand_eye(data, &centers_in_sensor(circles, radius, side)?)?;
        return Ok(SphereState { mount, center, radius });
    }
    let r_max = circles.iter().map(|c| c.radius_mm).fold(0.0, f64::max);
    let mut best: Option<(SphereState, f64)> = None;
    for step in 0..=60 {
        let radius = r_max * (1.0 + 2.0 * step as f64 / 60.0);
        let (mount, center, residual) = hand_eye(data, &centers_in_sensor(circles, radius, side)?)?;
        if best.as_ref().is_none_or(|(_, b)| residual < *b) {
            best = Some((SphereState { mount, center, radius }, residual));
        }
    }
    best.map(|(s, _)| s).ok_or_else(|| Error::Singular { stage: "sphere radius scan", detail: format!("largest circle radius {r_max} mm") })
}

/// Plain least squares from `start`, then the robust stage of the options.
fn solve(data: &PosedPoints, start: SphereState, fit_radius: bool, options: &SphereOptions) -> Fitted {
    let problem = SphereLsq { data, fit_radius };
    let plain = minimize(&problem, start, Loss::Squared, &options.lm);
    let Some(loss) = robust_loss(&problem, &plain.state, options.loss) else {
        return Fitted { state: plain.state, iterations: plain.iterations, converged: plain.converged, loss: Loss::Squared };
    };
    let robust = minimize(&problem, plain.state, loss, &options.lm);
    Fitted { state: robust.state, iterations: plain.iterations + robust.iterations, converged: robust.converged, loss }
}

/// The robust loss with its scale from the residuals at `state` (`None` for plain LS or when
/// the residuals are all zero).
pub(crate) fn robust_loss<P: LeastSquares>(problem: &P, state: &P::State, choice: RobustLoss) -> Option<Loss> {
    let mut residuals = vec![0.0; problem.residual_count()];
    problem.evaluate(state, &mut residuals, None);
    let abs: Vec<f64> = residuals.iter().map(|r| r.abs()).collect();
    let sigma = 1.4826 * median(&abs);
    match choice {
        RobustLoss::None => None,
        _ if sigma <= 1e-12 => None,
        RobustLoss::Huber { k_sigma } => Some(Loss::Huber { scale: k_sigma * sigma }),
        RobustLoss::Cauchy { k_sigma } => Some(Loss::Cauchy { scale: k_sigma * sigma }),
    }
}

/// All samples mapped into base through `flange_from_sensor`, mm.
fn mapped_points(data: &PosedPoints, flange_from_sensor: &Iso3) -> Vec<Vector3> {
    let rotation = *flange_from_sensor.rotation.to_rotation_matrix().matrix();
    let t = flange_from_sensor.translation.vector;
    (0..data.samples.len()).into_par_iter().map(|k| data.point_in_base(k, &rotation, &t)).collect()
}

/// One row per pose from the signed residuals (profile order) and the circle fits.
fn pose_table(data: &PosedPoints, residuals: &[f64], circles: &[Circle]) -> Vec<PoseResidual> {
    data.ranges
        .iter()
        .zip(circles)
        .enumerate()
        .map(|(index, (range, circle))| {
            let (rms_mm, mean_mm, max_mm) = residual_stats(&residuals[range.clone()]);
            PoseResidual { index, points: range.len(), rms_mm, mean_mm, max_mm, circle_rms_mm: circle.rms_mm, outlier: false }
        })
        .collect()
}

/// Jacobian σ at the solution, jackknife over poses, and the point budget.
fn sphere_uncertainty(
    data: &PosedPoints,
    fitted: &Fitted,
    fit_radius: bool,
    circles: &[Circle],
    residuals: &[f64],
    options: &SphereOptions,
) -> Uncertainty {
    let problem = SphereLsq { data, fit_radius };
    let (r, j) = evaluate_full(&problem, &fitted.state);
    let jac_cov = jacobian_covariance(&r, &j, problem.parameter_count());
    let left_out: Option<Vec<Iso3>> = (options.jackknife && data.pose_count() >= 4).then(|| {
        (0..data.pose_count())
            .into_par_iter()
            .map(|i| {
                let subset = data.without_pose(i);
                let sub = SphereLsq { data: &subset, fit_radius };
                minimize(&sub, fitted.state.clone(), fitted.loss, &options.lm).state.mount
            })
            .collect()
    });
    let jk_cov = left_out.as_ref().map(|l| jackknife_covariance(&fitted.state.mount, l));
    let mut names: Vec<&str> = MOUNT_PARAMETER_NAMES.to_vec();
    names.extend(["center_x", "center_y", "center_z"]);
    if fit_radius {
        names.push("radius");
    }
    let sensor_mm = rms_of_circles(circles);
    let covariances = (jac_cov.as_ref(), jk_cov.as_ref());
    let budget = point_budget(
        residual_stats(residuals).0,
        sensor_mm,
        &fitted.state.mount,
        covariances,
        sample_centroid(data),
        options.reference_distance_mm,
    );
    Uncertainty {
        parameters: parameter_sigmas(&names, jac_cov.as_ref(), jk_cov.as_ref()),
        leave_one_out: left_out.map(|l| leave_one_out(&fitted.state.mount, &l)),
        budget,
    }
}

/// Pooled RMS of the per-profile circle fits (weighted by points), mm.
fn rms_of_circles(circles: &[Circle]) -> f64 {
    let (sum, n) = circles.iter().fold((0.0, 0usize), |(s, n), c| (s + c.rms_mm.powi(2) * c.points as f64, n + c.points));
    (sum / n.max(1) as f64).sqrt()
}

/// ΔP = ΔM + ΔS + ΔC at the reference point.
pub(crate) fn point_budget(
    rms_mm: f64,
    sensor_mm: f64,
    mount: &Iso3,
    (jac_cov, jk_cov): (Option<&DMatrix<f64>>, Option<&nalgebra::Matrix6<f64>>),
    data_centroid_in_sensor: Vector3,
    reference_distance_mm: f64,
) -> PointBudget {
    let manipulator_mm = (rms_mm * rms_mm - sensor_mm * sensor_mm).max(0.0).sqrt();
    let reference = Vector3::new(0.0, 0.0, reference_distance_mm);
    let jac_mount = jac_cov.map(mount_block);
    let chosen = jk_cov.copied().or(jac_mount);
    let sigma_at = |cov: Option<nalgebra::Matrix6<f64>>, p: &Vector3| cov.map_or(f64::NAN, |c| point_sigma_mm(&c, mount, p));
    let calibration_mm = sigma_at(chosen, &reference);
    PointBudget {
        reference_distance_mm,
        manipulator_mm,
        sensor_mm,
        calibration_mm,
        calibration_jacobian_mm: sigma_at(jac_mount, &reference),
        calibration_at_data_mm: sigma_at(chosen, &data_centroid_in_sensor),
        total_mm: manipulator_mm + sensor_mm + calibration_mm,
        root_sum_square_mm: (manipulator_mm.powi(2) + sensor_mm.powi(2) + calibration_mm.powi(2)).sqrt(),
    }
}

/// Observability of the mount with the sphere centre (and radius) marginalised.
fn sphere_observability(data: &PosedPoints, state: &SphereState, fit_radius: bool, threshold: f64) -> Observability {
    let problem = SphereLsq { data, fit_radius };
    let (r, j) = evaluate_full(&problem, state);
    let (h, _) = swath_solve::lm::normal_equations(&r, &j, problem.parameter_count(), Loss::Squared);
    let axes = state.mount.rotation.to_rotation_matrix().into_inner();
    let columns = [0, 1, 2].map(|k| [axes[(0, k)], axes[(1, k)], axes[(2, k)]]);
    let names = ["X", "Y", "Z"];
    let candidates = sensor_axis_candidates(columns, |translation, k| {
        if translation {
            "add poses with the flange rotated by ≥ 15° about at least two different axes: with one orientation the mount offset cannot be told apart from the sphere position".to_string()
        } else {
            format!(
                "add poses that view the sphere from other directions: rotate the flange by ≥ 15° about an axis other than the sensor {}",
                names[k]
            )
        }
    });
    analyze(&h, length_scale(data), threshold, &candidates)
}

/// Centroid of all valid samples in the sensor frame (y = 0), mm.
pub(crate) fn sample_centroid(data: &PosedPoints) -> Vector3 {
    let n = data.samples.len().max(1) as f64;
    let (sx, sz) = data.samples.iter().fold((0.0, 0.0), |(a, b), [x, z]| (a + x, b + z));
    Vector3::new(sx / n, 0.0, sz / n)
}

/// RMS distance of the samples from the sensor origin, mm (at least 1 mm).
pub(crate) fn length_scale(data: &PosedPoints) -> f64 {
    let n = data.samples.len().max(1) as f64;
    (data.samples.iter().map(|[x, z]| x * x + z * z).sum::<f64>() / n).sqrt().max(1.0)
}
