//! `swath mesh tsdf` end to end: two half-sphere clouds (each point seen from 300 mm along its
//! outward normal) fuse into one closed, welded, outward-facing sphere on the true radius,
//! written as binary PLY with shared vertices; clear errors on bad input.

mod common;

use std::path::{Path, PathBuf};

use common::{failure, json, s, swath};

const RADIUS: f32 = 10.0;

/// Writes an ASCII PLY of the points of a Fibonacci sphere (radius 10 mm at the origin) with
/// `keep(p)`, each with its sensor 300 mm out along its normal (or without sensor columns).
fn half_sphere(path: &Path, keep: impl Fn([f32; 3]) -> bool, with_sensor: bool) -> PathBuf {
    let n = 40_000;
    let golden = std::f32::consts::PI * (3.0 - 5f32.sqrt());
    let mut rows = Vec::new();
    for i in 0..n {
        let z = 1.0 - 2.0 * (i as f32 + 0.5) / n as f32;
        let r = (1.0 - z * z).sqrt();
        let u = [r * (golden * i as f32).cos(), r * (golden * i as f32).sin(), z];
        let p = u.map(|x| x * RADIUS);
        if keep(p) {
            let q = u.map(|x| x * (RADIUS + 300.0));
            rows.push(if with_sensor {
                format!("{} {} {} {} {} {}", p[0], p[1], p[2], q[0], q[1], q[2])
            } else {
                format!("{} {} {}", p[0], p[1], p[2])
            });
        }
    }
    let sensor = if with_sensor { "property float sensor_x\nproperty float sensor_y\nproperty float sensor_z\n" } else { "" };
    let text = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n{sensor}end_header\n{}\n",
        rows.len(),
        rows.join("\n")
    );
    std::fs::write(path, text).expect("write ply");
    path.to_path_buf()
}

#[test]
fn two_half_spheres_fuse_into_one_closed_sphere() {
    let dir = tempfile::tempdir().expect("tempdir");
    let a = half_sphere(&dir.path().join("a.ply"), |p| p[0] >= -1.0, true);
    let b = half_sphere(&dir.path().join("b.ply"), |p| p[0] <= 1.0, true);
    let out = dir.path().join("mesh.ply");
    let (ok, stdout, stderr) = swath(&["mesh", "tsdf", s(&a), s(&b), "--out", s(&out), "--voxel", "0.25", "--json"]);
    assert!(ok, "{stderr}");
    let r = json(&stdout);
    println!("{r}");
    assert_eq!(r["inputs"].as_array().map(Vec::len), Some(2));
    assert!(r["points"].as_u64() > Some(40_000));
    assert_eq!(r["truncation_mm"].as_f64(), Some(0.75));
    assert!(std::fs::read(&out).expect("mesh").starts_with(b"ply\nformat binary_little_endian 1.0\n"));
    let loaded = swath_io::read_any_file(&out).expect("read back");
    let mesh = loaded.mesh.expect("triangles");
    assert_eq!(r["triangles"].as_u64(), Some(mesh.triangles.len() as u64));
    let t = swath_mesh::topology(&mesh);
    assert!(t.is_closed() && t.is_consistently_oriented(), "{t:?}");
    // Welded: a closed mesh of genus 0 has V − E + F = 2.
    assert_eq!(mesh.vertices.len() as i64 - t.edges as i64 + mesh.triangles.len() as i64, 2);
    let worst = mesh.vertices.iter().map(|v| ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() - RADIUS).abs()).fold(0.0, f32::max);
    assert!(worst < 0.02, "every vertex on the sphere: worst {worst} mm");
    let outward = (0..mesh.triangles.len()).all(|i| {
        let n = mesh.face_normal(i);
        let c = mesh.vertices[mesh.triangles[i][0] as usize];
        n[0] * c[0] + n[1] * c[1] + n[2] * c[2] > 0.0
    });
    assert!(outward, "triangles face the sensors (outward)");
    // The table names what was done.
    let (ok, stdout, stderr) = swath(&["mesh", "tsdf", s(&a), s(&b), "--out", s(&dir.path().join("m.stl"))]);
    assert!(ok, "{stderr}");
    for word in ["points fused", "blocks (8³)", "triangles", "peak memory"] {
        assert!(stdout.contains(word), "{word}: {stdout}");
    }
}

#[test]
fn bad_input_is_refused_with_the_reason() {
    let dir = tempfile::tempdir().expect("tempdir");
    let a = half_sphere(&dir.path().join("a.ply"), |_| true, true);
    let bare = half_sphere(&dir.path().join("bare.ply"), |_| true, false);
    let out = dir.path().join("mesh.ply");
    let e = failure(&["mesh", "tsdf", s(&a), s(&bare), "--out", s(&out)]);
    assert!(e.contains("bare.ply") && e.contains("no sensor positions"), "{e}");
    let e = failure(&["mesh", "tsdf", s(&a), "--out", s(&out), "--voxel", "0"]);
    assert!(e.contains("voxel (mm) = 0"), "{e}");
    let e = failure(&["mesh", "tsdf", s(&a), "--out", s(&out), "--voxel", "0.5", "--truncation", "0.4"]);
    assert!(e.contains("truncation (mm) = 0.4") && e.contains("> the voxel size 0.5 mm"), "{e}");
    let e = failure(&["mesh", "tsdf", s(&dir.path().join("missing*.ply")), "--out", s(&out)]);
    assert!(e.contains("no file matches"), "{e}");
    let e = failure(&["mesh", "tsdf", s(&a), "--out", s(&out), "--viewpoint", "1,2"]);
    assert!(e.contains("--viewpoint"), "{e}");
    // With a viewpoint, the cloud without sensor positions fuses (the cap facing it).
    let (ok, _, stderr) = swath(&["mesh", "tsdf", s(&bare), "--out", s(&out), "--viewpoint", "0,0,300", "--json"]);
    assert!(ok, "{stderr}");
    assert!(!out.with_extension("tmp").exists());
}
