//! `swath demo` end to end, scaled down (coarser profile spacing, fewer samples) so it runs in
//! the test profile; the full-size run is a benchmark (BENCHMARKS.md).

mod common;
use common::swath;

use std::path::Path;

fn info(path: &Path) -> serde_json::Value {
    let (ok, stdout, stderr) = swath(&["info", path.to_str().expect("utf8"), "--json"]);
    assert!(ok, "{stderr}");
    serde_json::from_str(&stdout).expect("json")
}

#[test]
fn demo_writes_scene_sweeps_cloud_and_an_accurate_summary() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out");
    let (ok, _, stderr) = swath(&["demo", "--out", out.to_str().expect("utf8"), "--spacing-mm", "3", "--samples", "320", "--json"]);
    assert!(ok, "{stderr}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary")).expect("json");
    assert_eq!(summary["sweeps"].as_array().expect("sweeps").len(), 6);
    let scene = info(&out.join("scene.stl"));
    assert!(scene["triangles"].as_u64().expect("triangles") > 100);
    let mut total = 0;
    for i in 0..6 {
        let sweep = info(&out.join(format!("sweep_{i}.ply")));
        let attributes: Vec<&str> = sweep["attributes"].as_array().expect("attributes").iter().filter_map(|v| v.as_str()).collect();
        assert!(attributes.contains(&"sensor_position"), "sweep {i}: {attributes:?}");
        assert!(attributes.contains(&"scan_id"), "sweep {i}: {attributes:?}");
        let points = sweep["points"].as_u64().expect("points");
        assert!(points > 1000, "sweep {i} saw the part: {points} points");
        assert_eq!(points, summary["sweeps"][i]["valid_points"].as_u64().expect("valid"));
        total += points;
    }
    assert_eq!(info(&out.join("cloud.ply"))["points"].as_u64(), Some(total));
    // The profiler's range noise is σ = 0.02 mm along the ray and the pose stream jitters by
    // 0.1 ms at 100 mm/s (0.01 mm): the points must sit on the true surface at that level.
    let rms = summary["accuracy"]["rms_mm"].as_f64().expect("rms");
    assert!(rms > 0.005 && rms < 0.05, "RMS to the true surface {rms} mm");
    assert_eq!(summary["sweeps"][0]["unposed_profiles"], 0);
}

#[test]
fn demo_on_a_user_mesh_about_a_given_centre() {
    let dir = tempfile::tempdir().expect("tempdir");
    // A 100 mm cube, top face at z = 50, written by hand as ASCII STL (12 triangles).
    let (lo, hi) = (-50.0f32, 50.0f32);
    let v = |i: u32| [if i & 1 == 0 { lo } else { hi } + 800.0, if i & 2 == 0 { lo } else { hi }, if i & 4 == 0 { lo } else { hi }];
    let faces = [
        [0, 2, 1],
        [1, 2, 3],
        [4, 5, 6],
        [5, 7, 6],
        [0, 1, 4],
        [1, 5, 4],
        [2, 6, 3],
        [3, 6, 7],
        [0, 4, 2],
        [2, 4, 6],
        [1, 3, 5],
        [3, 7, 5],
    ];
    let mut stl = String::from("solid cube\n");
    for f in faces {
        stl.push_str("facet normal 0 0 0\nouter loop\n");
        for i in f {
            let p = v(i);
            stl.push_str(&format!("vertex {} {} {}\n", p[0], p[1], p[2]));
        }
        stl.push_str("endloop\nendfacet\n");
    }
    stl.push_str("endsolid cube\n");
    let part = dir.path().join("cube.stl");
    std::fs::write(&part, stl).expect("write stl");
    let out = dir.path().join("out");
    let (ok, _, stderr) = swath(&[
        "demo",
        "--scene",
        part.to_str().expect("utf8"),
        "--center",
        "800,0,50",
        "--out",
        out.to_str().expect("utf8"),
        "--spacing-mm",
        "5",
        "--samples",
        "200",
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary")).expect("json");
    assert_eq!(summary["center_mm"], serde_json::json!([800.0, 0.0, 50.0]));
    assert!(summary["valid_points"].as_u64().expect("points") > 1000);
    assert!(summary["accuracy"]["rms_mm"].as_f64().expect("rms") < 0.05);
}

#[test]
fn demo_rejects_an_unknown_scene_and_a_bad_centre() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out");
    let (ok, _, stderr) = swath(&["demo", "--scene", "no-such-scene", "--out", out.to_str().expect("utf8")]);
    assert!(!ok);
    assert!(stderr.contains("steel-node"), "lists the built-in scenes: {stderr}");
    let (ok, _, stderr) = swath(&["demo", "--center", "1,2", "--out", out.to_str().expect("utf8")]);
    assert!(!ok);
    assert!(stderr.contains("X,Y,Z"), "{stderr}");
}
