//! Pairwise rigid registration: point-to-point and point-to-plane ICP and GICP, with robust
//! kernels and failure detection.
//!
//! Each iteration matches every finite source point, moved by the current pose, to its nearest
//! target point (one kiddo tree per target, rayon over source points, no allocation per point),
//! keeps pairs within `max_correspondence_mm`, and takes one Gauss–Newton step with the kernel's
//! weights. The sums are taken about the target's centroid (well conditioned, and the
//! convergence thresholds then mean motion at the part). After the last step one more matching
//! pass measures the result: RMS, inlier share and the information matrix.
//!
//! The result is refused, with the figures, when it cannot be trusted: too little of the source
//! matched ([`Error::TooLittleOverlap`]), the matched residuals spread over the whole distance
//! ([`Error::StartTooFarOff`]), steps still large at the end ([`Error::NotConverged`]), or
//! directions no pair constrains ([`Error::Degenerate`]) — unless
//! [`IcpOptions::weak_directions`] is [`WeakDirections::Constrain`]: then each step is solved in
//! the constrained subspace only and the registration is returned, its information matrix
//! saying how weak each direction is (multiway registration, where the pose graph fixes them).

use nalgebra::{Isometry3, Matrix6, Point3, Translation3, Vector3};
use rayon::prelude::*;
use swath_cloud::PointCloud;
use swath_filter::{estimate_normals, Neighbourhood, NormalOptions, Orientation};

use crate::degenerate::{
    constrained_information, constrained_step, free_directions, normal_noise_floor, WeakDirections, NOISE_FLOOR_FACTOR,
};
use crate::error::{Error, Result};
use crate::gicp::{equivalent_residual, mahalanobis};
use crate::kernel::Kernel;
use crate::registration::Registration;
use crate::step::{isometry_from_twist, NormalEquations};
use crate::target::PreparedTarget;

/// The residual ICP minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Distance between matched points (Besl & McKay).
    PointToPoint,
    /// Distance along the target's normal (Chen & Medioni); needs target normals.
    PointToPlane,
    /// Plane-to-plane Mahalanobis distance ([`crate::gicp`]); needs normals of both clouds.
    Gicp,
}

impl Method {
    /// True when the target needs normals.
    pub fn needs_target_normals(self) -> bool {
        !matches!(self, Self::PointToPoint)
    }
}

/// When iterating stops: both parts of a step below these (with
/// [`WeakDirections::Constrain`]: the RMS change of the residuals a step causes,
/// `√(xᵀHx / n)`, below `translation_mm`, so that only the constrained directions count).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Convergence {
    /// Translation of a step at the target's centroid, mm.
    pub translation_mm: f64,
    /// Rotation angle of a step, rad.
    pub rotation_rad: f64,
}

/// What [`Registration::information`] is computed from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InformationFrom {
    /// Σ JᵀJ of point-to-point pairs at the target points, as Open3D's
    /// `get_information_matrix_from_point_clouds` computes it (well conditioned even where the
    /// overlap is one plane, so it hides weak directions).
    #[default]
    PointToPoint,
    /// The final pass's unweighted point-to-plane Hessian Σ JᵀJ, J = [p × n, n] (point-to-point
    /// for point-to-point ICP): small exactly along the directions the overlap leaves weak.
    PointToPlane,
}

