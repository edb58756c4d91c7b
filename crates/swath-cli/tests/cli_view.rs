//! `swath view` end to end: the scene list against the files the test wrote, clear errors for
//! files it cannot show, and the page in headless Chromium (tests/view/browser.py drives it
//! through Playwright; needs SWATH_PYTHON with playwright + open3d, and /usr/bin/chromium).
//! Screenshots are kept in the target folder's `view-screenshots/`.

mod common;

use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

use common::{failure, s};
use serde_json::{json, Value};
use swath_cloud::PointCloud;
use swath_io::WriteOptions;
use swath_mesh::TriMesh;

/// The plane z = 0.5·x over x, y = 0 … 199 mm at 1 mm: 40 000 points, intensity 4000 − 20·x
/// (high where the plane is low).
fn plane() -> PointCloud {
    let positions: Vec<[f32; 3]> = (0..40_000).map(|i| [(i % 200) as f32, (i / 200) as f32, 0.5 * (i % 200) as f32]).collect();
    let intensity = positions.iter().map(|p| (4000.0 - 20.0 * p[0]) as u16).collect();
    PointCloud { intensity: Some(intensity), ..PointCloud::from_positions(positions) }
}

/// The scene's files in `dir`: cloud, green mesh square, seams, obstacles, plan (module docs of
/// swath-view's overlays for the shapes); paths in that order.
fn write_scene(dir: &Path) -> Vec<PathBuf> {
    let cloud = dir.join("plane.ply");
    swath_io::write_cloud_file(&cloud, &plane(), &WriteOptions::default()).expect("cloud");
    let mesh = dir.join("square.ply");
    let square = TriMesh {
        vertices: vec![[230.0, 100.0, 60.0], [280.0, 100.0, 60.0], [280.0, 100.0, 100.0], [230.0, 100.0, 100.0]],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        vertex_normals: None,
    };
    swath_io::write_coloured_mesh_file(&mesh, &square, &[[0, 200, 0]; 4], &WriteOptions::default()).expect("mesh");
    let seams = dir.join("seams.json");
    let seam =
        json!({"seams": [{"kind": "fillet", "points": [[20, 100, 130], [100, 100, 130], [180, 100, 130]], "closed": false}], "stats": {}});
    std::fs::write(&seams, seam.to_string()).expect("seams");
    // block_from_input shifts x by −250: the block-frame box 0 … 50 × 80 … 120 × 0 … 40 is
    // 250 … 300 in the input frame.
    let boxes = dir.join("obstacles.json");
    let obstacles = json!({"block_from_input": [[1, 0, 0, -250], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
        "obstacles": [{"min": [0, 80, 0], "max": [50, 120, 40], "points": 100}]});
    std::fs::write(&boxes, obstacles.to_string()).expect("obstacles");
    let plan = dir.join("PLAN.json");
    let down = |x: f64| json!({"pose": [[1, 0, 0, x], [0, -1, 0, 100], [0, 0, -1, 170], [0, 0, 0, 1]], "profiles": 10});
    std::fs::write(&plan, json!({"targets": [down(50.0), down(100.0), down(150.0)]}).to_string()).expect("plan");
    vec![cloud, mesh, seams, boxes, plan]
}

/// A running `swath view`, stopped when dropped.
struct Viewer {
    child: Child,
    url: String,
}

impl Drop for Viewer {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn start(files: &[PathBuf]) -> Viewer {
    let mut args: Vec<&str> = vec!["view"];
    args.extend(files.iter().map(|p| s(p)));
    args.extend(["--port", "0"]);
    let mut child = Command::new(env!("CARGO_BIN_EXE_swath"))
        .args(&args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run swath view");
    let mut line = String::new();
    BufReader::new(child.stdout.take().expect("stdout")).read_line(&mut line).expect("first line");
    if !line.starts_with("http://") {
        let mut err = String::new();
        let _ = child.stderr.take().expect("stderr").read_to_string(&mut err);
        panic!("swath view printed {line:?}, stderr: {err}");
    }
    Viewer { child, url: line.trim().to_string() }
}

/// GET `path` from `url` (HTTP/1.0 on a plain socket): the body.
fn get(url: &str, path: &str) -> String {
    let host = url.trim_start_matches("http://").trim_end_matches('/');
    let mut stream = std::net::TcpStream::connect(host).expect("connect");
    write!(stream, "GET {path} HTTP/1.0\r\nHost: {host}\r\n\r\n").expect("request");
    let mut text = String::new();
    stream.read_to_string(&mut text).expect("response");
    let (head, body) = text.split_once("\r\n\r\n").expect("HTTP response");
    assert!(head.starts_with("HTTP/1.0 200") || head.starts_with("HTTP/1.1 200"), "{path}: {head}");
    body.to_string()
}

fn item<'a>(scene: &'a Value, name: &str) -> &'a Value {
    scene["items"].as_array().expect("items").iter().find(|i| i["name"] == name).unwrap_or_else(|| panic!("no {name} in {scene}"))
}

fn bounds(v: &Value) -> ([f64; 3], [f64; 3]) {
    let f = |a: &Value| -> [f64; 3] { std::array::from_fn(|k| a[k].as_f64().expect("number")) };
    (f(&v["bounds"]["min"]), f(&v["bounds"]["max"]))
}

#[test]
fn the_scene_lists_each_file_with_its_count_and_bounds() {
    let dir = tempfile::tempdir().expect("temp dir");
    let viewer = start(&write_scene(dir.path()));
    let scene: Value = serde_json::from_str(&get(&viewer.url, "/api/scene")).expect("JSON");
    let cloud = item(&scene, "plane.ply");
    assert_eq!((cloud["kind"].as_str(), cloud["count"].as_u64()), (Some("cloud"), Some(40_000)));
    assert_eq!(bounds(cloud), ([0.0, 0.0, 0.0], [199.0, 199.0, 99.5]));
    assert_eq!(cloud["attributes"], json!(["intensity"]));
    let mesh = item(&scene, "square.ply");
    assert_eq!((mesh["kind"].as_str(), mesh["count"].as_u64(), mesh["triangles"].as_u64()), (Some("mesh"), Some(4), Some(2)));
    assert_eq!(bounds(mesh), ([230.0, 100.0, 60.0], [280.0, 100.0, 100.0]));
    let seams = item(&scene, "seams.json");
    assert_eq!((seams["kind"].as_str(), seams["count"].as_u64()), (Some("seams"), Some(1)));
    assert_eq!(bounds(seams), ([20.0, 100.0, 130.0], [180.0, 100.0, 130.0]));
    let boxes = item(&scene, "obstacles.json");
    assert_eq!((boxes["kind"].as_str(), boxes["count"].as_u64()), (Some("boxes"), Some(1)));
    assert_eq!(bounds(boxes), ([250.0, 80.0, 0.0], [300.0, 120.0, 40.0]));
    let path = item(&scene, "PLAN.json");
    assert_eq!((path["kind"].as_str(), path["count"].as_u64()), (Some("path"), Some(3)));
    assert_eq!(bounds(path), ([50.0, 100.0, 170.0], [150.0, 100.0, 170.0]));
    // The octree's nodes hold every point once: their counts add up to the file's.
    let lod: Value = serde_json::from_str(&get(&viewer.url, "/api/items/0/lod")).expect("JSON");
    let nodes = lod["nodes"].as_array().expect("nodes");
    assert!(nodes.len() > 1, "40 000 points are more than one node");
    assert_eq!(nodes.iter().map(|n| n["count"].as_u64().expect("count")).sum::<u64>(), 40_000);
    assert!(dir.path().join("plane.ply.swathlod/chunks.bin").exists(), "the octree is cached beside the file");
}

#[test]
fn files_it_cannot_show_are_clear_errors() {
    let dir = tempfile::tempdir().expect("temp dir");
    let garbage = dir.path().join("garbage.ply");
    std::fs::write(&garbage, "not a ply file\n").expect("write");
    let other = dir.path().join("summary.json");
    std::fs::write(&other, r#"{"points": 3}"#).expect("write");
    let unknown = dir.path().join("notes.doc");
    std::fs::write(&unknown, "x").expect("write");
    let missing = dir.path().join("missing.ply");
    for (file, expect) in [
        (&garbage, "garbage.ply"),
        (&other, "no `seams`, `obstacles` or `targets` key"),
        (&unknown, "notes.doc"),
        (&missing, "missing.ply"),
    ] {
        let stderr = failure(&["view", s(file), "--port", "0"]);
        assert!(stderr.contains("swath view cannot show") && stderr.contains(expect), "{file:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
}

#[test]
fn a_port_in_use_is_a_clear_error() {
    let dir = tempfile::tempdir().expect("temp dir");
    let files = write_scene(dir.path());
    let taken = std::net::TcpListener::bind("127.0.0.1:0").expect("bind");
    let port = taken.local_addr().expect("addr").port().to_string();
    let stderr = failure(&["view", s(&files[2]), "--port", &port]);
    assert!(stderr.contains(&format!("127.0.0.1:{port}")) && !stderr.contains("panicked"), "{stderr}");
}

/// Runs tests/view/browser.py on `steps` against `url`: its per-step results.
fn browse(url: &str, name: &str, steps: Value) -> Vec<Value> {
    let python = swath_testdata::open3d_python();
    let shots = Path::new(env!("CARGO_TARGET_TMPDIR")).parent().expect("target dir").join("view-screenshots").join(name);
    let plan = tempfile::NamedTempFile::new().expect("temp file");
    let body = json!({"url": url, "screenshots": shots, "viewport": [800, 600], "steps": steps});
    std::fs::write(plan.path(), body.to_string()).expect("plan");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/view/browser.py");
    let out = Command::new(&python).arg(&script).arg(plan.path()).output().expect("running the browser driver");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "browser.py failed (needs playwright in {python} and /usr/bin/chromium): {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let result: Value = serde_json::from_str(stdout.trim()).unwrap_or_else(|e| panic!("browser.py: {e}: {stdout}"));
    assert!(result.get("error").is_none(), "page error: {}", result["error"]);
    result["steps"].as_array().expect("steps").clone()
}

fn rgb(v: &Value) -> [i64; 3] {
    std::array::from_fn(|k| v[k].as_i64().expect("channel"))
}

/// The patch colour around a probe closest to `want`.
fn nearest(probe: &Value, want: [i64; 3]) -> [i64; 3] {
    let d = |c: &[i64; 3]| (0..3).map(|k| (c[k] - want[k]).pow(2)).sum::<i64>();
    probe["patch"].as_array().expect("patch").iter().map(rgb).min_by_key(d).expect("pixels")
}

#[test]
fn the_page_draws_each_item_where_its_file_says() {
    let dir = tempfile::tempdir().expect("temp dir");
    let viewer = start(&write_scene(dir.path()));
    let low = [10.0, 30.0, 5.0];
    let high = [190.0, 30.0, 95.0];
    let seam = [60.0, 100.0, 130.0];
    let box_edge = [275.0, 80.0, 0.0];
    let mesh = [255.0, 100.0, 80.0];
    let probes = json!([low, high, seam, box_edge, mesh]);
    let steps = json!([
        {"do": "wait"},
        {"do": "size", "px": 6},
        {"do": "view", "eye": [150, -300, 350], "target": [150, 100, 50]},
        {"do": "mode", "mode": "height", "palette": "rainbow"},
        {"do": "shot", "name": "height", "probes": probes},
        {"do": "mode", "mode": "intensity", "palette": "rainbow"},
        {"do": "shot", "name": "intensity", "probes": probes},
        {"do": "mode", "mode": "height", "palette": "grey"},
        {"do": "shot", "name": "height-grey", "probes": probes},
        {"do": "budget", "points": 20_000},
        {"do": "budget", "points": 2_000_000},
    ]);
    let results = browse(&viewer.url, "scene", steps);
    let height = &results[4];
    println!("height shot: foreground {:.3}, probes {}", height["foreground"], height["probes"]);
    assert!(height["foreground"].as_f64().expect("share") > 0.1, "the canvas is nearly blank: {}", height["foreground"]);
    let p = &height["probes"];
    // Height, rainbow: z = 5 of 0 … 99.5 is blue (t = 0.05: 0, 51, 255), z = 95 red (t = 0.955: 255, 46, 0).
    let [r, g, b] = rgb(&p[0]["centre"]);
    assert!(b > 200 && r < 40 && g < 100, "low point {:?}", [r, g, b]);
    let [r, g, b] = rgb(&p[1]["centre"]);
    assert!(r > 200 && b < 40 && g < 100, "high point {:?}", [r, g, b]);
    // Overlays and the mesh in their colours (seams magenta, boxes orange, the mesh's green).
    let [r, g, b] = nearest(&p[2], [255, 0, 255]);
    assert!(r > 200 && b > 200 && g < 60, "seam pixel {:?}", [r, g, b]);
    let [r, g, b] = nearest(&p[3], [255, 160, 0]);
    assert!(r > 200 && (120..=200).contains(&g) && b < 60, "box pixel {:?}", [r, g, b]);
    let [r, g, b] = rgb(&p[4]["centre"]);
    assert!(g > r + 60 && g > b + 60, "mesh pixel {:?}", [r, g, b]);
    // Intensity falls as the plane rises: the low point turns red, the high one blue.
    let q = &results[6]["probes"];
    let ([r0, _, b0], [r1, _, b1]) = (rgb(&q[0]["centre"]), rgb(&q[1]["centre"]));
    assert!(r0 > 200 && b0 < 40 && b1 > 200 && r1 < 40, "intensity: low {:?}, high {:?}", q[0]["centre"], q[1]["centre"]);
    // The point budget bounds what is loaded; the whole plane once it allows (40 000 points).
    let lod: Value = serde_json::from_str(&get(&viewer.url, "/api/items/0/lod")).expect("JSON");
    let root = lod["nodes"][0]["count"].as_u64().expect("root count");
    let (small, large) = (&results[9]["stats"]["points_shown"], &results[10]["stats"]["points_shown"]);
    println!("points shown: {small} with a 20 000 budget (root {root}), {large} with 2 M");
    assert!(small.as_u64().expect("count") <= 20_000 && small.as_u64() >= Some(root), "{small}");
    assert_eq!(large.as_u64(), Some(40_000));
    // Grey: equal channels, darker low than high.
    let g = &results[8]["probes"];
    let (lo, hi) = (rgb(&g[0]["centre"]), rgb(&g[1]["centre"]));
    assert!(lo[0] == lo[1] && lo[1] == lo[2] && hi[0] == hi[1] && hi[1] == hi[2] && lo[0] + 100 < hi[0], "grey: {lo:?} {hi:?}");
}

#[test]
fn picking_two_points_gives_their_coordinates_and_distance() {
    let dir = tempfile::tempdir().expect("temp dir");
    let files = write_scene(dir.path());
    let viewer = start(&files[..1]);
    let (a, b) = ([40.0, 100.0, 20.0], [160.0, 60.0, 80.0]);
    let steps = json!([
        {"do": "wait"},
        {"do": "size", "px": 4},
        {"do": "view", "eye": [100, -250, 400], "target": [100, 100, 50]},
        {"do": "click", "point": a},
        {"do": "click", "point": b},
        {"do": "shot", "name": "picked", "probes": []},
    ]);
    let results = browse(&viewer.url, "pick", steps);
    let picks = results[4]["picks"].as_array().expect("picks");
    assert_eq!(picks.len(), 2, "{}", results[4]);
    let position = |v: &Value| -> [f64; 3] { std::array::from_fn(|k| v["position"][k].as_f64().expect("number")) };
    let (pa, pb) = (position(&picks[0]), position(&picks[1]));
    println!("picked {pa:?} for {a:?}, {pb:?} for {b:?}");
    let clicks = [&results[3]["pixel"], &results[4]["pixel"]];
    let drawn = &results[4]["pick_pixels"];
    for (k, (picked, aimed)) in [(pa, a), (pb, b)].into_iter().enumerate() {
        // A point of the file (x, y whole mm, z = 0.5 x), drawn under the click (within the
        // 4 px point's radius + 1), a few mm from the one aimed at (the plane is seen obliquely).
        assert!(picked[0].fract() == 0.0 && picked[1].fract() == 0.0 && picked[2] == 0.5 * picked[0], "{picked:?} is not in the file");
        let px = (0..2).map(|i| (drawn[k][i].as_f64().expect("x") - clicks[k][i].as_f64().expect("x")).powi(2)).sum::<f64>().sqrt();
        let off = (0..3).map(|i| (picked[i] - aimed[i]).powi(2)).sum::<f64>().sqrt();
        println!("pick {k}: {px:.2} px from the click, {off:.2} mm from the aimed point");
        assert!(px <= 3.0 && off < 5.0, "picked {picked:?}: {px:.2} px from the click, {off:.2} mm from {aimed:?}");
    }
    let distance = (0..3).map(|k| (pa[k] - pb[k]).powi(2)).sum::<f64>().sqrt();
    let text = results[4]["text"].as_str().expect("pick text");
    assert!(text.contains(&format!("{distance:.3} mm")), "the panel says {text:?}, the distance is {distance:.3} mm");
}

#[test]
fn a_cloud_s_own_colours_are_shown_as_they_are() {
    // A 100 × 100 mm sheet at z = 0, 1 mm apart: orange-red (230, 80, 20) for x < 50, teal
    // (20, 160, 150) beyond, as a deviation-coloured PLY carries them.
    let dir = tempfile::tempdir().expect("temp dir");
    let positions: Vec<[f32; 3]> = (0..10_000).map(|i| [(i % 100) as f32, (i / 100) as f32, 0.0]).collect();
    let colours: Vec<[u8; 3]> = positions.iter().map(|p| if p[0] < 50.0 { [230, 80, 20] } else { [20, 160, 150] }).collect();
    let mut cloud = PointCloud::from_positions(positions);
    swath_io::set_vertex_colours(&mut cloud, &colours).expect("one colour per point");
    let path = dir.path().join("coloured.ply");
    swath_io::write_cloud_file(&path, &cloud, &WriteOptions::default()).expect("cloud");
    let viewer = start(&[path]);
    let scene: Value = serde_json::from_str(&get(&viewer.url, "/api/scene")).expect("JSON");
    assert_eq!(item(&scene, "coloured.ply")["attributes"], json!(["rgb"]));
    let steps = json!([
        {"do": "wait"},
        {"do": "size", "px": 5},
        {"do": "view", "eye": [50, -60, 150], "target": [50, 50, 0]},
        {"do": "mode", "mode": "rgb"},
        {"do": "shot", "name": "rgb", "probes": [[25, 50, 0], [75, 50, 0]]},
    ]);
    let results = browse(&viewer.url, "rgb", steps);
    let p = &results[4]["probes"];
    assert_eq!((rgb(&p[0]["centre"]), rgb(&p[1]["centre"])), ([230, 80, 20], [20, 160, 150]), "{}", results[4]);
}

#[test]
fn a_mesh_is_shaded_by_its_faces_directions() {
    // Two 100 × 100 mm quads without colours: one facing the camera (−y), one turned 70° away
    // about z; lit alike, their greys must differ.
    let dir = tempfile::tempdir().expect("temp dir");
    let (c, s) = (70f32.to_radians().cos(), 70f32.to_radians().sin());
    let vertices = vec![
        [0.0, 0.0, 0.0],
        [100.0, 0.0, 0.0],
        [100.0, 0.0, 100.0],
        [0.0, 0.0, 100.0],
        [150.0, 0.0, 0.0],
        [150.0 + 100.0 * c, 100.0 * s, 0.0],
        [150.0 + 100.0 * c, 100.0 * s, 100.0],
        [150.0, 0.0, 100.0],
    ];
    let mesh = TriMesh { vertices, triangles: vec![[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]], vertex_normals: None };
    let path = dir.path().join("quads.stl");
    swath_io::write_mesh_file(&path, &mesh, &WriteOptions::default()).expect("mesh");
    let viewer = start(&[path]);
    let steps = json!([
        {"do": "wait"},
        {"do": "view", "eye": [100, -400, 50], "target": [100, 0, 50]},
        {"do": "shot", "name": "shaded", "probes": [[50, 0, 50], [150.0 + 50.0 * c as f64, 50.0 * s as f64, 50]]},
    ]);
    let results = browse(&viewer.url, "mesh", steps);
    let p = &results[2]["probes"];
    let (front, turned) = (rgb(&p[0]["centre"]), rgb(&p[1]["centre"]));
    println!("shaded mesh: facing {front:?}, turned 70° {turned:?}");
    let grey = |c: [i64; 3]| (c[0] - c[2]).abs() < 40 && c[0] > 60;
    assert!(grey(front) && grey(turned), "{front:?} {turned:?}");
    // Measured: facing (168, 172, 178), turned (128, 130, 136).
    assert!(front[1] - turned[1] > 25, "the face turned 70° away is not darker: {front:?} {turned:?}");
}
