//! A pose graph of N scans: nodes are `reference_from_scan` poses (node 0 is the reference and
//! stays fixed), edges are measured relative poses between two scans with the information matrix
//! of the measurement.
//!
//! **Convention.** An edge `(source = i, target = j)` holds `target_from_source` = the measured
//! `scan_j_from_scan_i`, exactly what pairwise ICP of scan i (source) onto scan j (target) returns,
//! with the ICP's information matrix: the inverse covariance of a left perturbation of that
//! transform about the target frame's origin, order rotation x, y, z (rad), translation x, y, z
//! (mm) — [`crate::Registration::information`]. Its residual is
//! `e = log(reference_from_scan_j⁻¹ · reference_from_scan_i · target_from_source⁻¹)`, zero when the
//! poses agree with the measurement, and its cost `eᵀ Λ e`. `log` is the inverse of
//! [`crate::isometry_from_twist`] (scaled rotation axis, translation).

use nalgebra::{Isometry3, Matrix3, Matrix6, Vector6};

use crate::{Error, Result};

/// What kind of measurement an edge is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EdgeKind {
    /// Between consecutive scans (i, i + 1): trusted, never pruned.
    Odometry,
    /// Between any other overlapping pair: weighed by a line process and pruned when it
    /// disagrees with the rest of the graph.
    Loop,
}

/// One measured relative pose between two scans (see the module's convention).
#[derive(Debug, Clone, PartialEq)]
pub struct PoseGraphEdge {
    /// Index of the source scan i.
    pub source: usize,
    /// Index of the target scan j.
    pub target: usize,
    /// The measured `scan_j_from_scan_i` (mm).
    pub target_from_source: Isometry3<f64>,
    /// Information (inverse covariance) of the measurement, order ω (rad), v (mm), about the
    /// target frame's origin.
    pub information: Matrix6<f64>,
    /// Odometry or loop.
    pub kind: EdgeKind,
}

/// Nodes (initial poses) and edges.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PoseGraph {
    /// Initial `reference_from_scan` per scan (mm); entry 0 is the reference and is kept as given.
    pub reference_from_scan: Vec<Isometry3<f64>>,
    /// The measurements.
    pub edges: Vec<PoseGraphEdge>,
}

impl PoseGraph {
    /// Checks the indices, poses and information matrices of every edge; the first problem found
    /// is an [`Error::BadEdge`] (an empty graph is an [`Error::BadParameter`]).
    pub fn validate(&self) -> Result<()> {
        let nodes = self.reference_from_scan.len();
        if nodes == 0 {
            return Err(Error::BadParameter { what: "pose-graph nodes", value: 0.0, why: "at least one scan is needed".into() });
        }
        if let Some(node) = self.reference_from_scan.iter().position(|pose| !finite_pose(pose)) {
            return Err(Error::BadParameter { what: "pose-graph node", value: node as f64, why: "its initial pose is not finite".into() });
        }
        for (index, edge) in self.edges.iter().enumerate() {
            let bad = |why: String| Err(Error::BadEdge { edge: index, why });
            if edge.source >= nodes || edge.target >= nodes {
                return bad(format!("scans {} → {} but the graph has {nodes} scans", edge.source, edge.target));
            }
            if edge.source == edge.target {
                return bad(format!("links scan {} to itself", edge.source));
            }
            if !finite_pose(&edge.target_from_source) {
                return bad("its measured pose is not finite".into());
            }
            let info = &edge.information;
            if info.iter().any(|v| !v.is_finite()) {
                return bad("its information matrix is not finite".into());
            }
            let scale = info.abs().max().max(f64::MIN_POSITIVE);
            if (info - info.transpose()).abs().max() > 1e-9 * scale {
                return bad("its information matrix is not symmetric".into());
            }
            let smallest = info.symmetric_eigenvalues().min();
            if smallest < -1e-9 * scale {
                return bad(format!("its information matrix has a negative eigenvalue ({smallest:.3e})"));
            }
            if info.trace() <= 0.0 {
                return bad("its information matrix is zero".into());
            }
        }
        Ok(())
    }

    /// The scans that no path of the given edges links to scan 0 (sorted; empty when connected).
    pub fn unreached(&self, active: impl Fn(usize) -> bool) -> Vec<usize> {
        let nodes = self.reference_from_scan.len();
        let mut reached = vec![false; nodes];
        let mut stack = vec![0_usize];
        if nodes > 0 {
            reached[0] = true;
        }
        while let Some(node) = stack.pop() {
            for (index, edge) in self.edges.iter().enumerate() {
                if !active(index) {
                    continue;
                }
                let other = if edge.source == node {
                    edge.target
                } else if edge.target == node {
                    edge.source
                } else {
                    continue;
                };
                if other < nodes && !reached[other] {
                    reached[other] = true;
                    stack.push(other);
                }
            }
        }
        (0..nodes).filter(|&node| !reached[node]).collect()
    }
}

