//! The twin's three ceramic parts on the conveyor (crates/swath-twin/src/scenes/ceramic_plates.rs),
//! captured by a simulated line profiler with an encoder (conveyor.rs): centre ≤ 0.2 mm,
//! min/max distance ≤ 0.3 mm, border height ≤ 0.1 mm against the scene's true dimensions.

use swath_geom::{Iso3, UnitQuat, Vector3};
use swath_measure::{measure_parts, MeasureOptions, PartMeasurement};
use swath_twin::conveyor::{simulate_conveyor, ConveyorModel, ConveyorSweepConfig};
use swath_twin::profiler::ProfilerModel;
use swath_twin::scanner::Surface;
use swath_twin::scenes::ceramic_plates::{rectangular_half_long_side_mm, CIRCULAR_MM, OVAL_MM, RECTANGULAR_MM};
use swath_twin::sweep::Stamping;

/// The sensor 430 mm above the belt at belt x = `x`, its line across the belt (sensor X = base Y,
/// sensor Y = base X, sensor Z = base −Z).
fn sensor_at(x: f64) -> Iso3 {
    let m = nalgebra::Matrix3::from_columns(&[Vector3::y(), Vector3::x(), -Vector3::z()]);
    let rotation = UnitQuat::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(m));
    Iso3::from_parts(Vector3::new(x, 0.0, 430.0).into(), rotation)
}

/// The cloud (scene frame: z = height above the belt) of a conveyor capture over belt
/// x ∈ [`from`, `to`], 0.25 mm between profiles and about 0.25 mm between samples on the belt.
fn capture(from: f64, to: f64) -> Vec<[f32; 3]> {
    let scene = swath_twin::scenes::build("ceramic-plates").expect("the scene");
    let raycaster = scene.raycaster().expect("a raycaster");
    let surface = Surface::from_scene(&raycaster, &scene).expect("a surface");
    let profiler = ProfilerModel { samples: 801, line_width_mm: 200.0 * 380.0 / 430.0, ..ProfilerModel::lj_x8400() };
    let config = ConveyorSweepConfig {
        conveyor: ConveyorModel { speed_mm_s: 100.0, counts_per_mm: 100.0, encoder_start: 7 },
        base_from_sensor: sensor_at(to),
        length_mm: to - from,
        trigger_counts: 25,
        profile_stamping: Stamping::SensorClock,
        start_time_nanos: 0,
        seed: 3,
    };
    let rec = simulate_conveyor(&surface, &profiler, &config).expect("a capture");
    let conveyor = config.conveyor;
    let mut points = Vec::new();
    for (k, profile) in rec.profiles.iter().enumerate() {
        // the belt axis from the encoder, as a real capture would have it
        let belt = conveyor.travel_mm(rec.encoder_counts[0], rec.encoder_counts[k]);
        let scene_from_sensor = Iso3::translation(-belt, 0.0, 0.0) * config.base_from_sensor;
        for (x, z) in profile.x_mm.iter().zip(&profile.z_mm) {
            if x.is_finite() && z.is_finite() {
                let p = scene_from_sensor * nalgebra::Point3::new(f64::from(*x), 0.0, f64::from(*z));
                points.push([p.x as f32, p.y as f32, p.z as f32]);
            }
        }
    }
    points
}

struct Truth {
    name: &'static str,
    center: [f64; 2],
    min: f64,
    max: f64,
    height: f64,
}

fn truths() -> [Truth; 3] {
    [
        Truth { name: "circular", center: [650.0, 0.0], min: CIRCULAR_MM[0], max: CIRCULAR_MM[0], height: CIRCULAR_MM[1] },
        Truth { name: "oval", center: [800.0, 0.0], min: OVAL_MM[1], max: OVAL_MM[0], height: OVAL_MM[2] },
        Truth {
            name: "rectangular",
            center: [950.0, 0.0],
            min: RECTANGULAR_MM[0],
            max: RECTANGULAR_MM[1].min(RECTANGULAR_MM[0].hypot(rectangular_half_long_side_mm())),
            height: RECTANGULAR_MM[2],
        },
    ]
}

/// Errors (centre, min, max, height) of a measurement against a truth.
fn errors(m: &PartMeasurement, t: &Truth) -> [f64; 4] {
    [
        (m.center[0] - t.center[0]).hypot(m.center[1] - t.center[1]),
        (m.min_distance_mm - t.min).abs(),
        (m.max_distance_mm - t.max).abs(),
        (m.border_height_mm - t.height).abs(),
    ]
}

#[test]
fn the_three_ceramic_parts_are_measured_within_the_issue_s_figures() {
    let cloud = capture(585.0, 1045.0);
    let parts = measure_parts(&cloud, &MeasureOptions::default()).expect("parts");
    assert_eq!(parts.len(), 3, "three parts above 9 mm");
    let mut worst = [0.0_f64; 4];
    for t in truths() {
        let m =
            parts.iter().min_by(|a, b| (a.center[0] - t.center[0]).abs().total_cmp(&(b.center[0] - t.center[0]).abs())).expect("a part");
        let e = errors(m, &t);
        eprintln!(
            "{}: centre ({:.3}, {:.3}) err {:.3}; min {:.3} err {:.3}; max {:.3} err {:.3}; height {:.3} err {:.3}; {} border points",
            t.name,
            m.center[0],
            m.center[1],
            e[0],
            m.min_distance_mm,
            e[1],
            m.max_distance_mm,
            e[2],
            m.border_height_mm,
            e[3],
            m.border.len()
        );
        for k in 0..4 {
            worst[k] = worst[k].max(e[k]);
        }
        // clockwise from above: the signed area of the border polygon is negative
        let b = &m.border;
        let signed: f64 = (0..b.len())
            .map(|i| {
                let (p, q) = (b[i], b[(i + 1) % b.len()]);
                p[0] * q[1] - q[0] * p[1]
            })
            .sum();
        assert!(signed < 0.0, "{}: clockwise", t.name);
        assert_eq!(m.border.len(), m.border_distances_mm.len());
    }
    eprintln!("worst: centre {:.3}, min {:.3}, max {:.3}, height {:.3} mm", worst[0], worst[1], worst[2], worst[3]);
    assert!(worst[0] <= 0.2 && worst[1] <= 0.3 && worst[2] <= 0.3 && worst[3] <= 0.1, "issue's figures: {worst:?}");
    // pinned near the measured 0.005 / 0.125 / 0.129 / 0.001 mm (half the 0.25 mm spacing on the distances)
    assert!(worst[0] < 0.02 && worst[1] < 0.14 && worst[2] < 0.14 && worst[3] < 0.01, "pinned: {worst:?}");
}
