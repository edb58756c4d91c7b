//! `swath mesh delaunay` end to end: a 10 × 10 height field at 1 mm pitch with a 5 mm gap
//! meshes without bridging the gap (PLY and STL out, `--json`), seen from its sensor; and the
//! clear refusals of a mesh as input, a bad edge limit or view direction, all-NaN and
//! collinear clouds.

mod common;

use std::path::Path;

use common::{json, run_json, s, swath};

/// A 10 × 10 grid, z = 0.1 x, 1 mm pitch, the columns x ≥ 5 moved 5 mm further (a gap), the
/// sensor 400 mm above; `z` replaces every height when given (e.g. "nan").
fn field(dir: &Path, name: &str, z: Option<&str>) -> std::path::PathBuf {
    let mut text = String::from(
        "ply\nformat ascii 1.0\nelement vertex 100\nproperty float x\nproperty float y\nproperty float z\n\
         property float sensor_x\nproperty float sensor_y\nproperty float sensor_z\nend_header\n",
    );
    for i in 0..10 {
        for j in 0..10 {
            let x = if i >= 5 { i as f32 + 5.0 } else { i as f32 };
            let height = z.map_or_else(|| format!("{}", 0.1 * x), str::to_string);
            text.push_str(&format!("{x} {j} {height} 7 5 400\n"));
        }
    }
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write");
    path
}

#[test]
fn a_height_field_meshes_without_bridging_its_gap() {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = field(dir.path(), "f.ply", None);
    let out = dir.path().join("m.ply");
    let j = run_json(&["mesh", "delaunay", s(&input), "--out", s(&out)]);
    // Two 5 × 10 halves: 2 × 4 × 9 cells, two triangles each; the gap's triangles dropped.
    assert_eq!(j["vertices"], 100);
    assert_eq!(j["triangles"], 2 * 2 * 4 * 9, "{j}");
    assert!(j["dropped"]["long_edge"].as_u64().expect("dropped") >= 18, "{j}");
    assert!(j["up"][2].as_f64().expect("up") > 0.99, "seen from the sensor above: {j}");
    let info = run_json(&["info", s(&out)]);
    assert_eq!(info["triangles"], 144);
    let stl = dir.path().join("m.stl");
    let (ok, stdout, stderr) = swath(&["mesh", "delaunay", s(&input), "--out", s(&stl), "--max-edge", "10"]);
    assert!(ok && stdout.contains("mesh delaunay"), "{stderr}");
    assert_eq!(run_json(&["info", s(&stl)])["triangles"], 2 * 9 * 9, "a 10 mm limit bridges the 6 mm gap");
}

#[test]
fn bad_input_is_refused_clearly() {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = field(dir.path(), "f.ply", None);
    let out = dir.path().join("m.ply");
    let mesh = dir.path().join("mesh.ply");
    run_json(&["mesh", "delaunay", s(&input), "--out", s(&mesh)]);
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec![s(&mesh).into()], "is a mesh"),
        (vec![s(&input).into(), "--max-edge".into(), "0".into()], "max edge"),
        (vec![s(&input).into(), "--max-edge".into(), "-1".into()], "max edge"),
        (vec![s(&input).into(), "--up".into(), "0,0,0".into()], "view direction"),
        (vec![s(&input).into(), "--up".into(), "1,2".into()], "--up"),
        (vec![s(&field(dir.path(), "nan.ply", Some("nan"))).into()], "none of the cloud's 100 points is finite"),
    ];
    for (args, needle) in cases {
        let mut all = vec!["mesh", "delaunay"];
        all.extend(args.iter().map(String::as_str));
        all.extend(["--out", s(&out), "--json"]);
        let (ok, stdout, stderr) = swath(&all);
        assert!(!ok && stderr.contains(needle) && !stderr.contains("panicked"), "{all:?}: {stderr}");
        assert_eq!(json(&stdout)["kind"], "failure");
    }
    let line = dir.path().join("line.ply");
    std::fs::write(
        &line,
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n2 0 0\n",
    )
    .expect("write");
    let (ok, _, stderr) = swath(&["mesh", "delaunay", s(&line), "--out", s(&out)]);
    assert!(!ok && stderr.contains("nothing to triangulate"), "{stderr}");
}
