//! Global optimisation of a [`PoseGraph`]: Levenberg–Marquardt over SE(3) (6 parameters per free
//! node, dense f64 normal equations — fine for N ≤ ~50 scans), loop edges weighed by a line
//! process, loop edges that disagree pruned, and a second pass without them (Choi, Zhou and
//! Koltun 2015; the scheme of Open3D's `global_optimization` with `edge_prune_threshold` 0.25).
//!
//! The line process of a loop edge with cost `s = eᵀΛe` is `l = (μ / (μ + s))²`, the minimiser of
//! `l·s + μ(√l − 1)²`; putting it back gives the robust cost `μ s / (μ + s)` that the LM steps
//! minimise (by re-weighting with `l`). `μ = loop_preference · max_correspondence_mm² · mean
//! translational information of the edges`, as Open3D sets it (its information's (5,5) entry is
//! the correspondence count), so a loop edge is pruned (`l < 0.25`) roughly when it disagrees with
//! the rest by more than the ICP's correspondence distance along a well-measured direction.
//!
//! Each node moves by a left perturbation `T ← exp(ξ) T` in the reference frame; the Jacobians
//! of an edge's residual are `±Ad(reference_from_scan_j⁻¹)` (first order in the residual).

use nalgebra::{DMatrix, DVector, Isometry3, Matrix6, Vector6};

use crate::pose_graph::{adjoint, edge_residual, EdgeKind, PoseGraph};
use crate::{isometry_from_twist, Error, Result};

/// Parameters of [`optimize_pose_graph`].
#[derive(Debug, Clone, PartialEq)]
pub struct PoseGraphOptions {
    /// Most Levenberg–Marquardt iterations per pass (default 100).
    pub max_iterations: usize,
    /// The pairwise registration's correspondence distance, mm (scales the line process; default
    /// 1.0).
    pub max_correspondence_mm: f64,
    /// Preference for keeping loop edges (Open3D's `preference_loop_closure`; default 1.0).
    pub loop_preference: f64,
    /// Loop edges whose line-process weight ends the first pass below this are pruned (0 … 1;
    /// default 0.25).
    pub edge_prune_threshold: f64,
}

impl Default for PoseGraphOptions {
    fn default() -> Self {
        Self { max_iterations: 100, max_correspondence_mm: 1.0, loop_preference: 1.0, edge_prune_threshold: 0.25 }
    }
}

/// The optimised graph.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseGraphSolution {
    /// Optimised `reference_from_scan` per scan (mm); entry 0 as given.
    pub reference_from_scan: Vec<Isometry3<f64>>,
    /// Line-process weight of each edge after the last pass (1 for odometry, 0 for pruned).
    pub weights: Vec<f64>,
    /// Whether each edge was pruned after the first pass.
    pub pruned: Vec<bool>,
    /// Covariance of each node's pose (left perturbation about the reference frame's origin,
    /// order ω rad, v mm) from the final normal equations; zero for node 0. Meaningful when the
    /// edges' information matrices are true inverse covariances.
    pub covariance: Vec<Matrix6<f64>>,
    /// Robust cost `Σ s (odometry) + Σ μ s / (μ + s) (loops)` of the initial poses, all edges.
    pub initial_cost: f64,
    /// The same cost of the final poses over the edges kept.
    pub final_cost: f64,
    /// LM iterations of both passes.
    pub iterations: usize,
}

