//! The twin's double hull scanned by its rotating 2D LiDAR (Hokuyo UHG-08LX model on a rotary
//! stage at the nominal position, the cell's centre 800 mm above the floor; σ = 10 mm range
//! noise): every placed obstacle found with its centre within 30 mm of the box of its
//! LiDAR-visible surfaces, no stiffener reported (issue 10 item 3).
//!
//! Capture and truth come from the twin's shared fixture (`swath_twin::double_hull_cloud`):
//! the truth boxes are the noise-free hits of the same beams per obstacle, in the scene's base
//! frame (the input frame); the reported boxes are mapped there by the reported
//! `block_from_input` (axes along the walls either way).

#![allow(clippy::unwrap_used)] // test scaffolding: a failed twin scan is a failed test

use swath_geom::{Iso3, Point3, Vector3};
use swath_obstacles::{detect_obstacles, ObstacleOptions};
use swath_twin::double_hull_capture::DOUBLE_HULL_OBSTACLES;
use swath_twin::double_hull_cloud;

fn centre(lo: &[f64; 3], hi: &[f64; 3]) -> Vector3 {
    Vector3::new(lo[0] + hi[0], lo[1] + hi[1], lo[2] + hi[2]) * 0.5
}

#[test]
fn every_obstacle_of_the_noisy_double_hull_is_found_within_30_mm() {
    check(10.0, 20.0, Iso3::identity()); // measured 14.4 mm (robot-b) at the nominal position
}

#[test]
fn a_turned_and_tilted_input_frame_gives_the_same_obstacles() {
    // The LiDAR's own frame need not be level nor along the walls: turned 30° about z,
    // tilted 3°, shifted.
    let input_from_base = Iso3::new(Vector3::new(250.0, -400.0, 1200.0), Vector3::new(0.05, 0.0, 0.52));
    check(10.0, 20.0, input_from_base); // measured 14.4 mm
}

#[test]
fn every_obstacle_of_the_noise_free_double_hull_is_found_within_30_mm() {
    check(0.0, 2.0, Iso3::identity()); // measured 0.8 mm (the table)
}

fn check(noise_mm: f64, pinned_mm: f64, input_from_base: Iso3) {
    let capture = double_hull_cloud(noise_mm, 5).unwrap();
    let (mut cloud, truth) = (capture.cloud, capture.obstacles);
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
    let mut worst: f64 = 0.0;
    for box_ in &truth {
        let (name, lo, hi) = (box_.name, &box_.min, &box_.max);
        let c = Vector3::from(box_.centre());
        let best = report
            .obstacles
            .iter()
            .map(|o| (t * Point3::from(centre(&o.min, &o.max)) - Point3::from(c)).norm())
            .fold(f64::INFINITY, f64::min);
        println!("{name}: truth {:?}..{:?}, nearest box centre {best:.1} mm", lo.map(|v| v.round()), hi.map(|v| v.round()));
        worst = worst.max(best);
    }
    println!("σ = {noise_mm} mm: worst centre error {worst:.1} mm");
    // No reported box is anything but a placed obstacle (no stiffener, no wall noise).
    assert_eq!(report.obstacles.len(), DOUBLE_HULL_OBSTACLES.len(), "one box per placed obstacle");
    assert!(worst <= pinned_mm && worst <= 30.0, "worst centre error {worst} mm (pinned {pinned_mm}; issue: 30)");
}
