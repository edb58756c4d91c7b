//! Scan-to-CAD best fit: ICP of a scan against the triangles of a reference mesh.
//!
//! Every iteration pairs each (moved) scan point with its exact closest point on the reference
//! ([`SignedMesh`], the f64 BVH of swath-mesh) and the normal of that point's triangle, and takes
//! one Gauss–Newton step of the point-to-plane residuals `nᵀ(p − q)` ([`NormalEquations`]) with
//! Huber weights, over the points within a correspondence gate. The gate starts at
//! [`CadFitOptions::max_distance_mm`]; each time the pose has settled it shrinks to a few robust
//! σ of the residuals (never below [`CadFitOptions::min_distance_mm`]). Iterations first run on an evenly strided subsample of
//! the scan (the pose of a rigid fit needs thousands of points, not millions), then a final pass
//! iterates on all finite points. Points run in parallel (rayon); sums are f64.
//!
//! The linearisation is about the centroid of the scan (in the CAD frame), so the reported σ
//! are of the rotation about that centroid and of the centroid's position — the figures that
//! say how well the part is placed, free of the lever arm to a far-away CAD origin.

use nalgebra::{Isometry3, Matrix6, Point3, Translation3, Vector3, Vector6};
use rayon::prelude::*;
use swath_cloud::PointCloud;
use swath_mesh::{SignedMesh, TriMesh};

use crate::cad_error::{CadError, CadResult};
use crate::step::NormalEquations;

/// Names of the six fitted parameters, in the order of [`CadFit::sigma`].
pub const PARAMETER_NAMES: [&str; 6] = ["rx_rad", "ry_rad", "rz_rad", "tx_mm", "ty_mm", "tz_mm"];

/// Parameters of [`fit_to_cad`].
#[derive(Debug, Clone, PartialEq)]
pub struct CadFitOptions {
    /// Correspondence gate of the first iteration, mm: scan points farther from the reference
    /// are ignored. Also bounds how far off the start may be.
    pub max_distance_mm: f64,
    /// Smallest gate the schedule shrinks to, mm.
    pub min_distance_mm: f64,
    /// Once the pose settles, the gate shrinks to `gate_factor ×` the robust σ of the residuals
    /// (1.4826 × median |r|), between the two bounds above.
    pub gate_factor: f64,
    /// Huber threshold, mm: residuals beyond it get weight `huber / |r|`.
    pub huber_mm: f64,
    /// Most points used per iteration before the final pass (evenly strided subsample).
    pub subsample: usize,
    /// Most iterations on the subsample, and again in the final pass.
    pub max_iterations: usize,
    /// Converged when an increment moves the centroid less than this, mm, and turns less than
    /// this divided by 100 mm, rad.
    pub convergence_mm: f64,
    /// Smallest share (0 … 1) of the scan's finite points that must lie within the final gate
    /// after the fit (else [`CadError::TooLittleOverlap`]).
    pub min_inlier_share: f64,
    /// Smallest share (0 … 1) of the subsample that must lie within `max_distance_mm` at the
    /// start (else [`CadError::TooFarOff`]).
    pub min_start_share: f64,
}

impl Default for CadFitOptions {
    fn default() -> Self {
        Self {
            max_distance_mm: 5.0,
            min_distance_mm: 0.2,
            gate_factor: 5.0,
            huber_mm: 0.05,
            subsample: 30_000,
            max_iterations: 60,
            convergence_mm: 1e-5,
            min_inlier_share: 0.3,
            min_start_share: 0.3,
        }
    }
}

