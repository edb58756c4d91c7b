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
    let Some(dir) = real_data("sphere-r40-15poses") else {
        return;
    };
    let (profiles, poses) = load(&dir);
    let metric = sphere_metric(&profiles, &poses, &published_mount(), 40.0).unwrap();
    eprintln!("published mount: {metric:?}");
    assert!((metric.rms_mm - 0.202).abs() < 0.003, "README says 0.202 mm, got {:.4}", metric.rms_mm);
}

#[test]
fn real_sphere_calibration_reaches_0_125_mm_rms() {
    let Some(dir) = real_data("sphere-r40-15poses") else {
        return;
    };
    let (profiles, poses) = load(&dir);
    let problem = SphereProblem {
        profiles: profiles.clone(),
        base_from_flange: poses.clone(),
        radius_mm: Some(40.0),
        center_side: CenterSide::NegativeY,
    };
    let cal = calibrate_sphere(&problem, &SphereOptions::default()).unwrap();
    eprintln!("{}", serde_json::to_string_pretty(&cal).unwrap());
    assert!(cal.mount.rms_mm <= 0.125, "rms {:.4} mm", cal.mount.rms_mm);
    // rms_mm is exactly the published metric applied to our mount.
    let metric = sphere_metric(&profiles, &poses, &cal.mount.flange_from_sensor, 40.0).unwrap();
    assert!((metric.rms_mm - cal.mount.rms_mm).abs() < 1e-6, "{} vs {}", metric.rms_mm, cal.mount.rms_mm);
    assert_eq!(cal.mount.points, profiles.iter().map(Profile::valid_count).sum::<usize>());
    // Per profile the sensor is far better than the joint fit: the robot pose error dominates.
    assert!(cal.mount.per_pose.iter().all(|p| p.circle_rms_mm < 0.03), "{:?}", cal.mount.per_pose);
    assert!(cal.mount.notes[0].contains("robot's pose error"), "{:?}", cal.mount.notes);
    // Jacobian σ is optimistic, the jackknife over poses is not (README: up to 0.7 mm / 0.4°).
    let tx = &cal.mount.uncertainty.parameters[0];
    let jk = tx.jackknife_sigma.unwrap();
    assert!(tx.jacobian_sigma < 0.05 && jk > 5.0 * tx.jacobian_sigma, "{tx:?}");
    let loo = cal.mount.uncertainty.leave_one_out.as_ref().unwrap();
    assert!(loo.max_translation_mm > 0.1 && loo.max_translation_mm < 3.0, "{loo:?}");
    assert!(!cal.mount.observability.degenerate, "{:?}", cal.mount.observability);
    // Same side of the sphere as the published solution: mounts agree to a few mm.
    let d = (cal.mount.flange_from_sensor.translation.vector - published_mount().translation.vector).norm();
    assert!(d < 5.0, "mount differs from the published one by {d} mm");
    let svg = residual_svg(&cal.mount.per_pose);
    assert_eq!(svg.matches("<rect").count(), 45);
}

#[test]
fn real_sphere_with_unknown_radius_finds_the_40_mm_ball() {
    let Some(dir) = real_data("sphere-r40-15poses") else {
        return;
    };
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