/// Options of [`icp`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IcpOptions {
    /// The residual minimised.
    pub method: Method,
    /// The robust kernel (residuals in mm).
    pub kernel: Kernel,
    /// Pairs farther apart than this are not matched, mm (> 0).
    pub max_correspondence_mm: f64,
    /// Largest number of Gauss–Newton steps (≥ 1).
    pub max_iterations: usize,
    /// When to stop.
    pub convergence: Convergence,
    /// Smallest share of the source's finite points that must match at the end, 0 … 1.
    pub min_inlier_share: f64,
    /// Largest final RMS accepted, as a share of `max_correspondence_mm` (0 … 1]: residuals of a
    /// right pose sit near the sensor noise, those of a wrong one spread over the whole distance.
    pub max_rms_share: f64,
    /// Neighbours of the normals estimated for clouds that have none.
    pub normals: Neighbourhood,
    /// Refuse weakly constrained directions or solve in the constrained subspace.
    pub weak_directions: WeakDirections,
    /// What the information matrix of the result is computed from.
    pub information: InformationFrom,
    /// When set (rad, 0 … π) and both clouds have normals, a pair whose source normal (turned
    /// by the current pose) and target normal differ by more than this is not matched: a point
    /// on a face the target did not see (a flange's edge face) then finds no partner on the
    /// neighbouring face, whose point-to-plane residual would pull every such point the same
    /// way. Both normals must be oriented alike (toward their sensors). `None`: no check.
    pub max_normal_angle_rad: Option<f64>,
    /// Point-to-plane along the mean of the target normal and the source normal turned by the
    /// current pose, when the source has normals (symmetric point-to-plane, Rusinkiewicz 2019):
    /// two points of one circle then have a zero residual, so a curved surface (a tube) pulls
    /// no pair off the truth, and the normals' noise is halved. `false`: the target normal.
    pub symmetric_normals: bool,
}

impl Default for IcpOptions {
    /// Point-to-plane, Huber 0.1 mm, 1.0 mm correspondences, 50 iterations, convergence 1e-4 mm /
    /// 1e-6 rad, 10 % overlap, RMS ≤ 30 % of the distance, normals from the 30 nearest within 1.5 mm,
    /// weak directions refused, Open3D's point-to-point information matrix.
    fn default() -> Self {
        Self {
            method: Method::PointToPlane,
            kernel: Kernel::Huber(0.1),
            max_correspondence_mm: 1.0,
            max_iterations: 50,
            convergence: Convergence { translation_mm: 1e-4, rotation_rad: 1e-6 },
            min_inlier_share: 0.1,
            max_rms_share: 0.3,
            normals: Neighbourhood::Hybrid { radius_mm: 1.5, max_nn: 30 },
            weak_directions: WeakDirections::Refuse,
            information: InformationFrom::PointToPoint,
            max_normal_angle_rad: None,
            symmetric_normals: false,
        }
    }
}

impl IcpOptions {
    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<()> {
        let bad = |what, value: f64, why: &str| Err(Error::BadParameter { what, value, why: why.into() });
        if !(self.max_correspondence_mm.is_finite() && self.max_correspondence_mm > 0.0) {
            return bad("max correspondence distance (mm)", self.max_correspondence_mm, "must be finite and > 0");
        }
        if self.max_iterations == 0 {
            return bad("max iterations", 0.0, "must be at least 1");
        }
        let c = self.convergence;
        if !(c.translation_mm.is_finite() && c.translation_mm > 0.0) {
            return bad("convergence translation (mm)", c.translation_mm, "must be finite and > 0");
        }
        if !(c.rotation_rad.is_finite() && c.rotation_rad > 0.0) {
            return bad("convergence rotation (rad)", c.rotation_rad, "must be finite and > 0");
        }
        if !(0.0..=1.0).contains(&self.min_inlier_share) {
            return bad("min inlier share", self.min_inlier_share, "must be within 0 … 1");
        }
        if !(self.max_rms_share > 0.0 && self.max_rms_share <= 1.0) {
            return bad("max RMS share", self.max_rms_share, "must be within (0, 1]");
        }
        if let Some(angle) = self.max_normal_angle_rad {
            if !(0.0..=std::f64::consts::PI).contains(&angle) {
                return bad("max normal angle (rad)", angle, "must be within 0 … π");
            }
        }
        self.kernel.validate()?;
        self.normals.validate()?;
        Ok(())
    }
}

/// Registers `source` onto `target` from `initial_target_from_source` (see the module doc).
/// Computes target normals (and source normals for GICP) when the clouds have none.
pub fn icp(
    source: &PointCloud,
    target: &PointCloud,
    initial_target_from_source: &Isometry3<f64>,
    options: &IcpOptions,
) -> Result<Registration> {
    options.validate()?;
    let prepared = PreparedTarget::new(target, options.method.needs_target_normals(), options.normals)?;
    icp_prepared(source, &prepared, initial_target_from_source, options)
}