/// A scan fitted to a reference mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct CadFit {
    /// Maps scan coordinates (mm) into the reference (CAD) frame.
    pub cad_from_scan: Isometry3<f64>,
    /// RMS of the point-to-plane residuals of the inliers of the final iteration, mm.
    pub rms_mm: f64,
    /// Share of the scan's finite points within the final gate, 0 … 1.
    pub inlier_share: f64,
    /// Inliers of the final iteration.
    pub correspondences: usize,
    /// Final correspondence gate, mm.
    pub gate_mm: f64,
    /// Iterations run (subsample and final pass together).
    pub iterations: usize,
    /// The scan's centroid in the CAD frame after the fit, mm: the point σ refers to.
    pub centroid_mm: Vector3<f64>,
    /// Standard deviations of the six parameters ([`PARAMETER_NAMES`]: rotation about
    /// `centroid_mm`, rad, and translation of it, mm, CAD axes) from residual variance ×
    /// (JᵀWJ)⁻¹. It assumes independent residuals: correlated noise (a profiler's row-wise
    /// errors, pose errors between profiles, a reference that differs from the part) makes it
    /// optimistic.
    pub sigma: [f64; 6],
    /// The covariance behind `sigma` (same order and units).
    pub covariance: Matrix6<f64>,
}

/// Best-fit `cad_from_scan` of `scan` (its finite points, mm) onto `reference` (mm, triangles
/// counter-clockwise seen from outside), starting from `initial_cad_from_scan`.
///
/// Errors: an empty scan or reference, bad options, a start too far off (too few points within
/// the first gate), too little overlap after the fit, or degenerate geometry — each with its figure.
pub fn fit_to_cad(
    scan: &PointCloud,
    reference: &TriMesh,
    initial_cad_from_scan: &Isometry3<f64>,
    options: &CadFitOptions,
) -> CadResult<CadFit> {
    check_options(options)?;
    let finite = initial_cad_from_scan.translation.vector.iter().chain(initial_cad_from_scan.rotation.coords.iter()).all(|c| c.is_finite());
    if !finite {
        return Err(CadError::BadInitialPose);
    }
    let points: Vec<Point3<f64>> = scan
        .positions
        .iter()
        .filter(|p| p.iter().all(|c| c.is_finite()))
        .map(|p| Point3::new(p[0].into(), p[1].into(), p[2].into()))
        .collect();
    if points.is_empty() {
        return Err(CadError::EmptyScan { points: scan.len() });
    }
    let mesh = SignedMesh::new(reference)?;
    let stride = points.len().div_ceil(options.subsample).max(1);
    let subsample: Vec<Point3<f64>> = points.iter().step_by(stride).copied().collect();
    let centroid_scan = points.iter().fold(Vector3::zeros(), |s, p| s + p.coords) / points.len() as f64;

    check_start(&mesh, &subsample, initial_cad_from_scan, options)?;
    let mut state = State { pose: *initial_cad_from_scan, gate: options.max_distance_mm, iterations: 0 };
    state.iterate(&mesh, &subsample, &centroid_scan, options)?;
    let last = state.iterate(&mesh, &points, &centroid_scan, options)?;

    let inlier_share = last.count as f64 / points.len() as f64;
    if inlier_share < options.min_inlier_share {
        return Err(CadError::TooLittleOverlap {
            share_percent: 100.0 * inlier_share,
            gate_mm: state.gate,
            needed_percent: 100.0 * options.min_inlier_share,
        });
    }
    let rms_mm = (last.squares / last.count as f64).sqrt();
    let dof = (last.count as f64 - 6.0).max(1.0);
    let variance = last.weighted_squares / dof;
    let covariance = last.hessian.try_inverse().map(|h| h * variance).unwrap_or_else(|| Matrix6::from_element(f64::INFINITY));
    let sigma = [0, 1, 2, 3, 4, 5].map(|k| covariance[(k, k)].max(0.0).sqrt());
    Ok(CadFit {
        cad_from_scan: state.pose,
        rms_mm,
        inlier_share,
        correspondences: last.count,
        gate_mm: state.gate,
        iterations: state.iterations,
        centroid_mm: (state.pose * Point3::from(centroid_scan)).coords,
        sigma,
        covariance,
    })
}

