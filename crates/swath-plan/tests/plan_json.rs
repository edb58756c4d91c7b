//! PLAN.json: what a script prints reads back as the same plan; malformed plans get a clear
//! message naming the place or the field.

use swath_plan::{plan_from_script, Error, Plan};

const SCRIPT: &str = "convention kuka\nspeed 80\ntool scanner 0,0,100,0,0,0 mass 1.5\nline 500,-75,400,0,180,0 500,75,400 profiles 300\n";
const IDENTITY: &str = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";

#[test]
fn a_plan_round_trips_through_its_json() {
    let plan = plan_from_script(SCRIPT).expect("plan");
    let text = plan.to_json();
    let value: serde_json::Value = serde_json::from_str(&text).expect("json");
    assert_eq!(value["targets"][1]["profiles"], 300);
    assert_eq!(value["targets"][1]["speed_mm_s"], 80.0);
    assert_eq!(value["targets"][1]["tool"]["name"], "scanner");
    assert_eq!(value["targets"][1]["tool"]["mass_kg"], 1.5);
    assert_eq!(value["targets"][1]["tool"]["flange_from_tcp"][2][3], 100.0);
    assert_eq!(value["targets"][1]["pose"][1][3], 75.0);
    assert_eq!(Plan::from_json(&text).expect("reads back"), plan);
}

#[test]
fn a_plan_of_poses_alone_is_read() {
    let plan = Plan::from_json(&format!(r#"{{"targets": [{{"pose": {IDENTITY}}}], "skipped": 0}}"#)).expect("poses only");
    assert_eq!(plan.targets[0].profiles, 0);
    assert_eq!(plan.targets[0].speed_mm_s, None);
}

fn refused(text: &str, fragment: &str) {
    let err = Plan::from_json(text).expect_err(text);
    let message = err.to_string();
    assert!(message.starts_with("PLAN.json: ") && message.contains(fragment), "{text}\n  gave: {message}\n  want: …{fragment}…");
}

#[test]
fn malformed_plans_are_refused_with_the_place_or_field() {
    refused("{\"targets\": [\n  {\"pose\": [[1,0,0,0]],}\n]}", "line 2 column");
    refused("{\"poses\": []}", "missing field `targets`");
    refused("{\"targets\": [{\"profiles\": 3}]}", "missing field `pose`");
    refused("{\"targets\": []}", "targets: the plan has no targets");
    refused(
        &format!(r#"{{"targets": [{{"pose": {IDENTITY}}}, {{"pose": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}}]}}"#),
        "targets[1].pose: ",
    );
    refused(&format!(r#"{{"targets": [{{"pose": {IDENTITY}, "speed_mm_s": -3}}]}}"#), "targets[0].speed_mm_s: -3 must be finite and > 0");
    refused(&format!(r#"{{"targets": [{{"pose": {IDENTITY}, "profiles": -1}}]}}"#), "invalid value: integer `-1`");
    let tool = format!(r#"{{"name": "s", "flange_from_tcp": {IDENTITY}, "mass_kg": 0}}"#);
    refused(&format!(r#"{{"targets": [{{"pose": {IDENTITY}, "tool": {tool}}}]}}"#), "targets[0].tool.mass_kg: 0 must be finite and > 0");
    assert!(matches!(Plan::from_json("[1, 2]"), Err(Error::PlanJson(_))));
}
