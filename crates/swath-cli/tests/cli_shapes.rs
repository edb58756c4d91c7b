//! `swath shapes` end to end on analytic clouds (a sphere cap, a cylinder patch and a plane,
//! known exactly) and bad input.

#![allow(clippy::unwrap_used)] // test scaffolding: a failed write or scan is a failed test

mod common;

use std::path::Path;

use common::{failure, run_json, s};
use swath_cloud::PointCloud;
use swath_io::{write_cloud_file, WriteOptions};

fn write(path: &Path, positions: Vec<[f32; 3]>) {
    write_cloud_file(path, &PointCloud::from_positions(positions), &WriteOptions::default()).expect("write cloud");
}

/// A sphere cap (R 40 about (10, 20, 30)), a cylinder patch (R 25, axis along y through
/// (200, 0, 0)) and the plane z = −5 under them.
fn scene() -> Vec<[f32; 3]> {
    let mut p = Vec::new();
    for i in 0..60 {
        for j in 0..60 {
            let (a, b) = (i as f64 / 59.0 * std::f64::consts::TAU, j as f64 / 59.0 * 1.2);
            p.push([(10.0 + 40.0 * b.sin() * a.cos()) as f32, (20.0 + 40.0 * b.sin() * a.sin()) as f32, (30.0 + 40.0 * b.cos()) as f32]);
            let c = -1.3 + 2.6 * j as f64 / 59.0; // angle from +z about the axis
            p.push([(200.0 + 25.0 * c.sin()) as f32, (i as f64 * 2.0 - 60.0) as f32, (25.0 * c.cos()) as f32]);
        }
    }
    for i in 0..100 {
        for j in 0..100 {
            p.push([(i as f32) * 4.0 - 100.0, (j as f32) * 4.0 - 150.0, -5.0]);
        }
    }
    p
}

#[test]
fn each_model_is_found_with_its_parameters_in_the_documented_json() {
    let dir = tempfile::tempdir().unwrap();
    let cloud = dir.path().join("scene.ply");
    write(&cloud, scene());
    let out = run_json(&["shapes", s(&cloud), "--model", "sphere", "--threshold", "0.05", "--max-radius", "100"]);
    let sphere = &out["shapes"][0];
    assert_eq!(sphere["model"], "sphere");
    assert!(sphere["inliers"].as_u64().unwrap() >= 3500);
    let c: Vec<f64> = sphere["params"]["center"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert!((sphere["params"]["radius"].as_f64().unwrap() - 40.0).abs() < 1e-3, "{sphere}");
    assert!((c[0] - 10.0).abs() < 1e-3 && (c[1] - 20.0).abs() < 1e-3 && (c[2] - 30.0).abs() < 1e-3, "{sphere}");

    let out = run_json(&["shapes", s(&cloud), "--model", "cylinder", "--threshold", "0.05", "--max-radius", "100"]);
    let cyl = &out["shapes"][0]["params"];
    assert!((cyl["radius"].as_f64().unwrap() - 25.0).abs() < 1e-3, "{cyl}");
    let dir_y = cyl["axis_dir"][1].as_f64().unwrap();
    assert!((dir_y.abs() - 1.0).abs() < 1e-6, "{cyl}");
    assert!((cyl["axis_point"][0].as_f64().unwrap() - 200.0).abs() < 1e-3 && cyl["axis_point"][2].as_f64().unwrap().abs() < 1e-3, "{cyl}");

    let out = run_json(&["shapes", s(&cloud), "--model", "plane", "--threshold", "0.05", "--max-shapes", "2"]);
    let plane = &out["shapes"][0];
    assert_eq!(plane["inliers"], 10_000, "{plane}");
    assert!((plane["params"]["normal"][2].as_f64().unwrap() - 1.0).abs() < 1e-9, "normal toward +z: {plane}");
    assert!((plane["params"]["d"].as_f64().unwrap() - 5.0).abs() < 1e-4, "{plane}");
    let shapes = out["shapes"].as_array().unwrap();
    assert!(shapes.windows(2).all(|w| w[0]["inliers"].as_u64() >= w[1]["inliers"].as_u64()), "largest first");
    // Toward a viewpoint below, the normal turns down.
    let out = run_json(&["shapes", s(&cloud), "--model", "plane", "--threshold", "0.05", "--viewpoint", "0,0,-1000"]);
    assert!((out["shapes"][0]["params"]["normal"][2].as_f64().unwrap() + 1.0).abs() < 1e-9);
}

#[test]
fn bad_input_gets_a_clear_message() {
    let dir = tempfile::tempdir().unwrap();
    let empty = dir.path().join("empty.ply");
    write(&empty, Vec::new());
    assert!(failure(&["shapes", s(&empty), "--model", "plane"]).contains("finite points"));
    let nan = dir.path().join("nan.ply");
    write(&nan, vec![[f32::NAN; 3]; 300]);
    assert!(failure(&["shapes", s(&nan), "--model", "sphere"]).contains("0 finite points"));
    let tiny = dir.path().join("tiny.ply");
    write(&tiny, vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
    assert!(failure(&["shapes", s(&tiny), "--model", "plane"]).contains("finite points"));
    assert!(failure(&["shapes", s(&tiny), "--model", "cone"]).contains("plane, cylinder or sphere"));
    assert!(failure(&["shapes", s(&tiny), "--model", "plane", "--threshold", "-1"]).contains("threshold"));
    assert!(failure(&["shapes", s(&tiny), "--model", "plane", "--viewpoint", "1,2"]).contains("viewpoint"));
    assert!(failure(&["shapes", "/nonexistent.ply", "--model", "plane"]).contains("nonexistent"));
}
