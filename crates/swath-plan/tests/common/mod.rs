//! Independent maths for the tests: rotation matrices written out from their definitions (not
//! swath-geom's conversions), and the angle between two rotations.
#![allow(dead_code)]

use nalgebra::{Matrix3, Vector3};

/// Rz(a)·Ry(b)·Rx(c), angles in degrees, multiplied out by hand.
pub fn zyx_deg(a: f64, b: f64, c: f64) -> Matrix3<f64> {
    let (sa, ca) = a.to_radians().sin_cos();
    let (sb, cb) = b.to_radians().sin_cos();
    let (sc, cc) = c.to_radians().sin_cos();
    Matrix3::new(
        ca * cb,
        ca * sb * sc - sa * cc,
        ca * sb * cc + sa * sc,
        sa * cb,
        sa * sb * sc + ca * cc,
        sa * sb * cc - ca * sc,
        -sb,
        cb * sc,
        cb * cc,
    )
}

/// A, B, C (degrees) of a rotation matrix, R = Rz(A)·Ry(B)·Rx(C), away from gimbal lock.
pub fn abc_deg(r: &Matrix3<f64>) -> [f64; 3] {
    let a = r[(1, 0)].atan2(r[(0, 0)]);
    let b = (-r[(2, 0)]).atan2(r[(0, 0)].hypot(r[(1, 0)]));
    let c = r[(2, 1)].atan2(r[(2, 2)]);
    [a.to_degrees(), b.to_degrees(), c.to_degrees()]
}

/// The rotation of a scalar-first quaternion (normalised here).
pub fn quat_wxyz(w: f64, x: f64, y: f64, z: f64) -> Matrix3<f64> {
    let n = (w * w + x * x + y * y + z * z).sqrt();
    let (w, x, y, z) = (w / n, x / n, y / n, z / n);
    Matrix3::new(
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    )
}

/// Rodrigues: the rotation of a rotation vector (radians).
pub fn rotation_vector(v: Vector3<f64>) -> Matrix3<f64> {
    let theta = v.norm();
    if theta == 0.0 {
        return Matrix3::identity();
    }
    let k = v / theta;
    let kx = Matrix3::new(0.0, -k.z, k.y, k.z, 0.0, -k.x, -k.y, k.x, 0.0);
    Matrix3::identity() + kx * theta.sin() + kx * kx * (1.0 - theta.cos())
}

/// The angle between two rotations, degrees: ‖Ra − Rb‖_F = 2√2 sin(θ/2), well conditioned at 0.
pub fn angle_between_deg(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    let f = (a - b).norm();
    (2.0 * (f / (2.0 * 2f64.sqrt())).min(1.0).asin()).to_degrees()
}

/// The rotation block and translation of a PLAN.json pose.
pub fn split(pose: &[[f64; 4]; 4]) -> (Matrix3<f64>, Vector3<f64>) {
    let r = Matrix3::from_fn(|i, j| pose[i][j]);
    (r, Vector3::new(pose[0][3], pose[1][3], pose[2][3]))
}
