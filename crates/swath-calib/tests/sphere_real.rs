//! The real 15-pose capture of a 40 mm sphere (shared/data/real/sphere-r40-15poses).

#![allow(clippy::unwrap_used)] // a test reports failure by panicking

use swath_testdata::real_data;

use nalgebra::{Matrix3, Matrix4, Rotation3, UnitQuaternion};
use swath_calib::{calibrate_sphere, residual_svg, sphere_metric, CenterSide, SphereOptions, SphereProblem};
use swath_cloud::Profile;
use swath_geom::{Iso3, Vector3};

/// FANUC x y z w p r (mm, deg) → base_from_flange, R = Rz(r)·Ry(p)·Rx(w), written out from the
/// elementary rotation matrices (independent of the library's pose code).
fn fanuc(v: &[f64]) -> Iso3 {
    let (w, p, r) = (v[3].to_radians(), v[4].to_radians(), v[5].to_radians());
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, w.cos(), -w.sin(), 0.0, w.sin(), w.cos());
    let ry = Matrix3::new(p.cos(), 0.0, p.sin(), 0.0, 1.0, 0.0, -p.sin(), 0.0, p.cos());
    let rz = Matrix3::new(r.cos(), -r.sin(), 0.0, r.sin(), r.cos(), 0.0, 0.0, 0.0, 1.0);
    let rot = Rotation3::from_matrix_unchecked(rz * ry * rx);
    Iso3::from_parts(Vector3::new(v[0], v[1], v[2]).into(), UnitQuaternion::from_rotation_matrix(&rot))
}

fn load(dir: &std::path::Path) -> (Vec<Profile>, Vec<Iso3>) {
    let profiles =
        (1..=15).map(|n| swath_io::scan_yaml::read_scan_line_yaml_file(&dir.join(format!("line_{n:02}.yml"))).unwrap()).collect();
    let poses = swath_io::pose_text::read_pose_text_file_with(&dir.join("poses_xyzwpr.txt"), 6, |v| Ok(fanuc(v))).unwrap();
    (profiles, poses)
}

/// The published tool's own flange_from_sensor for this capture (README), row-major, mm.
fn published_mount() -> Iso3 {
    let m = Matrix4::new(
        -0.03442474454641342,
        -0.9992609620094299,
        -0.017098482698202133,
        -149.39202880859375,
        -0.9993982315063477,
        0.03434619680047035,
        0.004864775110036135,
        709.9173583984375,
        -0.004273905884474516,
        0.017255807295441628,
        -0.99984210729599,
        485.9944763183594,
        0.0,
        0.0,
        0.0,
        1.0,
    );
    let rot = Rotation3::from_matrix(&m.fixed_view::<3, 3>(0, 0).into_owned());
    Iso3::from_parts(Vector3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]).into(), UnitQuaternion::from_rotation_matrix(&rot))
}

#[test]
fn published_solution_scores_0_202_mm_with_our_metric() {
    let dir = real_data("sphere-r40-15poses");
    let (profiles, poses) = load(&dir);
    let metric = sphere_metric(&profiles, &poses, &published_mount(), 40.0).unwrap();
    eprintln!("published mount: {metric:?}");
    assert!((metric.rms_mm - 0.202).abs() < 0.003, "README says 0.202 mm, got {:.4}", metric.rms_mm);
}

/// Sensor samples `(x, 0, z)` mapped into base through `base_from_flange · mount`, written
/// out with plain matrix arithmetic (the library's mapping is not used).
fn map_independently(profiles: &[Profile], poses: &[Iso3], mount: &Iso3) -> Vec<Vector3> {
    let m = mount.to_homogeneous();
    profiles
        .iter()
        .zip(poses)
        .flat_map(|(profile, pose)| {
            let bm = pose.to_homogeneous() * m;
            profile.x_mm.iter().zip(&profile.z_mm).filter(|(x, z)| x.is_finite() && z.is_finite()).map(move |(&x, &z)| {
                let p = bm * nalgebra::Vector4::new(f64::from(x), 0.0, f64::from(z), 1.0);
                Vector3::new(p.x, p.y, p.z)
            })
        })
        .collect()
}

/// RMS of ‖p − c‖ − R over every point for the best centre c (R fixed): a linear fit
/// `‖p‖² = 2c·p + k` for the start, then Gauss–Newton on the centre, in plain nalgebra.
fn independent_sphere_rms(points: &[Vector3], radius: f64) -> f64 {
    let origin = points.iter().fold(Vector3::zeros(), |a, p| a + p) / points.len() as f64;
    let (mut h, mut g) = (nalgebra::Matrix4::<f64>::zeros(), nalgebra::Vector4::<f64>::zeros());
    for p in points {
        let d = p - origin;
        let row = nalgebra::Vector4::new(2.0 * d.x, 2.0 * d.y, 2.0 * d.z, 1.0);
        h += row * row.transpose();
        g += row * d.norm_squared();
    }
    let u = h.try_inverse().unwrap() * g;
    let mut c = origin + Vector3::new(u[0], u[1], u[2]);
    for _ in 0..50 {
        let (mut jtj, mut jtr) = (Matrix3::zeros(), Vector3::zeros());
        for p in points {
            let d = p - c;
            let n = d / d.norm();
            let r = d.norm() - radius;
            jtj += n * n.transpose();
            jtr -= n * r;
        }
        let step = jtj.try_inverse().unwrap() * (-jtr);
        c += step;
        if step.norm() < 1e-12 {
            break;
        }
    }
    (points.iter().map(|p| ((p - c).norm() - radius).powi(2)).sum::<f64>() / points.len() as f64).sqrt()
}

