//! Normals against independent geometry: a tilted plane, a sphere, a cylinder (angle error to
//! the exact normal), the eigenvalues of a uniform disc, and orientation on a two-sided merged
//! cloud (each point toward its own sensor).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_cloud::PointCloud;
use swath_filter::{estimate_normals, Error, Neighbourhood, NormalOptions, Orientation};

fn angle_deg(a: [f32; 3], b: [f64; 3]) -> f64 {
    let dot: f64 = (0..3).map(|k| f64::from(a[k]) * b[k]).sum();
    let nb = b.iter().map(|v| v * v).sum::<f64>().sqrt();
    (dot / nb).clamp(-1.0, 1.0).acos().to_degrees()
}

/// Largest and mean angle between the estimated normals and `truth(p)`, over all points.
fn angle_errors(cloud: &PointCloud, options: &NormalOptions, truth: impl Fn([f32; 3]) -> [f64; 3]) -> (f64, f64) {
    let f = estimate_normals(cloud, options).expect("normals");
    assert_eq!(f.undetermined, 0);
    let errors: Vec<f64> = cloud.positions.iter().zip(&f.normals).map(|(p, n)| angle_deg(*n, truth(*p))).collect();
    let (max, mean) = (errors.iter().copied().fold(0.0, f64::max), errors.iter().sum::<f64>() / errors.len() as f64);
    eprintln!("angle error: max {max:.4}°, mean {mean:.4}°");
    (max, mean)
}

fn hybrid() -> NormalOptions {
    NormalOptions { neighbourhood: Neighbourhood::Hybrid { radius_mm: 1.5, max_nn: 30 }, orientation: Orientation::Sensor }
}

#[test]
fn tilted_plane_normals_are_exact_and_face_the_sensor() {
    // Plane through (5, 5, 5) with unit normal n = (1, 2, 2) / 3; random points on it.
    let n = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0];
    let (u, v) = ([2.0 / 3.0, 1.0 / 3.0, -2.0 / 3.0], [2.0 / 3.0, -2.0 / 3.0, 1.0 / 3.0]);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let positions: Vec<[f32; 3]> = (0..20_000)
        .map(|_| {
            let (a, b): (f64, f64) = (rng.random_range(-10.0..10.0), rng.random_range(-10.0..10.0));
            [0, 1, 2].map(|k| (5.0 + a * u[k] + b * v[k]) as f32)
        })
        .collect();
    // The sensor stands 300 mm along -n: every normal must be -n.
    let sensors = positions.iter().map(|p| [0, 1, 2].map(|k| p[k] - (300.0 * n[k]) as f32)).collect();
    let cloud = PointCloud { sensor_position: Some(sensors), ..PointCloud::from_positions(positions) };
    let (max, mean) = angle_errors(&cloud, &hybrid(), |_| n.map(|x| -x));
    // Measured: max 0.016°, mean 0.004° (f32 positions).
    assert!(max < 0.03 && mean < 0.008, "plane: max {max:.4}°, mean {mean:.4}°");
}

#[test]
fn sphere_and_cylinder_normals_are_radial() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let r = 20.0_f64;
    // Sphere of radius 20 mm at the origin, uniform on the surface; sensor at the centre
    // (normals point inward, toward it).
    let sphere: Vec<[f32; 3]> = (0..60_000)
        .map(|_| {
            let z: f64 = rng.random_range(-1.0..1.0);
            let phi: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            let s = (1.0 - z * z).sqrt();
            [r * s * phi.cos(), r * s * phi.sin(), r * z].map(|v| v as f32)
        })
        .collect();
    let cloud = PointCloud { sensor_position: Some(vec![[0.0; 3]; sphere.len()]), ..PointCloud::from_positions(sphere) };
    let (max, mean) = angle_errors(&cloud, &hybrid(), |p| p.map(|v| -f64::from(v)));
    // Measured: max 0.93°, mean 0.19° (random sampling, ~30 neighbours on a 20 mm sphere).
    assert!(max < 1.1 && mean < 0.22, "sphere: max {max:.3}°, mean {mean:.3}°");

    // Cylinder of radius 20 mm about z, 40 mm long; sensors outside (normals outward).
    let cylinder: Vec<[f32; 3]> = (0..40_000)
        .map(|_| {
            let phi: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            [r * phi.cos(), r * phi.sin(), rng.random_range(-20.0..20.0)].map(|v| v as f32)
        })
        .collect();
    let sensors = cylinder.iter().map(|p| [p[0] * 20.0, p[1] * 20.0, p[2]]).collect();
    let cloud = PointCloud { sensor_position: Some(sensors), ..PointCloud::from_positions(cylinder) };
    let nearest = NormalOptions { neighbourhood: Neighbourhood::Nearest { k: 20 }, orientation: Orientation::Sensor };
    let (max, mean) = angle_errors(&cloud, &nearest, |p| [f64::from(p[0]), f64::from(p[1]), 0.0]);
    // Measured: max 1.27° (at the open ends), mean 0.24°.
    assert!(max < 1.5 && mean < 0.27, "cylinder: max {max:.3}°, mean {mean:.3}°");
}

