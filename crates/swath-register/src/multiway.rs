//! Multiway registration of N scans that are already roughly in one frame (as a robot poses its
//! sweeps): voxel each scan, normals toward the sensor, find the overlapping pairs, register
//! each pair (coarse then fine point-to-plane ICP, rayon over pairs), build a pose graph of
//! odometry edges (i, i + 1) and loop edges with their information matrices, optimise and prune
//! it ([`optimize_pose_graph`]), then refine: ICP of every kept pair again from the optimised
//! relative poses, and optimise once more (three passes by default).
//!
//! The steel node's overlaps are dominated by one flange plane, so the pairwise ICP runs with
//! [`WeakDirections::Constrain`]: each pair solves only the directions its overlap measures above
//! the noise of the normals, and reports the point-to-plane information of those alone; the
//! graph fixes the weak ones from the other edges, and each refinement pass starts them at the
//! graph's estimate. What biased the pairs on the twin is kept out: correspondences whose
//! normals differ by more than 30° (a flange's edge face matched onto the top face), points whose
//! neighbourhood is not planar (voxels and normals that blend two faces at a crease), and the
//! tangent-plane error on curved surfaces (residuals along the mean of both normals). A scan
//! that sees nothing but a plane keeps its input pose within that plane (no data measures it);
//! a scan whose own surfaces fix a direction that none of its pairs measures is refused
//! with the figures (its features matched nothing: `multiway_unmatched.rs`).
//!
//! Frames: every input is in one common frame (mm), with its own error; the result is
//! `reference_from_scan` per input, mapping input i's coordinates into the frame of input 0 (the
//! first is the identity). A pair that cannot be registered (too little overlap, a start too far
//! off) leaves no edge; a scan that then links to scan 0 by no edge is an
//! [`Error::Disconnected`] whose note carries each failed pair's figures — never a silently wrong
//! pose. So is a scan whose pairs overlap at the start yet fail (it reached the graph through an
//! edge that slid along a weak direction).

use nalgebra::{Isometry3, Point3};
use rayon::prelude::*;
use swath_cloud::PointCloud;
use swath_filter::{estimate_normals, voxel_downsample, Neighbourhood, NormalOptions, Orientation};

use crate::degenerate::WeakDirections;
use crate::icp::{icp_prepared, IcpOptions, InformationFrom};
use crate::multiway_unmatched::{refuse_unmatched, OwnGeometry};
use crate::pose_graph::{EdgeKind, PoseGraph, PoseGraphEdge};
use crate::pose_graph_optimize::{optimize_pose_graph, PoseGraphOptions};
use crate::registration::Registration;
use crate::target::PreparedTarget;
use crate::{Error, Result};

/// Parameters of [`multiway`].
#[derive(Debug, Clone, PartialEq)]
pub struct MultiwayOptions {
    /// Voxel edge of the downsampling before registration, mm (> 0; default 0.5).
    pub voxel_mm: f64,
    /// Neighbours of the normals (default the 30 nearest within 1.5 mm), oriented toward each
    /// point's sensor position.
    pub normals: Neighbourhood,
    /// The first ICP of each pair (default [`IcpOptions::default`]: point-to-plane, Huber 0.1 mm,
    /// 1.0 mm correspondences, but weak directions constrained, the point-to-plane information
    /// matrix, pairs whose normals differ by more than 30° refused and residuals along the mean
    /// of both normals). Its `normals` are replaced by [`MultiwayOptions::normals`] (they set the
    /// normals' noise floor).
    pub coarse: IcpOptions,
    /// The second ICP of each pair and the refinement (default the same with 100 iterations).
    pub fine: IcpOptions,
    /// Loop pairs are registered only when at least this share of a sample of the source lies
    /// within the coarse distance of the target (0 … 1; default 0.1). Odometry pairs always are.
    pub min_overlap_share: f64,
    /// The pose graph's options (its correspondence distance is set to the fine distance).
    pub pose_graph: PoseGraphOptions,
    /// Points whose neighbourhood's surface variation `λ0 / (λ0 + λ1 + λ2)` exceeds this take
    /// no part in the registration (their normal is left NaN): at a crease (a flange's edge, a
    /// tube's end) the voxel centroids and the normals blend two faces, and their
    /// point-to-plane residuals pull a pair off the truth along its weak directions. Flat and
    /// gently curved surfaces sit near the noise floor (≈ 1e-4); default 0.003.
    pub max_surface_variation: f64,
    /// Run the refinement pass (default true).
    pub refine: bool,
    /// How many refinement passes (≥ 1 when `refine`; default 3). The pairs' weak directions stay
    /// where each pass starts them, at the graph's estimate, so repeating lets the strong
    /// directions of every pair and the graph agree.
    pub refinement_passes: usize,
}

