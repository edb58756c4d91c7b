//! Which mount parameters a pose set can see: degeneracy from the Jacobian, with names.
//!
//! The information matrix `H = JᵀJ` of the whole problem is reduced to the mount block by the
//! Schur complement `S = A − B·D⁺·Bᵀ` (target parameters such as a sphere centre or a plane
//! marginalised out). Rotations are scaled by a length `L` (mm: the typical distance of the
//! measured points from the sensor origin) so that a rotation step and a translation step
//! that move the points equally weigh the same. Singular values of the scaled `S` below
//! `threshold · σ_max` mark unobservable directions (Strang, "Linear algebra and its
//! applications", §6.3: null space of the normal matrix).
//!
//! An unobservable subspace has no unique basis, so it is named by testing candidate
//! directions that mean something to a user ("translation along the plate normal", "rotation
//! about the sensor Z"), each with the kind of pose that would make it visible. A candidate
//! lying (≥ 95 %) inside the null space, and not already explained by earlier ones, is reported.

use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// A direction of the mount step that a user can picture, and how to make it observable.
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// What the direction is, e.g. "translation along the plate normal".
    pub name: String,
    /// Which poses to add, e.g. "tilt the sensor by ≥ 15° about two different axes".
    pub hint: String,
    /// The direction as a step `(δt mm, δφ rad)` in the flange frame (see `mount`).
    pub step: [f64; 6],
}

/// A mount direction the pose set cannot determine.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UnobservableDirection {
    /// What the direction is.
    pub name: String,
    /// Which poses to add.
    pub hint: String,
    /// Fraction (0–1) of the direction lying in the unobservable subspace.
    pub share: f64,
}

/// Observability of the six mount parameters.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Observability {
    /// Singular values of the scaled mount information, relative to the largest, descending.
    pub relative_singular_values: Vec<f64>,
    /// Length scale `L` used for rotations, mm.
    pub length_scale_mm: f64,
    /// Relative threshold below which a direction counts as unobservable.
    pub threshold: f64,
    /// True when at least one direction is unobservable.
    pub degenerate: bool,
    /// The unobservable directions, named.
    pub unobservable: Vec<UnobservableDirection>,
    /// Unobservable directions no candidate explains, as step components `(tx, ty, tz mm;
    /// rx, ry, rz as mm at distance L)`.
    pub unexplained: Vec<[f64; 6]>,
}

/// Analyses the information matrix `h` (parameters: 6 mount first, then the target's).
pub fn analyze(h: &DMatrix<f64>, length_scale_mm: f64, threshold: f64, candidates: &[Candidate]) -> Observability {
    let scaled = scaled_mount_information(h, length_scale_mm);
    let eigen = SymmetricEigen::new(scaled);
    let mut order: Vec<usize> = (0..6).collect();
    order.sort_by(|&a, &b| eigen.eigenvalues[b].total_cmp(&eigen.eigenvalues[a]));
    let sigma: Vec<f64> = order.iter().map(|&k| eigen.eigenvalues[k].max(0.0).sqrt()).collect();
    let largest = sigma[0].max(f64::MIN_POSITIVE);
    let relative: Vec<f64> = sigma.iter().map(|s| s / largest).collect();
    let null: Vec<DVector<f64>> =
        order.iter().zip(&relative).filter(|(_, &r)| r < threshold).map(|(&k, _)| eigen.eigenvectors.column(k).into_owned()).collect();
    let (unobservable, unexplained) = name_null_space(&null, length_scale_mm, candidates);
    Observability {
        relative_singular_values: relative,
        length_scale_mm,
        threshold,
        degenerate: !null.is_empty(),
        unobservable,
        unexplained,
    }
}

/// Schur complement of the mount block, rotations scaled by `l` (mm).
fn scaled_mount_information(h: &DMatrix<f64>, l: f64) -> DMatrix<f64> {
    let n = h.nrows();
    let a = h.view((0, 0), (6, 6)).into_owned();
    let mut s = a;
    if n > 6 {
        let b = h.view((0, 6), (6, n - 6)).into_owned();
        let d = h.view((6, 6), (n - 6, n - 6)).into_owned();
        let eps = 1e-12 * d.amax().max(f64::MIN_POSITIVE);
        let d_pinv = d.pseudo_inverse(eps).unwrap_or_else(|_| DMatrix::zeros(n - 6, n - 6));
        s -= &b * d_pinv * b.transpose();
    }
    let scale = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 1.0, 1.0, 1.0 / l, 1.0 / l, 1.0 / l]));
    &scale * s * &scale
}

