//! `swath plan script` and `swath plan export` end to end: the example steel-node script as
//! PLAN.json, a table and a preview over a part; every robot program written; bad scripts and
//! plans refused with the file, line and column.

mod common;

use common::{box_stl, decode_png, failure, json, run_json, s, swath, swath_code};

const EXAMPLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/examples/steel-node.traj");

#[test]
fn the_example_script_prints_its_plan_and_a_table() {
    let plan = run_json(&["plan", "script", EXAMPLE]);
    let targets = plan["targets"].as_array().expect("targets");
    assert_eq!(targets.len(), 12);
    let profiles: u64 = targets.iter().map(|t| t["profiles"].as_u64().expect("profiles")).sum();
    assert_eq!(profiles, 6 * 1500);
    assert_eq!(targets[0]["speed_mm_s"], 100.0);
    assert_eq!(targets[0]["tool"]["name"], "profiler");
    assert_eq!(targets[0]["pose"].as_array().expect("rows").len(), 4);
    let (ok, table, stderr) = swath(&["plan", "script", EXAMPLE]);
    assert!(ok, "{stderr}");
    assert!(table.lines().next().expect("header").starts_with("target"), "{table}");
    assert!(table.lines().any(|l| l.starts_with("all") && l.trim_end().ends_with("9000")), "{table}");
}

#[test]
fn the_preview_shows_dots_arrows_and_the_part() {
    let dir = tempfile::tempdir().expect("tempdir");
    let stl = dir.path().join("part.stl");
    std::fs::write(&stl, box_stl([700.0, -100.0, 90.0], [900.0, 100.0, 190.0])).expect("stl");
    let png = dir.path().join("plan.png");
    let (ok, _, stderr) = swath(&["plan", "script", EXAMPLE, "--png", s(&png), "--mesh", s(&stl)]);
    assert!(ok, "{stderr}");
    let (w, h, rgb) = decode_png(&png);
    assert!(w == 1200 && h > 100, "{w} × {h}");
    let count = |f: &dyn Fn(i32, i32, i32) -> bool| rgb.chunks(3).filter(|p| f(i32::from(p[0]), i32::from(p[1]), i32::from(p[2]))).count();
    let blue = count(&|r, g, b| b > 60 + r.max(g));
    let green = count(&|r, g, b| g > 60 + r.max(b));
    let red = count(&|r, g, b| r > 60 + g.max(b));
    assert!(blue > 2000 && green > 50 && red > 200, "part {blue}, dots {green}, arrows {red} pixels");
}

#[test]
fn every_robot_program_is_written() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (ok, plan_json, stderr) = swath(&["plan", "script", EXAMPLE, "--json"]);
    assert!(ok, "{stderr}");
    let plan = dir.path().join("PLAN.json");
    std::fs::write(&plan, plan_json).expect("plan");
    for (robot, files) in [
        ("krl", &["swath_plan.src", "swath_plan.dat"][..]),
        ("rapid", &["swath_plan.mod"]),
        ("urscript", &["swath_plan.script"]),
        ("fanuc", &["swath_plan.ls"]),
        ("csv", &["swath_plan.csv"]),
    ] {
        let out = dir.path().join(robot);
        let report = run_json(&["plan", "export", s(&plan), "--to", robot, "--out", s(&out)]);
        assert_eq!(report["targets"], 12);
        for f in files {
            let text = std::fs::read_to_string(out.join(f)).unwrap_or_else(|e| panic!("{robot}: {f}: {e}"));
            assert!(text.len() > 200, "{robot}: {f}");
        }
    }
    let ur = std::fs::read_to_string(dir.path().join("urscript/swath_plan.script")).expect("script");
    assert_eq!(ur.matches("movel(p[").count(), 12);
}

#[test]
fn bad_scripts_and_plans_are_refused_with_where() {
    let dir = tempfile::tempdir().expect("tempdir");
    let bad = dir.path().join("bad.traj");
    std::fs::write(&bad, "convention kuka\nspeed 100\ntool s 0,0,0,0,0,0\nline 500,-75,400,0,180,0 500,-75,400 profiles 3\n")
        .expect("write");
    let message = failure(&["plan", "script", s(&bad)]);
    assert!(message.contains("bad.traj: line 4, column 26: TO is where FROM is"), "{message}");
    let (code, stdout, _) = swath_code(&["plan", "script", s(&bad), "--json"]);
    assert_eq!(code, Some(1));
    assert!(json(&stdout)["error"].as_str().expect("error").contains("line 4, column 26"), "{stdout}");
    let plan = dir.path().join("PLAN.json");
    std::fs::write(&plan, "{\"targets\": [{\"pose\": [[1,0,0]]}]}").expect("write");
    let message = failure(&["plan", "export", s(&plan), "--to", "krl", "--out", s(&dir.path().join("k"))]);
    assert!(message.contains("PLAN.json: ") && message.contains("line 1 column"), "{message}");
    let (code, _, _) = swath_code(&["plan", "export", s(&plan), "--to", "abb", "--out", s(dir.path())]);
    assert_eq!(code, Some(2), "an unknown robot is a usage error");
    let message = failure(&["plan", "script", s(&dir.path().join("none.traj"))]);
    assert!(message.contains("cannot read"), "{message}");
}
