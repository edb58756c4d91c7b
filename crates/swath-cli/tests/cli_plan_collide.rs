//! Collisions in every plan command, end to end, against ground truth by construction: a
//! profiler (the cell's default housing, 70 × 150 × 100 mm behind the window at the TCP)
//! swept along a line a known height above a flat part, and a post from the cell file standing
//! in the middle of the sweep; the twin's own steel-node scan passes clear; `--no-check` skips;
//! bad collision bodies in the cell file are refused by key.

mod common;

use std::path::Path;

use common::{json, s, swath_code};

/// A 400 × 400 mm floor z = 0 centred at (800, 0): two triangles, ASCII STL.
fn floor_stl() -> String {
    let v = |x: f64, y: f64| format!("   vertex {x} {y} 0\n");
    let mut out = String::from("solid floor\n");
    for tri in [[(600.0, -200.0), (1000.0, -200.0), (1000.0, 200.0)], [(600.0, -200.0), (1000.0, 200.0), (600.0, 200.0)]] {
        out += " facet normal 0 0 1\n  outer loop\n";
        for (x, y) in tri {
            out += &v(x, y);
        }
        out += "  endloop\n endfacet\n";
    }
    out + "endsolid floor\n"
}

/// A script: the profiler (TCP at the window, 100 mm out along the flange z) looking straight
/// down (KUKA C = 180°) swept along y from −150 to 150 at height `z_mm` above the floor.
fn sweep(z_mm: f64) -> String {
    format!("convention kuka\nspeed 100\ntool profiler 0,0,100,0,0,0\nline 800,-150,{z_mm},0,0,180 800,150,{z_mm} profiles 30\n")
}

/// A cell with a post 10 × 10 × 50 mm standing on the floor at (800, 0) in the sweep's middle.
const POST_CELL: &str = "[[collision.obstacles]]\nname = \"post\"\npose = { xyz_mm = [800, 0, 25] }\nsize_mm = [10, 10, 50]\n";

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write");
    s(&path).to_string()
}