/// [`icp`] onto a target prepared once ([`PreparedTarget::new`] with normals for point-to-plane
/// and GICP), so that many sources can share it.
pub fn icp_prepared(
    source: &PointCloud,
    target: &PreparedTarget,
    initial_target_from_source: &Isometry3<f64>,
    options: &IcpOptions,
) -> Result<Registration> {
    options.validate()?;
    if options.method.needs_target_normals() && !target.has_normals() {
        return Err(Error::BadParameter {
            what: "target normals",
            value: 0.0,
            why: "point-to-plane and GICP need a target prepared with normals".into(),
        });
    }
    let initial = initial_target_from_source;
    let finite_pose = initial.translation.vector.iter().chain(initial.rotation.coords.iter()).all(|v| v.is_finite());
    if !finite_pose {
        return Err(Error::BadParameter { what: "initial pose", value: f64::NAN, why: "must be finite".into() });
    }
    let points = SourcePoints::new(source, options)?;
    let c = target.centroid();
    let around = Translation3::from(c);
    // Jacobian rotations at the part are scaled by its size when naming free directions.
    let length = {
        let sum: f64 = points.positions.iter().map(|p| (initial * Point3::from(p.map(f64::from)).coords - c).norm_squared()).sum();
        (sum / points.positions.len() as f64).sqrt()
    };
    let mut pose = *initial;
    let mut hints = vec![NO_HINT; points.positions.len()];
    let mut iterations = 0;
    let mut last = (f64::INFINITY, f64::INFINITY);
    let mut converged = false;
    let mut degenerate = None;
    for _ in 0..options.max_iterations {
        let sums = accumulate(&points, target, &pose, &c, options, &mut hints);
        if sums.count < 6 {
            break; // the final pass reports the missing overlap
        }
        // Free directions are judged on the final, unweighted pass (a kernel may weigh a
        // direction down for a while), after the overlap checks: a start far off or a small
        // overlap also leaves directions free, and is the better explanation then.
        let (step, effect) = match options.weak_directions {
            WeakDirections::Refuse => (sums.increment(), None),
            WeakDirections::Constrain => match constrained_step(&sums.hessian, &sums.gradient, length, floor(&sums, options)) {
                // How much the step changes the residuals (RMS, mm): a slide along a weak
                // direction changes them little, and is left to the pose graph.
                Some(x) => (Some(isometry_from_twist(&x)), Some((x.dot(&(sums.hessian * x)) / sums.count as f64).max(0.0).sqrt())),
                None => (None, None),
            },
        };
        let Some(step) = step else {
            degenerate = Some(Error::Degenerate { count: 6, free: "some direction (the normal equations are singular)".into() });
            break;
        };
        pose = around * step * around.inverse() * pose;
        iterations += 1;
        last = (step.translation.vector.norm(), step.rotation.angle());
        converged = match effect {
            Some(effect) => effect < options.convergence.translation_mm,
            None => last.0 < options.convergence.translation_mm && last.1 < options.convergence.rotation_rad,
        };
        if converged {
            break;
        }
    }
    let fit = evaluate(&points, target, &pose, &c, options, &mut hints);
    let inlier_share = fit.count as f64 / points.finite as f64;
    let rms_mm = if fit.count > 0 { (fit.squares / fit.count as f64).sqrt() } else { f64::NAN };
    let max_dist = options.max_correspondence_mm;
    let limit_mm = options.max_rms_share * max_dist;
    if fit.count > 0 && rms_mm > limit_mm {
        return Err(Error::StartTooFarOff { rms_mm, limit_mm, inlier_share, max_correspondence_mm: max_dist, iterations });
    }
    if fit.count < 6 || inlier_share < options.min_inlier_share {
        return Err(Error::TooLittleOverlap {
            inlier_share,
            required: options.min_inlier_share,
            rms_mm,
            max_correspondence_mm: max_dist,
            iterations,
        });
    }
    let free = match options.weak_directions {
        WeakDirections::Refuse => free_directions(&fit.geometry, length),
        WeakDirections::Constrain => Vec::new(),
    };
    if !free.is_empty() {
        return Err(Error::Degenerate { count: free.len(), free: free.join(", ") });
    }
    if let Some(err) = degenerate {
        return Err(err);
    }
    if !converged {
        return Err(Error::NotConverged {
            iterations,
            last_step_mm: last.0,
            last_step_rad: last.1,
            threshold_mm: options.convergence.translation_mm,
            threshold_rad: options.convergence.rotation_rad,
            rms_mm,
            inlier_share,
        });
    }
    Ok(Registration {
        target_from_source: pose,
        rms_mm,
        inlier_share,
        correspondences: fit.count,
        information: match (options.information, options.weak_directions) {
            (InformationFrom::PointToPoint, _) => fit.information,
            (InformationFrom::PointToPlane, WeakDirections::Refuse) => about_origin(&fit.geometry, &c),
            (InformationFrom::PointToPlane, WeakDirections::Constrain) => {
                let floor = floor(&NormalEquations { squares: fit.squares, count: fit.count, ..NormalEquations::zero() }, options);
                let kept = constrained_information(&fit.geometry, length, floor).unwrap_or(fit.geometry);
                about_origin(&kept, &c)
            }
        },
        iterations,
    })
}

