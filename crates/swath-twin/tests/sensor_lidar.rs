//! The simulated 2D LiDARs in a box room: every beam's range follows from ray–plane geometry.

mod sensor_util;

use approx::assert_relative_eq;
use sensor_util::aabox;
use swath_acquire::ScannerKind;
use swath_geom::Iso3;
use swath_mesh::Raycaster;
use swath_twin::lidar::LidarModel;
use swath_twin::scanner::{SimulatedSensor, Surface};

/// Room interior x ∈ [−2000, 3000], y ∈ [−1000, 1000], z ∈ [−1500, 2500] mm.
const LO: [f64; 3] = [-2000.0, -1000.0, -1500.0];
const HI: [f64; 3] = [3000.0, 1000.0, 2500.0];

/// Range from the origin along (sin a, 0, cos a) to the room's walls, and the incidence angle.
fn analytic_range(a: f64) -> (f64, f64) {
    let (s, c) = (a.sin(), a.cos());
    let mut best = (f64::INFINITY, 0.0);
    for (d, wall_lo, wall_hi) in [(s, LO[0], HI[0]), (c, LO[2], HI[2])] {
        if d.abs() < 1e-12 {
            continue;
        }
        let t = if d > 0.0 { wall_hi / d } else { wall_lo / d };
        if t < best.0 {
            best = (t, d.abs().acos());
        }
    }
    best
}

fn room() -> Raycaster {
    Raycaster::new(&aabox(LO, HI)).expect("room mesh")
}

#[test]
fn hokuyo_in_a_box_room_measures_the_analytic_wall_distances() {
    let raycaster = room();
    let surface = Surface::uniform(&raycaster, 0.5).unwrap();
    let model = LidarModel { range_noise_mm: 0.0, ..LidarModel::hokuyo_uhg08lx() };
    assert_eq!(model.beams, 751);
    assert_relative_eq!(model.beam_angle_rad(0), -135f64.to_radians(), epsilon = 1e-12);
    assert_relative_eq!(model.beam_angle_rad(750), 135f64.to_radians(), epsilon = 1e-12);
    let scan = model.measure(&surface, &Iso3::identity(), 0, 0).unwrap();
    let mut checked = 0;
    for i in 0..scan.len() {
        let a = -135f64.to_radians() + i as f64 * 0.36f64.to_radians();
        let (range, incidence) = analytic_range(a);
        if (incidence.to_degrees() - 85.0).abs() < 0.5 {
            continue;
        }
        assert_eq!(scan.is_valid(i), incidence.to_degrees() < 85.0, "beam {i}");
        if scan.is_valid(i) {
            assert!((scan.x_mm[i] as f64 - range * a.sin()).abs() < 1e-3, "beam {i} x"); // mm
            assert!((scan.z_mm[i] as f64 - range * a.cos()).abs() < 1e-3, "beam {i} z"); // mm
            checked += 1;
        }
    }
    assert!(checked > 700);
    // Beam 375 (0°) hits the z = 2500 wall head on: intensity 1000 · 0.5 · (1000/2500)².
    assert_eq!(scan.intensity.as_ref().unwrap()[375], (1000.0 * 0.5 * 0.16f64).round() as u16);
    assert!(scan.width.is_none());
    // Beams onto the same wall at incidence a: 1000 · 0.5 · cos a · (1000 / (2500 / cos a))².
    for i in [300usize, 340, 410, 440] {
        let a = model.beam_angle_rad(i);
        let expected = 1000.0 * 0.5 * a.cos() * (1000.0 * a.cos() / 2500.0).powi(2);
        assert_eq!(scan.intensity.as_ref().unwrap()[i], expected.round() as u16, "beam {i}");
    }
}

#[test]
fn lms400_keeps_to_its_700_to_3000_mm_range() {
    let raycaster = room();
    let surface = Surface::uniform(&raycaster, 0.5).unwrap();
    let model = LidarModel { range_noise_mm: 0.0, ..LidarModel::sick_lms400() };
    assert_eq!(model.beams, 701);
    assert_eq!(model.info().kind, ScannerKind::TimeOfFlight);
    // Facing +Z: the wall at 2500 mm is inside the range for |a| < acos(2500/3000) = 33.6°.
    let scan = model.measure(&surface, &Iso3::identity(), 0, 0).unwrap();
    for i in 0..scan.len() {
        let a = model.beam_angle_rad(i);
        let range = 2500.0 / a.cos();
        if (range - 3000.0).abs() < 2.0 {
            continue;
        }
        assert_eq!(scan.is_valid(i), range <= 3000.0, "beam {i} at {:.2}°", a.to_degrees());
    }
    // Facing −X, the wall 2000 mm away: every beam within 2000/cos 35° = 2442 mm, all valid.
    let facing_minus_x = Iso3::rotation(swath_geom::Vector3::y() * -std::f64::consts::FRAC_PI_2);
    assert_eq!(model.measure(&surface, &facing_minus_x, 0, 0).unwrap().valid_count(), 701);
    let near_wall = Iso3::translation(0.0, 0.0, 2000.0); // wall ≤ 500/cos 35° = 610 mm ahead: below 700 mm
    assert_eq!(model.measure(&surface, &near_wall, 0, 0).unwrap().valid_count(), 0);
    assert_eq!(LidarModel::sick_lms400_with_resolution(1.0).unwrap().beams, 71);
    assert!(LidarModel::sick_lms400_with_resolution(0.05).is_err());
}

#[test]
fn lidar_noise_is_seeded_and_has_its_sigma() {
    let raycaster = room();
    let surface = Surface::uniform(&raycaster, 0.5).unwrap();
    let model = LidarModel::hokuyo_uhg08lx().with_seed(3);
    let scan = model.measure(&surface, &Iso3::identity(), 0, 9).unwrap();
    let again = model.measure(&surface, &Iso3::identity(), 0, 9).unwrap();
    assert_eq!(scan, again);
    let errors: Vec<f64> = (0..scan.len())
        .filter(|&i| scan.is_valid(i))
        .map(|i| (scan.x_mm[i] as f64).hypot(scan.z_mm[i] as f64) - analytic_range(model.beam_angle_rad(i)).0)
        .collect();
    let sigma = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
    assert!((sigma - 10.0).abs() < 1.5, "σ {sigma} mm over {} beams", errors.len());
    let other = model.clone().with_seed(4).measure(&surface, &Iso3::identity(), 0, 9).unwrap();
    assert_ne!(scan.z_mm, other.z_mm);
}
