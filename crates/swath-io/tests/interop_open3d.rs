//! Independent reader: files written by Swath are opened by Open3D 0.20
//! (tests/interop/check_open3d.py), which must find the same counts, coordinates, normals and
//! triangles. Needs SWATH_PYTHON = a python with open3d; fails with the reason without it.

mod common;

use std::path::{Path, PathBuf};

use common::{corners, full_cloud, tetrahedron};
use serde_json::{json, Value};
use swath_cloud::PointCloud;
use swath_io::WriteOptions;

fn cloud_spec(path: &Path, cloud: &PointCloud) -> Value {
    let valid: Vec<usize> = (0..cloud.len()).filter(|&i| cloud.is_valid(i)).step_by(5).collect();
    let positions: Vec<Value> =
        valid.iter().map(|&i| json!([i, cloud.positions[i][0], cloud.positions[i][1], cloud.positions[i][2]])).collect();
    let normals: Vec<Value> =
        cloud.normals.as_ref().map_or(Vec::new(), |n| valid.iter().map(|&i| json!([i, n[i][0], n[i][1], n[i][2]])).collect());
    json!({ "path": path, "kind": "cloud", "points": cloud.len(), "positions": positions, "normals": normals })
}

fn mesh_spec(path: &Path, mesh: &swath_mesh::TriMesh, vertices: Option<usize>) -> Value {
    let c: Vec<Value> = corners(mesh).iter().enumerate().map(|(t, c)| json!([t, c])).collect();
    let mut spec = json!({ "path": path, "kind": "mesh", "triangles": mesh.triangle_count(), "corners": c });
    if let Some(v) = vertices {
        spec["points"] = json!(v);
    }
    spec
}

#[test]
fn open3d_reads_what_swath_writes() {
    let python = swath_testdata::open3d_python();
    let dir = tempfile::tempdir().unwrap();
    let at = |name: &str| -> PathBuf { dir.path().join(name) };
    // An organised cloud with NaN points and every column (Open3D must skip the extra
    // properties it does not know and keep NaN points in place).
    let full = full_cloud(6, 8, 11);
    let mut simple = PointCloud::from_positions(full.positions.iter().copied().filter(|p| p[0].is_finite()).collect());
    simple.normals = Some(
        simple
            .positions
            .iter()
            .map(|p| {
                let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
                [p[0] / n, p[1] / n, p[2] / n]
            })
            .collect(),
    );
    let mut specs = Vec::new();
    for (name, cloud, ascii) in [
        ("full_bin.ply", &full, false),
        ("full_ascii.ply", &full, true),
        ("full_bin.pcd", &full, false),
        ("full_ascii.pcd", &full, true),
        ("simple_bin.pcd", &simple, false),
        ("simple.xyz", &simple, false),
    ] {
        swath_io::write_cloud_file(&at(name), cloud, &WriteOptions { ascii }).unwrap();
        let mut spec = cloud_spec(&at(name), cloud);
        if name.ends_with(".xyz") {
            spec["normals"] = json!([]); // Open3D reads normals only from .xyzn
        }
        specs.push(spec);
    }
    let mesh = tetrahedron();
    for (name, ascii, vertices) in [
        ("mesh_bin.ply", false, Some(4)),
        ("mesh_ascii.ply", true, Some(4)),
        ("mesh_bin.stl", false, None),
        ("mesh_ascii.stl", true, None),
        ("mesh.obj", false, Some(4)),
    ] {
        swath_io::write_mesh_file(&at(name), &mesh, &WriteOptions { ascii }).unwrap();
        specs.push(mesh_spec(&at(name), &mesh, vertices));
    }
    // Vertex colours (the thickness map's blue → red) as PLY uchar red green blue.
    let colours = [[0, 0, 255], [255, 0, 0], [0, 255, 0], [7, 128, 250]];
    for (name, ascii) in [("mesh_coloured_bin.ply", false), ("mesh_coloured_ascii.ply", true)] {
        swath_io::write_coloured_mesh_file(&at(name), &mesh, &colours, &WriteOptions { ascii }).unwrap();
        let mut spec = mesh_spec(&at(name), &mesh, Some(4));
        spec["colours"] = json!(colours.iter().enumerate().map(|(v, c)| json!([v, c[0], c[1], c[2]])).collect::<Vec<_>>());
        specs.push(spec);
    }
    let sidecar = at("expected.json");
    std::fs::write(&sidecar, serde_json::to_vec_pretty(&json!({ "files": specs })).unwrap()).unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/interop/check_open3d.py");
    let out = std::process::Command::new(&python).arg(&script).arg(&sidecar).output().expect("running the Open3D checker");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    println!("{text}");
    assert!(out.status.success(), "Open3D disagrees with what Swath wrote:\n{text}");
    assert!(text.contains("checked 13 files, 0 mismatches"), "{text}");

    // The checker is not vacuous: one wrong coordinate, one wrong triangle count and one wrong
    // colour fail it.
    specs[0]["positions"][0][1] = json!(12345.5);
    specs[7]["triangles"] = json!(5);
    specs[11]["colours"][3][2] = json!(251);
    let wrong = at("wrong.json");
    std::fs::write(&wrong, serde_json::to_vec(&json!({ "files": specs })).unwrap()).unwrap();
    let out = std::process::Command::new(&python).arg(&script).arg(&wrong).output().expect("running the Open3D checker");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(!out.status.success() && text.contains("3 mismatches"), "{text}");
}

