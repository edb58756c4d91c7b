//! Per-vertex colours: a coloured mesh written as PLY (binary and ASCII) reads back with the
//! same colours and triangles; formats without colours refuse; a wrong colour count is an error.
//! (Open3D reading them: interop_open3d.rs.)

#![allow(clippy::unwrap_used)] // test scaffolding

mod common;

use common::tetrahedron;
use swath_io::{vertex_colours, write_coloured_mesh_file, Error, WriteOptions};

const COLOURS: [[u8; 3]; 4] = [[0, 0, 255], [255, 0, 0], [0, 255, 0], [7, 128, 250]];

#[test]
fn a_coloured_ply_mesh_reads_back_with_its_colours() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = tetrahedron();
    for ascii in [false, true] {
        let path = dir.path().join(if ascii { "a.ply" } else { "b.ply" });
        write_coloured_mesh_file(&path, &mesh, &COLOURS, &WriteOptions { ascii }).unwrap();
        let text = String::from_utf8_lossy(&std::fs::read(&path).unwrap()).to_string();
        assert!(text.contains("property uchar red\nproperty uchar green\nproperty uchar blue\n"), "{text}");
        let loaded = swath_io::read_any_file(&path).unwrap();
        assert_eq!(vertex_colours(&loaded.cloud).as_deref(), Some(&COLOURS[..]));
        assert_eq!(loaded.mesh.unwrap().triangles, mesh.triangles);
    }
}

#[test]
fn colours_are_refused_where_they_cannot_go() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = tetrahedron();
    for name in ["m.stl", "m.obj"] {
        let path = dir.path().join(name);
        let err = write_coloured_mesh_file(&path, &mesh, &COLOURS, &WriteOptions::default()).unwrap_err();
        assert!(matches!(err, Error::WouldLose { .. }) && err.to_string().contains("red"), "{name}: {err}");
        assert!(!path.exists(), "{name}: nothing written");
    }
    let err = write_coloured_mesh_file(&dir.path().join("m.ply"), &mesh, &COLOURS[..3], &WriteOptions::default()).unwrap_err();
    assert!(err.to_string().contains("'colour' has 3 values but the cloud has 4 points"), "{err}");
    // A cloud without colour scalars, or with a channel that is not whole bytes, has none.
    let mut cloud = swath_io::cloud_of_mesh(&mesh);
    assert_eq!(vertex_colours(&cloud), None);
    swath_io::set_vertex_colours(&mut cloud, &COLOURS).unwrap();
    cloud.scalars[0].values[1] = 0.5;
    assert_eq!(vertex_colours(&cloud), None);
}
