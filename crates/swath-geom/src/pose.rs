//! Robot pose conventions ↔ rigid transforms ([`Iso3`], millimetres).
//!
//! Every robot controller prints poses its own way. This module converts each of them
//! exactly to and from [`Iso3`] (translation in mm, rotation as a unit quaternion):
//!
//! | [`Convention`] | values (in order)                          | units             | rotation                                 |
//! |----------------|--------------------------------------------|-------------------|------------------------------------------|
//! | `kuka`         | X Y Z A B C                                | mm, degrees       | R = Rz(A)·Ry(B)·Rx(C)                    |
//! | `fanuc`        | X Y Z W P R                                | mm, degrees       | R = Rz(R)·Ry(P)·Rx(W)                    |
//! | `abb`          | X Y Z q1 q2 q3 q4                          | mm, unit quaternion | q1 = w (scalar first), q2..q4 = x y z  |
//! | `ur`           | X Y Z Rx Ry Rz                             | **metres**, radians | rotation vector (axis · angle)         |
//! | `urdf`         | x y z roll pitch yaw                       | **metres**, radians | fixed axes: R = Rz(yaw)·Ry(pitch)·Rx(roll) |
//! | `matrix`       | 16 values, row-major 4×4 homogeneous       | mm                | rotation block                           |
//!
//! ## Canonical output
//! * Euler triples (KUKA, FANUC, URDF): the middle angle (B, P, pitch) lies in [−90°, 90°],
//!   the outer two in (−180°, 180°]. The middle angle uses `atan2(−r20, √(r00² + r10²))`,
//!   which stays accurate near ±90°, and the inner angle is solved from the outer one, so the
//!   returned triple reproduces the rotation to rounding error even very close to the lock.
//! * **Gimbal lock** (middle angle ±90°, i.e. √(r00² + r10²) < [`GIMBAL_LOCK_COS`]):
//!   only A − C (B = +90°) or A + C (B = −90°) is defined. We return the middle angle as
//!   exactly ±90°, put the whole rotation in the Z angle (KUKA A, FANUC R, URDF yaw) and set
//!   the X angle (KUKA C, FANUC W, URDF roll) to 0. The rotation is still reproduced (to
//!   within [`GIMBAL_LOCK_COS`] rad).
//! * ABB quaternions have w ≥ 0; when w = 0 the first non-zero of x, y, z is positive.
//! * UR rotation vectors have angle θ ∈ [0, π], computed as θ = 2·atan2(|v|, w) from the
//!   canonical quaternion, which is exact near θ = π; at θ = π the axis sign follows the
//!   quaternion rule above.
//!
//! ```
//! use swath_geom::pose::{iso_from_kuka, kuka_from_iso};
//! let base_from_flange = iso_from_kuka([100.0, 0.0, 500.0, 90.0, 0.0, 0.0]);
//! // A = 90° turns the flange's x axis onto the base's y axis.
//! let x_axis_in_base = base_from_flange.rotation * swath_geom::Vector3::x();
//! assert!((x_axis_in_base - swath_geom::Vector3::y()).norm() < 1e-12);
//! let abc = kuka_from_iso(&base_from_flange);
//! assert!((abc[3] - 90.0).abs() < 1e-12);
//! ```

use std::f64::consts::FRAC_PI_2;
use std::fmt;
use std::str::FromStr;

use nalgebra::{Matrix3, Quaternion, Rotation3, Translation3};

use crate::{Error, Iso3, Matrix4, Result, UnitQuat, Vector3};

/// Below this value of cos(B) = √(r00² + r10²) a rotation counts as gimbal-locked
/// (|B| within about 1e-12 rad of 90°); see the module docs for what is returned then.
pub const GIMBAL_LOCK_COS: f64 = 1e-12;

/// Largest deviation of RᵀR from I (and of det R from 1) that [`iso_from_matrix`] accepts
/// and re-orthonormalises.
pub const ORTHONORMAL_TOLERANCE: f64 = 1e-6;

/// Largest deviation of a homogeneous matrix's last row from `0 0 0 1` that
/// [`iso_from_matrix`] accepts.
pub const LAST_ROW_TOLERANCE: f64 = 1e-9;

