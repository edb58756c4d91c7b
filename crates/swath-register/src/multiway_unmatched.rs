//! A scan whose own surfaces fix a direction of its pose that none of its pairs measures.
//!
//! With weak directions constrained, a pair leaves unmeasured what its overlap does not fix (a
//! shared plane fixes nothing within it). That is right when the scan sees nothing more there
//! (a sweep of the flange's top face alone), but when the scan's own surfaces do fix the
//! direction (a tube, a post) and no pair measures it, those surfaces matched nothing: the scan
//! is off along that direction by more than the correspondence distance (a sweep slid 30 mm
//! along the flange), or saw them where no other scan did. Either way its pose there is not
//! measured, and [`multiway`](crate::multiway) refuses it with the figures.

use nalgebra::{Matrix6, SymmetricEigen, Vector3, Vector6};
use swath_cloud::PointCloud;

use crate::degenerate::FREE_SHARE;
use crate::pose_graph::adjoint;
use crate::registration::Registration;
use crate::step::NormalEquations;
use crate::{Error, Result};

/// A direction the scan's own surfaces fix counts as measured when its pairs' information along
/// it is at least this share of the scan's own (on the twin's six sweeps 0.2 … 4; a sweep slid
/// 30 mm along the flange 3e-4 along the slide, its pairs keeping only a token there).
pub const MIN_MEASURED_SHARE: f64 = 1e-2;

/// What one scan's own surfaces fix: the point-to-plane Hessian of its points with finite
/// normals against their own tangent planes, about its centroid, rotations scaled by its RMS
/// radius (both halves in mm).
#[derive(Debug, Clone)]
pub(crate) struct OwnGeometry {
    centroid: Vector3<f64>,
    length_mm: f64,
    scaled: Matrix6<f64>,
}

impl OwnGeometry {
    /// The geometry of `cloud` (its normals attached; points with a NaN normal left out).
    pub(crate) fn of(cloud: &PointCloud) -> Self {
        let normals = cloud.normals.as_deref().unwrap_or(&[]);
        let points: Vec<(Vector3<f64>, Vector3<f64>)> = cloud
            .positions
            .iter()
            .zip(normals)
            .map(|(p, n)| (Vector3::from(p.map(f64::from)), Vector3::from(n.map(f64::from))))
            .filter(|(p, n)| p.iter().chain(n.iter()).all(|v| v.is_finite()))
            .collect();
        let count = points.len().max(1) as f64;
        let centroid = points.iter().map(|(p, _)| p).sum::<Vector3<f64>>() / count;
        let length_mm = (points.iter().map(|(p, _)| (p - centroid).norm_squared()).sum::<f64>() / count).sqrt().max(1e-9);
        let mut sums = NormalEquations::zero();
        for (p, n) in &points {
            let p = p - centroid;
            sums.add_point_to_plane(&p, &p, n, 1.0);
        }
        Self { centroid, length_mm, scaled: scale(&sums.hessian, length_mm) }
    }

    /// `information` (order ω, v about this scan's frame origin) about the centroid, scaled.
    fn rescaled(&self, information: &Matrix6<f64>) -> Matrix6<f64> {
        let mut shift = Matrix6::identity();
        shift.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-self.centroid.cross_matrix()));
        scale(&(shift * information * shift.transpose()), self.length_mm)
    }
}

fn scale(hessian: &Matrix6<f64>, length_mm: f64) -> Matrix6<f64> {
    let s = Vector6::new(1.0 / length_mm, 1.0 / length_mm, 1.0 / length_mm, 1.0, 1.0, 1.0);
    Matrix6::from_fn(|i, j| hessian[(i, j)] * s[i] * s[j])
}

