//! What the pose graph measured of each scan's pose, and what it could not.
//!
//! After the last optimisation, the graph's covariance of node k (left perturbation about the
//! reference frame's origin, [`crate::PoseGraphSolution::covariance`]) is moved to the scan's
//! centroid (in the reference frame, the frame of input 0), inverted into its information, and
//! its rotations scaled by the scan's RMS radius so both halves are in mm (as
//! [`crate::degenerate`] judges an overlap). Eigen-directions whose information is below
//! [`UNMEASURED_SHARE`] of the largest are unmeasured: there only the token information of the
//! pairs' dropped directions holds the scan ([`crate::degenerate::constrained_information`]), and
//! the scan keeps its input pose along them (a sweep of one plane: its two in-plane translations
//! and its rotation about the plane's normal). They are named as translations along and rotations
//! about unit axes of the reference frame; σ is given over the measured directions alone.
//!
//! σ: the pairs' information is `Σ JᵀJ` (unit residual variance), so the graph's covariance is
//! scaled by the pooled point-to-plane RMS after registration squared — a Cramér–Rao figure that
//! treats every pair's noise as independent (pairs sharing a scan share its noise, so it is
//! optimistic by up to √(pairs per scan)).

use nalgebra::{DMatrix, Isometry3, Matrix3, Matrix6, Point3, SymmetricEigen, Vector3, Vector6};

/// A measured direction holds at least this share of the largest eigenvalue of the scan's scaled
/// information. Dropped directions keep [`crate::degenerate::TOKEN_SHARE`] (1e-2) of the limit
/// they fell below, and a kept one at least that limit, itself ≥ 4 × the normals' noise floor
/// (≈ 5e-5 of a plane's normal direction at 30 neighbours within 1.5 mm): the token sits near
/// 5e-7, measured directions above 5e-5, and the threshold between them. On the twin's six
/// sweeps it names exactly scan 2's three in-plane directions (`multiway_twin.rs`).
pub const UNMEASURED_SHARE: f64 = 5e-6;

/// Whether a direction of the pose is a translation or a rotation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DirectionKind {
    /// A translation along the axis.
    Translation,
    /// A rotation about the axis through the scan's centroid.
    Rotation,
}

/// One direction of a scan's pose.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseDirection {
    /// Translation along or rotation about `axis`.
    pub kind: DirectionKind,
    /// Unit axis in the reference frame (input 0's); a rotation's passes through the scan's
    /// centroid.
    pub axis: Vector3<f64>,
}

impl std::fmt::Display for PoseDirection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let kind = match self.kind {
            DirectionKind::Translation => "translation along",
            DirectionKind::Rotation => "rotation about",
        };
        write!(f, "{kind} ({:.2}, {:.2}, {:.2})", self.axis.x, self.axis.y, self.axis.z)
    }
}

/// What the registration measured of one scan's pose.
#[derive(Debug, Clone, PartialEq)]
pub struct ScanPrecision {
    /// The directions no edge measured (the scan keeps its input pose along them); empty for
    /// scan 0, the reference.
    pub unmeasured: Vec<PoseDirection>,
    /// Largest 1-σ translation of the scan's centroid over the measured directions, mm (0 for
    /// scan 0; see the module documentation for what it assumes).
    pub sigma_mm: f64,
    /// Largest 1-σ rotation over the measured directions, degrees (0 for scan 0).
    pub sigma_deg: f64,
    /// The scan's centroid in the reference frame, mm (the rotations' pivot).
    pub centroid: Point3<f64>,
}