/// Smallest quaternion norm [`iso_from_abb`] accepts before normalising.
pub const MIN_QUATERNION_NORM: f64 = 1e-9;

const MM_PER_M: f64 = 1000.0;

/// The 16 entries of a row-major 4×4 matrix, `m<row><column>`.
const MATRIX_NAMES: [&str; 16] =
    ["m00", "m01", "m02", "m03", "m10", "m11", "m12", "m13", "m20", "m21", "m22", "m23", "m30", "m31", "m32", "m33"];

/// A robot pose convention: how a controller writes a pose as a list of numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Convention {
    /// KUKA: `X Y Z A B C`, mm and degrees, R = Rz(A)·Ry(B)·Rx(C).
    Kuka,
    /// FANUC: `X Y Z W P R`, mm and degrees, R = Rz(R)·Ry(P)·Rx(W) (same matrix as KUKA with
    /// A = R, B = P, C = W, but the values come in the order W P R).
    Fanuc,
    /// ABB: `X Y Z q1 q2 q3 q4`, mm and a scalar-first quaternion (q1 = w).
    Abb,
    /// Universal Robots: `X Y Z Rx Ry Rz`, **metres** and a rotation vector in radians.
    Ur,
    /// URDF / ROS `origin xyz rpy`: **metres**, roll pitch yaw in radians about fixed axes
    /// X then Y then Z, i.e. R = Rz(yaw)·Ry(pitch)·Rx(roll).
    Urdf,
    /// A 4×4 homogeneous matrix as 16 values in row-major order, translation in mm.
    Matrix,
}

impl Convention {
    /// All conventions, in declaration order.
    pub const ALL: [Convention; 6] =
        [Convention::Kuka, Convention::Fanuc, Convention::Abb, Convention::Ur, Convention::Urdf, Convention::Matrix];

    /// Lower-case name as accepted by [`FromStr`], e.g. `"kuka"`.
    pub fn name(self) -> &'static str {
        match self {
            Convention::Kuka => "kuka",
            Convention::Fanuc => "fanuc",
            Convention::Abb => "abb",
            Convention::Ur => "ur",
            Convention::Urdf => "urdf",
            Convention::Matrix => "matrix",
        }
    }

    /// The names of all conventions, comma-separated, for messages (`"kuka, fanuc, …, matrix"`).
    pub fn list() -> String {
        Convention::ALL.map(Convention::name).join(", ")
    }

    /// The names of the values in order, as a controller labels them (`X Y Z A B C` for KUKA;
    /// `m00 … m33` row-major for a matrix).
    pub fn value_names(self) -> &'static [&'static str] {
        match self {
            Convention::Kuka => &["X", "Y", "Z", "A", "B", "C"],
            Convention::Fanuc => &["X", "Y", "Z", "W", "P", "R"],
            Convention::Abb => &["X", "Y", "Z", "q1", "q2", "q3", "q4"],
            Convention::Ur => &["X", "Y", "Z", "Rx", "Ry", "Rz"],
            Convention::Urdf => &["x", "y", "z", "roll", "pitch", "yaw"],
            Convention::Matrix => &MATRIX_NAMES,
        }
    }

    /// The unit of each value in order (`mm`, `deg`, `m`, `rad`; empty for a quaternion or
    /// rotation-matrix entry, which has none).
    pub fn value_units(self) -> &'static [&'static str] {
        match self {
            Convention::Kuka | Convention::Fanuc => &["mm", "mm", "mm", "deg", "deg", "deg"],
            Convention::Abb => &["mm", "mm", "mm", "", "", "", ""],
            Convention::Ur | Convention::Urdf => &["m", "m", "m", "rad", "rad", "rad"],
            Convention::Matrix => &["", "", "", "mm", "", "", "", "mm", "", "", "", "mm", "", "", "", ""],
        }
    }

    /// How many numbers a pose takes in this convention (6, 6, 7, 6, 6, 16).
    pub fn value_count(self) -> usize {
        match self {
            Convention::Abb => 7,
            Convention::Matrix => 16,
            _ => 6,
        }
    }
}

impl fmt::Display for Convention {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Convention {
    type Err = Error;

