//! Universal Robots arms (offset wrist, no OPW form): forward kinematics from UR's standard DH
//! table and the closed-form inverse of Hawkins, "Analytic Inverse Kinematics for the Universal
//! Robots UR-5/UR-10 Arms" (2013), as written out by Andersen, "Kinematics of a UR5" (Aalborg
//! University, 2018) for θ1, θ5 and θ6; θ2, θ3 and θ4 are the planar two-link solution in the
//! x1–y1 plane of the standard DH frame 1. Lengths mm, angles rad, `robot_from_flange` (UR's
//! base and tool0 frames).

use nalgebra::Matrix4;
use swath_geom::pose::iso_from_matrix;
use swath_geom::Iso3;

use super::table::UrDhMm;

const ALPHA: [f64; 6] = [std::f64::consts::FRAC_PI_2, 0.0, 0.0, std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2, 0.0];

/// The DH link transform `Rz(θ)·Tz(d)·Tx(a)·Rx(α)` (mm).
fn link(theta: f64, d: f64, a: f64, alpha: f64) -> Matrix4<f64> {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    Matrix4::new(ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0.0, sa, ca, d, 0.0, 0.0, 0.0, 1.0)
}

fn d_a(p: &UrDhMm) -> ([f64; 6], [f64; 6]) {
    ([p.d1, 0.0, 0.0, p.d4, p.d5, p.d6], [0.0, p.a2, p.a3, 0.0, 0.0, 0.0])
}

/// The transform from link `i` to link `i + 1` (0-based joint `i`) at angle `theta`.
fn joint_link(p: &UrDhMm, i: usize, theta: f64) -> Matrix4<f64> {
    let (d, a) = d_a(p);
    link(theta, d[i], a[i], ALPHA[i])
}

/// `robot_from_flange` as a 4×4 matrix (mm) for joint angles `q` (rad).
fn forward_matrix(p: &UrDhMm, q: &[f64; 6]) -> Matrix4<f64> {
    (0..6).fold(Matrix4::identity(), |t, i| t * joint_link(p, i, q[i]))
}

/// `robot_from_flange` (mm) for joint angles `q` (rad); `None` when a joint is not finite.
pub fn forward(p: &UrDhMm, q: &[f64; 6]) -> Option<Iso3> {
    if q.iter().any(|v| !v.is_finite()) {
        return None;
    }
    iso_from_matrix(&forward_matrix(p, q)).ok()
}

/// Every joint solution (rad, up to 8) placing the flange at `robot_from_flange` (mm); each is
/// checked by forward kinematics (1e-6 mm, 1e-8 in the rotation matrix), so only exact solutions are returned.
/// At a wrist singularity (sin θ5 = 0) θ6 is set to 0.
pub fn inverse(p: &UrDhMm, robot_from_flange: &Iso3) -> Vec<[f64; 6]> {
    let t = robot_from_flange.to_homogeneous();
    let mut out = Vec::new();
    for th1 in theta1(p, &t) {
        for th5 in theta5(p, &t, th1) {
            let th6 = theta6(&t, th1, th5);
            for [th2, th3, th4] in theta234(p, &t, th1, th5, th6) {
                let q = [th1, th2, th3, th4, th5, th6].map(wrap);
                if agrees(p, &q, &t) {
                    out.push(q);
                }
            }
        }
    }
    out
}

fn theta1(p: &UrDhMm, t: &Matrix4<f64>) -> Vec<f64> {
    let p05 = t * nalgebra::Vector4::new(0.0, 0.0, -p.d6, 1.0);
    let r = p05.x.hypot(p05.y);
    if r < p.d4.abs() {
        return Vec::new();
    }
    let psi = p05.y.atan2(p05.x);
    let phi = (p.d4 / r).clamp(-1.0, 1.0).acos();
    let h = std::f64::consts::FRAC_PI_2;
    vec![psi + phi + h, psi - phi + h]
}

fn theta5(p: &UrDhMm, t: &Matrix4<f64>, th1: f64) -> Vec<f64> {
    let (s1, c1) = th1.sin_cos();
    let c = (t[(0, 3)] * s1 - t[(1, 3)] * c1 - p.d4) / p.d6;
    if c.abs() > 1.0 + 1e-12 {
        return Vec::new();
    }
    let th5 = c.clamp(-1.0, 1.0).acos();
    vec![th5, -th5]
}

fn theta6(t: &Matrix4<f64>, th1: f64, th5: f64) -> f64 {
    let s5 = th5.sin();
    if s5.abs() < 1e-12 {
        return 0.0;
    }
    let (s1, c1) = th1.sin_cos();
    // Rows of base_from_flange's rotation are the columns of flange_from_base (X60, Y60).
    let (x60x, x60y) = (t[(0, 0)], t[(0, 1)]);
    let (y60x, y60y) = (t[(1, 0)], t[(1, 1)]);
    ((-x60y * s1 + y60y * c1) / s5).atan2((x60x * s1 - y60x * c1) / s5)
}

fn theta234(p: &UrDhMm, t: &Matrix4<f64>, th1: f64, th5: f64, th6: f64) -> Vec<[f64; 3]> {
    let t01 = joint_link(p, 0, th1);
    let t45 = joint_link(p, 4, th5);
    let t56 = joint_link(p, 5, th6);
    let (Some(i01), Some(i46)) = (t01.try_inverse(), (t45 * t56).try_inverse()) else {
        return Vec::new();
    };
    let t14 = i01 * t * i46;
    // Joints 2, 3 and 4 turn about z1: the wrist's first frame moves in the x1–y1 plane.
    let (px, py) = (t14[(0, 3)], t14[(1, 3)]);
    let r2 = px * px + py * py;
    let c3 = (r2 - p.a2 * p.a2 - p.a3 * p.a3) / (2.0 * p.a2 * p.a3);
    if c3.abs() > 1.0 + 1e-12 {
        return Vec::new();
    }
    let base = c3.clamp(-1.0, 1.0).acos();
    let mut out = Vec::new();
    for th3 in [base, -base] {
        let th2 = py.atan2(px) - (p.a3 * th3.sin()).atan2(p.a2 + p.a3 * th3.cos());
        let t12 = joint_link(p, 1, th2);
        let t23 = joint_link(p, 2, th3);
        let Some(i13) = (t12 * t23).try_inverse() else { continue };
        let t34 = i13 * t14;
        let th4 = t34[(1, 0)].atan2(t34[(0, 0)]);
        out.push([th2, th3, th4]);
    }
    out
}

fn agrees(p: &UrDhMm, q: &[f64; 6], t: &Matrix4<f64>) -> bool {
    let f = forward_matrix(p, q);
    let dp = (f.fixed_view::<3, 1>(0, 3) - t.fixed_view::<3, 1>(0, 3)).norm();
    let dr = (f.fixed_view::<3, 3>(0, 0) - t.fixed_view::<3, 3>(0, 0)).norm();
    dp < 1e-6 && dr < 1e-8
}

/// `v` wrapped into (−π, π].
fn wrap(v: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let w = v.rem_euclid(two_pi);
    if w > std::f64::consts::PI {
        w - two_pi
    } else {
        w
    }
}
