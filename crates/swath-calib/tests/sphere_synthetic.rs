//! Sphere calibration on synthetic captures built from independent geometry: exact circle
//! arcs where the laser plane of a known mount cuts a known sphere.

#![allow(clippy::unwrap_used)] // a test reports failure by panicking

use nalgebra::{Rotation3, UnitQuaternion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_calib::{calibrate_sphere, CenterSide, Error, SphereOptions, SphereProblem};
use swath_cloud::Profile;
use swath_geom::{Iso3, Vector3};

const RADIUS: f64 = 40.0;

fn true_mount() -> Iso3 {
    Iso3::from_parts(Vector3::new(12.5, -30.25, 140.75).into(), UnitQuaternion::from_euler_angles(0.1, -0.2, 2.5))
}

fn center_in_base() -> Vector3 {
    Vector3::new(-500.0, 1200.0, 100.0)
}

/// One capture: the sphere centre sits at `c_s = (a, −b, d)` in the sensor frame, so the
/// laser plane y = 0 cuts it in the circle of centre (a, d), radius sqrt(R² − b²); the arc
/// facing the sensor (θ ∈ [−1, 1] rad from −Z) is sampled. The robot pose follows from
/// `base_from_sensor = base_from_flange · flange_from_sensor`.
fn capture(rng: &mut ChaCha8Rng, n: usize) -> (Profile, Iso3) {
    let c_s = Vector3::new(rng.random_range(-5.0..5.0), -rng.random_range(5.0..30.0), rng.random_range(-5.0..5.0));
    let axis = Vector3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
    let rotation = UnitQuaternion::from_scaled_axis(axis.normalize() * rng.random_range(0.0..0.7))
        * UnitQuaternion::from_rotation_matrix(&Rotation3::from_euler_angles(std::f64::consts::PI, 0.0, 0.0));
    let base_from_sensor = Iso3::from_parts((center_in_base() - rotation * c_s).into(), rotation);
    let r = (RADIUS * RADIUS - c_s.y * c_s.y).sqrt();
    let (x, z): (Vec<f32>, Vec<f32>) = (0..n)
        .map(|i| {
            let t = -1.0 + 2.0 * i as f64 / (n - 1) as f64;
            ((c_s.x + r * t.sin()) as f32, (c_s.z - r * t.cos()) as f32)
        })
        .unzip();
    (Profile::new(0, 0, x, z).unwrap(), base_from_sensor * true_mount().inverse())
}

fn problem(seed: u64, poses: usize, radius_mm: Option<f64>) -> SphereProblem {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (profiles, base_from_flange) = (0..poses).map(|_| capture(&mut rng, 300)).unzip();
    SphereProblem { profiles, base_from_flange, radius_mm, center_side: CenterSide::NegativeY }
}

fn fast() -> SphereOptions {
    SphereOptions { jackknife: false, ..SphereOptions::default() }
}

fn mount_error(a: &Iso3) -> (f64, f64) {
    let b = true_mount();
    ((a.translation.vector - b.translation.vector).norm(), (a.rotation * b.rotation.inverse()).angle())
}

#[test]
fn exact_arcs_recover_the_mount_within_a_micrometre_fraction() {
    let cal = calibrate_sphere(&problem(1, 10, Some(RADIUS)), &fast()).unwrap();
    let (dt, dr) = mount_error(&cal.mount.flange_from_sensor);
    // Samples are stored as f32 (≈ 2e-6 mm steps at 40 mm), hence not 1e-12.
    eprintln!("exact: {dt:e} mm {dr:e} rad rms {:e}", cal.mount.rms_mm);
    assert!(dt < 1e-6, "translation error {dt:e} mm"); // mm
    assert!(dr < 1e-8, "rotation error {dr:e} rad"); // rad
    assert!((Vector3::from(cal.sphere_center_in_base) - center_in_base()).norm() < 1e-6);
    assert!(cal.mount.rms_mm < 1e-5, "{}", cal.mount.rms_mm);
    assert!(!cal.mount.observability.degenerate);
}

#[test]
fn unknown_radius_is_estimated_with_the_mount() {
    let cal = calibrate_sphere(&problem(2, 8, None), &fast()).unwrap();
    assert!(cal.radius_estimated);
    assert!((cal.radius_mm - RADIUS).abs() < 1e-6, "{}", cal.radius_mm);
    let (dt, dr) = mount_error(&cal.mount.flange_from_sensor);
    assert!(dt < 1e-5 && dr < 1e-7, "{dt:e} mm {dr:e} rad");
}

#[test]
fn a_pose_with_a_robot_error_is_flagged_by_index() {
    let mut p = problem(3, 12, Some(RADIUS));
    // Pose 7 is reported 1.5 mm off where the robot really was.
    p.base_from_flange[7] = Iso3::translation(1.5, 0.0, 0.0) * p.base_from_flange[7];
    let cal = calibrate_sphere(&p, &fast()).unwrap();
    assert_eq!(cal.mount.outlier_poses, vec![7], "{:?}", cal.mount.per_pose);
    // Notes count poses from 1, as the profile files are numbered: index 7 is pose 8.
    assert!(cal.mount.notes.iter().any(|n| n.contains(": 8 (")), "{:?}", cal.mount.notes);
}

#[test]
fn pure_translations_leave_the_mount_offset_unobservable() {
    // Same orientation for every pose: the mount translation and the sphere position trade off.
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let (first, pose0) = capture(&mut rng, 200);
    let mut profiles = vec![first];
    let mut poses = vec![pose0];
    for k in 1..6 {
        // Move the flange by a pure translation; the sensor sees the sphere shifted by −shift.
        let shift = Vector3::new(3.0 * k as f64, -2.0 * k as f64, 1.5 * (k % 3) as f64);
        let pose = Iso3::translation(shift.x, shift.y, shift.z) * pose0;
        let c_s = (pose * true_mount()).inverse_transform_point(&center_in_base().into()).coords;
        let r = (RADIUS * RADIUS - c_s.y * c_s.y).sqrt();
        let (x, z) = (0..200)
            .map(|i| {
                let t = -1.0 + 2.0 * i as f64 / 199.0;
                ((c_s.x + r * t.sin()) as f32, (c_s.z - r * t.cos()) as f32)
            })
            .unzip();
        profiles.push(Profile::new(0, 0, x, z).unwrap());
        poses.push(pose);
    }
    let p = SphereProblem { profiles, base_from_flange: poses, radius_mm: Some(RADIUS), center_side: CenterSide::NegativeY };
    let cal = calibrate_sphere(&p, &fast()).unwrap();
    assert!(cal.mount.observability.degenerate);
    let names: Vec<&str> = cal.mount.observability.unobservable.iter().map(|d| d.name.as_str()).collect();
    assert_eq!(names.iter().filter(|n| n.starts_with("translation")).count(), 3, "{names:?}");
    assert!(cal.mount.notes.iter().any(|n| n.starts_with("DEGENERATE")), "{:?}", cal.mount.notes);
}

#[test]
fn bad_inputs_are_clear_errors() {
    let good = problem(5, 4, Some(RADIUS));
    let opts = fast();
    let mut p = good.clone();
    p.profiles.truncate(2);
    p.base_from_flange.truncate(2);
    assert_eq!(calibrate_sphere(&p, &opts).unwrap_err(), Error::TooFewPoses { method: "sphere", needed: 3, got: 2 });
    let mut p = good.clone();
    p.base_from_flange.pop();
    assert_eq!(calibrate_sphere(&p, &opts).unwrap_err(), Error::CountMismatch { profiles: 4, poses: 3 });
    let mut p = good.clone();
    p.profiles[2].x_mm.iter_mut().for_each(|v| *v = f32::NAN);
    let e = calibrate_sphere(&p, &opts).unwrap_err();
    assert_eq!(e, Error::TooFewSamples { index: 2, valid: 0, needed: 3 });
    // Index 2 is the third profile: messages count from 1, as the files are numbered.
    assert!(e.to_string().contains("profile 3 has 0 valid samples"), "{e}");
    let mut p = good.clone();
    p.base_from_flange[1].translation.vector.y = f64::NAN;
    assert_eq!(calibrate_sphere(&p, &opts).unwrap_err(), Error::NonFinitePose { index: 1 });
    let mut p = good;
    p.radius_mm = Some(-3.0);
    assert_eq!(calibrate_sphere(&p, &opts).unwrap_err(), Error::BadRadius { radius_mm: -3.0 });
}

#[test]
fn result_serialises_with_rows_and_notes() {
    let cal = calibrate_sphere(&problem(6, 5, Some(RADIUS)), &SphereOptions::default()).unwrap();
    let json: serde_json::Value = serde_json::to_value(&cal).unwrap();
    let rows = json["flange_from_sensor"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    assert_eq!(rows[3], serde_json::json!([0.0, 0.0, 0.0, 1.0]));
    let expected = true_mount().to_homogeneous();
    assert!((rows[0][3].as_f64().unwrap() - expected[(0, 3)]).abs() < 1e-5);
    assert!(json["rms_mm"].is_number() && json["per_pose"].as_array().unwrap().len() == 5);
    assert!(json["notes"].as_array().unwrap().len() >= 2);
    assert_eq!(json["uncertainty"]["parameters"][3]["unit"], "deg");
}

#[test]
fn centre_on_the_positive_y_side_is_supported() {
    // Turning the sensor frame by π about its Z maps (x, y, z) → (−x, −y, z): the same capture
    // seen by a sensor whose sphere centre lies at +Y, mounted at flange_from_sensor · Rz(π).
    let mut p = problem(7, 8, Some(RADIUS));
    for profile in &mut p.profiles {
        profile.x_mm.iter_mut().for_each(|x| *x = -*x);
    }
    p.center_side = CenterSide::PositiveY;
    let cal = calibrate_sphere(&p, &fast()).unwrap();
    let expected = true_mount() * Iso3::rotation(Vector3::new(0.0, 0.0, std::f64::consts::PI));
    let dt = (cal.mount.flange_from_sensor.translation.vector - expected.translation.vector).norm();
    let dr = (cal.mount.flange_from_sensor.rotation * expected.rotation.inverse()).angle();
    assert!(dt < 1e-5 && dr < 1e-7, "{dt:e} mm {dr:e} rad");
}

#[test]
fn with_robot_pose_error_the_jackknife_covers_the_truth_and_the_jacobian_does_not_claim_to() {
    use rand_distr::{Distribution, Normal};
    let mut p = problem(8, 14, Some(RADIUS));
    let mut rng = ChaCha8Rng::seed_from_u64(80);
    let pose_noise = Normal::new(0.0, 0.15).unwrap(); // mm per axis
    let point_noise = Normal::new(0.0, 0.01).unwrap(); // mm
    for pose in &mut p.base_from_flange {
        let shift = Vector3::from_fn(|_, _| pose_noise.sample(&mut rng));
        *pose = Iso3::translation(shift.x, shift.y, shift.z) * *pose;
    }
    for profile in &mut p.profiles {
        profile.z_mm.iter_mut().for_each(|z| *z += point_noise.sample(&mut rng) as f32);
    }
    let cal = calibrate_sphere(&p, &SphereOptions::default()).unwrap();
    let truth = true_mount().translation.vector;
    let mut worst_in_jacobian_sigmas = 0.0f64;
    for k in 0..3 {
        let sigma = &cal.mount.uncertainty.parameters[k];
        let jk = sigma.jackknife_sigma.unwrap();
        let error = (cal.mount.flange_from_sensor.translation.vector[k] - truth[k]).abs();
        eprintln!("{}: error {error:.4} mm, jackknife σ {jk:.4} mm, Jacobian σ {:.4} mm", sigma.name, sigma.jacobian_sigma);
        assert!(error < 4.0 * jk, "{}: error {error} mm, jackknife σ {jk} mm", sigma.name);
        assert!(jk > 3.0 * sigma.jacobian_sigma, "{sigma:?}");
        worst_in_jacobian_sigmas = worst_in_jacobian_sigmas.max(error / sigma.jacobian_sigma);
    }
    // Points are not independent when the error is per pose: the Jacobian σ is overconfident.
    assert!(worst_in_jacobian_sigmas > 3.0, "{worst_in_jacobian_sigmas}");
    // The sensor noise is read from the circle fits, the rest is attributed to the robot.
    let budget = &cal.mount.uncertainty.budget;
    assert!((budget.sensor_mm - 0.01).abs() < 0.003, "{budget:?}");
    assert!(budget.manipulator_mm > 3.0 * budget.sensor_mm, "{budget:?}");
}

#[test]
fn nan_samples_are_skipped_not_fatal_and_not_counted() {
    let mut p = problem(9, 6, Some(RADIUS));
    for profile in &mut p.profiles {
        for k in (0..profile.len()).step_by(7) {
            profile.x_mm[k] = f32::NAN;
            profile.z_mm[k] = f32::NAN;
        }
    }
    let valid: usize = p.profiles.iter().map(Profile::valid_count).sum();
    assert_eq!(valid, 6 * (300 - 43));
    let cal = calibrate_sphere(&p, &fast()).unwrap();
    assert_eq!(cal.mount.points, valid);
    assert!(cal.mount.per_pose.iter().all(|row| row.points == 300 - 43));
    let (dt, dr) = mount_error(&cal.mount.flange_from_sensor);
    assert!(dt < 1e-5 && dr < 1e-7, "{dt:e} mm {dr:e} rad");
}