#[test]
fn eigenvalues_of_a_dense_disc_neighbourhood_match_the_uniform_disc() {
    // A 0.05 mm grid in z = 0; with radius 1.01 mm and room for every neighbour, the covariance is
    // that of the grid offsets within the radius (enumerated here), close to a uniform disc's
    // diag(r²/4, r²/4, 0).
    let positions: Vec<[f32; 3]> = (0..81).flat_map(|i| (0..81).map(move |j| [i as f32 * 0.05, j as f32 * 0.05, 0.0])).collect();
    let centre = 40 * 81 + 40;
    let offsets: Vec<f64> = (-20..=20_i32)
        .flat_map(|i| (-20..=20_i32).map(move |j| (i, j)))
        .filter(|(i, j)| i * i + j * j <= 408) // radius 1.01 mm: no grid point on the circle
        .map(|(i, _)| f64::from(i) * 0.05)
        .collect();
    let expected = offsets.iter().map(|x| x * x).sum::<f64>() / offsets.len() as f64;
    assert!((expected - 1.01_f64.powi(2) / 4.0).abs() < 0.01, "{expected}");
    let cloud = PointCloud::from_positions(positions);
    let options = NormalOptions {
        neighbourhood: Neighbourhood::Hybrid { radius_mm: 1.01, max_nn: 10_000 },
        orientation: Orientation::Viewpoint([0.0, 0.0, 100.0]),
    };
    let f = estimate_normals(&cloud, &options).expect("normals");
    let e = f.eigenvalues[centre];
    assert!(e[0].abs() < 1e-9, "{e:?}");
    assert!((f64::from(e[1]) - expected).abs() < 1e-5 && (f64::from(e[2]) - expected).abs() < 1e-5, "{e:?} vs {expected}");
    assert!(f.surface_variation[centre].abs() < 1e-9);
    assert_eq!(f.normals[centre], [0.0, 0.0, 1.0]);
}

#[test]
fn two_sided_merged_cloud_points_every_normal_to_its_own_sensor() {
    // A 3 mm plate: top z = 0 seen from z = +300 (scan 0), bottom z = -3 from z = -300 (scan 1),
    // merged into one cloud. Every normal must face its own sensor; one camera location fails.
    let mut positions = Vec::new();
    let mut sensors = Vec::new();
    for i in 0..120 {
        for j in 0..120 {
            let (x, y) = (i as f32 * 0.1, j as f32 * 0.1);
            positions.push([x, y, 0.0]);
            sensors.push([x, 5.0, 300.0]);
            positions.push([x + 0.05, y + 0.05, -3.0]);
            sensors.push([x, 5.0, -300.0]);
        }
    }
    let cloud = PointCloud { sensor_position: Some(sensors), ..PointCloud::from_positions(positions) };
    let f = estimate_normals(&cloud, &hybrid()).expect("normals");
    let wrong =
        |normals: &[[f32; 3]]| normals.iter().enumerate().filter(|(i, n)| if i % 2 == 0 { n[2] < 0.999 } else { n[2] > -0.999 }).count();
    assert_eq!(wrong(&f.normals), 0);
    let camera = NormalOptions { orientation: Orientation::Viewpoint([6.0, 6.0, 300.0]), ..hybrid() };
    let one_camera = estimate_normals(&cloud, &camera).expect("normals");
    assert_eq!(wrong(&one_camera.normals), cloud.len() / 2, "one camera location turns the bottom side");
}

#[test]
fn bad_input_is_refused_clearly() {
    let plane: Vec<[f32; 3]> = (0..100).map(|i| [(i % 10) as f32, (i / 10) as f32, 0.0]).collect();
    let cloud = PointCloud::from_positions(plane.clone());
    let err = estimate_normals(&cloud, &hybrid()).expect_err("no sensor positions");
    assert!(matches!(err, Error::MissingAttribute { .. }) && err.to_string().contains("sensor"), "{err}");
    let fallback = NormalOptions { orientation: Orientation::SensorOr([0.0, 0.0, 10.0]), ..hybrid() };
    let f = estimate_normals(&cloud, &fallback).expect("fallback viewpoint");
    assert!(f.normals.iter().all(|n| n[2] > 0.999));
    for hood in [
        Neighbourhood::Nearest { k: 2 },
        Neighbourhood::Hybrid { radius_mm: 0.0, max_nn: 30 },
        Neighbourhood::Hybrid { radius_mm: -1.0, max_nn: 30 },
        Neighbourhood::Hybrid { radius_mm: f64::NAN, max_nn: 30 },
        Neighbourhood::Hybrid { radius_mm: 1.0, max_nn: 2 },
    ] {
        let err = estimate_normals(&cloud, &NormalOptions { neighbourhood: hood, ..fallback }).expect_err("bad neighbourhood");
        assert!(matches!(err, Error::InvalidParameter { .. }), "{err}");
    }
    let err = estimate_normals(&PointCloud::default(), &fallback).expect_err("empty");
    assert!(matches!(err, Error::EmptyCloud { .. }), "{err}");
    let bad_view = NormalOptions { orientation: Orientation::Viewpoint([f64::NAN, 0.0, 0.0]), ..hybrid() };
    assert!(matches!(estimate_normals(&cloud, &bad_view), Err(Error::InvalidParameter { .. })));
    // NaN points are skipped: NaN features, counted, the others unaffected.
    let mut with_nan = plane;
    with_nan[5] = [f32::NAN; 3];
    let f = estimate_normals(&PointCloud::from_positions(with_nan.clone()), &fallback).expect("NaN skipped");
    assert_eq!(f.undetermined, 1);
    assert!(f.normals[5][0].is_nan() && f.normals[6][2] > 0.999);
    // A NaN sensor position cannot orient its point's normal: NaN features, counted.
    let mut sensors = vec![[0.0, 0.0, 10.0]; with_nan.len()];
    sensors[9] = [f32::NAN; 3];
    let cloud = PointCloud { sensor_position: Some(sensors), ..PointCloud::from_positions(with_nan) };
    let f = estimate_normals(&cloud, &hybrid()).expect("NaN sensor skipped");
    assert_eq!(f.undetermined, 2);
    assert!(f.normals[9][0].is_nan() && f.normals[8][2] > 0.999);
}