#[test]
fn a_sweep_3_mm_above_the_part_is_clear_and_with_a_5_mm_margin_is_listed() {
    let dir = tempfile::tempdir().expect("tmp");
    let (floor, script) = (write(dir.path(), "floor.stl", &floor_stl()), write(dir.path(), "low.traj", &sweep(3.0)));
    let (code, stdout, stderr) = swath_code(&["plan", "script", &script, "--part", &floor, "--json"]);
    assert_eq!(code, Some(0), "{stderr}");
    let plan = json(&stdout);
    assert_eq!(plan["unreachable"], serde_json::json!([]));
    let least = plan["check"]["collisions"]["min_clearance_mm"].as_f64().expect("a clearance");
    println!("least clearance of the housing 3 mm above the floor: {least} mm");
    assert!((least - 3.0).abs() < 1e-6, "{least}");
    assert_eq!(plan["check"]["collisions"]["poses_checked"], 2 + 149, "two targets, 300 mm at 2 mm steps");
    let (code, stdout, stderr) = swath_code(&["plan", "script", &script, "--part", &floor, "--clearance", "5", "--json"]);
    assert_eq!(code, Some(3), "{stderr}");
    let listed = json(&stdout)["unreachable"].as_array().expect("list").clone();
    let indices: Vec<u64> = listed.iter().map(|u| u["index"].as_u64().expect("index")).collect();
    assert_eq!(indices, [0, 1, 1], "target 0, the move 0→1, target 1");
    for u in &listed {
        assert!((u["detail"]["distance_mm"].as_f64().expect("d") - 3.0).abs() < 1e-6);
        assert!(u["reason"].as_str().expect("reason").ends_with("3.00 mm clearance < 5 mm margin"), "{u}");
    }
    assert!(stderr.contains("2 of 2 targets unreachable or colliding"), "{stderr}");
    // The table lists them too, one line each.
    let (code, table, _) = swath_code(&["plan", "script", &script, "--part", &floor, "--clearance", "5"]);
    assert_eq!(code, Some(3));
    assert!(table.contains("target 1: collision: sensor with part at (800.0, 150.0, 0.0), 3.00 mm clearance < 5 mm margin"), "{table}");
    // Below the floor: 2 mm deep.
    let sunk = write(dir.path(), "sunk.traj", &sweep(-2.0));
    let (code, stdout, _) = swath_code(&["plan", "script", &sunk, "--part", &floor, "--json"]);
    assert_eq!(code, Some(3));
    let first = &json(&stdout)["unreachable"][0];
    assert!((first["detail"]["distance_mm"].as_f64().expect("d") + 2.0).abs() < 1e-6, "{first}");
    assert!(first["reason"].as_str().expect("r").starts_with("collision: sensor with part at (800.0, -150.0, 0.0)"), "{first}");
    // --no-check writes the plan without a verdict and exits 0.
    let (code, stdout, stderr) = swath_code(&["plan", "script", &sunk, "--part", &floor, "--no-check", "--json"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(json(&stdout).get("unreachable").is_none());
}

#[test]
fn a_post_in_the_middle_of_the_sweep_is_caught_between_two_clear_targets() {
    let dir = tempfile::tempdir().expect("tmp");
    let (cell, script) = (write(dir.path(), "cell.toml", POST_CELL), write(dir.path(), "sweep.traj", &sweep(3.0)));
    let (code, stdout, stderr) = swath_code(&["plan", "script", &script, "--cell", &cell, "--json"]);
    assert_eq!(code, Some(3), "{stderr}");
    let plan = json(&stdout);
    let listed = plan["unreachable"].as_array().expect("list");
    assert_eq!(listed.len(), 1, "{listed:?}");
    let u = &listed[0];
    assert_eq!(u["index"], 1);
    assert_eq!(u["detail"]["between"], serde_json::json!([0, 1]));
    assert_eq!(u["detail"]["obstacle"], "post");
    // Over the post the housing (x 765..835, z 3..103) straddles it (x 795..805, z 0..50): the
    // smallest push that parts them is sideways in x, 35 + 5 = 40 mm (z: 50 − 3 = 47; y: 75 + 5
    // − |y|), so 40 mm deep wherever |y| ≤ 40 — 110..190 mm of the 300 mm move.
    let fraction = u["detail"]["fraction"].as_f64().expect("f");
    assert!((110.0 / 300.0 - 1e-9..=190.0 / 300.0).contains(&fraction), "{u}");
    assert!((u["detail"]["distance_mm"].as_f64().expect("d") + 40.0).abs() < 1e-9, "{u}");
    println!("{}", u["reason"]);
    // plan check says the same of the written plan, with the part as well.
    let plan_file = write(dir.path(), "plan.json", &stdout);
    let floor = write(dir.path(), "floor.stl", &floor_stl());
    let (code, stdout, stderr) = swath_code(&["plan", "check", &plan_file, "--part", &floor, "--cell", &cell, "--json"]);
    assert_eq!(code, Some(3), "{stderr}");
    let report = json(&stdout);
    assert_eq!(report["all_reachable"], true);
    assert_eq!(report["all_clear"], false);
    assert_eq!(report["unreachable"].as_array().expect("list").len(), 1);
    assert_eq!(report["collision"]["obstacles"], serde_json::json!(["part", "post"]));
    let (code, table, _) = swath_code(&["plan", "check", &plan_file, "--cell", &cell]);
    assert_eq!(code, Some(3));
    assert!(
        table.contains("collision: sensor with post at (800.0, -5.0, 50.0) on the move 0→1") && table.contains("40.00 mm deep"),
        "{table}"
    );
}

#[test]
fn the_twin_steel_node_scan_clears_the_part() {
    let example = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/examples/steel-node.traj");
    let (code, stdout, stderr) = swath_code(&["plan", "script", example, "--part", "steel-node", "--json"]);
    assert_eq!(code, Some(0), "{stderr}");
    let plan = json(&stdout);
    assert_eq!(plan["unreachable"], serde_json::json!([]));
    let c = &plan["check"]["collisions"];
    println!("steel node: {} poses checked, least clearance {}", c["poses_checked"], c["min_clearance_mm"]);
    assert_eq!(c["bodies"], serde_json::json!(["sensor", "torch"]));
    assert!(c["poses_checked"].as_u64().expect("n") > 12 * 30);
}

#[test]
fn bad_collision_bodies_in_the_cell_are_refused_by_key() {
    let dir = tempfile::tempdir().expect("tmp");
    let script = write(dir.path(), "sweep.traj", &sweep(3.0));
    let body = |size: &str| {
        format!("[[collision.bodies]]\nname = \"sensor\"\nframe = \"sensor\"\npose = {{ xyz_mm = [0, 0, -50] }}\nsize_mm = {size}\n")
    };
    for (size, shown) in [("[70, -150, 100]", "-150"), ("[70, nan, 100]", "NaN")] {
        let cell = write(dir.path(), "bad.toml", &body(size));
        let (code, _, stderr) = swath_code(&["plan", "script", &script, "--cell", &cell]);
        assert_eq!(code, Some(1), "{stderr}");
        assert!(stderr.contains("collision.bodies.sensor.size_mm") && stderr.contains(shown), "{stderr}");
    }
    let cell =
        write(dir.path(), "mesh.toml", "[[collision.obstacles]]\nname = \"jig\"\npose = { xyz_mm = [0, 0, 0] }\nmesh = \"missing.stl\"\n");
    let (code, _, stderr) = swath_code(&["plan", "script", &script, "--cell", &cell]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains("obstacle jig") && stderr.contains("missing.stl"), "{stderr}");
    let (code, _, stderr) = swath_code(&["plan", "script", &script, "--clearance", "-1"]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains("--clearance"), "{stderr}");
}
