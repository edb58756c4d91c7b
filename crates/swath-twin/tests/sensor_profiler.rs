//! The simulated line profiler against hand-built geometry whose answers follow from analytic
//! geometry: flat plates, a shadowing wall, tilted plates.

mod sensor_util;

use approx::assert_relative_eq;
use sensor_util::{aabox, boxes, looking_down_at};
use swath_acquire::{Scanner, ScannerKind};
use swath_geom::{Iso3, Vector3};
use swath_mesh::Raycaster;
use swath_twin::profiler::ProfilerModel;
use swath_twin::scanner::{Simulated, SimulatedSensor, Surface};

/// A noise-free profiler with `samples` samples across the LJ-X8400 line.
fn clean_profiler(samples: usize) -> ProfilerModel {
    ProfilerModel { samples, range_noise_mm: 0.0, ..ProfilerModel::lj_x8400() }
}

/// Camera baseline of the default model: 380 mm · tan 25°.
fn baseline_mm() -> f64 {
    380.0 * 25f64.to_radians().tan()
}

/// A 600 × 600 mm plate whose top face is z = 0.
fn plate() -> Raycaster {
    Raycaster::new(&aabox([-300.0, -300.0, -5.0], [300.0, 300.0, 0.0])).expect("plate mesh")
}

#[test]
fn flat_plate_gives_analytic_z_and_fan_x() {
    let raycaster = plate();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let model = clean_profiler(3200);
    let height_mm = 400.0;
    let profile = model.measure(&surface, &looking_down_at([10.0, 20.0, height_mm]), 5, 0).unwrap();
    assert_eq!(profile.len(), 3200);
    assert_eq!(profile.valid_count(), 3200);
    for i in 0..3200 {
        // Independent fan geometry: x_i at 380 mm is −105 + 210·i/3199, scaled to 400 mm.
        let x_expected = (-105.0 + 210.0 * i as f64 / 3199.0) * height_mm / 380.0;
        assert!((profile.z_mm[i] as f64 - height_mm).abs() <= 1e-6, "z[{i}] = {}", profile.z_mm[i]); // mm
        assert!((profile.x_mm[i] as f64 - x_expected).abs() <= 2e-5, "x[{i}] = {} vs {x_expected}", profile.x_mm[i]);
        // mm (f32 storage)
    }
}

#[test]
fn plate_points_lie_on_the_plate_after_mapping() {
    let raycaster = plate();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let model = clean_profiler(257);
    // A sensor tilted by 20° about the line direction and 10° about Y: the plane is z = 0.
    let tilt = Iso3::rotation(Vector3::new(0.0, 10f64.to_radians(), 0.0)) * Iso3::rotation(Vector3::new(20f64.to_radians(), 0.0, 0.0));
    let world_from_sensor = Iso3::translation(5.0, -3.0, 390.0) * tilt * looking_down_at([0.0; 3]);
    let profile = model.measure(&surface, &world_from_sensor, 0, 0).unwrap();
    assert!(profile.valid_count() > 200);
    for i in (0..profile.len()).filter(|&i| profile.is_valid(i)) {
        let p = world_from_sensor * swath_geom::Point3::new(profile.x_mm[i] as f64, 0.0, profile.z_mm[i] as f64);
        // f32 storage of ~400 mm values: half an ulp is 1.5e-5 mm per coordinate.
        assert!(p.z.abs() < 5e-5, "sample {i} is {} mm off the plate", p.z); // mm
    }
}

#[test]
fn out_of_range_plates_are_invalid() {
    let raycaster = plate();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let model = clean_profiler(64);
    for height_mm in [300.0, 450.0] {
        let profile = model.measure(&surface, &looking_down_at([0.0, 0.0, height_mm]), 0, 0).unwrap();
        assert_eq!(profile.valid_count(), 0, "plate at {height_mm} mm is outside 380 ± 60 mm");
        assert!(profile.intensity.as_ref().unwrap().iter().all(|&v| v == 0));
    }
    let inside = model.measure(&surface, &looking_down_at([0.0, 0.0, 435.0]), 0, 0).unwrap();
    assert!(inside.valid_count() > 0);
}