/// With [`WeakDirections::Constrain`] and point-to-plane residuals, the eigenvalue below which a
/// direction counts as unmeasured: [`NOISE_FLOOR_FACTOR`] × what the target normals' noise
/// alone contributes ([`normal_noise_floor`], from the pairs' RMS and the neighbourhood of
/// [`IcpOptions::normals`], which must be the one the target's normals were estimated with).
/// Zero for point-to-point and GICP, and for a neighbourhood without a radius.
fn floor(sums: &NormalEquations, options: &IcpOptions) -> f64 {
    let Neighbourhood::Hybrid { radius_mm, max_nn } = options.normals else { return 0.0 };
    if options.method != Method::PointToPlane || sums.count == 0 {
        return 0.0;
    }
    let rms = (sums.squares / sums.count as f64).sqrt();
    NOISE_FLOOR_FACTOR * normal_noise_floor(sums.count, rms, max_nn, radius_mm)
}

/// The finite source points (with a finite normal for GICP), mm, source frame.
struct SourcePoints {
    positions: Vec<[f32; 3]>,
    /// Unit normals: GICP's, or the source's own for the normal-angle check.
    normals: Option<Vec<[f32; 3]>>,
    /// Cosine of [`IcpOptions::max_normal_angle_rad`] when the check applies (both clouds
    /// have normals), else `None`.
    min_normal_cos: Option<f64>,
    /// Residuals along the mean of both normals ([`IcpOptions::symmetric_normals`]).
    symmetric: bool,
    /// Finite points of the source (the denominator of the inlier share).
    finite: usize,
}

impl SourcePoints {
    fn new(source: &PointCloud, options: &IcpOptions) -> Result<Self> {
        let finite = source.valid_count();
        if finite == 0 {
            return Err(Error::EmptyCloud { which: "source".into() });
        }
        let own = source.normals.as_ref().filter(|n| n.len() == source.len());
        let normals = if options.method != Method::Gicp {
            own.filter(|_| options.max_normal_angle_rad.is_some() || options.symmetric_normals).cloned()
        } else if let Some(n) = own {
            Some(n.clone())
        } else {
            let normal_options = NormalOptions { neighbourhood: options.normals, orientation: Orientation::SensorOr([0.0; 3]) };
            Some(estimate_normals(source, &normal_options)?.normals)
        };
        let ok = |i: usize| source.is_valid(i) && normals.as_ref().is_none_or(|n| n[i].iter().all(|v| v.is_finite()));
        let keep: Vec<usize> = (0..source.len()).filter(|&i| ok(i)).collect();
        let positions = keep.iter().map(|&i| source.positions[i]).collect();
        let normals: Option<Vec<[f32; 3]>> = normals.map(|n| keep.iter().map(|&i| unit(n[i])).collect());
        let min_normal_cos = options.max_normal_angle_rad.filter(|_| normals.is_some()).map(f64::cos);
        let symmetric = options.symmetric_normals && options.method == Method::PointToPlane && normals.is_some();
        Ok(Self { positions, normals, min_normal_cos, symmetric, finite })
    }
}