/// The precision of a scan from its node covariance (about the reference origin, order ω rad,
/// v mm, unit residual variance), its centroid in the reference frame, its RMS radius (mm) and
/// the residual RMS (mm) that scales the covariance.
pub(crate) fn scan_precision(covariance: &Matrix6<f64>, centroid: &Point3<f64>, length_mm: f64, rms_mm: f64) -> ScanPrecision {
    let reference = ScanPrecision { unmeasured: Vec::new(), sigma_mm: 0.0, sigma_deg: 0.0, centroid: *centroid };
    if covariance.iter().all(|v| *v == 0.0) || !covariance.iter().all(|v| v.is_finite()) {
        return reference;
    }
    // Displacement at c: ω × c + v, so v_c = v − [c]× ω.
    let mut shift = Matrix6::identity();
    shift.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-centroid.coords.cross_matrix()));
    let at_centroid = shift * covariance * shift.transpose();
    let length = length_mm.max(1e-9);
    // Scaled unknowns y = (ω l, v): covariance S⁻¹ C S⁻¹ with S = diag(1/l, 1/l, 1/l, 1, 1, 1).
    let unscale = Vector6::new(length, length, length, 1.0, 1.0, 1.0);
    let scaled_cov = Matrix6::from_fn(|i, j| at_centroid[(i, j)] * unscale[i] * unscale[j]);
    let eigen = SymmetricEigen::new(0.5 * (scaled_cov + scaled_cov.transpose()));
    // Information eigenvalues are the reciprocals of the covariance's.
    let information: Vec<f64> = eigen.eigenvalues.iter().map(|&c| if c > 0.0 { 1.0 / c } else { f64::INFINITY }).collect();
    let largest = information.iter().copied().filter(|v| v.is_finite()).fold(0.0, f64::max);
    let (mut weak, mut measured_cov) = (Vec::new(), Matrix6::zeros());
    for (k, &lambda) in information.iter().enumerate() {
        let u: Vector6<f64> = eigen.eigenvectors.column(k).into_owned();
        if lambda < UNMEASURED_SHARE * largest {
            weak.push(u);
        } else if lambda.is_finite() {
            measured_cov += u * u.transpose() / lambda;
        }
    }
    let block = |m: &Matrix6<f64>, r: usize| -> f64 {
        let b: Matrix3<f64> = m.fixed_view::<3, 3>(r, r).into_owned();
        b.symmetric_eigenvalues().max().max(0.0).sqrt()
    };
    let sigma_mm = rms_mm * block(&measured_cov, 3);
    let sigma_deg = (rms_mm * block(&measured_cov, 0) / length).to_degrees();
    ScanPrecision { unmeasured: name_subspace(&weak), sigma_mm, sigma_deg, centroid: *centroid }
}

/// Names a subspace of scaled twists (unit columns, `[ω l, v]`): its pure translations, its pure
/// rotations (about the centroid), and any direction left mixing both by its larger half.
fn name_subspace(basis: &[Vector6<f64>]) -> Vec<PoseDirection> {
    let m = basis.len();
    if m == 0 {
        return Vec::new();
    }
    let u = DMatrix::from_fn(6, m, |r, c| basis[c][r]);
    let mut named: Vec<PoseDirection> = Vec::new();
    let mut used: Vec<Vector6<f64>> = Vec::new();
    for (kind, zero_rows, axis_rows) in [(DirectionKind::Translation, 0, 3), (DirectionKind::Rotation, 3, 0)] {
        // Combinations whose other half vanishes: right-singular vectors of that half with a
        // small singular value.
        let half = u.rows(zero_rows, 3).into_owned();
        let gram = half.transpose() * &half;
        let eigen = gram.symmetric_eigen();
        for k in 0..m {
            if eigen.eigenvalues[k] < 1e-2 {
                let coefficients = eigen.eigenvectors.column(k);
                let twist = Vector6::from_iterator((&u * coefficients).iter().copied());
                let axis: Vector3<f64> = twist.fixed_rows::<3>(axis_rows).into_owned();
                if axis.norm() > 0.5 {
                    named.push(PoseDirection { kind, axis: axis.normalize() });
                    used.push(twist.normalize());
                }
            }
        }
    }
    // What is left (a screw mixing both) by its larger half.
    for v in basis {
        if named.len() >= m {
            break;
        }
        let mut rest = *v;
        for w in &used {
            rest -= *w * w.dot(&rest);
        }
        if rest.norm() > 0.5 {
            let rest = rest.normalize();
            let (rot, tra) = (rest.fixed_rows::<3>(0).into_owned(), rest.fixed_rows::<3>(3).into_owned());
            let (kind, axis) = if rot.norm() > tra.norm() { (DirectionKind::Rotation, rot) } else { (DirectionKind::Translation, tra) };
            named.push(PoseDirection { kind, axis: axis.normalize() });
            used.push(rest);
        }
    }
    named
}