/// `a` within `relative` of `b`; with `relative == 0` the same f32 (the JSON carries f32
/// values as f64, and serde_json may parse them one f64 ulp off).
fn close(a: f64, b: f64, relative: f64) -> bool {
    if relative == 0.0 {
        a as f32 == b as f32
    } else {
        (a - b).abs() <= relative * b.abs().max(1.0)
    }
}

#[test]
fn swath_reads_what_open3d_writes() {
    let python = swath_testdata::open3d_python();
    let dir = tempfile::tempdir().unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/interop/check_open3d.py");
    let out = std::process::Command::new(&python).arg(&script).arg("--write").arg(dir.path()).output().expect("running the Open3D writer");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let expected: Value = serde_json::from_slice(&std::fs::read(dir.path().join("open3d_written.json")).unwrap()).unwrap();
    let triple = |v: &Value| -> [f64; 3] { [0, 1, 2].map(|k| v[k].as_f64().unwrap()) };
    let positions: Vec<[f64; 3]> = expected["positions"].as_array().unwrap().iter().map(triple).collect();
    let normals: Vec<[f64; 3]> = expected["normals"].as_array().unwrap().iter().map(triple).collect();
    let vertices: Vec<[f64; 3]> = expected["vertices"].as_array().unwrap().iter().map(triple).collect();
    let triangles: Vec<[usize; 3]> = expected["triangles"].as_array().unwrap().iter().map(|t| triple(t).map(|i| i as usize)).collect();
    assert!(!positions.is_empty() && normals.len() == positions.len(), "{} positions, {} normals", positions.len(), normals.len());
    assert!(!triangles.is_empty() && !vertices.is_empty());
    let files = expected["files"].as_array().unwrap();
    assert_eq!(files.len(), 9);
    for f in files {
        let path = PathBuf::from(f["path"].as_str().unwrap());
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        // Open3D prints ASCII PLY with 6 significant digits; binary values are the f32s exactly.
        let tol = if name.contains("ascii") { 1e-5 } else { 0.0 };
        let loaded = swath_io::read_any_file(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        if f["kind"] == "cloud" {
            let c = &loaded.cloud;
            assert_eq!(c.len(), positions.len(), "{name}");
            for (got, want) in c.positions.iter().zip(&positions) {
                assert!((0..3).all(|k| close(got[k] as f64, want[k], tol)), "{name}: {got:?} vs {want:?}");
            }
            if f["normals"] == true {
                let n = c.normals.as_ref().unwrap_or_else(|| panic!("{name}: no normals"));
                assert_eq!(n.len(), normals.len(), "{name}: normal count");
                for (got, want) in n.iter().zip(&normals) {
                    assert!((0..3).all(|k| close(got[k] as f64, want[k], tol)), "{name}: normal {got:?} vs {want:?}");
                }
            }
        } else {
            if name.ends_with(".ply") {
                // Open3D writes its vertex colours as uchar red green blue: Swath reads them back.
                let want: Vec<[u8; 3]> = expected["colours"].as_array().unwrap().iter().map(|c| triple(c).map(|v| v as u8)).collect();
                assert_eq!(swath_io::vertex_colours(&loaded.cloud), Some(want), "{name}: vertex colours");
            }
            let mesh = loaded.mesh.unwrap_or_else(|| panic!("{name}: no mesh"));
            assert_eq!(mesh.triangle_count(), triangles.len(), "{name}");
            let got_corners = corners(&mesh);
            assert_eq!(got_corners.len(), triangles.len(), "{name}: corner triples");
            for (got, want) in got_corners.iter().zip(&triangles) {
                for k in 0..3 {
                    let w = vertices[want[k]];
                    assert!((0..3).all(|j| close(got[k][j] as f64, w[j], tol)), "{name}: corner {:?} vs {w:?}", got[k]);
                }
            }
        }
    }
}