    /// Parses a convention name, ignoring case and surrounding white space.
    fn from_str(s: &str) -> Result<Self> {
        let wanted = s.trim().to_ascii_lowercase();
        Convention::ALL.into_iter().find(|c| c.name() == wanted).ok_or_else(|| Error::UnknownConvention(s.to_string()))
    }
}

/// A KUKA pose `[X, Y, Z, A, B, C]` (mm, degrees; R = Rz(A)·Ry(B)·Rx(C)) as an [`Iso3`] (mm).
pub fn iso_from_kuka(xyzabc: [f64; 6]) -> Iso3 {
    let [x, y, z, a, b, c] = xyzabc;
    iso_from_zyx(Vector3::new(x, y, z), a.to_radians(), b.to_radians(), c.to_radians())
}

/// An [`Iso3`] (mm) as a canonical KUKA pose `[X, Y, Z, A, B, C]` (mm, degrees):
/// B ∈ [−90, 90], A and C ∈ (−180, 180]; at gimbal lock C = 0 (see the module docs).
pub fn kuka_from_iso(pose: &Iso3) -> [f64; 6] {
    let t = pose.translation.vector;
    let (a, b, c) = zyx_degrees(pose);
    [t.x, t.y, t.z, a, b, c]
}

/// A FANUC pose `[X, Y, Z, W, P, R]` (mm, degrees; R = Rz(R)·Ry(P)·Rx(W)) as an [`Iso3`] (mm).
pub fn iso_from_fanuc(xyzwpr: [f64; 6]) -> Iso3 {
    let [x, y, z, w, p, r] = xyzwpr;
    iso_from_zyx(Vector3::new(x, y, z), r.to_radians(), p.to_radians(), w.to_radians())
}

/// An [`Iso3`] (mm) as a canonical FANUC pose `[X, Y, Z, W, P, R]` (mm, degrees):
/// P ∈ [−90, 90], W and R ∈ (−180, 180]; at gimbal lock W = 0 (see the module docs).
pub fn fanuc_from_iso(pose: &Iso3) -> [f64; 6] {
    let t = pose.translation.vector;
    let (r, p, w) = zyx_degrees(pose);
    [t.x, t.y, t.z, w, p, r]
}

/// An ABB pose `[X, Y, Z, q1, q2, q3, q4]` (mm; scalar-first quaternion q1 = w) as an
/// [`Iso3`] (mm). The quaternion is normalised.
///
/// # Errors
/// [`Error::NotFinite`] for NaN or infinite values, [`Error::BadQuaternion`] when the
/// quaternion's norm is below [`MIN_QUATERNION_NORM`].
pub fn iso_from_abb(xyz_q: [f64; 7]) -> Result<Iso3> {
    check_finite(Convention::Abb, &xyz_q)?;
    let [x, y, z, w, qx, qy, qz] = xyz_q;
    let q = Quaternion::new(w, qx, qy, qz);
    let norm = q.norm();
    if norm < MIN_QUATERNION_NORM {
        return Err(Error::BadQuaternion { norm });
    }
    let rotation = UnitQuat::new_unchecked(q / norm);
    Ok(Iso3::from_parts(Translation3::new(x, y, z), rotation))
}

/// An [`Iso3`] (mm) as an ABB pose `[X, Y, Z, q1, q2, q3, q4]` (mm; q1 = w ≥ 0; when w = 0 the
/// first non-zero of q2..q4 is positive).
pub fn abb_from_iso(pose: &Iso3) -> [f64; 7] {
    let t = pose.translation.vector;
    let q = canonical_quaternion(&pose.rotation);
    [t.x, t.y, t.z, q.w, q.i, q.j, q.k]
}

/// A Universal Robots pose `[X, Y, Z, Rx, Ry, Rz]` (**metres**; rotation vector in radians)
/// as an [`Iso3`] (mm).
pub fn iso_from_ur(pose: [f64; 6]) -> Iso3 {
    let [x, y, z, rx, ry, rz] = pose;
    let translation = Translation3::new(x * MM_PER_M, y * MM_PER_M, z * MM_PER_M);
    Iso3::from_parts(translation, quaternion_from_rotation_vector(Vector3::new(rx, ry, rz)))
}

/// An [`Iso3`] (mm) as a Universal Robots pose `[X, Y, Z, Rx, Ry, Rz]` (**metres**; rotation
/// vector in radians with angle in [0, π], exact near π).
pub fn ur_from_iso(pose: &Iso3) -> [f64; 6] {
    let t = pose.translation.vector / MM_PER_M;
    let v = rotation_vector_from_quaternion(&pose.rotation);
    [t.x, t.y, t.z, v.x, v.y, v.z]
}

/// A URDF origin `[x, y, z, roll, pitch, yaw]` (**metres**, radians; fixed axes X, Y, Z:
/// R = Rz(yaw)·Ry(pitch)·Rx(roll)) as an [`Iso3`] (mm).
pub fn iso_from_urdf(xyz_rpy: [f64; 6]) -> Iso3 {
    let [x, y, z, roll, pitch, yaw] = xyz_rpy;
    iso_from_zyx(Vector3::new(x, y, z) * MM_PER_M, yaw, pitch, roll)
}

/// An [`Iso3`] (mm) as a canonical URDF origin `[x, y, z, roll, pitch, yaw]` (**metres**,
/// radians): pitch ∈ [−π/2, π/2], roll and yaw ∈ (−π, π]; at gimbal lock roll = 0.
pub fn urdf_from_iso(pose: &Iso3) -> [f64; 6] {
    let t = pose.translation.vector / MM_PER_M;
    let (yaw, pitch, roll) = zyx_radians(&rotation_matrix(pose));
    [t.x, t.y, t.z, roll, pitch, yaw]
}

/// A 4×4 homogeneous matrix (translation in mm) as an [`Iso3`] (mm).
///
/// Checks that the matrix is finite, that its last row is `0 0 0 1` (within
/// [`LAST_ROW_TOLERANCE`]), that its rotation block is orthonormal (max |RᵀR − I| within
/// [`ORTHONORMAL_TOLERANCE`]) and that det R is +1 (within the same tolerance). Tiny
/// deviations are removed by re-orthonormalising (via the nearest unit quaternion).
///
/// # Errors
/// [`Error::NotFinite`] or [`Error::NotRigid`] with the measured value.
pub fn iso_from_matrix(m: &Matrix4) -> Result<Iso3> {
    check_finite(Convention::Matrix, &row_major(m))?;
    check_last_row(m)?;
    let r: Matrix3<f64> = m.fixed_view::<3, 3>(0, 0).into_owned();
    check_orthonormal(&r)?;
    let rotation = UnitQuat::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    let rotation = UnitQuat::new_normalize(rotation.into_inner());
    let translation = Translation3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]);
    Ok(Iso3::from_parts(translation, rotation))
}