/// The first scan (by index) with a direction its own surfaces fix (eigenvalue of
/// [`OwnGeometry`] at least [`FREE_SHARE`] of its largest) that its registered pairs measure
/// by less than [`MIN_MEASURED_SHARE`] of that, as an [`Error::Disconnected`] naming the
/// direction and every pair of the scan with its figures.
pub(crate) fn refuse_unmatched(pairs: &[(usize, usize, f64)], registrations: &[Result<Registration>], own: &[OwnGeometry]) -> Result<()> {
    for (scan, geometry) in own.iter().enumerate().skip(1) {
        let mut measured = Matrix6::zeros();
        for (&(i, j, _), r) in pairs.iter().zip(registrations) {
            let Ok(r) = r else { continue };
            if j == scan {
                measured += r.information;
            } else if i == scan {
                // A left perturbation of the source frame is Ad(target_from_source) of the target's.
                let ad = adjoint(&r.target_from_source);
                measured += ad.transpose() * r.information * ad;
            }
        }
        let measured = geometry.rescaled(&measured);
        let eigen = SymmetricEigen::new(geometry.scaled);
        let largest = eigen.eigenvalues.max();
        for k in (0..6).filter(|&k| eigen.eigenvalues[k] >= FREE_SHARE * largest) {
            let u = eigen.eigenvectors.column(k).into_owned();
            let share = u.dot(&(measured * u)) / eigen.eigenvalues[k];
            if share < MIN_MEASURED_SHARE {
                let list: Vec<String> = pairs
                    .iter()
                    .zip(registrations)
                    .filter(|((i, j, _), _)| *i == scan || *j == scan)
                    .map(|(&(i, j, overlap), r)| match r {
                        Ok(r) => format!("scan {i} → {j} (sampled overlap {:.1} %, RMS {:.4} mm)", 100.0 * overlap, r.rms_mm),
                        Err(e) => format!("scan {i} → {j} (sampled overlap {:.1} %): {e}", 100.0 * overlap),
                    })
                    .collect();
                return Err(Error::Disconnected {
                    unreached: vec![scan],
                    note: format!(
                        "; scan {scan}'s own surfaces fix its {} but its pairs measure {:.1e} of that: they matched nothing \
                         within the correspondence distance (its start is off along it, or no other scan saw them); its pairs: {}",
                        name(&u),
                        share,
                        list.join("; ")
                    ),
                });
            }
        }
    }
    Ok(())
}

/// "rotation about (x, y, z)" or "translation along (x, y, z)" of a scaled direction.
fn name(u: &Vector6<f64>) -> String {
    let (rot, tra) = (u.fixed_rows::<3>(0).into_owned(), u.fixed_rows::<3>(3).into_owned());
    let (kind, axis) = if rot.norm() > tra.norm() { ("rotation about", rot.normalize()) } else { ("translation along", tra.normalize()) };
    format!("{kind} ({:.2}, {:.2}, {:.2})", axis.x, axis.y, axis.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Isometry3;

    /// A 20 × 20 mm top face z = 0 every 0.5 mm (normals +z) and, with `post`, a face x = 10
    /// rising 5 mm from it (normals +x): the post fixes translation along x, the face cannot.
    fn scan(post: bool) -> PointCloud {
        let (mut positions, mut normals) = (Vec::new(), Vec::new());
        for i in 0..=40 {
            for j in 0..=40 {
                positions.push([i as f32 * 0.5, j as f32 * 0.5, 0.0]);
                normals.push([0.0, 0.0, 1.0]);
            }
        }
        if post {
            for k in 1..=10 {
                for j in 0..=40 {
                    positions.push([10.0, j as f32 * 0.5, k as f32 * 0.5]);
                    normals.push([1.0, 0.0, 0.0]);
                }
            }
        }
        let mut cloud = PointCloud::from_positions(positions);
        cloud.normals = Some(normals);
        cloud
    }

    /// Point-to-plane information (about the origin) of `cloud`'s points with normals.
    fn information(cloud: &PointCloud) -> Matrix6<f64> {
        let mut sums = NormalEquations::zero();
        for (p, n) in cloud.positions.iter().zip(cloud.normals.as_deref().unwrap_or(&[])) {
            let (p, n) = (Vector3::from(p.map(f64::from)), Vector3::from(n.map(f64::from)));
            sums.add_point_to_plane(&p, &p, &n, 1.0);
        }
        sums.hessian
    }

    fn registration(information: Matrix6<f64>) -> Result<Registration> {
        Ok(Registration {
            target_from_source: Isometry3::identity(),
            rms_mm: 0.01,
            inlier_share: 0.9,
            correspondences: 1000,
            information,
            iterations: 3,
        })
    }

    #[test]
    fn a_post_that_matched_nothing_refuses_its_scan() {
        let own = [OwnGeometry::of(&scan(false)), OwnGeometry::of(&scan(true))];
        let pairs = [(0, 1, 0.8)];
        // The pair measured the face alone (plus the token of a dropped direction).
        let face_only = information(&scan(false)) + Matrix6::identity() * 1e-3;
        let error = refuse_unmatched(&pairs, &[registration(face_only)], &own).expect_err("refused");
        let text = error.to_string();
        assert!(matches!(&error, Error::Disconnected { unreached, .. } if unreached == &vec![1]), "{text}");
        // The post fixes translation along x and rotation about z (its face spans y): named.
        let named = text.contains("rotation about (0.00, 0.00, -1.00)") || text.contains("translation along (1.00, 0.00, 0.00)");
        assert!(named && text.contains("scan 0 → 1 (sampled overlap 80.0 %"), "{text}");
        // The post matched: the pair measured it too.
        assert!(refuse_unmatched(&pairs, &[registration(information(&scan(true)))], &own).is_ok());
        // A scan that sees the face alone is not refused for what no data measures.
        let flat = [OwnGeometry::of(&scan(false)), OwnGeometry::of(&scan(false))];
        assert!(refuse_unmatched(&pairs, &[registration(face_only)], &flat).is_ok());
    }
}
