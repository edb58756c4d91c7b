//! The twin's double hull scanned by its rotating 2D LiDAR (Hokuyo UHG-08LX model on a rotary
//! stage, σ = 10 mm range noise): every placed obstacle found with its centre within 30 mm of
//! the box of its LiDAR-visible surfaces, no stiffener reported (issue 10 item 3).
//!
//! Truth, computed independently of the pipeline: the same beams (the recording's true sensor
//! poses, the model's beam angles) cast noise-free into the scene mesh, each hit assigned to
//! the part whose triangle it hit and kept under the LiDAR's range and incidence limits; the
//! box of those hits per obstacle (parts that touch — feeder and hose drum, table top and legs
//! — are one obstacle), in the scene's base frame (the input frame); the reported boxes are
//! mapped there by the reported `block_from_input` (axes along the walls either way).

#![allow(clippy::unwrap_used)] // test scaffolding: a failed twin scan is a failed test

use std::f64::consts::PI;

use swath_cloud::PointCloud;
use swath_geom::{Iso3, Point3, Vector3};
use swath_obstacles::{detect_obstacles, ObstacleOptions};
use swath_twin::lidar::LidarModel;
use swath_twin::rotary::{simulate_rotary, vertical_scan_mount, RotaryStage, RotarySweepConfig};
use swath_twin::scanner::Surface;
use swath_twin::scenes::double_hull::{build, DoubleHullConfig};
use swath_twin::sweep::Stamping;

/// Obstacle name → the scene parts it is made of.
const OBSTACLES: [(&str, &[&str]); 6] = [
    ("pipe-165", &["pipe-165"]),
    ("pipe-115", &["pipe-115"]),
    ("robot-a", &["robot-a"]),
    ("robot-b", &["robot-b"]),
    ("hose-feeder", &["hose-feeder", "hose-drum"]),
    ("table", &["table-top", "table-leg-0", "table-leg-1", "table-leg-2", "table-leg-3"]),
];