/// A pose given as `values` in `convention` (see [`Convention`] for order and units) as an
/// [`Iso3`] (mm). `Matrix` takes 16 values in row-major order.
///
/// # Errors
/// [`Error::WrongValueCount`], [`Error::NotFinite`], and the errors of [`iso_from_abb`] and
/// [`iso_from_matrix`].
///
/// ```
/// use swath_geom::pose::{iso_from_values, Convention};
/// let pose = iso_from_values(Convention::Ur, &[0.1, 0.0, 0.0, 0.0, 0.0, 0.0]).unwrap();
/// assert!((pose.translation.x - 100.0).abs() < 1e-12); // metres in, millimetres out
/// ```
pub fn iso_from_values(convention: Convention, values: &[f64]) -> Result<Iso3> {
    if values.len() != convention.value_count() {
        return Err(Error::WrongValueCount { convention: convention.name(), expected: convention.value_count(), got: values.len() });
    }
    check_finite(convention, values)?;
    match convention {
        Convention::Kuka => Ok(iso_from_kuka(six(values))),
        Convention::Fanuc => Ok(iso_from_fanuc(six(values))),
        Convention::Ur => Ok(iso_from_ur(six(values))),
        Convention::Urdf => Ok(iso_from_urdf(six(values))),
        Convention::Abb => {
            let mut v = [0.0; 7];
            v.copy_from_slice(values);
            iso_from_abb(v)
        }
        Convention::Matrix => iso_from_matrix(&Matrix4::from_row_slice(values)),
    }
}

