//! The pose graph on synthetic graphs with exact truth: six scans around a part, odometry and
//! loop edges whose noise is drawn from their own information matrices.
#![allow(clippy::needless_range_loop)] // scans are indexed by number in several arrays at once

use nalgebra::{Cholesky, Isometry3, Matrix6, Vector6};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use swath_register::pose_graph::twist_from_isometry;
use swath_register::{isometry_from_twist, optimize_pose_graph, EdgeKind, Error, PoseGraph, PoseGraphEdge, PoseGraphOptions};

const SCANS: usize = 6;

/// `reference_from_scan` of scan k: a sensor frame turned 60° · k about the part's z axis, 150 mm
/// out, slightly tilted (independent of the code under test).
fn truth() -> Vec<Isometry3<f64>> {
    (0..SCANS)
        .map(|k| {
            let angle = k as f64 * std::f64::consts::FRAC_PI_3;
            let about_part = isometry_from_twist(&Vector6::new(0.0, 0.0, angle, 0.0, 0.0, 0.0));
            let tilt = isometry_from_twist(&Vector6::new(0.05 * k as f64, -0.1, 0.0, 150.0, 0.0, 20.0));
            let pose = about_part * tilt;
            if k == 0 {
                Isometry3::identity()
            } else {
                truth_base().inverse() * pose
            }
        })
        .collect()
}

fn truth_base() -> Isometry3<f64> {
    isometry_from_twist(&Vector6::new(0.0, -0.1, 0.0, 150.0, 0.0, 20.0))
}

/// An information matrix like an ICP's of a curved part: anisotropic, correlated, in units of
/// 1/rad² and 1/mm² (σ ≈ 0.2 mrad and 5 … 20 µm).
fn information(seed: u64) -> Matrix6<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let sigmas: [f64; 6] = [2e-4, 3e-4, 1.5e-4, 0.005, 0.01, 0.02];
    let mut factor = Matrix6::zeros();
    for i in 0..6 {
        factor[(i, i)] = 1.0 / sigmas[i];
        for j in 0..i {
            let n: f64 = StandardNormal.sample(&mut rng);
            factor[(i, j)] = 0.2 * n / (sigmas[i] * sigmas[j]).sqrt();
        }
    }
    factor * factor.transpose()
}

/// Pairs (source, target): the odometry chain and loops (i, i + 2) and (5, 0).
fn pairs() -> Vec<(usize, usize, EdgeKind)> {
    let mut pairs: Vec<_> = (0..SCANS - 1).map(|i| (i, i + 1, EdgeKind::Odometry)).collect();
    pairs.extend((0..SCANS - 2).map(|i| (i, i + 2, EdgeKind::Loop)));
    pairs.push((5, 0, EdgeKind::Loop));
    pairs
}

/// A graph with measurements `exp(δ) · truth` (δ drawn with covariance Λ⁻¹, left perturbation
/// in the target frame, as the convention says) and initial poses chained from the noisy odometry.
fn graph(seed: u64, noise: bool) -> PoseGraph {
    let truth = truth();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let edges: Vec<PoseGraphEdge> = pairs()
        .into_iter()
        .enumerate()
        .map(|(k, (source, target, kind))| {
            let info = information(seed * 100 + k as u64);
            let exact = truth[target].inverse() * truth[source];
            let delta = if noise {
                let covariance = info.try_inverse().expect("invertible");
                let factor = Cholesky::new(covariance).expect("positive definite").l();
                let z = Vector6::from_fn(|_, _| StandardNormal.sample(&mut rng));
                factor * z
            } else {
                Vector6::zeros()
            };
            PoseGraphEdge { source, target, target_from_source: isometry_from_twist(&delta) * exact, information: info, kind }
        })
        .collect();
    let mut poses = vec![Isometry3::identity(); SCANS];
    for i in 1..SCANS {
        let edge = &edges[i - 1];
        poses[i] = poses[i - 1] * edge.target_from_source.inverse();
    }
    // A worse start than odometry: 0.5 mm / 0.3° more on every free node.
    for (i, pose) in poses.iter_mut().enumerate().skip(1) {
        let s = if i % 2 == 0 { 1.0 } else { -1.0 };
        *pose = isometry_from_twist(&Vector6::new(0.005 * s, 0.003, -0.002 * s, 0.5 * s, -0.3, 0.2)) * *pose;
    }
    PoseGraph { reference_from_scan: poses, edges }
}

/// Joint Mahalanobis distance of all free nodes' errors to the truth, with the optimiser's
/// covariance blocks treated as independent per node (a conservative check), and the largest
/// position error, mm.
fn errors(solution: &[Isometry3<f64>], covariance: &[Matrix6<f64>]) -> (f64, f64) {
    let truth = truth();
    let mut chi2 = 0.0;
    let mut worst: f64 = 0.0;
    for k in 1..SCANS {
        let error = twist_from_isometry(&(solution[k] * truth[k].inverse()));
        let inverse = covariance[k].try_inverse().expect("covariance invertible");
        chi2 += error.dot(&(inverse * error));
        worst = worst.max((solution[k].translation.vector - truth[k].translation.vector).norm());
    }
    (chi2, worst)
}

