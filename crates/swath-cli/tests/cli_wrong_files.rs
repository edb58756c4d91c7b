//! Every command given the wrong kind of file: a mesh where a point cloud is needed, a cloud
//! where a mesh is needed, a cloud without sensor positions where rays are needed, a cloud where
//! a session is needed. Each is exit 1 (the work failed; `"kind": "failure"` with `--json`) with
//! a message that names the file, what was wrong with it and what the command takes instead.

mod common;

use std::path::{Path, PathBuf};

use common::{json, s, swath_code};

/// A 2 × 2 mm tent of four triangles as an ASCII PLY with faces.
fn mesh_ply(dir: &Path) -> PathBuf {
    let text = "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n\
                element face 4\nproperty list uchar int vertex_indices\nend_header\n\
                0 0 0\n2 0 0\n2 2 0\n0 2 0\n1 1 0.5\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n";
    let path = dir.join("tent.ply");
    std::fs::write(&path, text).expect("write mesh");
    path
}

/// The same tent as an ASCII STL.
fn mesh_stl(dir: &Path) -> PathBuf {
    let v = [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [2.0, 2.0, 0.0], [0.0, 2.0, 0.0], [1.0, 1.0, 0.5]];
    let mut text = String::from("solid tent\n");
    for [a, b, c] in [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]] {
        text.push_str("facet normal 0 0 1\nouter loop\n");
        for i in [a, b, c] {
            let p: [f64; 3] = v[i];
            text.push_str(&format!("vertex {} {} {}\n", p[0], p[1], p[2]));
        }
        text.push_str("endloop\nendfacet\n");
    }
    text.push_str("endsolid tent\n");
    let path = dir.join("tent.stl");
    std::fs::write(&path, text).expect("write stl");
    path
}

/// A 40 × 40 grid of points (0.2 mm apart) on a curved patch; with sensor positions 100 mm
/// above when `sensor`.
fn cloud(dir: &Path, name: &str, sensor: bool) -> PathBuf {
    let extra = if sensor { "property float sensor_x\nproperty float sensor_y\nproperty float sensor_z\n" } else { "" };
    let mut text =
        format!("ply\nformat ascii 1.0\nelement vertex 1600\nproperty float x\nproperty float y\nproperty float z\n{extra}end_header\n");
    for i in 0..40 {
        for j in 0..40 {
            let (x, y) = (i as f32 * 0.2, j as f32 * 0.2);
            let z = 0.05 * x * x - 0.03 * y * y;
            text.push_str(&format!("{x} {y} {z}"));
            text.push_str(if sensor { " 4 4 100\n" } else { "\n" });
        }
    }
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write cloud");
    path
}

/// Runs `swath ARGS… --json`: it must fail with exit 1, a failure JSON, and a message on stderr
/// that holds every one of `needles`.
fn refused(args: &[&str], needles: &[&str]) {
    let mut all = args.to_vec();
    all.push("--json");
    let (code, stdout, stderr) = swath_code(&all);
    assert_eq!(code, Some(1), "{args:?}: {stderr}");
    assert_eq!(json(&stdout)["kind"], "failure", "{stdout}");
    for needle in needles {
        assert!(stderr.contains(needle), "{args:?}: «{needle}» not in: {stderr}");
    }
    assert!(!stderr.contains("panicked"), "{stderr}");
}

struct Files {
    dir: tempfile::TempDir,
    out: PathBuf,
    stl: PathBuf,
    mesh_ply: PathBuf,
    bare: PathBuf,
    sweep: PathBuf,
}

fn files() -> Files {
    let dir = tempfile::tempdir().expect("tempdir");
    Files {
        out: dir.path().join("out.ply"),
        stl: mesh_stl(dir.path()),
        mesh_ply: mesh_ply(dir.path()),
        bare: cloud(dir.path(), "bare.ply", false),
        sweep: cloud(dir.path(), "sweep.ply", true),
        dir,
    }
}

#[test]
fn mesh_tsdf_given_a_mesh_says_it_needs_clouds_with_sensor_positions_and_where_they_come_from() {
    let f = files();
    for mesh in [&f.stl, &f.mesh_ply] {
        refused(
            &["mesh", "tsdf", s(mesh), "--out", s(&f.out)],
            &[s(mesh), "is a mesh (4 triangles), not a point cloud", "sensor positions", "swath build"],
        );
    }
    refused(&["mesh", "tsdf", s(&f.sweep), s(&f.stl), "--out", s(&f.out)], &[s(&f.stl), "is a mesh"]);
    refused(&["mesh", "tsdf", s(&f.bare), "--out", s(&f.out)], &[s(&f.bare), "has no sensor positions", "swath build", "--viewpoint"]);
}

#[test]
fn mesh_grid_given_a_mesh_asks_for_a_sweep() {
    let f = files();
    refused(&["mesh", "grid", s(&f.stl), "--out", s(&f.out)], &["is a mesh", "one sweep as the profiler wrote it"]);
}

#[test]
fn register_icp_given_a_mesh_points_to_register_cad() {
    let f = files();
    refused(&["register", "icp", s(&f.stl), s(&f.sweep), "--max-dist", "1.0"], &[s(&f.stl), "is a mesh", "swath register cad"]);
    refused(&["register", "icp", s(&f.sweep), s(&f.mesh_ply), "--max-dist", "1.0"], &[s(&f.mesh_ply), "is a mesh", "swath register cad"]);
}

#[test]
fn register_multiway_refuses_meshes_and_clouds_without_sensor_positions_by_name() {
    let f = files();
    refused(&["register", "multiway", s(&f.sweep), s(&f.stl)], &[s(&f.stl), "is a mesh", "sensor positions"]);
    refused(&["register", "multiway", s(&f.sweep), s(&f.bare)], &[s(&f.bare), "has no sensor positions", "swath build"]);
}

#[test]
fn commands_that_need_a_mesh_refuse_a_cloud() {
    let f = files();
    refused(&["register", "cad", s(&f.sweep), s(&f.bare)], &[s(&f.bare), "no triangles", "STL, OBJ or PLY with faces"]);
    refused(&["deviation", s(&f.sweep), s(&f.bare), "--no-fit"], &[s(&f.bare), "no triangles"]);
    refused(&["smooth", "taubin", s(&f.sweep), "--out", s(&f.out)], &[s(&f.sweep), "no triangles", "needs a mesh"]);
    refused(&["demo", "--scene", s(&f.sweep), "--out", s(&f.dir.path().join("demo"))], &["--scene", "a mesh file"]);
    let mcap = f.dir.path().join("s.mcap");
    refused(&["simulate", "--scene", s(&f.bare), "--out", s(&mcap)], &["--scene", "a mesh file"]);
}

#[test]
fn normals_of_a_mesh_without_sensor_positions_ask_for_a_viewpoint() {
    let f = files();
    refused(&["normals", s(&f.stl), "--out", s(&f.out)], &[s(&f.stl), "no sensor positions", "--viewpoint"]);
}

#[test]
fn commands_that_need_a_session_refuse_a_cloud_before_parsing_it() {
    let f = files();
    refused(
        &["build", s(&f.sweep), "--out", s(&f.out)],
        &[s(&f.sweep), "is not an MCAP session but a .ply cloud or mesh file", "swath simulate"],
    );
    refused(&["calibrate", "scene", s(&f.stl), s(&f.sweep)], &["is not an MCAP session", "swath simulate"]);
    refused(&["calibrate", "time", s(&f.bare)], &["is not an MCAP session"]);
}