/// An [`Iso3`] (mm) as values in `convention` (canonical form, see the module docs).
/// `Matrix` gives 16 values in row-major order.
pub fn values_from_iso(convention: Convention, pose: &Iso3) -> Vec<f64> {
    match convention {
        Convention::Kuka => kuka_from_iso(pose).to_vec(),
        Convention::Fanuc => fanuc_from_iso(pose).to_vec(),
        Convention::Abb => abb_from_iso(pose).to_vec(),
        Convention::Ur => ur_from_iso(pose).to_vec(),
        Convention::Urdf => urdf_from_iso(pose).to_vec(),
        Convention::Matrix => row_major(&pose.to_homogeneous()).to_vec(),
    }
}

/// Iso3 from a translation (mm) and Z-Y-X angles (rad): R = Rz(z)·Ry(y)·Rx(x).
fn iso_from_zyx(translation_mm: Vector3, z: f64, y: f64, x: f64) -> Iso3 {
    // nalgebra's from_euler_angles(roll, pitch, yaw) is Rz(yaw)·Ry(pitch)·Rx(roll).
    let rotation = UnitQuat::from_euler_angles(x, y, z);
    Iso3::from_parts(Translation3::from(translation_mm), rotation)
}

fn rotation_matrix(pose: &Iso3) -> Matrix3<f64> {
    pose.rotation.to_rotation_matrix().into_inner()
}

/// Canonical (Z, Y, X) angles in degrees of a pose's rotation.
fn zyx_degrees(pose: &Iso3) -> (f64, f64, f64) {
    let (z, y, x) = zyx_radians(&rotation_matrix(pose));
    (wrap_degrees(z.to_degrees()), y.to_degrees().clamp(-90.0, 90.0), wrap_degrees(x.to_degrees()))
}

/// Canonical (Z, Y, X) angles in radians with R = Rz(z)·Ry(y)·Rx(x).
///
/// With sA, cA the sine and cosine of the Z angle, the product gives
/// sA·r02 − cA·r12 = sin x and cA·r11 − sA·r01 = cos x for any y, so x is solved from z
/// and the triple reproduces R even when z is ill-conditioned near the lock.
fn zyx_radians(r: &Matrix3<f64>) -> (f64, f64, f64) {
    let cos_y = r[(0, 0)].hypot(r[(1, 0)]);
    let y = (-r[(2, 0)]).atan2(cos_y);
    if cos_y < GIMBAL_LOCK_COS {
        // With x = 0: r01 = −sin z and r11 = cos z for every y. y is snapped to exactly ±π/2
        // (an error below GIMBAL_LOCK_COS rad) so that locked poses print B = ±90 exactly.
        let z = (-r[(0, 1)]).atan2(r[(1, 1)]);
        return (wrap_radians(z), FRAC_PI_2.copysign(y), 0.0);
    }
    let z = r[(1, 0)].atan2(r[(0, 0)]);
    let (sin_z, cos_z) = z.sin_cos();
    let sin_x = sin_z * r[(0, 2)] - cos_z * r[(1, 2)];
    let cos_x = cos_z * r[(1, 1)] - sin_z * r[(0, 1)];
    (wrap_radians(z), y, wrap_radians(sin_x.atan2(cos_x)))
}

/// Maps an angle in degrees into (−180, 180].
fn wrap_degrees(a: f64) -> f64 {
    if a <= -180.0 {
        a + 360.0
    } else if a > 180.0 {
        a - 360.0
    } else {
        a
    }
}

/// Maps an angle in radians (from atan2, so within [−π, π]) into (−π, π].
fn wrap_radians(a: f64) -> f64 {
    if a <= -std::f64::consts::PI {
        a + std::f64::consts::TAU
    } else {
        a
    }
}

/// The quaternion with w ≥ 0; when w = 0 the first non-zero of x, y, z is positive.
fn canonical_quaternion(q: &UnitQuat) -> Quaternion<f64> {
    let q = *q.quaternion();
    let first_nonzero = [q.w, q.i, q.j, q.k].into_iter().find(|v| *v != 0.0);
    match first_nonzero {
        Some(v) if v < 0.0 => -q,
        _ => q,
    }
}

/// Unit quaternion of a rotation vector (axis · angle, radians).
fn quaternion_from_rotation_vector(v: Vector3) -> UnitQuat {
    let angle = v.norm();
    if angle == 0.0 {
        return UnitQuat::identity();
    }
    let (sin_half, cos_half) = (0.5 * angle).sin_cos();
    let xyz = v * (sin_half / angle);
    UnitQuat::new_normalize(Quaternion::new(cos_half, xyz.x, xyz.y, xyz.z))
}

