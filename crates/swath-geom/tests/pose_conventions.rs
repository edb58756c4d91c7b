//! Hand-derived exact cases of the robot pose conventions and their error paths.

use std::f64::consts::{FRAC_PI_2, PI};

use approx::assert_relative_eq;
use swath_geom::pose::*;
use swath_geom::{Error, Iso3, Matrix4, Vector3};

fn maps(pose: &Iso3, from: Vector3, to: Vector3) {
    let got = pose.rotation * from;
    assert_relative_eq!(got, to, epsilon = 1e-12);
}

#[test]
fn kuka_single_axis_turns_map_axes_as_drawn() {
    // A about Z: x → y.  B about Y: x → −z.  C about X: y → z.
    maps(&iso_from_kuka([0.0, 0.0, 0.0, 90.0, 0.0, 0.0]), Vector3::x(), Vector3::y());
    maps(&iso_from_kuka([0.0, 0.0, 0.0, 0.0, 90.0, 0.0]), Vector3::x(), -Vector3::z());
    maps(&iso_from_kuka([0.0, 0.0, 0.0, 0.0, 0.0, 90.0]), Vector3::y(), Vector3::z());
}

#[test]
fn kuka_order_is_z_then_y_then_x_applied_right_to_left() {
    // R = Rz(90)·Ry(90)·Rx(0): x → (Ry) −z → (Rz) −z.  y → (Ry) y → (Rz) −x.
    let pose = iso_from_kuka([0.0, 0.0, 0.0, 90.0, 90.0, 0.0]);
    maps(&pose, Vector3::x(), -Vector3::z());
    maps(&pose, Vector3::y(), -Vector3::x());
}

#[test]
fn translation_units_per_convention() {
    let mm = iso_from_kuka([1.0, 2.0, 3.0, 0.0, 0.0, 0.0]);
    assert_relative_eq!(mm.translation.vector, Vector3::new(1.0, 2.0, 3.0));
    let from_m = iso_from_ur([0.001, 0.002, 0.003, 0.0, 0.0, 0.0]);
    assert_relative_eq!(from_m.translation.vector, Vector3::new(1.0, 2.0, 3.0), epsilon = 1e-12);
    let urdf = iso_from_urdf([1.0, 0.0, -0.5, 0.0, 0.0, 0.0]);
    assert_relative_eq!(urdf.translation.vector, Vector3::new(1000.0, 0.0, -500.0));
    let back = ur_from_iso(&Iso3::translation(250.0, 0.0, 0.0));
    assert_relative_eq!(back[0], 0.25, epsilon = 1e-15);
}

#[test]
fn fanuc_values_are_w_p_r_about_x_y_z() {
    maps(&iso_from_fanuc([0.0, 0.0, 0.0, 90.0, 0.0, 0.0]), Vector3::y(), Vector3::z());
    maps(&iso_from_fanuc([0.0, 0.0, 0.0, 0.0, 0.0, 90.0]), Vector3::x(), Vector3::y());
    let kuka = iso_from_kuka([0.0, 0.0, 0.0, 30.0, 20.0, 10.0]);
    let fanuc = iso_from_fanuc([0.0, 0.0, 0.0, 10.0, 20.0, 30.0]);
    assert_relative_eq!(kuka, fanuc, epsilon = 1e-15);
}

#[test]
fn urdf_rpy_is_fixed_axis_roll_pitch_yaw() {
    maps(&iso_from_urdf([0.0, 0.0, 0.0, FRAC_PI_2, 0.0, 0.0]), Vector3::y(), Vector3::z());
    // Roll 90 then (fixed) yaw 90: y → z (roll) → z (yaw); x → x → y.
    let pose = iso_from_urdf([0.0, 0.0, 0.0, FRAC_PI_2, 0.0, FRAC_PI_2]);
    maps(&pose, Vector3::y(), Vector3::z());
    maps(&pose, Vector3::x(), Vector3::y());
}

#[test]
fn abb_quaternion_is_scalar_first_and_sign_free() {
    let h = FRAC_PI_2.sin() / 2.0_f64.sqrt(); // sin 45° = cos 45°
    let rz90 = iso_from_abb([0.0, 0.0, 0.0, h, 0.0, 0.0, h]).expect("unit quaternion");
    maps(&rz90, Vector3::x(), Vector3::y());
    let negated = iso_from_abb([0.0, 0.0, 0.0, -h, 0.0, 0.0, -h]).expect("unit quaternion");
    maps(&negated, Vector3::x(), Vector3::y());
    let q = abb_from_iso(&negated);
    assert!(q[3] > 0.0 && q[6] > 0.0, "canonical w ≥ 0: {q:?}");
    // w = 0: first non-zero of x, y, z made positive.
    let q = abb_from_iso(&iso_from_abb([0.0, 0.0, 0.0, 0.0, 0.0, -0.6, 0.8]).expect("unit"));
    assert_relative_eq!(q[5], 0.6, epsilon = 1e-15);
    assert_relative_eq!(q[6], -0.8, epsilon = 1e-15);
}

#[test]
fn abb_normalises_and_rejects_zero_or_nan() {
    let scaled = iso_from_abb([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 5.0]).expect("normalised");
    maps(&scaled, Vector3::x(), -Vector3::x());
    assert_eq!(iso_from_abb([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]), Err(Error::BadQuaternion { norm: 0.0 }));
    assert!(matches!(iso_from_abb([0.0, f64::NAN, 0.0, 1.0, 0.0, 0.0, 0.0]), Err(Error::NotFinite { convention: "abb", index: 1, .. })));
}

