//! The torch frame at a seam point from the two surface normals.
//!
//! b = (n₁ + n₂)/|n₁ + n₂| is the bisector (out of the inside corner); t the tangent made
//! perpendicular to b; u the unit vector ⊥ b, t on n₁'s side. The torch's "out" axis
//! a = cos w·b + sin w·u (work angle w about the tangent: positive turns the torch toward the
//! first surface's normal — its angle to surface 1 grows by w, to surface 2 shrinks), then
//! a' = cos θ·a − sin θ·t (travel angle θ along the tangent: positive pushes, the tip pointing
//! ahead). The TCP frame: z = −a' (the torch axis, into the joint), x = the tangent made ⊥ z
//! (the travel direction), y = z × x.

use swath_geom::{UnitQuat, Vector3};

use crate::weld::input::SeamPoint;

/// The torch's angles, radians: work angle about the seam tangent, travel angle along it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorchAngles {
    /// Work angle, rad: tilt about the tangent from the bisector toward the first normal.
    pub work_rad: f64,
    /// Travel angle, rad: tilt along the tangent; positive pushes (the tip points ahead).
    pub travel_rad: f64,
}

/// `base_from_tcp`'s rotation at a seam point (the module's rule), or why the point has none.
///
/// # Errors
/// A message when the two normals are opposite (no corner) or the tangent lies along the
/// bisector.
pub fn torch_rotation(point: &SeamPoint, angles: TorchAngles) -> Result<UnitQuat, String> {
    let [n1, n2] = point.normals;
    let sum = n1 + n2;
    if sum.norm() < 1e-6 {
        return Err("the two surface normals are opposite: no inside corner to weld".into());
    }
    let b = sum.normalize();
    let t = point.tangent - point.tangent.dot(&b) * b;
    if t.norm() < 1e-6 {
        return Err("the tangent lies along the normals' bisector".into());
    }
    let t = t.normalize();
    let mut u = t.cross(&b);
    if u.dot(&(n1 - n2)) < 0.0 {
        u = -u;
    }
    let (sw, cw) = angles.work_rad.sin_cos();
    let (st, ct) = angles.travel_rad.sin_cos();
    let a = cw * b + sw * u;
    let z = -(ct * a - st * t);
    let x = (t - t.dot(&z) * z).normalize();
    let y = z.cross(&x);
    Ok(rotation_from_axes(x, y, z))
}

fn rotation_from_axes(x: Vector3, y: Vector3, z: Vector3) -> UnitQuat {
    let m = nalgebra::Matrix3::from_columns(&[x, y, z]);
    UnitQuat::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(m))
}