impl Default for MultiwayOptions {
    fn default() -> Self {
        // Weak directions (an overlap dominated by one plane) are solved in the constrained
        // subspace and reported through the point-to-plane information: the graph fixes them.
        // Correspondences across a crease (a point on a face the target did not see matched to
        // the neighbouring face) are refused by their normals; residuals along the mean of both
        // normals leave curved surfaces (the tube, the post's corners) unbiased.
        let coarse = IcpOptions {
            weak_directions: WeakDirections::Constrain,
            information: InformationFrom::PointToPlane,
            max_normal_angle_rad: Some(30f64.to_radians()),
            symmetric_normals: true,
            ..IcpOptions::default()
        };
        let fine = IcpOptions { max_iterations: 100, ..coarse };
        Self {
            voxel_mm: 0.5,
            normals: Neighbourhood::Hybrid { radius_mm: 1.5, max_nn: 30 },
            coarse,
            fine,
            min_overlap_share: 0.1,
            max_surface_variation: 0.003,
            pose_graph: PoseGraphOptions::default(),
            refine: true,
            refinement_passes: 3,
        }
    }
}

/// What became of one tried pair.
#[derive(Debug, Clone, PartialEq)]
pub struct MultiwayEdge {
    /// Source scan i.
    pub source: usize,
    /// Target scan j.
    pub target: usize,
    /// Odometry (j = i + 1) or loop.
    pub kind: EdgeKind,
    /// Sampled share of the source within the coarse distance of the target at the start.
    pub overlap_share: f64,
    /// Point-to-plane RMS of the last ICP of the pair, mm (NaN when it failed).
    pub rms_mm: f64,
    /// Inlier share of the last ICP of the pair (NaN when it failed).
    pub inlier_share: f64,
    /// Line-process weight after the last optimisation (0 when pruned or failed).
    pub weight: f64,
    /// Pruned by the pose graph as disagreeing with the rest.
    pub pruned: bool,
    /// Why the pair gave no edge (the ICP's error, with its figures), `None` when it did.
    pub failure: Option<String>,
    /// The last ICP's `target_from_source` (input i into input j's frame, mm), `None` when it
    /// failed.
    pub target_from_source: Option<Isometry3<f64>>,
}

/// The registered scans.
#[derive(Debug, Clone, PartialEq)]
pub struct Multiway {
    /// Per input, maps its coordinates (mm) into the frame of input 0; entry 0 is the identity.
    pub reference_from_scan: Vec<Isometry3<f64>>,
    /// Every pair tried.
    pub edges: Vec<MultiwayEdge>,
    /// Point-to-plane RMS over the kept pairs' overlaps (voxelled source onto target, within the
    /// coarse distance) with the input poses, mm.
    pub rms_before_mm: f64,
    /// The same with the registered poses, mm.
    pub rms_after_mm: f64,
    /// Points of each voxelled scan.
    pub voxelled_points: Vec<usize>,
}