/// The scan's centroid mapped into the reference frame by its registered pose.
pub(crate) fn centroid_in_reference(reference_from_scan: &Isometry3<f64>, centroid: &Vector3<f64>) -> Point3<f64> {
    reference_from_scan * Point3::from(*centroid)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A covariance that is tight everywhere but along x, y translation and z rotation at the
    /// centroid (a plane z = c seen alone): those three are named, in the reference frame, and σ
    /// comes from the measured three.
    #[test]
    fn a_plane_leaves_its_in_plane_directions_unmeasured() {
        let centroid = Point3::new(10.0, -20.0, 190.0);
        let length = 30.0;
        // A covariance about the origin from a scaled information at the centroid.
        let covariance = |scaled_info: Vector6<f64>| {
            let s = Vector6::new(1.0 / length, 1.0 / length, 1.0 / length, 1.0, 1.0, 1.0);
            let info_c = Matrix6::from_fn(|i, j| if i == j { scaled_info[i] / (s[i] * s[j]) } else { 0.0 });
            let cov_c = info_c.try_inverse().expect("invertible");
            // Back to the origin: v = v_c + [c]× ω.
            let mut back = Matrix6::identity();
            back.fixed_view_mut::<3, 3>(3, 0).copy_from(&centroid.coords.cross_matrix());
            back * cov_c * back.transpose()
        };
        // Measured 1e4 (tilts, z), token 1e-3 (x, y, rz).
        let cov = covariance(Vector6::new(1e4, 1e4, 1e-3, 1e-3, 1e-3, 1e4));
        let p = scan_precision(&cov, &centroid, length, 0.02);
        let names: Vec<String> = p.unmeasured.iter().map(ToString::to_string).collect();
        assert_eq!(p.unmeasured.len(), 3, "{names:?}");
        let translations: Vec<_> = p.unmeasured.iter().filter(|d| d.kind == DirectionKind::Translation).collect();
        let rotations: Vec<_> = p.unmeasured.iter().filter(|d| d.kind == DirectionKind::Rotation).collect();
        assert_eq!((translations.len(), rotations.len()), (2, 1), "{names:?}");
        assert!(translations.iter().all(|d| d.axis.z.abs() < 1e-6), "{names:?}");
        assert!(rotations[0].axis.z.abs() > 1.0 - 1e-6, "{names:?}");
        // σ of the measured: 0.02 / √1e4 mm along z; tilts 0.02 / √1e4 / 30 rad.
        assert!((p.sigma_mm - 2e-4).abs() < 1e-9, "{}", p.sigma_mm);
        assert!((p.sigma_deg - (2e-4 / 30.0_f64).to_degrees()).abs() < 1e-9, "{}", p.sigma_deg);
        // Everything measured: nothing named; the reference: nothing, σ 0.
        let full = covariance(Vector6::new(1e4, 1e4, 1e2, 1e2, 1e2, 1e4));
        assert!(scan_precision(&full, &centroid, length, 0.02).unmeasured.is_empty());
        let zero = scan_precision(&Matrix6::zeros(), &centroid, length, 0.02);
        assert!(zero.unmeasured.is_empty() && zero.sigma_mm == 0.0);
    }
}
