//! `swath plan cover` and `swath plan auto` end to end on a box whose covered share follows
//! from its face areas, the coloured PLY, and bad input refused clearly.

mod common;

use common::{box_stl, failure, run_json, s, swath_code};

/// A 100 × 100 × 20 mm box, top at z = 20: faces 10 000 (top, bottom) and 2 000 mm² (sides).
fn write_box(dir: &std::path::Path) -> std::path::PathBuf {
    let path = dir.join("box.stl");
    std::fs::write(&path, box_stl([-50.0, -50.0, 0.0], [50.0, 50.0, 20.0])).expect("write the box");
    path
}

/// One sweep straight down over the whole box, the sensor (the TCP: the cell's default mount,
/// 100 mm out along the flange) 380 mm above the top, a profile every 0.5 mm.
const DOWN_SWEEP: &str = "convention kuka\nspeed 100\ntool profiler 0,0,100,0,0,0\n\
    line 0,-80,400,0,0,180 0,80,400 profiles step 0.5\n";

#[test]
fn a_sweep_straight_down_covers_the_top_and_nothing_else() {
    let dir = tempfile::tempdir().expect("tempdir");
    let part = write_box(dir.path());
    let plan = dir.path().join("down.traj");
    std::fs::write(&plan, DOWN_SWEEP).expect("write the plan");
    let ply = dir.path().join("cover.ply");
    let r = run_json(&["plan", "cover", s(&part), "--plan", s(&plan), "--spacing", "2", "--out", s(&ply)]);
    // Independent maths: the sides are seen at ≥ 82.5° (the fan reaches x = ±50 mm at
    // atan(50/380) = 7.5°) or lie parallel to the laser plane; the bottom is hidden. So the top,
    // 10 000 of 28 000 mm², is what is covered.
    let share = r["covered_area_share"].as_f64().expect("a share");
    assert!((r["area_mm2"].as_f64().expect("an area") - 28_000.0).abs() < 1e-6, "{r}");
    assert!((share - 10_000.0 / 28_000.0).abs() < 1e-9, "share {share}");
    assert_eq!(r["moves"].as_array().expect("moves").len(), 1);
    assert_eq!(r["moves"][0]["profiles"].as_u64(), Some(320));
    assert!(r["uncovered"]["laser_occluded_mm2"].as_f64().expect("occluded") >= 10_000.0 - 1e-6, "the bottom is hidden: {r}");
    let gaps = r["gaps"].as_array().expect("gaps");
    assert!(!gaps.is_empty() && (gaps[0]["area_mm2"].as_f64().expect("gap area") - 18_000.0).abs() < 1e-6, "{gaps:?}");
    let header = std::fs::read(&ply).expect("the PLY");
    let text = String::from_utf8_lossy(&header[..400.min(header.len())]).to_string();
    assert!(text.contains("property uchar red") && text.contains(&format!("element face {}", r["samples"])), "{text}");
}

#[test]
fn auto_reaches_what_the_box_allows_and_says_why_not_beyond() {
    let dir = tempfile::tempdir().expect("tempdir");
    let part = write_box(dir.path());
    // The robot 900 mm behind the box reaches every candidate (from the cell's −600 mm some of the
    // ±60° views are past its joint limits: `auto_plans_are_checked_before_they_are_written`).
    let common = ["--spacing", "2", "--profile-step", "0.5", "--base-from-robot=-900,0,0,0,0,0"];
    let mut args = vec!["plan", "auto", s(&part), "--coverage", "0.6"];
    args.extend(common);
    let auto = run_json(&args);
    assert_eq!(auto["reached"].as_bool(), Some(true), "{auto}");
    let claimed = auto["covered_area_share"].as_f64().expect("a share");
    assert!(claimed >= 0.6, "{claimed}");
    // The plan it prints gives the coverage it claims.
    let plan = dir.path().join("auto.json");
    std::fs::write(&plan, auto.to_string()).expect("write the plan");
    let r = run_json(&["plan", "cover", s(&part), "--plan", s(&plan), "--spacing", "2"]);
    assert!((r["covered_area_share"].as_f64().expect("a share") - claimed).abs() < 1e-12, "{r}");
    // Top and four sides: 18 000 of 28 000 mm² at most; the bottom stays hidden.
    let mut args = vec!["plan", "auto", s(&part), "--coverage", "0.7"];
    args.extend(common);
    args.push("--json");
    let (code, out, err) = swath_code(&args);
    assert_eq!(code, Some(3), "{out}\n{err}");
    let best: serde_json::Value = serde_json::from_str(&out).expect("JSON even when not reached");
    assert!((best["all_candidates_share"].as_f64().expect("share") - 18.0 / 28.0).abs() < 1e-9, "{best}");
    assert!(err.contains("cannot reach 70.0 % coverage") && err.contains("occluded from the laser"), "{err}");
}