#[test]
fn real_sphere_calibration_reaches_0_125_mm_rms() {
    let dir = real_data("sphere-r40-15poses");
    let (profiles, poses) = load(&dir);
    let problem = SphereProblem {
        profiles: profiles.clone(),
        base_from_flange: poses.clone(),
        radius_mm: Some(40.0),
        center_side: CenterSide::NegativeY,
    };
    let cal = calibrate_sphere(&problem, &SphereOptions::default()).unwrap();
    eprintln!("{}", serde_json::to_string_pretty(&cal).unwrap());
    // The RMS of our mount, recomputed here with this file's own mapping and sphere fit.
    let points = map_independently(&profiles, &poses, &cal.mount.flange_from_sensor);
    let rms = independent_sphere_rms(&points, 40.0);
    eprintln!("independent RMS {rms:.5} mm, library {:.5} mm", cal.mount.rms_mm);
    assert!((rms - cal.mount.rms_mm).abs() < 1e-6, "{rms} vs {}", cal.mount.rms_mm);
    // Target (the published tool reaches 0.202 mm) and the pinned figure: measured 0.12156 mm
    // (real data, a deterministic solver: no seed spread; the pin allows solver-tolerance drift).
    assert!(rms <= 0.125, "rms {rms:.4} mm");
    assert!((rms - 0.12156).abs() < 0.0005, "rms {rms:.5} mm moved from the measured 0.12156 mm");
    assert_eq!(points.len(), profiles.iter().map(Profile::valid_count).sum::<usize>());
    assert_eq!(cal.mount.points, points.len());
    // Per profile the sensor is far better than the joint fit: the robot pose error dominates.
    assert!(cal.mount.per_pose.iter().all(|p| p.circle_rms_mm < 0.03), "{:?}", cal.mount.per_pose);
    assert!(cal.mount.notes[0].contains("robot's pose error"), "{:?}", cal.mount.notes);
    // Jacobian σ is optimistic, the jackknife over poses is not (measured: σ(tx) 0.0118 mm vs
    // 0.624 mm; leave-one-out up to 0.947 mm / 0.431°); the reported σ is the larger one.
    let tx = &cal.mount.uncertainty.parameters[0];
    let jk = tx.jackknife_sigma.unwrap();
    assert!(tx.jacobian_sigma < 0.05 && jk > 5.0 * tx.jacobian_sigma && tx.sigma == jk, "{tx:?}");
    let loo = cal.mount.uncertainty.leave_one_out.as_ref().unwrap();
    assert!((loo.max_translation_mm - 0.947).abs() < 0.005 && (loo.max_rotation_deg - 0.431).abs() < 0.005, "{loo:?}");
    assert!(!cal.mount.observability.degenerate, "{:?}", cal.mount.observability);
    assert!(cal.mount.verdict.plausible, "{:?}", cal.mount.verdict);
    // Against the published tool's mount (which scores 0.202 mm on the same data): the data
    // determine the mount to the jackknife σ (|σ_t| = 1.38 mm, σ_r up to 0.61°); measured
    // 1.71 mm and 2.43° apart, so the bounds are 2.5 mm and 3°: on the same side of the
    // sphere and within the data's own uncertainty (a wrong side is ~2 × 40 mm away).
    let mount = cal.mount.flange_from_sensor;
    let d = (mount.translation.vector - published_mount().translation.vector).norm();
    let angle = (mount.rotation.inverse() * published_mount().rotation).angle().to_degrees();
    eprintln!("published mount is {d:.3} mm and {angle:.3}° away");
    assert!(d < 2.5 && angle < 3.0, "mount differs from the published one by {d} mm, {angle}°");
    let svg = residual_svg(&cal.mount.per_pose);
    assert_eq!(svg.matches("<rect").count(), 45);
}

#[test]
fn real_sphere_with_unknown_radius_finds_the_40_mm_ball() {
    let dir = real_data("sphere-r40-15poses");
    let (profiles, poses) = load(&dir);
    let problem = SphereProblem { profiles, base_from_flange: poses, radius_mm: None, center_side: CenterSide::NegativeY };
    let options = SphereOptions { jackknife: false, ..SphereOptions::default() };
    let cal = calibrate_sphere(&problem, &options).unwrap();
    eprintln!("estimated radius {:.4} mm, rms {:.4} mm", cal.radius_mm, cal.mount.rms_mm);
    assert!(cal.radius_estimated);
    assert!((cal.radius_mm - 40.0).abs() < 0.5, "radius {} mm", cal.radius_mm);
    // A free radius fits at least as well as R held at 40 (0.1216 mm with the same options).
    assert!(cal.mount.rms_mm <= 0.122, "rms {} mm", cal.mount.rms_mm);
}