#[test]
fn exact_edges_give_the_exact_truth() {
    let solution = optimize_pose_graph(&graph(1, false), &PoseGraphOptions::default()).expect("solves");
    let truth = truth();
    for k in 0..SCANS {
        let error = solution.reference_from_scan[k] * truth[k].inverse();
        assert!(error.translation.vector.norm() < 1e-9 && error.rotation.angle() < 1e-11, "scan {k}: {error}");
    }
    assert!(solution.pruned.iter().all(|p| !p));
    assert!(solution.final_cost < 1e-12 && solution.initial_cost > 1e3, "{} → {}", solution.initial_cost, solution.final_cost);
}

/// Over 20 noisy graphs the errors stay within what the information says: the per-node χ² summed
/// over the five free nodes (30 degrees of freedom) averages near 30 and none is beyond the
/// 99.9 % point of χ²(30) = 59.7; no consistent loop edge is pruned.
#[test]
fn noisy_consistent_edges_converge_within_their_information() {
    let mut total = 0.0;
    let mut worst_mm: f64 = 0.0;
    for seed in 1..=20 {
        let solution = optimize_pose_graph(&graph(seed, true), &PoseGraphOptions::default()).expect("solves");
        assert!(solution.pruned.iter().all(|p| !p), "seed {seed}: {:?}", solution.weights);
        let (chi2, worst) = errors(&solution.reference_from_scan, &solution.covariance);
        assert!(chi2 < 59.7, "seed {seed}: χ² {chi2}");
        total += chi2;
        worst_mm = worst_mm.max(worst);
    }
    let mean = total / 20.0;
    // Measured: mean χ² 32.3 (30 expected), worst position error of a scan origin 0.101 mm (150 mm
    // from the part, so mostly the 0.2 mrad rotational noise times the lever arm).
    assert!((25.0..40.0).contains(&mean), "mean χ² {mean}");
    assert!(worst_mm < 0.12, "worst position error {worst_mm} mm");
    eprintln!("mean χ² {mean:.2}, worst position error {worst_mm:.4} mm");
}

/// One loop edge corrupted by 3 mm / 2° is pruned, and the result equals the optimum of the graph
/// without that edge.
#[test]
fn a_corrupted_loop_edge_is_pruned_and_does_not_move_the_result() {
    let clean = graph(7, true);
    let corrupted_edge = clean.edges.iter().position(|e| e.kind == EdgeKind::Loop && e.source == 2).expect("loop 2 → 4");
    let mut corrupted = clean.clone();
    let bad = &mut corrupted.edges[corrupted_edge];
    bad.target_from_source = isometry_from_twist(&Vector6::new(0.0, 0.035, 0.0, 3.0, 0.0, -1.0)) * bad.target_from_source;
    let solution = optimize_pose_graph(&corrupted, &PoseGraphOptions::default()).expect("solves");
    let pruned: Vec<usize> = (0..solution.pruned.len()).filter(|&i| solution.pruned[i]).collect();
    assert_eq!(pruned, vec![corrupted_edge], "weights {:?}", solution.weights);
    let mut without = clean.clone();
    without.edges.remove(corrupted_edge);
    let reference = optimize_pose_graph(&without, &PoseGraphOptions::default()).expect("solves");
    for k in 0..SCANS {
        let difference = solution.reference_from_scan[k] * reference.reference_from_scan[k].inverse();
        assert!(difference.translation.vector.norm() < 1e-6 && difference.rotation.angle() < 1e-8, "scan {k}: {difference}");
    }
    let (chi2, _) = errors(&solution.reference_from_scan, &solution.covariance);
    assert!(chi2 < 59.7, "χ² {chi2}");
}

#[test]
fn a_disconnected_graph_is_a_clear_error() {
    let mut disconnected = graph(3, true);
    // Keep only edges among {0, 1, 2} and between {3, 4}; scan 5 and the pair 3-4 are cut off.
    disconnected.edges.retain(|e| (e.source < 3 && e.target < 3) || (e.source.min(e.target) == 3 && e.source.max(e.target) == 4));
    let error = optimize_pose_graph(&disconnected, &PoseGraphOptions::default()).expect_err("disconnected");
    match &error {
        Error::Disconnected { unreached, .. } => assert_eq!(unreached, &vec![3, 4, 5]),
        other => panic!("{other}"),
    }
    assert!(error.to_string().contains("[3, 4, 5]"), "{error}");
}

#[test]
fn bad_parameters_are_refused() {
    let g = graph(2, false);
    for options in [
        PoseGraphOptions { edge_prune_threshold: 1.5, ..Default::default() },
        PoseGraphOptions { max_correspondence_mm: 0.0, ..Default::default() },
        PoseGraphOptions { loop_preference: f64::NAN, ..Default::default() },
        PoseGraphOptions { max_iterations: 0, ..Default::default() },
    ] {
        assert!(matches!(optimize_pose_graph(&g, &options), Err(Error::BadParameter { .. })), "{options:?}");
    }
    let single = PoseGraph { reference_from_scan: vec![Isometry3::identity()], edges: vec![] };
    let solution = optimize_pose_graph(&single, &PoseGraphOptions::default()).expect("one scan is its own reference");
    assert_eq!(solution.reference_from_scan, vec![Isometry3::identity()]);
}