/// Optimises `graph` (see the module documentation). Errors: a bad edge or parameter, or scans
/// that no edge links to scan 0 ([`Error::Disconnected`]), before or after pruning.
pub fn optimize_pose_graph(graph: &PoseGraph, options: &PoseGraphOptions) -> Result<PoseGraphSolution> {
    check_options(options)?;
    graph.validate()?;
    let unreached = graph.unreached(|_| true);
    if !unreached.is_empty() {
        return Err(Error::Disconnected { unreached, note: String::new() });
    }
    let edges = graph.edges.len();
    let translational: f64 =
        graph.edges.iter().map(|e| (e.information[(3, 3)] + e.information[(4, 4)] + e.information[(5, 5)]) / 3.0).sum();
    let mean_translational = if edges > 0 { translational / edges as f64 } else { 0.0 };
    let mu = options.loop_preference * options.max_correspondence_mm.powi(2) * mean_translational;
    let all = vec![true; edges];
    let mut poses = graph.reference_from_scan.clone();
    let initial_cost = cost(graph, &poses, &all, mu);
    let first = lm_pass(graph, &mut poses, &all, mu, options.max_iterations);
    let weights = line_process(graph, &poses, &all, mu);
    let pruned: Vec<bool> =
        graph.edges.iter().zip(&weights).map(|(e, &w)| e.kind == EdgeKind::Loop && w < options.edge_prune_threshold).collect();
    let kept: Vec<bool> = pruned.iter().map(|p| !p).collect();
    let unreached = graph.unreached(|index| kept[index]);
    if !unreached.is_empty() {
        return Err(Error::Disconnected { unreached, note: " after pruning the loop edges that disagree with the rest".into() });
    }
    let second = if pruned.iter().any(|&p| p) { lm_pass(graph, &mut poses, &kept, mu, options.max_iterations) } else { 0 };
    let weights = line_process(graph, &poses, &kept, mu);
    let covariance = node_covariance(graph, &poses, &kept, mu);
    let final_cost = cost(graph, &poses, &kept, mu);
    Ok(PoseGraphSolution { reference_from_scan: poses, weights, pruned, covariance, initial_cost, final_cost, iterations: first + second })
}

fn check_options(options: &PoseGraphOptions) -> Result<()> {
    let bad = |what: &'static str, value: f64, why: &str| Err(Error::BadParameter { what, value, why: why.into() });
    if !(options.max_correspondence_mm.is_finite() && options.max_correspondence_mm > 0.0) {
        return bad("max_correspondence_mm", options.max_correspondence_mm, "must be finite and > 0");
    }
    if !(options.loop_preference.is_finite() && options.loop_preference > 0.0) {
        return bad("loop_preference", options.loop_preference, "must be finite and > 0");
    }
    if !(0.0..=1.0).contains(&options.edge_prune_threshold) {
        return bad("edge_prune_threshold", options.edge_prune_threshold, "must be within 0 … 1");
    }
    if options.max_iterations == 0 {
        return bad("max_iterations", 0.0, "must be ≥ 1");
    }
    Ok(())
}

/// `eᵀΛe` of an edge.
fn edge_cost(graph: &PoseGraph, index: usize, poses: &[Isometry3<f64>]) -> (Vector6<f64>, f64) {
    let edge = &graph.edges[index];
    let residual = edge_residual(edge, poses);
    (residual, residual.dot(&(edge.information * residual)))
}

fn robust(kind: EdgeKind, s: f64, mu: f64) -> (f64, f64) {
    match kind {
        EdgeKind::Odometry => (s, 1.0),
        // mu = 0 only when every information matrix has no translational part: no line process.
        EdgeKind::Loop if mu > 0.0 => (mu * s / (mu + s), (mu / (mu + s)).powi(2)),
        EdgeKind::Loop => (s, 1.0),
    }
}

fn cost(graph: &PoseGraph, poses: &[Isometry3<f64>], active: &[bool], mu: f64) -> f64 {
    (0..graph.edges.len()).filter(|&i| active[i]).map(|i| robust(graph.edges[i].kind, edge_cost(graph, i, poses).1, mu).0).sum()
}

fn line_process(graph: &PoseGraph, poses: &[Isometry3<f64>], active: &[bool], mu: f64) -> Vec<f64> {
    (0..graph.edges.len()).map(|i| if active[i] { robust(graph.edges[i].kind, edge_cost(graph, i, poses).1, mu).1 } else { 0.0 }).collect()
}

