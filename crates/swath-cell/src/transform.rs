//! Rigid transforms as a human writes them in TOML.
//!
//! Exactly one of three forms, as an inline table:
//! * `{ xyz_mm = [x, y, z], rpy_deg = [roll, pitch, yaw] }` — translation in mm, rotation
//!   `R = Rz(yaw) · Ry(pitch) · Rx(roll)` in degrees (either key may be left out: zero);
//! * `{ kuka = [X, Y, Z, A, B, C] }` — KUKA XYZABC, mm and degrees, `R = Rz(A) · Ry(B) · Rx(C)`;
//! * `{ matrix = [[r00, r01, r02, tx], …, [0, 0, 0, 1]] }` — 4×4 homogeneous rows, mm.
//!
//! Writing always uses the `xyz_mm` + `rpy_deg` form.

use nalgebra::{Matrix3, Rotation3, Translation3, UnitQuaternion};
use swath_geom::{Iso3, Matrix4};

use crate::error::{Error, Result};

/// Largest deviation from orthonormality accepted in a `matrix` transform.
pub const RIGID_TOLERANCE: f64 = 1e-6;

/// A transform table as read from / written to TOML (see the module docs for the forms).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransformToml {
    /// Translation, mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub xyz_mm: Option<[f64; 3]>,
    /// Roll, pitch, yaw in degrees: `R = Rz(yaw) · Ry(pitch) · Rx(roll)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rpy_deg: Option<[f64; 3]>,
    /// KUKA X, Y, Z (mm), A, B, C (degrees).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kuka: Option<[f64; 6]>,
    /// 4×4 homogeneous matrix, row by row, translation in mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub matrix: Option<[[f64; 4]; 4]>,
}

impl TransformToml {
    /// The `xyz_mm` + `rpy_deg` form of `iso`.
    pub fn from_iso(iso: &Iso3) -> Self {
        let (roll, pitch, yaw) = iso.rotation.euler_angles();
        let t = iso.translation.vector;
        Self {
            xyz_mm: Some([t.x, t.y, t.z].map(no_negative_zero)),
            rpy_deg: Some([roll.to_degrees(), pitch.to_degrees(), yaw.to_degrees()].map(no_negative_zero)),
            kuka: None,
            matrix: None,
        }
    }

    /// The rigid transform this table describes; `key` names it in errors.
    pub fn to_iso(&self, key: &str) -> Result<Iso3> {
        let euler = self.xyz_mm.is_some() || self.rpy_deg.is_some();
        let forms = [euler, self.kuka.is_some(), self.matrix.is_some()].iter().filter(|f| **f).count();
        if forms != 1 {
            return Err(Error::bad_transform(key, format!("give exactly one form (xyz_mm/rpy_deg, kuka or matrix), found {forms}")));
        }
        if let Some(k) = self.kuka {
            check_finite(key, &k)?;
            return Ok(swath_geom::pose::iso_from_kuka(k));
        }
        if let Some(rows) = self.matrix {
            return iso_from_rows(key, &rows);
        }
        let xyz = self.xyz_mm.unwrap_or([0.0; 3]);
        let rpy = self.rpy_deg.unwrap_or([0.0; 3]);
        check_finite(key, &xyz)?;
        check_finite(key, &rpy)?;
        Ok(iso_from_xyz_rpy_deg(xyz, rpy))
    }
}

/// `-0.0` becomes `0.0` (for tidy files); every other value is unchanged.
fn no_negative_zero(v: f64) -> f64 {
    v + 0.0
}

fn check_finite(key: &str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(Error::bad_transform(key, format!("value {i} is not finite ({})", values[i]))),
        None => Ok(()),
    }
}

fn iso_from_xyz_rpy_deg(xyz_mm: [f64; 3], rpy_deg: [f64; 3]) -> Iso3 {
    let rotation = UnitQuaternion::from_euler_angles(rpy_deg[0].to_radians(), rpy_deg[1].to_radians(), rpy_deg[2].to_radians());
    Iso3::from_parts(Translation3::new(xyz_mm[0], xyz_mm[1], xyz_mm[2]), rotation)
}

/// A rigid transform from 4×4 rows; rejects non-orthonormal rotations, reflections and a last
/// row other than `[0, 0, 0, 1]`.
pub fn iso_from_rows(key: &str, rows: &[[f64; 4]; 4]) -> Result<Iso3> {
    for row in rows {
        check_finite(key, row)?;
    }
    let m = Matrix4::from_fn(|r, c| rows[r][c]);
    let bottom_error = (m.row(3) - nalgebra::RowVector4::new(0.0, 0.0, 0.0, 1.0)).abs().max();
    if bottom_error > RIGID_TOLERANCE {
        return Err(Error::bad_transform(key, format!("last row must be [0, 0, 0, 1], off by {bottom_error:e}")));
    }
    let r: Matrix3<f64> = m.fixed_view::<3, 3>(0, 0).into_owned();
    let orthonormal_error = (r.transpose() * r - Matrix3::identity()).abs().max();
    if orthonormal_error > RIGID_TOLERANCE {
        return Err(Error::bad_transform(key, format!("rotation is not orthonormal: |RᵀR − I| = {orthonormal_error:e}")));
    }
    let det = r.determinant();
    if det < 0.0 {
        return Err(Error::bad_transform(key, format!("rotation is a reflection (det = {det})")));
    }
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    Ok(Iso3::from_parts(Translation3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]), rotation))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kuka_form_is_rz_a_ry_b_rx_c() {
        let t = TransformToml { kuka: Some([1.0, 2.0, 3.0, 30.0, -20.0, 10.0]), ..Default::default() };
        let iso = t.to_iso("k").unwrap();
        let expect = Rotation3::from_axis_angle(&nalgebra::Vector3::z_axis(), 30f64.to_radians())
            * Rotation3::from_axis_angle(&nalgebra::Vector3::y_axis(), -20f64.to_radians())
            * Rotation3::from_axis_angle(&nalgebra::Vector3::x_axis(), 10f64.to_radians());
        assert!((iso.rotation.to_rotation_matrix().matrix() - expect.matrix()).abs().max() < 1e-12);
        assert_eq!(iso.translation.vector, nalgebra::Vector3::new(1.0, 2.0, 3.0));
    }

    #[test]
    fn two_forms_at_once_are_rejected() {
        let t = TransformToml { xyz_mm: Some([0.0; 3]), kuka: Some([0.0; 6]), ..Default::default() };
        assert!(matches!(t.to_iso("x"), Err(Error::BadTransform { .. })));
    }
}
