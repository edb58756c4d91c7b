//! `swath obstacles` end to end on the twin's double hull scanned by its rotating LiDAR
//! (σ = 10 mm): the documented JSON, every placed obstacle's box where the scene puts it, XML
//! written; bad input.

#![allow(clippy::unwrap_used)] // test scaffolding: a failed write or scan is a failed test

mod common;

use std::f64::consts::PI;
use std::path::Path;

use common::{failure, run_json, s};
use swath_cloud::PointCloud;
use swath_geom::{Iso3, Matrix4, Point3};
use swath_io::{write_cloud_file, WriteOptions};
use swath_twin::lidar::LidarModel;
use swath_twin::rotary::{simulate_rotary, vertical_scan_mount, RotaryStage, RotarySweepConfig};
use swath_twin::scanner::Surface;
use swath_twin::scenes::double_hull::{build, DoubleHullConfig};
use swath_twin::sweep::Stamping;

fn write_scan(path: &Path) {
    let scene = build(&DoubleHullConfig::default()).unwrap();
    let raycaster = scene.raycaster().unwrap();
    let surface = Surface::from_scene(&raycaster, &scene).unwrap();
    let lidar = LidarModel::hokuyo_uhg08lx().with_seed(9);
    let config = RotarySweepConfig {
        stage: RotaryStage { base_from_stage_zero: Iso3::translation(0.0, 0.0, 300.0), speed_rad_s: 0.25, ..RotaryStage::default() },
        stage_from_sensor: vertical_scan_mount(200.0),
        sweep_rad: 2.0 * PI,
        profile_stamping: Stamping::SensorClock,
        start_time_nanos: 0,
        seed: 4,
    };
    let rec = simulate_rotary(&surface, &lidar, &config).unwrap();
    let mut positions = Vec::new();
    for (profile, pose) in rec.profiles.iter().zip(&rec.true_base_from_sensor) {
        for i in (0..profile.len()).filter(|&i| profile.is_valid(i)) {
            let p = pose * Point3::new(profile.x_mm[i] as f64, 0.0, profile.z_mm[i] as f64);
            positions.push([p.x as f32, p.y as f32, p.z as f32]);
        }
    }
    write_cloud_file(path, &PointCloud::from_positions(positions), &WriteOptions::default()).unwrap();
}

#[test]
fn the_double_hulls_obstacles_come_out_as_boxes_in_the_block_frame() {
    let dir = tempfile::tempdir().unwrap();
    let (cloud, xml) = (dir.path().join("hull.ply"), dir.path().join("hull.xml"));
    write_scan(&cloud);
    let out = run_json(&["obstacles", s(&cloud), "--stiffener-spacing", "600", "--stiffener-height", "150", "--xml", s(&xml)]);
    let rows: Vec<f64> = out["block_from_input"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|r| r.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()))
        .collect();
    assert_eq!(rows.len(), 16);
    let input_from_block = Matrix4::from_row_slice(&rows).try_inverse().unwrap();
    let obstacles = out["obstacles"].as_array().unwrap();
    assert_eq!(obstacles.len(), 6, "{out}");
    assert_eq!(out["stiffeners"].as_array().unwrap().len(), 8);
    // The two robots' true boxes (base frame): centres (−1000, 600, 150) and (400, 0, 150).
    for truth in [[-1000.0, 600.0, 150.0], [400.0, 0.0, 150.0]] {
        let nearest = obstacles
            .iter()
            .map(|o| {
                let c: Vec<f64> = (0..3).map(|k| 0.5 * (o["min"][k].as_f64().unwrap() + o["max"][k].as_f64().unwrap())).collect();
                let q = input_from_block * nalgebra::Vector4::new(c[0], c[1], c[2], 1.0);
                ((q.x - truth[0]).powi(2) + (q.y - truth[1]).powi(2) + (q.z - truth[2]).powi(2)).sqrt()
            })
            .fold(f64::INFINITY, f64::min);
        assert!(nearest < 30.0, "robot at {truth:?}: nearest box centre {nearest} mm");
    }
    assert!(obstacles.iter().all(|o| o["points"].as_u64().unwrap() >= 50));
    let text = std::fs::read_to_string(&xml).unwrap();
    assert!(text.contains("<obstacles units=\"mm\" frame=\"block\">") && text.matches("<obstacle ").count() == 6, "{text}");
}

#[test]
fn bad_input_gets_a_clear_message() {
    let dir = tempfile::tempdir().unwrap();
    let empty = dir.path().join("empty.ply");
    write_cloud_file(&empty, &PointCloud::from_positions(Vec::new()), &WriteOptions::default()).unwrap();
    let args = |p: &Path| {
        vec![
            "obstacles".to_string(),
            s(p).to_string(),
            "--stiffener-spacing".into(),
            "600".into(),
            "--stiffener-height".into(),
            "150".into(),
        ]
    };
    let run = |a: Vec<String>| failure(&a.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(run(args(&empty)).contains("finite points"));
    let nan = dir.path().join("nan.ply");
    write_cloud_file(&nan, &PointCloud::from_positions(vec![[f32::NAN; 3]; 1000]), &WriteOptions::default()).unwrap();
    assert!(run(args(&nan)).contains("0 finite points"));
    let mut bad = args(&nan);
    bad[3] = "-600".into();
    assert!(run(bad).contains("stiffener spacing"));
    assert!(failure(&["obstacles", s(&nan), "--stiffener-spacing", "600"]).contains("--stiffener-height"));
}