struct Scan {
    cloud: PointCloud,
    truth: Vec<(&'static str, [f64; 3], [f64; 3])>,
}

fn scan(noise_mm: f64) -> Scan {
    let scene = build(&DoubleHullConfig::default()).unwrap();
    let raycaster = scene.raycaster().unwrap();
    let surface = Surface::from_scene(&raycaster, &scene).unwrap();
    let lidar = LidarModel { range_noise_mm: noise_mm, ..LidarModel::hokuyo_uhg08lx().with_seed(5) };
    let config = RotarySweepConfig {
        stage: RotaryStage { base_from_stage_zero: Iso3::translation(0.0, 0.0, 300.0), speed_rad_s: 0.25, ..RotaryStage::default() },
        stage_from_sensor: vertical_scan_mount(200.0),
        sweep_rad: 2.0 * PI,
        profile_stamping: Stamping::SensorClock,
        start_time_nanos: 0,
        seed: 3,
    };
    let rec = simulate_rotary(&surface, &lidar, &config).unwrap();
    let mut positions = Vec::new();
    let mut sensors = Vec::new();
    for (profile, pose) in rec.profiles.iter().zip(&rec.true_base_from_sensor) {
        let o = pose.translation.vector;
        for i in 0..profile.len() {
            let (x, z) = (profile.x_mm[i] as f64, profile.z_mm[i] as f64);
            if x.is_finite() && z.is_finite() {
                let p = pose * Point3::new(x, 0.0, z);
                positions.push([p.x as f32, p.y as f32, p.z as f32]);
                sensors.push([o.x as f32, o.y as f32, o.z as f32]);
            }
        }
    }
    // Truth: noise-free hits of the same beams, per part, in the true block frame.
    let corner = Vector3::zeros();
    let part_of = |triangle: usize| scene.parts.iter().find(|p| p.triangles.contains(&triangle)).map(|p| p.name.as_str());
    let mut truth = Vec::new();
    for (name, parts) in OBSTACLES {
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for pose in &rec.true_base_from_sensor {
            for i in 0..lidar.beams {
                let a = lidar.beam_angle_rad(i);
                let dir = pose.rotation * Vector3::new(a.sin(), 0.0, a.cos());
                let Some(hit) = raycaster.cast(pose.translation.vector.into(), dir.into(), lidar.max_range_mm) else { continue };
                let incidence_ok = -Vector3::from(hit.normal).dot(&dir) >= lidar.max_incidence_rad.cos();
                if hit.distance_mm < lidar.min_range_mm
                    || !incidence_ok
                    || !part_of(hit.triangle as usize).is_some_and(|p| parts.contains(&p))
                {
                    continue;
                }
                let q = Vector3::from(hit.point) - corner;
                for k in 0..3 {
                    lo[k] = lo[k].min(q[k]);
                    hi[k] = hi[k].max(q[k]);
                }
            }
        }
        truth.push((name, lo, hi));
    }
    let mut cloud = PointCloud::from_positions(positions);
    cloud.sensor_position = Some(sensors);
    Scan { cloud, truth }
}

fn centre(lo: &[f64; 3], hi: &[f64; 3]) -> Vector3 {
    Vector3::new(lo[0] + hi[0], lo[1] + hi[1], lo[2] + hi[2]) * 0.5
}

#[test]
fn every_obstacle_of_the_noisy_double_hull_is_found_within_30_mm() {
    check(10.0, 25.0, Iso3::identity()); // measured 16 mm
}

#[test]
fn a_turned_and_tilted_input_frame_gives_the_same_obstacles() {
    // The LiDAR's own frame need not be level nor along the walls: turned 30° about z,
    // tilted 3°, shifted.
    let input_from_base = Iso3::new(Vector3::new(250.0, -400.0, 1200.0), Vector3::new(0.05, 0.0, 0.52));
    check(10.0, 25.0, input_from_base);
}

#[test]
fn every_obstacle_of_the_noise_free_double_hull_is_found_within_30_mm() {
    check(0.0, 2.0, Iso3::identity()); // measured 0.6 mm
}

fn check(noise_mm: f64, pinned_mm: f64, input_from_base: Iso3) {
    let Scan { mut cloud, truth } = scan(noise_mm);
    for p in cloud.positions.iter_mut().chain(cloud.sensor_position.iter_mut().flatten()) {
        let q = input_from_base * Point3::new(p[0] as f64, p[1] as f64, p[2] as f64);
        *p = [q.x as f32, q.y as f32, q.z as f32];
    }
    let started = std::time::Instant::now();
    let report = detect_obstacles(&cloud, &ObstacleOptions::default()).unwrap();
    println!("detect_obstacles: {:.3} s", started.elapsed().as_secs_f64());
    println!(
        "{} points, {} stiffeners, {} obstacles, {} dropped",
        cloud.len(),
        report.stiffeners.len(),
        report.obstacles.len(),
        report.dropped
    );
    for s in &report.stiffeners {
        println!("  stiffener {:?} y {:.1} h {:.1} ({} points)", s.side, s.y_mm, s.height_mm, s.points);
    }
    let t = input_from_base.inverse() * report.block_from_input.inverse(); // base_from_block
    for o in &report.obstacles {
        let (a, b) = (t * Point3::from(o.min), t * Point3::from(o.max));
        println!(
            "  box (input) {:?} {:?} {} points",
            a.coords.map(|v| v.round()).as_slice(),
            b.coords.map(|v| v.round()).as_slice(),
            o.points
        );
    }
    // All eight stiffeners (y = ±300, ±900 on floor and ceiling) found and excluded.
    assert_eq!(report.stiffeners.len(), 8);
    for s in &report.stiffeners {
        let y_input = (t * Point3::new(0.0, s.y_mm, 0.0)).y;
        let nearest = [-900.0, -300.0, 300.0, 900.0].iter().map(|y: &f64| (y - y_input).abs()).fold(f64::INFINITY, f64::min);
        assert!(nearest < 15.0 && (s.height_mm - 150.0).abs() < 20.0, "stiffener {s:?} (y in input {y_input:.1})");
    }
    // No reported box is anything but a placed obstacle (no stiffener, no wall noise).
    assert_eq!(report.obstacles.len(), OBSTACLES.len(), "one box per placed obstacle");
    let mut worst: f64 = 0.0;
    for (name, lo, hi) in &truth {
        let c = centre(lo, hi);
        let best = report
            .obstacles
            .iter()
            .map(|o| (t * Point3::from(centre(&o.min, &o.max)) - Point3::from(c)).norm())
            .fold(f64::INFINITY, f64::min);
        println!("{name}: truth {:?}..{:?}, nearest box centre {best:.1} mm", lo.map(|v| v.round()), hi.map(|v| v.round()));
        worst = worst.max(best);
    }
    println!("σ = {noise_mm} mm: worst centre error {worst:.1} mm");
    assert!(worst <= pinned_mm && worst <= 30.0, "worst centre error {worst} mm (pinned {pinned_mm}; issue: 30)");
}