/// The residual of an edge for the given poses (see the module's convention).
pub fn edge_residual(edge: &PoseGraphEdge, reference_from_scan: &[Isometry3<f64>]) -> Vector6<f64> {
    let error = reference_from_scan[edge.target].inverse() * reference_from_scan[edge.source] * edge.target_from_source.inverse();
    twist_from_isometry(&error)
}

/// The inverse of [`crate::isometry_from_twist`]: `[scaled rotation axis (rad), translation (mm)]`.
pub fn twist_from_isometry(pose: &Isometry3<f64>) -> Vector6<f64> {
    let omega = pose.rotation.scaled_axis();
    let v = pose.translation.vector;
    Vector6::new(omega.x, omega.y, omega.z, v.x, v.y, v.z)
}

/// The adjoint of `pose` for twists ordered `[ω, v]` with the left perturbation
/// `p ↦ p + ω × p + v`: `pose · exp(ξ) · pose⁻¹ = exp(Ad · ξ)` to first order.
pub fn adjoint(pose: &Isometry3<f64>) -> Matrix6<f64> {
    let rotation: Matrix3<f64> = *pose.rotation.to_rotation_matrix().matrix();
    let shifted = pose.translation.vector.cross_matrix() * rotation;
    let mut ad = Matrix6::zeros();
    ad.fixed_view_mut::<3, 3>(0, 0).copy_from(&rotation);
    ad.fixed_view_mut::<3, 3>(3, 3).copy_from(&rotation);
    ad.fixed_view_mut::<3, 3>(3, 0).copy_from(&shifted);
    ad
}

fn finite_pose(pose: &Isometry3<f64>) -> bool {
    pose.translation.vector.iter().all(|v| v.is_finite()) && pose.rotation.coords.iter().all(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::isometry_from_twist;
    use nalgebra::Point3;

    fn pose(a: f64) -> Isometry3<f64> {
        isometry_from_twist(&Vector6::new(0.3 * a, -0.2, 0.1 * a, 5.0, -3.0 * a, 2.0))
    }

    /// The adjoint against its definition, by finite differences on a point.
    #[test]
    fn adjoint_matches_conjugation() {
        let t = pose(1.0);
        let xi = Vector6::new(1e-7, -2e-7, 3e-7, 4e-7, 1e-7, -5e-7);
        let p = Point3::new(3.0, -7.0, 11.0);
        let conjugated = t * isometry_from_twist(&xi) * t.inverse() * p;
        let mapped = isometry_from_twist(&(adjoint(&t) * xi)) * p;
        assert!((conjugated - mapped).norm() < 1e-12, "{}", (conjugated - mapped).norm());
    }

    #[test]
    fn twist_round_trip() {
        let xi = Vector6::new(0.1, -0.2, 0.3, 4.0, 5.0, -6.0);
        assert!((twist_from_isometry(&isometry_from_twist(&xi)) - xi).norm() < 1e-12);
    }

    #[test]
    fn bad_edges_are_named() {
        let mut graph = PoseGraph {
            reference_from_scan: vec![Isometry3::identity(); 2],
            edges: vec![PoseGraphEdge {
                source: 0,
                target: 2,
                target_from_source: Isometry3::identity(),
                information: Matrix6::identity(),
                kind: EdgeKind::Odometry,
            }],
        };
        assert!(matches!(graph.validate(), Err(Error::BadEdge { edge: 0, .. })));
        graph.edges[0].target = 1;
        graph.edges[0].information[(0, 1)] = 0.5;
        assert!(matches!(graph.validate(), Err(Error::BadEdge { edge: 0, .. })));
        graph.edges[0].information = -Matrix6::identity();
        assert!(matches!(graph.validate(), Err(Error::BadEdge { edge: 0, .. })));
        graph.edges[0].information = Matrix6::identity();
        graph.edges[0].target_from_source.translation.vector.x = f64::NAN;
        assert!(matches!(graph.validate(), Err(Error::BadEdge { edge: 0, .. })));
        graph.edges[0].target_from_source = Isometry3::identity();
        assert!(graph.validate().is_ok());
        assert!(PoseGraph::default().validate().is_err());
    }
}