/// Rotation vector (radians, angle in [0, π]) of a unit quaternion, via θ = 2·atan2(|v|, w).
fn rotation_vector_from_quaternion(q: &UnitQuat) -> Vector3 {
    let q = canonical_quaternion(q);
    let v = q.imag();
    let sin_half = v.norm();
    if sin_half == 0.0 {
        return Vector3::zeros();
    }
    let angle = 2.0 * sin_half.atan2(q.w);
    v * (angle / sin_half)
}

fn check_finite(convention: Convention, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(Error::NotFinite { convention: convention.name(), index, value: values[index] }),
        None => Ok(()),
    }
}

fn check_last_row(m: &Matrix4) -> Result<()> {
    let row = [m[(3, 0)], m[(3, 1)], m[(3, 2)], m[(3, 3)]];
    let deviation = row.iter().zip([0.0, 0.0, 0.0, 1.0]).map(|(got, want)| (got - want).abs()).fold(0.0, f64::max);
    if deviation > LAST_ROW_TOLERANCE {
        return Err(Error::NotRigid {
            reason: format!("last row is {row:?}, expected [0, 0, 0, 1] (deviation {deviation:e}, limit {LAST_ROW_TOLERANCE:e})"),
        });
    }
    Ok(())
}

fn check_orthonormal(r: &Matrix3<f64>) -> Result<()> {
    let deviation = (r.transpose() * r - Matrix3::identity()).abs().max();
    if deviation > ORTHONORMAL_TOLERANCE {
        return Err(Error::NotRigid {
            reason: format!("rotation block is not orthonormal: max |RᵀR − I| = {deviation:e} (limit {ORTHONORMAL_TOLERANCE:e})"),
        });
    }
    let det = r.determinant();
    if (det - 1.0).abs() > ORTHONORMAL_TOLERANCE {
        return Err(Error::NotRigid { reason: format!("rotation block has determinant {det}, expected +1 (a reflection?)") });
    }
    Ok(())
}

fn row_major(m: &Matrix4) -> [f64; 16] {
    let mut out = [0.0; 16];
    for (i, v) in out.iter_mut().enumerate() {
        *v = m[(i / 4, i % 4)];
    }
    out
}

/// First six values; callers have checked the length.
fn six(values: &[f64]) -> [f64; 6] {
    let mut out = [0.0; 6];
    out.copy_from_slice(&values[..6]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn wrap_keeps_180_and_maps_minus_180() {
        assert_eq!(wrap_degrees(-180.0), 180.0);
        assert_eq!(wrap_degrees(180.0), 180.0);
        assert_eq!(wrap_degrees(190.0), -170.0);
    }

    #[test]
    fn every_value_has_a_name_and_a_unit() {
        for c in Convention::ALL {
            assert_eq!(c.value_names().len(), c.value_count(), "{c}");
            assert_eq!(c.value_units().len(), c.value_count(), "{c}");
        }
        assert_eq!(Convention::Matrix.value_names()[7], "m13", "row 1, column 3: the Y translation");
        assert_eq!(Convention::Matrix.value_units()[7], "mm");
        assert_eq!(Convention::Fanuc.value_names()[3..], ["W", "P", "R"]);
        assert_eq!(Convention::list(), "kuka, fanuc, abb, ur, urdf, matrix");
    }

    #[test]
    fn convention_names_parse_back() {
        for c in Convention::ALL {
            assert_eq!(c.name().parse::<Convention>(), Ok(c));
            assert_eq!(c.name().to_uppercase().parse::<Convention>(), Ok(c));
        }
        assert_eq!("staubli".parse::<Convention>(), Err(Error::UnknownConvention("staubli".into())));
    }

    #[test]
    fn rotation_vector_tiny_angle_is_linear() {
        let v = Vector3::new(1e-14, -2e-14, 3e-14);
        let back = rotation_vector_from_quaternion(&quaternion_from_rotation_vector(v));
        assert_relative_eq!(back, v, max_relative = 1e-9);
    }
}