/// The source point `i` moved by `pose`, f64 and f32 (for the tree), target frame.
fn moved(points: &SourcePoints, i: usize, pose: &Isometry3<f64>) -> (Vector3<f64>, [f32; 3]) {
    let s = (pose * Point3::from(points.positions[i].map(f64::from))).coords;
    (s, [s.x as f32, s.y as f32, s.z as f32])
}

fn f64v(v: [f32; 3]) -> Vector3<f64> {
    Vector3::from(v.map(f64::from))
}

/// `v` scaled to unit length (normals read from files may not be; zero stays zero).
fn unit(v: [f32; 3]) -> [f32; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n > 0.0 {
        v.map(|c| c / n)
    } else {
        v
    }
}

/// The normal a point-to-plane residual of source point `i` and target point `j` is taken
/// along: the target's, or with [`IcpOptions::symmetric_normals`] the mean of it and the source
/// normal turned by `pose`; `None` when not finite.
fn plane_normal(points: &SourcePoints, i: usize, j: usize, pose: &Isometry3<f64>, target: &PreparedTarget) -> Option<Vector3<f64>> {
    let nt = target.normal(j).map(f64v).filter(|n| n.iter().all(|v| v.is_finite()))?;
    match points.normals.as_ref().filter(|_| points.symmetric) {
        Some(normals) => (pose.rotation * f64v(normals[i]) + nt).try_normalize(1e-6),
        None => Some(nt),
    }
}

/// No partner known for a source point yet (see [`partner`]).
const NO_HINT: u32 = u32::MAX;

/// The nearest target point within `max_dist` of source point `i` (at `s32`, moved by `pose`)
/// that passes the normal-angle check (when it applies). `hint` holds the previous iteration's
/// nearest target point of `i` ([`NO_HINT`] if none), where the search starts (a warm start:
/// poses change little between iterations, so few cells need a look), and is set to this one's.
fn partner(
    points: &SourcePoints,
    i: usize,
    s32: &[f32; 3],
    pose: &Isometry3<f64>,
    target: &PreparedTarget,
    max_dist: f32,
    hint: &mut u32,
) -> Option<usize> {
    let found = target.nearest_within_from(s32, max_dist, (*hint != NO_HINT).then_some(*hint as usize));
    *hint = found.map_or(NO_HINT, |(j, _)| j as u32);
    let (j, _) = found?;
    if let (Some(min_cos), Some(normals)) = (points.min_normal_cos, points.normals.as_ref()) {
        let ns = pose.rotation * f64v(normals[i]);
        let nt = f64v(target.normal(j)?);
        if ns.dot(&nt) < min_cos {
            return None;
        }
    }
    Some(j)
}