#[test]
fn ur_rotation_vector_is_exact_at_and_near_pi() {
    for axis in [Vector3::x(), -Vector3::y(), Vector3::new(1.0, 1.0, 1.0).normalize()] {
        for angle in [PI, PI - 1e-9, PI - 1e-6, 1e-12] {
            let v = axis * angle;
            let pose = iso_from_ur([0.0, 0.0, 0.0, v.x, v.y, v.z]);
            let back = ur_from_iso(&pose);
            let back_v = Vector3::new(back[3], back[4], back[5]);
            assert_relative_eq!(back_v.norm(), angle, max_relative = 1e-12);
            // Same axis up to the sign ambiguity that exists only at exactly π.
            let cos_to_axis = back_v.dot(&axis) / angle;
            if angle < PI {
                assert_relative_eq!(cos_to_axis, 1.0, epsilon = 1e-12);
            } else {
                assert_relative_eq!(cos_to_axis.abs(), 1.0, epsilon = 1e-12);
            }
        }
    }
}

#[test]
fn gimbal_lock_keeps_a_minus_c_or_a_plus_c_in_a() {
    // B = +90°: R depends on A − C only; B = −90°: on A + C only.
    let up = kuka_from_iso(&iso_from_kuka([0.0, 0.0, 0.0, 30.0, 90.0, 20.0]));
    assert_relative_eq!(up[3], 10.0, epsilon = 1e-9);
    assert_eq!((up[4], up[5]), (90.0, 0.0));
    let down = kuka_from_iso(&iso_from_kuka([0.0, 0.0, 0.0, 30.0, -90.0, 20.0]));
    assert_relative_eq!(down[3], 50.0, epsilon = 1e-9);
    assert_eq!((down[4], down[5]), (-90.0, 0.0));
    let fanuc = fanuc_from_iso(&iso_from_fanuc([0.0, 0.0, 0.0, 20.0, 90.0, 30.0]));
    assert_relative_eq!(fanuc[5], 10.0, epsilon = 1e-9);
    assert_eq!((fanuc[3], fanuc[4]), (0.0, 90.0));
}

#[test]
fn near_gimbal_lock_reproduces_rotation_to_rounding() {
    for b in [89.999_999_9, 89.999_999_999, -89.999_999_99, 89.9] {
        for (a, c) in [(37.0, -123.0), (-179.5, 179.5), (0.0, 90.0)] {
            let pose = iso_from_kuka([0.0, 0.0, 0.0, a, b, c]);
            let back = iso_from_kuka(kuka_from_iso(&pose));
            assert!(pose.rotation.angle_to(&back.rotation) < 1e-12, "A {a} B {b} C {c}");
        }
    }
}

#[test]
fn matrix_validation_reports_measured_values() {
    let mut reflection = Matrix4::identity();
    reflection[(2, 2)] = -1.0;
    let err = iso_from_matrix(&reflection).expect_err("reflection");
    assert!(matches!(&err, Error::NotRigid { reason } if reason.contains("determinant -1")), "{err}");

    let scaled = Matrix4::identity() * 1.01;
    let mut scaled = scaled;
    scaled[(3, 3)] = 1.0;
    let err = iso_from_matrix(&scaled).expect_err("scaled");
    assert!(matches!(&err, Error::NotRigid { reason } if reason.contains("orthonormal")), "{err}");

    let mut projective = Matrix4::identity();
    projective[(3, 0)] = 0.5;
    assert!(matches!(iso_from_matrix(&projective), Err(Error::NotRigid { .. })));

    let mut nan = Matrix4::identity();
    nan[(1, 3)] = f64::NAN;
    assert!(matches!(iso_from_matrix(&nan), Err(Error::NotFinite { convention: "matrix", index: 7, .. })));
}

#[test]
fn matrix_tiny_errors_are_orthonormalised() {
    let exact = iso_from_kuka([10.0, 20.0, 30.0, 40.0, -50.0, 60.0]).to_homogeneous();
    let mut noisy = exact;
    noisy[(0, 1)] += 3e-8;
    noisy[(2, 0)] -= 2e-8;
    let pose = iso_from_matrix(&noisy).expect("within tolerance");
    let r = pose.rotation.to_rotation_matrix().into_inner();
    assert!((r.transpose() * r - nalgebra::Matrix3::identity()).abs().max() < 1e-14);
    assert!((pose.to_homogeneous() - exact).abs().max() < 1e-7);
}

#[test]
fn iso_from_values_checks_count_and_finiteness() {
    assert_eq!(iso_from_values(Convention::Abb, &[0.0; 6]), Err(Error::WrongValueCount { convention: "abb", expected: 7, got: 6 }));
    assert!(matches!(
        iso_from_values(Convention::Kuka, &[0.0, 0.0, 0.0, 0.0, f64::INFINITY, 0.0]),
        Err(Error::NotFinite { convention: "kuka", index: 4, .. })
    ));
    let counts: Vec<usize> = Convention::ALL.iter().map(|c| c.value_count()).collect();
    assert_eq!(counts, [6, 6, 7, 6, 6, 16]);
}

#[test]
fn matrix_values_are_row_major() {
    let pose = Iso3::translation(1.0, 2.0, 3.0);
    let v = values_from_iso(Convention::Matrix, &pose);
    assert_eq!(&v[0..4], &[1.0, 0.0, 0.0, 1.0]);
    assert_eq!(&v[12..16], &[0.0, 0.0, 0.0, 1.0]);
    let back = iso_from_values(Convention::Matrix, &v).expect("rigid");
    assert_relative_eq!(back, pose, epsilon = 1e-15);
}