#[test]
fn bad_input_is_refused_clearly() {
    let dir = tempfile::tempdir().expect("tempdir");
    let part = write_box(dir.path());
    let plan = dir.path().join("down.traj");
    std::fs::write(&plan, DOWN_SWEEP).expect("write the plan");
    let empty = dir.path().join("empty.stl");
    std::fs::write(&empty, "solid empty\nendsolid empty\n").expect("write");
    let err = failure(&["plan", "cover", s(&empty), "--plan", s(&plan)]);
    assert!(err.contains("no triangles") || err.contains("empty"), "{err}");
    let still = dir.path().join("still.traj");
    std::fs::write(&still, DOWN_SWEEP.replace("profiles step 0.5", "profiles 1")).expect("write");
    let err = failure(&["plan", "cover", s(&part), "--plan", s(&still)]);
    assert!(err.contains("no move takes two profiles or more"), "{err}");
    let err = failure(&["plan", "cover", s(&part), "--plan", s(&plan), "--min-density", "NaN"]);
    assert!(err.contains("min-density") && err.contains("finite"), "{err}");
    let err = failure(&["plan", "cover", s(&part), "--plan", s(&plan), "--spacing", "0"]);
    assert!(err.contains("spacing") && err.contains("> 0"), "{err}");
    let nan = dir.path().join("nan.stl");
    std::fs::write(&nan, box_stl([-50.0, -50.0, 0.0], [50.0, 50.0, 20.0]).replacen("vertex -50", "vertex NaN", 1)).expect("write");
    let err = failure(&["plan", "cover", s(&nan), "--plan", s(&plan)]);
    assert!(err.to_lowercase().contains("finite") || err.contains("NaN") || err.contains("nan"), "{err}");
    let err = failure(&["plan", "auto", s(&part), "--coverage", "1.5"]);
    assert!(err.contains("coverage") && err.contains("(0, 1]"), "{err}");
    let err = failure(&["plan", "auto", s(&part), "--phi", "40..-40"]);
    assert!(err.contains("--phi"), "{err}");
}

#[test]
fn auto_plans_are_checked_before_they_are_written() {
    // From the cell's robot place (−600, 0, 0) the greedy choice includes a view past the KR
    // 30-3's joint limits: the plan is printed with it listed, and the command exits 3.
    let dir = tempfile::tempdir().expect("tempdir");
    let part = write_box(dir.path());
    let (code, out, err) =
        swath_code(&["plan", "auto", s(&part), "--coverage", "0.6", "--spacing", "2", "--profile-step", "0.5", "--json"]);
    assert_eq!(code, Some(3), "{out}\n{err}");
    let plan: serde_json::Value = serde_json::from_str(&out).expect("the plan is printed");
    assert_eq!(plan["reached"].as_bool(), Some(true), "the coverage is reached; the robot is what fails");
    let unreachable = plan["unreachable"].as_array().expect("unreachable listed");
    assert!(
        !unreachable.is_empty() && unreachable.iter().all(|u| u["reason"].as_str().is_some_and(|r| r.starts_with("joint limit"))),
        "{unreachable:?}"
    );
    assert_eq!(plan["check"]["robot"].as_str(), Some("kr30-3"));
    assert!(err.contains("unreachable or colliding on the kr30-3"), "{err}");
}