fn check_options(o: &CadFitOptions) -> CadResult<()> {
    let positive = [
        ("max_distance_mm", o.max_distance_mm),
        ("min_distance_mm", o.min_distance_mm),
        ("gate_factor", o.gate_factor),
        ("huber_mm", o.huber_mm),
        ("convergence_mm", o.convergence_mm),
    ];
    for (what, value) in positive {
        if !(value.is_finite() && value > 0.0) {
            return Err(CadError::BadParameter { what, value, why: "must be finite and > 0".into() });
        }
    }
    if o.min_distance_mm > o.max_distance_mm {
        return Err(CadError::BadParameter {
            what: "min_distance_mm",
            value: o.min_distance_mm,
            why: format!("must not exceed max_distance_mm = {}", o.max_distance_mm),
        });
    }
    for (what, value) in [("min_inlier_share", o.min_inlier_share), ("min_start_share", o.min_start_share)] {
        if !(0.0..=1.0).contains(&value) {
            return Err(CadError::BadParameter { what, value, why: "must lie in [0, 1]".into() });
        }
    }
    for (what, value) in [("subsample", o.subsample), ("max_iterations", o.max_iterations)] {
        if value == 0 {
            return Err(CadError::BadParameter { what, value: 0.0, why: "must be at least 1".into() });
        }
    }
    Ok(())
}

/// Refuses a start where too little of the scan lies within the first gate.
fn check_start(mesh: &SignedMesh, points: &[Point3<f64>], pose: &Isometry3<f64>, o: &CadFitOptions) -> CadResult<()> {
    let mut distances: Vec<f64> =
        points.par_iter().filter_map(|p| mesh.closest((pose * p).coords.into()).map(|c| c.distance_mm.abs())).collect();
    let within = distances.iter().filter(|&&d| d <= o.max_distance_mm).count();
    let share = within as f64 / points.len() as f64;
    if share < o.min_start_share {
        let mid = distances.len() / 2;
        let median_mm = if distances.is_empty() { f64::INFINITY } else { *distances.select_nth_unstable_by(mid, f64::total_cmp).1 };
        return Err(CadError::TooFarOff { share_percent: 100.0 * share, gate_mm: o.max_distance_mm, median_mm });
    }
    Ok(())
}

/// The pose being fitted, the current gate and the iteration count.
struct State {
    pose: Isometry3<f64>,
    gate: f64,
    iterations: usize,
}

impl State {
    /// Iterates on `points` until converged (or `max_iterations`); returns the sums of the last
    /// iteration, taken at the final pose (so its RMS and covariance describe the result).
    fn iterate(
        &mut self,
        mesh: &SignedMesh,
        points: &[Point3<f64>],
        centroid_scan: &Vector3<f64>,
        o: &CadFitOptions,
    ) -> CadResult<NormalEquations> {
        for _ in 0..o.max_iterations {
            let centre = (self.pose * Point3::from(*centroid_scan)).coords;
            let (sums, scale) = self.sums(mesh, points, &centre, o);
            self.iterations += 1;
            let degenerate = CadError::Degenerate { iterations: self.iterations, correspondences: sums.count };
            if sums.count < 6 {
                return Err(degenerate);
            }
            let step = scaled_increment(&sums).ok_or(degenerate)?;
            let about_centre = Translation3::from(centre) * step * Translation3::from(-centre);
            self.pose = about_centre * self.pose;
            let moved = step.translation.vector.norm() + step.rotation.angle() * 100.0;
            // Coarse to fine: the gate shrinks (to a few robust σ) only once the pose has
            // settled at the current gate, so weakly constrained directions are not cut off.
            if moved < SETTLED_MM {
                let shrunk = (o.gate_factor * scale).clamp(o.min_distance_mm, self.gate);
                if shrunk < 0.9 * self.gate {
                    self.gate = shrunk;
                    continue;
                }
                if moved < o.convergence_mm {
                    break;
                }
            }
        }
        let centre = (self.pose * Point3::from(*centroid_scan)).coords;
        Ok(self.sums(mesh, points, &centre, o).0)
    }