/// Picks candidates inside the null space (scaled coordinates) until it is explained.
fn name_null_space(null: &[DVector<f64>], l: f64, candidates: &[Candidate]) -> (Vec<UnobservableDirection>, Vec<[f64; 6]>) {
    let mut named = Vec::new();
    let mut explained: Vec<DVector<f64>> = Vec::new();
    for c in candidates {
        if explained.len() == null.len() {
            break;
        }
        let u = scaled_unit(&c.step, l);
        let in_null = project(null, &u);
        let share = in_null.norm();
        let fresh = remove_components(&explained, &in_null);
        if share >= 0.95 && fresh.norm() >= 0.3 {
            explained.push(fresh.normalize());
            named.push(UnobservableDirection { name: c.name.clone(), hint: c.hint.clone(), share });
        }
    }
    let unexplained = null
        .iter()
        .map(|v| remove_components(&explained, v))
        .filter(|v| v.norm() > 0.3)
        .take(null.len() - explained.len())
        .map(|v| {
            let v = v.normalize();
            [v[0], v[1], v[2], v[3], v[4], v[5]]
        })
        .collect();
    (named, unexplained)
}

/// A step `(δt, δφ)` in scaled coordinates `(δt, L·δφ)`, unit length.
fn scaled_unit(step: &[f64; 6], l: f64) -> DVector<f64> {
    let v = DVector::from_vec(vec![step[0], step[1], step[2], step[3] * l, step[4] * l, step[5] * l]);
    let n = v.norm();
    if n > 0.0 {
        v / n
    } else {
        v
    }
}

/// Projection of `u` onto the span of the orthonormal `basis`.
fn project(basis: &[DVector<f64>], u: &DVector<f64>) -> DVector<f64> {
    basis.iter().fold(DVector::zeros(u.len()), |acc, b| acc + b * b.dot(u))
}

/// `v` minus its components along the orthonormal `basis`.
fn remove_components(basis: &[DVector<f64>], v: &DVector<f64>) -> DVector<f64> {
    v - project(basis, v)
}

/// Candidates every target shares: translations along and rotations about the sensor axes
/// (given in the flange frame as the columns of the mount rotation), with `hint_for` giving
/// the advice for each (`true` = translation, axis index 0–2).
pub fn sensor_axis_candidates(sensor_axes_in_flange: [[f64; 3]; 3], hint_for: impl Fn(bool, usize) -> String) -> Vec<Candidate> {
    let names = ["X", "Y", "Z"];
    let mut out = Vec::new();
    for (k, a) in sensor_axes_in_flange.iter().enumerate() {
        out.push(Candidate {
            name: format!("rotation about the sensor {}", names[k]),
            hint: hint_for(false, k),
            step: [0.0, 0.0, 0.0, a[0], a[1], a[2]],
        });
    }
    for (k, a) in sensor_axes_in_flange.iter().enumerate() {
        out.push(Candidate {
            name: format!("translation along the sensor {}", names[k]),
            hint: hint_for(true, k),
            step: [a[0], a[1], a[2], 0.0, 0.0, 0.0],
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_column_is_named_and_a_full_matrix_is_not_degenerate() {
        // J with columns tx, ty, tz, rx, ry, rz; rz never appears → unobservable.
        let mut h = DMatrix::<f64>::identity(6, 6);
        h[(5, 5)] = 0.0;
        let cands = vec![
            Candidate { name: "tx".into(), hint: "a".into(), step: [1.0, 0.0, 0.0, 0.0, 0.0, 0.0] },
            Candidate { name: "rz".into(), hint: "b".into(), step: [0.0, 0.0, 0.0, 0.0, 0.0, 1.0] },
        ];
        let o = analyze(&h, 1.0, 1e-6, &cands);
        assert!(o.degenerate);
        assert_eq!(o.unobservable.len(), 1);
        assert_eq!(o.unobservable[0].name, "rz");
        assert!(o.unexplained.is_empty());
        let full = analyze(&DMatrix::identity(6, 6), 1.0, 1e-6, &cands);
        assert!(!full.degenerate && full.unobservable.is_empty());
    }

    #[test]
    fn a_target_parameter_that_absorbs_a_mount_direction_makes_it_unobservable() {
        // Residual rows: tx always appears together with a target offset d (r = tx − d + …).
        let rows = [[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0], [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]];
        let mut j = DMatrix::<f64>::zeros(6, 7);
        for (i, r) in rows.iter().enumerate() {
            for (k, v) in r.iter().enumerate() {
                j[(i, k)] = *v;
            }
        }
        for k in 3..6 {
            j[(k, k)] = 1.0;
        }
        let h = j.transpose() * &j;
        let cands = vec![Candidate { name: "tx".into(), hint: String::new(), step: [1.0, 0.0, 0.0, 0.0, 0.0, 0.0] }];
        let o = analyze(&h, 100.0, 1e-6, &cands);
        assert!(o.degenerate);
        assert_eq!(o.unobservable.len(), 1);
        assert!((o.unobservable[0].share - 1.0).abs() < 1e-9);
    }
}
