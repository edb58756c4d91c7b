//! `swath obstacles` end to end on the twin's double hull scanned by its rotating LiDAR
//! at the nominal position (σ = 10 mm, the twin's shared capture): the documented JSON, every
//! placed obstacle's box centre within 30 mm of the box of its visible surfaces, XML written;
//! bad input.

#![allow(clippy::unwrap_used)] // test scaffolding: a failed write or scan is a failed test

mod common;

use std::path::Path;

use common::{failure, run_json, s};
use swath_cloud::PointCloud;
use swath_geom::Matrix4;
use swath_io::{write_cloud_file, WriteOptions};
use swath_twin::double_hull_cloud;

/// The twin's shared capture (nominal LiDAR position, σ = 10 mm) written as PLY (positions
/// and sensor positions); the truth boxes of its obstacles, base frame.
fn write_scan(path: &Path) -> Vec<swath_twin::ObstacleTruth> {
    let capture = double_hull_cloud(10.0, 9).unwrap();
    write_cloud_file(path, &capture.cloud, &WriteOptions::default()).unwrap();
    capture.obstacles
}

#[test]
fn the_double_hulls_obstacles_come_out_as_boxes_in_the_block_frame() {
    let dir = tempfile::tempdir().unwrap();
    let (cloud, xml) = (dir.path().join("hull.ply"), dir.path().join("hull.xml"));
    let truth = write_scan(&cloud);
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
    for truth in &truth {
        let c = truth.centre();
        let nearest = obstacles
            .iter()
            .map(|o| {
                let b: Vec<f64> = (0..3).map(|k| 0.5 * (o["min"][k].as_f64().unwrap() + o["max"][k].as_f64().unwrap())).collect();
                let q = input_from_block * nalgebra::Vector4::new(b[0], b[1], b[2], 1.0);
                ((q.x - c[0]).powi(2) + (q.y - c[1]).powi(2) + (q.z - c[2]).powi(2)).sqrt()
            })
            .fold(f64::INFINITY, f64::min);
        assert!(nearest < 30.0, "{}: nearest box centre {nearest} mm from the truth's {c:?}", truth.name);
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
