//! Plane calibration on synthetic captures built from independent geometry: where the laser
//! plane of a known mount meets a known plate.

#![allow(clippy::unwrap_used)] // a test reports failure by panicking

use nalgebra::{Rotation3, UnitQuaternion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_calib::{calibrate_plane, Error, PlaneOptions, PlaneProblem};
use swath_cloud::Profile;
use swath_geom::{Iso3, Vector3};

fn true_mount() -> Iso3 {
    Iso3::from_parts(Vector3::new(12.5, -30.25, 140.75).into(), UnitQuaternion::from_euler_angles(0.1, -0.2, 2.5))
}

/// The plate: unit normal and offset, points p with n·p = d (mm).
fn plate() -> (Vector3, f64) {
    (Vector3::new(0.1, -0.2, 1.0).normalize(), 30.0)
}

/// Samples of the laser line on the plate for a sensor at `base_from_sensor`: for each x, the
/// z solving n·(R (x, 0, z) + t) = d.
fn profile_on_plate(base_from_sensor: &Iso3) -> Profile {
    let (n, d) = plate();
    let r = base_from_sensor.rotation.to_rotation_matrix();
    let (ex, ez) = (r * Vector3::x(), r * Vector3::z());
    let t = base_from_sensor.translation.vector;
    let (x, z) = (0..120)
        .map(|i| {
            let x = -30.0 + 60.0 * i as f64 / 119.0;
            let z = (d - n.dot(&t) - x * n.dot(&ex)) / n.dot(&ez);
            (x as f32, z as f32)
        })
        .unzip();
    Profile::new(0, 0, x, z).unwrap()
}

/// A sensor looking down at the plate from `height` mm, tilted by `tilt` (rotation vector, rad).
fn sensor_pose(tilt: Vector3, lateral: (f64, f64), height: f64) -> Iso3 {
    let (n, d) = plate();
    let down = UnitQuaternion::from_rotation_matrix(&Rotation3::from_euler_angles(std::f64::consts::PI, 0.0, 0.0));
    let rotation = UnitQuaternion::from_scaled_axis(tilt) * down;
    let position = n * (d + height) + Vector3::new(lateral.0, lateral.1, 0.0);
    Iso3::from_parts(position.into(), rotation)
}

fn problem_from(sensors: &[Iso3], nominal: Iso3) -> PlaneProblem {
    PlaneProblem {
        profiles: sensors.iter().map(profile_on_plate).collect(),
        base_from_flange: sensors.iter().map(|s| s * true_mount().inverse()).collect(),
        nominal_flange_from_sensor: nominal,
    }
}

fn perturbed_nominal() -> Iso3 {
    let turn = UnitQuaternion::from_scaled_axis(Vector3::new(0.02, -0.015, 0.03));
    Iso3::from_parts((true_mount().translation.vector + Vector3::new(2.0, -1.5, 3.0)).into(), turn * true_mount().rotation)
}

fn fast() -> PlaneOptions {
    PlaneOptions { jackknife: false, ..PlaneOptions::default() }
}

#[test]
fn tilted_poses_recover_the_mount_from_a_rough_start() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let sensors: Vec<Iso3> = (0..12)
        .map(|_| {
            let axis = Vector3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)).normalize();
            sensor_pose(
                axis * rng.random_range(0.2..0.45),
                (rng.random_range(-50.0..50.0), rng.random_range(-50.0..50.0)),
                rng.random_range(20.0..40.0),
            )
        })
        .collect();
    let cal = calibrate_plane(&problem_from(&sensors, perturbed_nominal()), &fast()).unwrap();
    assert!(!cal.mount.observability.degenerate, "{:?}", cal.mount.observability);
    let dt = (cal.mount.flange_from_sensor.translation.vector - true_mount().translation.vector).norm();
    let dr = (cal.mount.flange_from_sensor.rotation * true_mount().rotation.inverse()).angle();
    assert!(dt < 1e-5, "translation error {dt:e} mm"); // mm (samples are f32)
    assert!(dr < 1e-7, "rotation error {dr:e} rad");
    let (n, d) = plate();
    let got = Vector3::from(cal.plane_normal_in_base);
    let sign = got.dot(&n).signum();
    assert!((got * sign - n).norm() < 1e-7 && (cal.plane_offset_mm * sign - d).abs() < 1e-5);
    assert!(cal.mount.rms_mm < 1e-5);
}