    /// Point-to-plane normal equations of the points within the gate at the current pose,
    /// with points and closest points taken relative to `centre` (CAD frame, mm), and the
    /// robust scale of their residuals (1.4826 × median |r|, mm).
    fn sums(&self, mesh: &SignedMesh, points: &[Point3<f64>], centre: &Vector3<f64>, o: &CadFitOptions) -> (NormalEquations, f64) {
        let (pose, gate, huber) = (self.pose, self.gate, o.huber_mm);
        let pairs: Vec<Pair> = points
            .par_iter()
            .filter_map(|p| {
                let moved = pose * p;
                let c = mesh.closest(moved.coords.into())?;
                (c.distance_mm.abs() <= gate).then(|| {
                    let (q, n) = (Vector3::from(c.point), Vector3::from(c.face_normal));
                    let r = n.dot(&(moved.coords - q));
                    Pair { source: moved.coords - centre, target: q - centre, normal: n, residual: r }
                })
            })
            .collect();
        let sums = pairs
            .par_iter()
            .fold(NormalEquations::zero, |mut sums, pair| {
                let r = pair.residual.abs();
                let weight = if r <= huber { 1.0 } else { huber / r };
                sums.add_point_to_plane(&pair.source, &pair.target, &pair.normal, weight);
                sums
            })
            .reduce(NormalEquations::zero, NormalEquations::merge);
        let mut absolute: Vec<f64> = pairs.iter().map(|p| p.residual.abs()).collect();
        let scale = if absolute.is_empty() {
            f64::INFINITY
        } else {
            let mid = absolute.len() / 2;
            1.4826 * *absolute.select_nth_unstable_by(mid, f64::total_cmp).1
        };
        (sums, scale)
    }
}

/// One correspondence, relative to the linearisation centre (CAD frame, mm).
struct Pair {
    source: Vector3<f64>,
    target: Vector3<f64>,
    normal: Vector3<f64>,
    residual: f64,
}

/// An increment moving the centroid less than this (plus 100 mm × its angle), mm, counts as
/// settled at the current gate.
const SETTLED_MM: f64 = 1e-3;

/// The Gauss–Newton increment of `sums`, solved with the Hessian scaled to a unit diagonal
/// (rotations in rad and translations in mm differ by the lever arm² ≈ 10⁴ in scale, which
/// can make the unscaled Cholesky fail on a well-constrained fit); `None` when degenerate.
fn scaled_increment(sums: &NormalEquations) -> Option<Isometry3<f64>> {
    let d = sums.hessian.diagonal();
    if d.iter().any(|&x| !(x > 0.0 && x.is_finite())) {
        return None;
    }
    let scale = d.map(|x| 1.0 / x.sqrt());
    let scaled = Matrix6::from_fn(|i, j| sums.hessian[(i, j)] * scale[i] * scale[j]);
    let rhs = -sums.gradient.component_mul(&scale);
    let step = scaled.cholesky()?.solve(&rhs).component_mul(&scale);
    Some(crate::step::isometry_from_twist(&step))
}

/// The error of a fitted pose against the truth as the six parameters of [`CadFit::sigma`]:
/// rotation vector (rad) of `fitted · true_scan_from_cad` and the displacement (mm) it gives
/// the point `centre` (CAD frame). For tests and reports.
pub fn pose_error(fitted_cad_from_scan: &Isometry3<f64>, true_cad_from_scan: &Isometry3<f64>, centre: &Vector3<f64>) -> Vector6<f64> {
    let error = fitted_cad_from_scan * true_cad_from_scan.inverse();
    let rotation = error.rotation.scaled_axis();
    let moved = (error * Point3::from(*centre)).coords - centre;
    Vector6::new(rotation.x, rotation.y, rotation.z, moved.x, moved.y, moved.z)
}