/// The normal equations of one iteration, about the target centroid `c`.
fn accumulate(
    points: &SourcePoints,
    target: &PreparedTarget,
    pose: &Isometry3<f64>,
    c: &Vector3<f64>,
    options: &IcpOptions,
    hints: &mut [u32],
) -> NormalEquations {
    let max_dist = options.max_correspondence_mm as f32;
    let kernel = options.kernel;
    // One pair's contribution, added in place (the sums are ≈ 350 bytes: a fold returning them by
    // value per point spent a tenth of the whole command copying them).
    let add = |sums: &mut NormalEquations, i: usize, hint: &mut u32| {
        let (s, s32) = moved(points, i, pose);
        let Some(j) = partner(points, i, &s32, pose, target, max_dist, hint) else { return };
        let (s, q) = (s - c, f64v(target.position(j)) - c);
        match options.method {
            Method::PointToPoint => {
                let w = kernel.weight((s - q).norm());
                sums.add_point_to_point(&s, &q, w);
            }
            Method::PointToPlane => {
                let Some(n) = plane_normal(points, i, j, pose, target) else { return };
                let w = kernel.weight(n.dot(&(s - q)));
                sums.add_point_to_plane(&s, &q, &n, w);
            }
            Method::Gicp => {
                let (Some(nq), Some(np)) = (target.normal(j).map(f64v), points.normals.as_ref().map(|n| f64v(n[i]))) else {
                    return;
                };
                let Some(m) = mahalanobis(&nq, &(pose.rotation * np)) else { return };
                let w = kernel.weight(equivalent_residual(&(s - q), &m));
                sums.add_gicp(&s, &q, &m, w);
            }
        }
    };
    hints
        .par_chunks_mut(CHUNK)
        .enumerate()
        .map(|(chunk, hints)| {
            let mut sums = NormalEquations::zero();
            for (k, hint) in hints.iter_mut().enumerate() {
                add(&mut sums, chunk * CHUNK + k, hint);
            }
            sums
        })
        .reduce(NormalEquations::zero, NormalEquations::merge)
}

/// Source points per parallel task of a matching pass.
const CHUNK: usize = 2048;

/// What the final matching pass measured.
struct Fit {
    count: usize,
    /// Σ r² of the report residual (point-to-point distance for point-to-point ICP, else the
    /// distance along the target normal), mm².
    squares: f64,
    /// Σ JᵀJ of point-to-point pairs at the target points, about the target origin.
    information: Matrix6<f64>,
    /// Σ JᵀJ of the report residuals, unweighted, about the target centroid (what the
    /// geometry constrains).
    geometry: Matrix6<f64>,
}

/// The final pass: inliers, their residuals and the information matrix.
fn evaluate(
    points: &SourcePoints,
    target: &PreparedTarget,
    pose: &Isometry3<f64>,
    c: &Vector3<f64>,
    options: &IcpOptions,
    hints: &mut [u32],
) -> Fit {
    let max_dist = options.max_correspondence_mm as f32;
    let zero = || (NormalEquations::zero(), NormalEquations::zero());
    let add = |(info, geometry): &mut (NormalEquations, NormalEquations), i: usize, hint: &mut u32| {
        let (s, s32) = moved(points, i, pose);
        let Some(j) = partner(points, i, &s32, pose, target, max_dist, hint) else { return };
        let q = f64v(target.position(j));
        match target.normal(j) {
            Some(_) if options.method != Method::PointToPoint => {
                let Some(n) = plane_normal(points, i, j, pose, target) else { return };
                geometry.add_point_to_plane(&(s - c), &(q - c), &n, 1.0);
            }
            _ => geometry.add_point_to_point(&(s - c), &(q - c), 1.0),
        }
        info.add_point_to_point(&q, &q, 1.0);
    };
    let (info, geometry) = hints
        .par_chunks_mut(CHUNK)
        .enumerate()
        .map(|(chunk, hints)| {
            let mut sums = zero();
            for (k, hint) in hints.iter_mut().enumerate() {
                add(&mut sums, chunk * CHUNK + k, hint);
            }
            sums
        })
        .reduce(zero, |a, b| (a.0.merge(b.0), a.1.merge(b.1)));
    Fit { count: geometry.count, squares: geometry.squares, information: info.hessian, geometry: geometry.hessian }
}

/// A Hessian of left perturbations about `c` re-expressed about the origin: the Jacobian row
/// about the origin is `[p × n, n] = A [(p − c) × n, n]` with `A = [[I, [c]×], [0, I]]`, so the
/// Hessian becomes `A H Aᵀ`.
fn about_origin(hessian: &Matrix6<f64>, c: &Vector3<f64>) -> Matrix6<f64> {
    let mut a = Matrix6::identity();
    a.fixed_view_mut::<3, 3>(0, 3).copy_from(&c.cross_matrix());
    a * hessian * a.transpose()
}