#[test]
fn pure_translations_are_degenerate_and_the_directions_are_named() {
    let tilt = Vector3::new(0.1, 0.15, 0.05);
    // Positions spread in all three directions (collinear ones would hide the plate normal too).
    let lateral = [(0.0, 0.0), (40.0, 5.0), (-30.0, 25.0), (15.0, -35.0), (-20.0, -15.0), (35.0, 30.0), (5.0, 40.0), (-40.0, -5.0)];
    let heights = [20.0, 35.0, 25.0, 40.0, 22.0, 30.0, 28.0, 38.0];
    let sensors: Vec<Iso3> = lateral.iter().zip(heights).map(|(&l, h)| sensor_pose(tilt, l, h)).collect();
    let cal = calibrate_plane(&problem_from(&sensors, perturbed_nominal()), &fast()).unwrap();
    let o = &cal.mount.observability;
    assert!(o.degenerate);
    let mut names: Vec<&str> = o.unobservable.iter().map(|d| d.name.as_str()).collect();
    names.sort();
    assert_eq!(
        names,
        vec![
            "rotation about the plate normal",
            "translation along the plate (across the laser line)",
            "translation along the plate (along the laser line)",
            "translation along the plate normal",
        ],
        "{o:?}"
    );
    assert!(o.unexplained.is_empty(), "{o:?}");
    // Two of six directions remain observable: the two tilts of the laser plane against the plate.
    assert_eq!(o.relative_singular_values.iter().filter(|s| **s >= o.threshold).count(), 2, "{o:?}");
    assert!(o.unobservable.iter().all(|d| d.hint.contains("15°")));
    assert!(cal.mount.notes.iter().filter(|n| n.starts_with("DEGENERATE")).count() == 4, "{:?}", cal.mount.notes);
}

#[test]
fn tilts_about_one_axis_leave_the_translation_along_it_unobservable() {
    // All tilts about the base X axis: the plate normal seen from the flange stays in one plane,
    // so a mount shift along the tilt axis (seen from the flange) never changes a residual.
    // Here the tilt axis is the laser line (sensor X looks along base X).
    let sensors: Vec<Iso3> = (0..8)
        .map(|k| sensor_pose(Vector3::new(-0.35 + 0.1 * k as f64, 0.0, 0.0), (5.0 * k as f64, 3.0 * k as f64), 25.0 + k as f64))
        .collect();
    let cal = calibrate_plane(&problem_from(&sensors, perturbed_nominal()), &fast()).unwrap();
    assert!(cal.mount.observability.degenerate, "{:?}", cal.mount.observability);
    assert!(
        cal.mount.observability.unobservable.iter().any(|d| d.name == "translation along the plate (along the laser line)"),
        "{:?}",
        cal.mount.observability
    );
}

#[test]
fn plane_input_errors() {
    let sensors: Vec<Iso3> = (0..4).map(|k| sensor_pose(Vector3::new(0.1 * k as f64, 0.0, 0.0), (0.0, 0.0), 30.0)).collect();
    let mut p = problem_from(&sensors, perturbed_nominal());
    p.nominal_flange_from_sensor.translation.vector.x = f64::INFINITY;
    assert_eq!(calibrate_plane(&p, &fast()).unwrap_err(), Error::BadNominalMount);
    let mut p = problem_from(&sensors[..2], perturbed_nominal());
    assert_eq!(calibrate_plane(&p, &fast()).unwrap_err(), Error::TooFewPoses { method: "plane", needed: 3, got: 2 });
    p.profiles.push(p.profiles[0].clone());
    assert_eq!(calibrate_plane(&p, &fast()).unwrap_err(), Error::CountMismatch { profiles: 3, poses: 2 });
}

#[test]
fn plane_result_serialises_with_jackknife() {
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let sensors: Vec<Iso3> = (0..6)
        .map(|_| {
            let axis = Vector3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), 0.2).normalize();
            sensor_pose(axis * 0.35, (rng.random_range(-20.0..20.0), 0.0), 30.0)
        })
        .collect();
    let cal = calibrate_plane(&problem_from(&sensors, perturbed_nominal()), &PlaneOptions::default()).unwrap();
    let json = serde_json::to_value(&cal).unwrap();
    assert_eq!(json["flange_from_sensor"].as_array().unwrap().len(), 4);
    let loo = cal.mount.uncertainty.leave_one_out.as_ref().unwrap();
    assert_eq!(loo.shifts.len(), 6);
    // Exact data: every leave-one-out fit lands on the same mount.
    assert!(loo.max_translation_mm < 1e-4, "{loo:?}");
}