#[test]
fn wall_shadows_exactly_the_samples_the_camera_cannot_see() {
    // Floor z = 0 plus a wall at y ∈ [10, 30], x ∈ [−50, 50], height 30 mm. Sensor 400 mm up at
    // the origin, looking down: laser plane y = 0, camera at (0, b, 400) in the world.
    let (y_wall, wall_half_x, wall_h, height) = (10.0, 50.0, 30.0, 400.0);
    let mesh = boxes(&[([-300.0, -300.0, -5.0], [300.0, 300.0, 0.0]), ([-wall_half_x, y_wall, 0.0], [wall_half_x, 30.0, wall_h])]);
    let raycaster = Raycaster::new(&mesh).unwrap();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let model = clean_profiler(801);
    let profile = model.measure(&surface, &looking_down_at([0.0, 0.0, height]), 0, 0).unwrap();
    // Segment floor (x, 0, 0) → camera (0, b, H) is p(s) = (x(1 − s), b s, H s). It is inside
    // the wall for s ∈ [y_wall/b, wall_h/H] where |x|(1 − s) ≤ 50: blocked iff |x| < 50/(1 − wall_h/H).
    assert!(y_wall / baseline_mm() < wall_h / height);
    let shadow_half_x = wall_half_x / (1.0 - wall_h / height);
    let (mut shadowed, mut lit) = (0, 0);
    for i in 0..profile.len() {
        let x_floor = model.x_at_reference_mm(i) * height / 380.0;
        if (x_floor.abs() - shadow_half_x).abs() < 0.3 {
            continue; // too close to the shadow edge to call
        }
        let expect_shadow = x_floor.abs() < shadow_half_x;
        assert_eq!(!profile.is_valid(i), expect_shadow, "sample {i} at floor x = {x_floor:.3} mm");
        if expect_shadow {
            shadowed += 1;
        } else {
            lit += 1;
            assert!((profile.z_mm[i] - 400.0).abs() < 1e-4); // mm
        }
    }
    assert!(shadowed > 100 && lit > 100, "{shadowed} shadowed, {lit} lit");
}

#[test]
fn intensity_follows_lambert_and_steep_incidence_is_invalid() {
    let model = clean_profiler(101); // sample 50 is the central ray, straight down
    let reflectance = 0.8;
    let mut last = u16::MAX;
    for alpha_deg in [0.0f64, -30.0, -60.0, -79.0, -81.0] {
        // A plate through the origin, tilted about world X towards the camera (+Y side).
        let tilt = Iso3::rotation(Vector3::x() * alpha_deg.to_radians());
        let mesh = aabox([-300.0, -300.0, -2.0], [300.0, 300.0, 0.0]).transformed(&tilt);
        let raycaster = Raycaster::new(&mesh).unwrap();
        let surface = Surface::uniform(&raycaster, reflectance).unwrap();
        let profile = model.measure(&surface, &looking_down_at([0.0, 0.0, 400.0]), 0, 0).unwrap();
        let intensity = profile.intensity.as_ref().unwrap()[50];
        if alpha_deg.abs() > 80.0 {
            assert!(!profile.is_valid(50), "incidence {alpha_deg}° must be invalid");
            continue;
        }
        assert!(profile.is_valid(50));
        assert_relative_eq!(profile.z_mm[50] as f64, 400.0, epsilon = 1e-4); // mm
        let expected = 1000.0 * reflectance as f64 * alpha_deg.to_radians().cos() * (380.0f64 / 400.0).powi(2);
        assert_eq!(intensity, expected.round() as u16, "incidence {alpha_deg}°");
        let width_expected = 60.0 * (400.0 / 380.0) / alpha_deg.to_radians().cos();
        assert_eq!(profile.width.as_ref().unwrap()[50], width_expected.round() as u16);
        assert!(intensity < last);
        last = intensity;
    }
}

#[test]
fn surface_facing_away_from_the_camera_is_invalid() {
    // Tilted 70° the other way: normal (0, −sin70°, cos70°) · (camera − p) < 0.
    let tilt = Iso3::rotation(Vector3::x() * 70f64.to_radians());
    let mesh = aabox([-300.0, -300.0, -2.0], [300.0, 300.0, 0.0]).transformed(&tilt);
    let raycaster = Raycaster::new(&mesh).unwrap();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let profile = clean_profiler(101).measure(&surface, &looking_down_at([0.0, 0.0, 400.0]), 0, 0).unwrap();
    let normal = Vector3::new(0.0, -(70f64.to_radians().sin()), 70f64.to_radians().cos());
    assert!(normal.dot(&Vector3::new(0.0, baseline_mm(), 400.0)) < 0.0);
    assert!(!profile.is_valid(50));
}