/// Registers `scans` (see the module documentation).
pub fn multiway(scans: &[PointCloud], options: &MultiwayOptions) -> Result<Multiway> {
    check(scans, options)?;
    // The ICPs judge the normals' noise by the neighbourhood the targets' normals come from.
    let coarse = IcpOptions { normals: options.normals, ..options.coarse };
    let fine = IcpOptions { normals: options.normals, ..options.fine };
    let options = &MultiwayOptions { coarse, fine, ..options.clone() };
    let prepared: Vec<(PointCloud, PreparedTarget)> =
        scans.par_iter().enumerate().map(|(i, scan)| prepare(scan, i, options)).collect::<Result<_>>()?;
    let n = scans.len();
    let identity = vec![Isometry3::identity(); n];
    let candidates: Vec<(usize, usize, EdgeKind, f64)> = (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .collect::<Vec<_>>()
        .into_par_iter()
        .filter_map(|(i, j)| {
            let kind = if j == i + 1 { EdgeKind::Odometry } else { EdgeKind::Loop };
            let share = overlap_share(&prepared[i].0, &prepared[j].1, options.coarse.max_correspondence_mm);
            (kind == EdgeKind::Odometry || share >= options.min_overlap_share).then_some((i, j, kind, share))
        })
        .collect();
    let first: Vec<Result<Registration>> = candidates
        .par_iter()
        .map(|&(i, j, _, _)| {
            let coarse = icp_prepared(&prepared[i].0, &prepared[j].1, &Isometry3::identity(), &options.coarse)?;
            icp_prepared(&prepared[i].0, &prepared[j].1, &coarse.target_from_source, &options.fine)
        })
        .collect();
    let graph_options = PoseGraphOptions { max_correspondence_mm: options.fine.max_correspondence_mm, ..options.pose_graph.clone() };
    let (mut poses, mut registrations, mut solution) = solve(&candidates, first, &identity, &graph_options)?;
    for _ in 0..if options.refine { options.refinement_passes.max(1) } else { 0 } {
        let again: Vec<Result<Registration>> = candidates
            .par_iter()
            .zip(registrations.into_par_iter())
            .map(|(&(i, j, _, _), previous)| {
                previous?;
                let start = poses[j].inverse() * poses[i];
                icp_prepared(&prepared[i].0, &prepared[j].1, &start, &options.fine)
            })
            .collect();
        (poses, registrations, solution) = solve(&candidates, again, &poses, &graph_options)?;
    }
    refuse_inconsistent(&candidates, &registrations, options.min_overlap_share)?;
    let own: Vec<OwnGeometry> = prepared.iter().map(|(cloud, _)| OwnGeometry::of(cloud)).collect();
    let pairs: Vec<(usize, usize, f64)> = candidates.iter().map(|&(i, j, _, share)| (i, j, share)).collect();
    refuse_unmatched(&pairs, &registrations, &own)?;
    let kept: Vec<(usize, usize)> = candidates
        .iter()
        .zip(&registrations)
        .zip(&solution.1)
        .filter(|((_, r), &pruned)| r.is_ok() && !pruned)
        .map(|((&(i, j, _, _), _), _)| (i, j))
        .collect();
    let rms = |poses: &[Isometry3<f64>]| pooled_rms(&prepared, &kept, poses, options.coarse.max_correspondence_mm);
    let edges = candidates
        .iter()
        .zip(&registrations)
        .enumerate()
        .map(|(k, (&(source, target, kind, overlap_share), r))| MultiwayEdge {
            source,
            target,
            kind,
            overlap_share,
            rms_mm: r.as_ref().map_or(f64::NAN, |r| r.rms_mm),
            inlier_share: r.as_ref().map_or(f64::NAN, |r| r.inlier_share),
            weight: solution.0[k],
            pruned: solution.1[k],
            failure: r.as_ref().err().map(ToString::to_string),
            target_from_source: r.as_ref().ok().map(|r| r.target_from_source),
        })
        .collect();
    Ok(Multiway {
        rms_before_mm: rms(&identity),
        rms_after_mm: rms(&poses),
        reference_from_scan: poses,
        edges,
        voxelled_points: prepared.iter().map(|(c, _)| c.len()).collect(),
    })
}

/// Per candidate pair: its line-process weight and pruned flag (failed pairs: 0, false).
type EdgeOutcome = (Vec<f64>, Vec<bool>);

/// Optimised poses, the pairs' registrations (as given) and their outcome in the graph.
type Solved = (Vec<Isometry3<f64>>, Vec<Result<Registration>>, EdgeOutcome);

/// Builds the graph of the pairs that registered and optimises it from `start`.
fn solve(
    candidates: &[(usize, usize, EdgeKind, f64)],
    registrations: Vec<Result<Registration>>,
    start: &[Isometry3<f64>],
    options: &PoseGraphOptions,
) -> Result<Solved> {
    let mut edges = Vec::new();
    let mut index = Vec::new();
    for (k, (&(source, target, kind, _), r)) in candidates.iter().zip(&registrations).enumerate() {
        if let Ok(r) = r {
            edges.push(PoseGraphEdge { source, target, target_from_source: r.target_from_source, information: r.information, kind });
            index.push(k);
        }
    }
    let graph = PoseGraph { reference_from_scan: start.to_vec(), edges };
    let unreached = graph.unreached(|_| true);
    if !unreached.is_empty() {
        let failures: Vec<String> = candidates
            .iter()
            .zip(&registrations)
            .filter_map(|(&(i, j, _, share), r)| {
                r.as_ref().err().map(|e| format!("scan {i} → {j} (sampled overlap {:.1} %): {e}", 100.0 * share))
            })
            .collect();
        let note = if failures.is_empty() { String::new() } else { format!("; pairs that failed: {}", failures.join("; ")) };
        return Err(Error::Disconnected { unreached, note });
    }
    let solution = optimize_pose_graph(&graph, options)?;
    let mut weights = vec![0.0; candidates.len()];
    let mut pruned = vec![false; candidates.len()];
    for (e, &k) in index.iter().enumerate() {
        weights[k] = solution.weights[e];
        pruned[k] = solution.pruned[e];
    }
    Ok((solution.reference_from_scan, registrations, (weights, pruned)))
}

/// With weak directions constrained, a pair can register with a start far off along a weak
/// direction (a scan slid along the beam) and reach the graph through that edge alone. Its
/// other pairs, which overlap by at least `min_share` at the start, then fail: the scans named
/// most by such failures are refused, with every failed pair's figures.
fn refuse_inconsistent(candidates: &[(usize, usize, EdgeKind, f64)], registrations: &[Result<Registration>], min_share: f64) -> Result<()> {
    let failed: Vec<(usize, usize, f64, String)> = candidates
        .iter()
        .zip(registrations)
        .filter(|((_, _, _, share), _)| *share >= min_share)
        .filter_map(|(&(i, j, _, share), r)| r.as_ref().err().map(|e| (i, j, share, e.to_string())))
        .collect();
    if failed.is_empty() {
        return Ok(());
    }
    let mut count = std::collections::BTreeMap::new();
    for (i, j, _, _) in &failed {
        *count.entry(*i).or_insert(0_usize) += 1;
        *count.entry(*j).or_insert(0_usize) += 1;
    }
    let most = count.values().copied().max().unwrap_or(0);
    let unreached: Vec<usize> = count.iter().filter(|(_, &c)| c == most).map(|(&k, _)| k).collect();
    let list: Vec<String> =
        failed.iter().map(|(i, j, share, e)| format!("scan {i} → {j} (sampled overlap {:.1} %): {e}", 100.0 * share)).collect();
    Err(Error::Disconnected {
        unreached,
        note: format!("; pairs that overlap but failed (inconsistent with the edges kept): {}", list.join("; ")),
    })
}

fn check(scans: &[PointCloud], options: &MultiwayOptions) -> Result<()> {
    if scans.len() < 2 {
        return Err(Error::BadParameter {
            what: "scans",
            value: scans.len() as f64,
            why: "multiway registration needs at least two".into(),
        });
    }
    if !(options.voxel_mm.is_finite() && options.voxel_mm > 0.0) {
        return Err(Error::BadParameter { what: "voxel size (mm)", value: options.voxel_mm, why: "must be finite and > 0".into() });
    }
    if options.max_surface_variation.is_nan() || options.max_surface_variation <= 0.0 {
        return Err(Error::BadParameter {
            what: "max surface variation",
            value: options.max_surface_variation,
            why: "must be > 0 (1/3 or more keeps every point)".into(),
        });
    }
    if !(0.0..=1.0).contains(&options.min_overlap_share) {
        return Err(Error::BadParameter {
            what: "min overlap share",
            value: options.min_overlap_share,
            why: "must be within 0 … 1".into(),
        });
    }
    options.coarse.validate()?;
    options.fine.validate()?;
    for (i, scan) in scans.iter().enumerate() {
        if scan.valid_count() == 0 {
            return Err(Error::EmptyCloud { which: format!("scan {i}") });
        }
        if scan.sensor_position.is_none() {
            return Err(Error::BadParameter {
                what: "scan without sensor positions",
                value: i as f64,
                why: "normals are turned toward each point's sensor position (sensor_x/y/z)".into(),
            });
        }
    }
    Ok(())
}

/// The voxelled scan with sensor-oriented normals, and it prepared as a target.
fn prepare(scan: &PointCloud, index: usize, options: &MultiwayOptions) -> Result<(PointCloud, PreparedTarget)> {
    let mut voxelled = voxel_downsample(scan, options.voxel_mm)?;
    if voxelled.valid_count() < 6 {
        return Err(Error::EmptyCloud { which: format!("voxelled scan {index} (fewer than 6 points)") });
    }
    let mut features = estimate_normals(&voxelled, &NormalOptions { neighbourhood: options.normals, orientation: Orientation::Sensor })?;
    let limit = options.max_surface_variation;
    for (normal, &variation) in features.normals.iter_mut().zip(&features.surface_variation) {
        if variation.is_nan() || f64::from(variation) > limit {
            *normal = [f32::NAN; 3];
        }
    }
    features.attach(&mut voxelled, false);
    let target = PreparedTarget::new(&voxelled, true, options.normals)?;
    Ok((voxelled, target))
}

/// Share of about 2000 evenly taken finite source points with a target point within `max_mm`.
fn overlap_share(source: &PointCloud, target: &PreparedTarget, max_mm: f64) -> f64 {
    let step = (source.len() / 2000).max(1);
    let (mut hits, mut tried) = (0_usize, 0_usize);
    for i in (0..source.len()).step_by(step).filter(|&i| source.is_valid(i)) {
        tried += 1;
        if target.nearest_within(&source.positions[i], max_mm as f32).is_some() {
            hits += 1;
        }
    }
    if tried == 0 {
        0.0
    } else {
        hits as f64 / tried as f64
    }
}

/// Point-to-plane RMS pooled over the pairs: each voxelled source point moved into its target's
/// frame, nearest target point within `max_mm`, residual along the target's normal.
fn pooled_rms(prepared: &[(PointCloud, PreparedTarget)], pairs: &[(usize, usize)], poses: &[Isometry3<f64>], max_mm: f64) -> f64 {
    let (squares, count) = pairs
        .par_iter()
        .map(|&(i, j)| {
            let relative = poses[j].inverse() * poses[i];
            let (source, target) = (&prepared[i].0, &prepared[j].1);
            let mut sums = (0.0_f64, 0_usize);
            for p in source.positions.iter().filter(|p| p.iter().all(|c| c.is_finite())) {
                let moved = relative * Point3::from(p.map(f64::from));
                if let Some((k, _)) = target.nearest_within(&[moved.x as f32, moved.y as f32, moved.z as f32], max_mm as f32) {
                    if let Some(n) = target.normal(k) {
                        let q = target.position(k);
                        let r: f64 = (0..3).map(|a| f64::from(n[a]) * (moved[a] - f64::from(q[a]))).sum();
                        sums.0 += r * r;
                        sums.1 += 1;
                    }
                }
            }
            sums
        })
        .reduce(|| (0.0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
    if count == 0 {
        f64::NAN
    } else {
        (squares / count as f64).sqrt()
    }
}