/// The weighted Gauss–Newton normal equations over the free nodes 1 … N−1.
fn normal_equations(graph: &PoseGraph, poses: &[Isometry3<f64>], active: &[bool], mu: f64) -> (DMatrix<f64>, DVector<f64>) {
    let dim = 6 * (poses.len() - 1);
    let mut hessian = DMatrix::zeros(dim, dim);
    let mut gradient = DVector::zeros(dim);
    for (index, edge) in graph.edges.iter().enumerate().filter(|(i, _)| active[*i]) {
        let (residual, s) = edge_cost(graph, index, poses);
        let weight = robust(edge.kind, s, mu).1;
        let ad = adjoint(&poses[edge.target].inverse());
        let info = weight * edge.information;
        // d e / d ξ_source = Ad, d e / d ξ_target = −Ad.
        let blocks = [(edge.source, ad), (edge.target, -ad)];
        for &(a, ja) in &blocks {
            if a == 0 {
                continue;
            }
            let ra = 6 * (a - 1);
            let g: Vector6<f64> = ja.transpose() * info * residual;
            let mut rows = gradient.fixed_rows_mut::<6>(ra);
            rows += g;
            for &(b, jb) in &blocks {
                if b == 0 {
                    continue;
                }
                let rb = 6 * (b - 1);
                let h: Matrix6<f64> = ja.transpose() * info * jb;
                let mut view = hessian.fixed_view_mut::<6, 6>(ra, rb);
                view += h;
            }
        }
    }
    (hessian, gradient)
}

/// One LM pass; returns the iterations run.
fn lm_pass(graph: &PoseGraph, poses: &mut [Isometry3<f64>], active: &[bool], mu: f64, max_iterations: usize) -> usize {
    if poses.len() < 2 {
        return 0;
    }
    let mut current = cost(graph, poses, active, mu);
    let mut lambda = 1e-6;
    let mut iterations = 0;
    while iterations < max_iterations {
        iterations += 1;
        let (hessian, gradient) = normal_equations(graph, poses, active, mu);
        let mut accepted = false;
        while lambda < 1e12 {
            let mut damped = hessian.clone();
            for k in 0..damped.nrows() {
                damped[(k, k)] += lambda * hessian[(k, k)].max(1e-12);
            }
            let Some(cholesky) = damped.cholesky() else {
                lambda *= 10.0;
                continue;
            };
            let step = cholesky.solve(&(-&gradient));
            let trial: Vec<Isometry3<f64>> = poses
                .iter()
                .enumerate()
                .map(|(node, pose)| {
                    if node == 0 {
                        *pose
                    } else {
                        isometry_from_twist(&Vector6::from_iterator(step.rows(6 * (node - 1), 6).iter().copied())) * pose
                    }
                })
                .collect();
            let trial_cost = cost(graph, &trial, active, mu);
            if trial_cost <= current {
                let decrease = current - trial_cost;
                poses.copy_from_slice(&trial);
                let small = step.amax() < 1e-13 || decrease <= 1e-15 * current.max(f64::MIN_POSITIVE);
                current = trial_cost;
                lambda = (lambda / 10.0).max(1e-12);
                accepted = true;
                if small {
                    return iterations;
                }
                break;
            }
            lambda *= 10.0;
        }
        if !accepted {
            break;
        }
    }
    iterations
}

fn node_covariance(graph: &PoseGraph, poses: &[Isometry3<f64>], active: &[bool], mu: f64) -> Vec<Matrix6<f64>> {
    let mut covariance = vec![Matrix6::zeros(); poses.len()];
    if poses.len() < 2 {
        return covariance;
    }
    let (hessian, _) = normal_equations(graph, poses, active, mu);
    if let Some(inverse) = hessian.cholesky().map(|c| c.inverse()) {
        for (node, block) in covariance.iter_mut().enumerate().skip(1) {
            *block = inverse.fixed_view::<6, 6>(6 * (node - 1), 6 * (node - 1)).into_owned();
        }
    }
    covariance
}