#[test]
fn range_noise_has_the_configured_sigma_along_the_ray() {
    let raycaster = plate();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let model = ProfilerModel { range_noise_mm: 0.05, seed: 7, ..ProfilerModel::lj_x8400() };
    let profile = model.measure(&surface, &looking_down_at([0.0, 0.0, 400.0]), 0, 3).unwrap();
    let errors: Vec<f64> = (0..profile.len())
        .map(|i| {
            let dir = model.ray_direction(i);
            // Range along the ray: measured z / dir.z against the true 400 / dir.z.
            (profile.z_mm[i] as f64 - 400.0) / dir.z
        })
        .collect();
    let mean = errors.iter().sum::<f64>() / errors.len() as f64;
    let sigma = (errors.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / errors.len() as f64).sqrt();
    assert!(mean.abs() < 0.005, "mean {mean} mm"); // 3200 samples: σ/√n ≈ 0.0009 mm
    assert!((sigma - 0.05).abs() < 0.005, "σ {sigma} mm");
    // x moves with z along the same ray.
    for i in [0, 1000, 3199] {
        let dir = model.ray_direction(i);
        assert_relative_eq!(profile.x_mm[i] as f64 / profile.z_mm[i] as f64, dir.x / dir.z, epsilon = 1e-6);
    }
}

#[test]
fn dropouts_remove_the_configured_fraction() {
    let raycaster = plate();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let model = ProfilerModel { dropout_probability: 0.3, ..clean_profiler(3200) };
    let profile = model.measure(&surface, &looking_down_at([0.0, 0.0, 400.0]), 0, 0).unwrap();
    let lost = (3200 - profile.valid_count()) as f64 / 3200.0;
    assert!((lost - 0.3).abs() < 0.035, "lost fraction {lost}"); // 4σ of a binomial(3200, 0.3)
}

#[test]
fn same_seed_same_bits_other_seed_other_noise() {
    let raycaster = plate();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let pose = looking_down_at([0.0, 0.0, 400.0]);
    let model = ProfilerModel { seed: 11, dropout_probability: 0.01, ..ProfilerModel::lj_x8400() };
    let bits = |p: &swath_cloud::Profile| p.z_mm.iter().map(|z| z.to_bits()).collect::<Vec<_>>();
    let a = model.measure(&surface, &pose, 0, 4).unwrap();
    let b = model.measure(&surface, &pose, 0, 4).unwrap();
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(a.x_mm.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), b.x_mm.iter().map(|x| x.to_bits()).collect::<Vec<_>>());
    let other_seed = model.clone().with_seed(12).measure(&surface, &pose, 0, 4).unwrap();
    let other_seq = model.measure(&surface, &pose, 0, 5).unwrap();
    let differing = |p: &swath_cloud::Profile| bits(&a).iter().zip(bits(p)).filter(|(x, y)| **x != *y).count();
    assert!(differing(&other_seed) > 3000);
    assert!(differing(&other_seq) > 3000);
}

#[test]
fn scanner_driver_numbers_and_stamps_profiles() {
    let raycaster = plate();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let mut scanner = Simulated::new(clean_profiler(32), &surface);
    let info = scanner.sensor.info();
    assert_eq!(info.kind, ScannerKind::Triangulation);
    assert_eq!((info.samples_per_profile, info.min_range_mm, info.max_range_mm, info.max_rate_hz), (32, 320.0, 440.0, 16_000.0));
    let pose = looking_down_at([0.0, 0.0, 400.0]);
    let first = scanner.measure_next(&pose, 1_000).unwrap();
    let second = scanner.measure_next(&pose, 2_000).unwrap();
    assert_eq!((first.seq, first.stamp_nanos, second.seq, second.stamp_nanos), (0, 1_000, 1, 2_000));
}

