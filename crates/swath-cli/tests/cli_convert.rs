//! `swath convert` end to end: lossless where the target format can hold everything, a
//! refusal naming what would be lost otherwise, `--drop-attributes` to confirm, empty inputs
//! and OS errors reported once.

mod common;

use common::{json, s, swath};

/// An ASCII STL tetrahedron (four facets, mm).
const TETRAHEDRON_STL: &str = "solid t\n\
 facet normal 0 0 -1\n outer loop\n vertex 0 0 0\n vertex 0 10 0\n vertex 10 0 0\n endloop\n endfacet\n\
 facet normal 0 -1 0\n outer loop\n vertex 0 0 0\n vertex 10 0 0\n vertex 0 0 10\n endloop\n endfacet\n\
 facet normal -1 0 0\n outer loop\n vertex 0 0 0\n vertex 0 0 10\n vertex 0 10 0\n endloop\n endfacet\n\
 facet normal 1 1 1\n outer loop\n vertex 10 0 0\n vertex 0 10 0\n vertex 0 0 10\n endloop\n endfacet\nendsolid t\n";

/// A 2 × 2 organised ASCII PLY with normals, row, col and sensor positions.
const ORGANISED_PLY: &str = "ply\nformat ascii 1.0\nobj_info organised 2 2\nelement vertex 4\n\
property float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\n\
property uint row\nproperty uint col\nproperty float sensor_x\nproperty float sensor_y\nproperty float sensor_z\nend_header\n\
0 0 1 0 0 1 0 0 0 0 400\n1 0 1 0 0 1 0 1 0 0 400\n0 1 1 0 0 1 1 0 0 1 400\n1 1 1 0 0 1 1 1 0 1 400\n";

fn info(path: &std::path::Path) -> serde_json::Value {
    let (ok, stdout, stderr) = swath(&["info", s(path), "--json"]);
    assert!(ok, "{stderr}");
    json(&stdout)
}

#[test]
fn stl_to_model_file_keeps_the_triangles() {
    let dir = tempfile::tempdir().expect("tempdir");
    let stl = dir.path().join("scene.stl");
    let xml = dir.path().join("scene.xml");
    std::fs::write(&stl, TETRAHEDRON_STL).expect("write");
    let (ok, _, stderr) = swath(&["convert", s(&stl), s(&xml)]);
    assert!(ok, "{stderr}");
    let i = info(&xml);
    assert_eq!(i["points"], 4);
    assert_eq!(i["triangles"], 4);
}

#[test]
fn organised_cloud_to_model_file_keeps_every_attribute_and_the_grid() {
    let dir = tempfile::tempdir().expect("tempdir");
    let ply = dir.path().join("c.ply");
    let xml = dir.path().join("c.xml");
    std::fs::write(&ply, ORGANISED_PLY).expect("write");
    let (ok, _, stderr) = swath(&["convert", s(&ply), s(&xml)]);
    assert!(ok, "{stderr}");
    let i = info(&xml);
    assert_eq!(i["points"], 4);
    assert_eq!(i["attributes"], serde_json::json!(["normal", "row", "col", "sensor_position"]));
    assert_eq!(i["organised"], serde_json::json!({ "rows": 2, "cols": 2 }));
    assert_eq!(i["bounds_mm"]["max"], serde_json::json!([1.0, 1.0, 1.0]));
}

#[test]
fn obj_refuses_what_it_cannot_hold_until_drop_attributes_confirms() {
    let dir = tempfile::tempdir().expect("tempdir");
    let ply = dir.path().join("c.ply");
    let obj = dir.path().join("c.obj");
    std::fs::write(&ply, ORGANISED_PLY).expect("write");
    let lost = "attribute 'row', attribute 'col', attribute 'sensor_position' and the organised grid (2 rows × 2 cols)";
    let (ok, _, stderr) = swath(&["convert", s(&ply), s(&obj)]);
    assert!(!ok);
    assert_eq!(
        stderr.trim(),
        format!("error: OBJ cannot hold {lost} of {}; pass --drop-attributes to convert without them", ply.display())
    );
    assert!(!obj.exists(), "nothing written");

    let (ok, _, stderr) = swath(&["convert", s(&ply), s(&obj), "--drop-attributes"]);
    assert!(ok, "{stderr}");
    assert!(stderr.contains(&format!("dropped (--drop-attributes): {lost}")), "{stderr}");
    let i = info(&obj);
    assert_eq!(i["points"], 4);
    assert_eq!(i["attributes"], serde_json::json!(["normal"]));
    assert_eq!(i["organised"], serde_json::Value::Null);

    let (ok, stdout, stderr) = swath(&["convert", s(&ply), s(&dir.path().join("d.obj")), "--drop-attributes", "--json"]);
    assert!(ok, "{stderr}");
    let dropped = json(&stdout)["dropped"].clone();
    assert_eq!(
        dropped,
        serde_json::json!(["attribute 'row'", "attribute 'col'", "attribute 'sensor_position'", "the organised grid (2 rows × 2 cols)"])
    );
}

#[test]
fn mesh_to_a_points_only_format_names_the_triangles() {
    let dir = tempfile::tempdir().expect("tempdir");
    let stl = dir.path().join("m.stl");
    std::fs::write(&stl, TETRAHEDRON_STL).expect("write");
    let (ok, _, stderr) = swath(&["convert", s(&stl), s(&dir.path().join("m.pcd"))]);
    assert!(!ok);
    assert!(stderr.contains("PCD cannot hold 4 triangles of"), "{stderr}");
    let (ok, _, stderr) = swath(&["convert", s(&stl), s(&dir.path().join("m.pcd")), "--drop-attributes"]);
    assert!(ok, "{stderr}");
    assert!(stderr.contains("dropped (--drop-attributes): 4 triangles"), "{stderr}");
    assert_eq!(info(&dir.path().join("m.pcd"))["points"], 4);
}

#[test]
fn empty_text_inputs_are_errors_naming_the_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (name, text) in [("empty.xyz", ""), ("header.csv", "x,y,z\n"), ("blank.txt", "\n"), ("novertex.obj", "# nothing\n")] {
        let path = dir.path().join(name);
        std::fs::write(&path, text).expect("write");
        let (ok, _, stderr) = swath(&["convert", s(&path), s(&dir.path().join("out.ply"))]);
        assert!(!ok, "{name}");
        assert!(stderr.contains(&path.display().to_string()), "{name}: {stderr}");
        assert!(stderr.contains("expected at least one"), "{name}: {stderr}");
        assert!(!dir.path().join("out.ply").exists());
    }
}

#[test]
fn os_errors_are_printed_once() {
    let dir = tempfile::tempdir().expect("tempdir");
    let missing = dir.path().join("missing.ply");
    let (ok, _, stderr) = swath(&["convert", s(&missing), s(&dir.path().join("out.ply"))]);
    assert!(!ok);
    assert_eq!(stderr.trim(), format!("error: cannot open {}: No such file or directory (os error 2)", missing.display()));
    let xyz = dir.path().join("a.xyz");
    std::fs::write(&xyz, "1 2 3\n").expect("write");
    let out = dir.path().join("no/such/dir/out.ply");
    let (ok, _, stderr) = swath(&["convert", s(&xyz), s(&out)]);
    assert!(!ok);
    // The output is checked before any work (preflight), so the missing folder is named once.
    let folder = dir.path().join("no/such/dir");
    assert_eq!(stderr.trim(), format!("error: OUTPUT {}: the folder {} does not exist", out.display(), folder.display()));
}