#[test]
fn simulated_scanner_measures_its_exposures_in_order_then_ends() {
    let raycaster = plate();
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    // The plate top is z = 0; sensors 400 and 380 mm above it see it at Z = 400 and 380 mm.
    let exposures = [(5_000, looking_down_at([0.0, 0.0, 400.0])), (6_000, looking_down_at([10.0, 0.0, 380.0]))];
    let mut scanner = Simulated::new(clean_profiler(32), &surface).along(exposures);
    assert_eq!(scanner.info().kind, ScannerKind::Triangulation);
    assert_eq!(scanner.remaining(), 2);
    for (seq, (stamp, height)) in [(5_000, 400.0f32), (6_000, 380.0)].into_iter().enumerate() {
        let profile = scanner.next_profile().unwrap().expect("an exposure is left");
        assert_eq!((profile.seq, profile.stamp_nanos), (seq as u64, stamp));
        let valid: Vec<f32> = profile.z_mm.iter().copied().filter(|z| z.is_finite()).collect();
        assert_eq!(valid.len(), 32, "a clean profiler sees the whole plate");
        assert!(valid.iter().all(|z| (z - height).abs() < 1e-3), "{valid:?} vs {height}");
    }
    assert!(scanner.next_profile().unwrap().is_none(), "no exposures left");
    assert_eq!(scanner.remaining(), 0);
}

#[test]
fn bad_models_and_surfaces_are_errors() {
    let raycaster = plate();
    assert!(Surface::new(&raycaster, vec![0.5; 3]).is_err());
    assert!(Surface::uniform(&raycaster, 1.5).is_err());
    let surface = Surface::uniform(&raycaster, 1.0).unwrap();
    let pose = looking_down_at([0.0, 0.0, 400.0]);
    for bad in [
        ProfilerModel { samples: 0, ..ProfilerModel::lj_x8400() },
        ProfilerModel { range_noise_mm: -1.0, ..ProfilerModel::lj_x8400() },
        ProfilerModel { dropout_probability: 2.0, ..ProfilerModel::lj_x8400() },
        ProfilerModel { range_half_mm: 400.0, ..ProfilerModel::lj_x8400() },
    ] {
        assert!(bad.measure(&surface, &pose, 0, 0).is_err());
    }
}

#[test]
fn black_surfaces_are_invalid_and_bright_ones_saturate() {
    let raycaster = plate();
    let pose = looking_down_at([0.0, 0.0, 400.0]);
    let model = clean_profiler(64);
    let black = Surface::uniform(&raycaster, 0.0).unwrap();
    assert_eq!(model.measure(&black, &pose, 0, 0).unwrap().valid_count(), 0);
    let hot = ProfilerModel { intensity_gain: 1e6, ..model.clone() };
    let white = Surface::uniform(&raycaster, 1.0).unwrap();
    let profile = hot.measure(&white, &pose, 0, 0).unwrap();
    assert_eq!(profile.valid_count(), 64);
    assert!(profile.intensity.unwrap().iter().all(|&v| v == 4095));
}

#[test]
fn scene_materials_set_the_reflectance_and_bad_indices_are_errors() {
    use swath_twin::scene::{Material, Scene};
    // Two plates side by side: x < 0 is material 0 (0.2), x > 0 material 1 (0.9).
    let mesh = boxes(&[([-300.0, -300.0, -5.0], [0.0, 300.0, 0.0]), ([0.0, -300.0, -5.0], [300.0, 300.0, 0.0])]);
    let mut scene = Scene::from_mesh("two plates", mesh, Iso3::identity());
    scene.materials = vec![Material { name: "dark".into(), reflectance: 0.2 }, Material { name: "bright".into(), reflectance: 0.9 }];
    scene.triangle_material = (0..24).map(|t| if t < 12 { 0 } else { 1 }).collect();
    let raycaster = scene.raycaster().unwrap();
    let surface = Surface::from_scene(&raycaster, &scene).unwrap();
    let model = clean_profiler(101);
    let profile = model.measure(&surface, &looking_down_at([0.0, 0.0, 400.0]), 0, 0).unwrap();
    let intensity = profile.intensity.unwrap();
    // Samples 10 (x < 0) and 90 (x > 0): Lambert with cos θ = 400 / d and (380 / d)².
    for (i, reflectance) in [(10usize, 0.2f32), (90, 0.9f32)] {
        let dir = model.ray_direction(i);
        let d = 400.0 / dir.z;
        let expected = 1000.0 * reflectance as f64 * dir.z * (380.0 / d).powi(2);
        assert_eq!(intensity[i], expected.round() as u16, "sample {i}");
    }
    scene.triangle_material[3] = 7;
    assert!(Surface::from_scene(&raycaster, &scene).is_err());
}
