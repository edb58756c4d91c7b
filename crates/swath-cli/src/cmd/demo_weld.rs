//! The weld program of `swath demo`: a torch path per seam it found (`swath plan weld`'s
//! library), checked for reachability on the cell's robot (`swath plan check`'s) and exported as
//! KUKA KRL (`swath plan export --to krl`'s) into `OUT/weld/`: `weld_plan.json` (what `swath
//! plan weld --json` prints), `reach.json` (what `swath plan check --json` prints),
//! `swath_plan.src` + `.dat`. Unreachable targets are listed with their reason, never clipped:
//! the program holds every target, and the summary says which the robot cannot take.
//!
//! Frames: the seams and the targets are in the cell's base frame (the frame of its
//! `home_base_from_tcp` and of the twin's robot pose stream); the arm's root stands at the cell's
//! `base_from_robot` in it (docs/cell.md), which the reachability check uses and the KRL program
//! declares as `BASE_PLAN` (its inverse, the base in the root frame), so the program's frames
//! are the plan's. The torch is the demo's [`TORCH_FRAME`] (the cell file names no torch).

use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result};
use swath::geom::pose::iso_from_kuka;
use swath::plan::export::export_krl_in_base;
use swath::plan::path_target::Role;
use swath::plan::robot::reach::{check_plan, ReachOptions, ReachReport};
use swath::plan::robot::Arm;
use swath::plan::weld::input::read_seams;
use swath::plan::weld::torch::TorchAngles;
use swath::plan::weld::{weld_plan, WeldOptions, WeldPlan};
use swath::plan::Tool;

use crate::output::Table;

/// The robot the demo's program is for (docs/reachability.md).
pub const ROBOT: &str = "kr30-3";

/// The demo's torch, `flange_from_tcp` as KUKA X, Y, Z, A, B, C (mm, degrees): a straight
/// torch with the wire tip 400 mm out along the flange's z axis (a common robot MIG torch).
pub const TORCH_FRAME: [f64; 6] = [0.0, 0.0, 400.0, 0.0, 0.0, 0.0];

/// The weld program's figures and where its files went.
pub struct WeldProgram {
    /// Where the arm's root stands in the base frame (the cell's), mm.
    pub base_from_robot: swath::geom::Iso3,
    /// The plan (every seam's targets), when there were seams.
    pub plan: Option<WeldPlan>,
    /// Its reachability, when there were seams.
    pub reach: Option<ReachReport>,
    /// Wall-clock seconds: plan, check, export.
    pub seconds: f64,
}

/// Plans, checks (the arm's root at `base_from_robot` in the base frame, mm) and exports the
/// welds of `seams_json` (the text of the demo's seams.json) into `out/weld/`. No seams: no
/// files, an empty program.
pub fn weld_program(seams_json: &str, base_from_robot: &swath::geom::Iso3, out: &Path) -> Result<WeldProgram> {
    let started = Instant::now();
    let base_from_robot = *base_from_robot;
    let seams = match read_seams(seams_json) {
        Ok(seams) => seams,
        Err(_) if no_seams(seams_json) => return Ok(WeldProgram { base_from_robot, plan: None, reach: None, seconds: 0.0 }),
        Err(e) => return Err(e).context("reading the demo's seams.json for the weld plan"),
    };
    let numbered: Vec<_> = seams.into_iter().enumerate().map(|(i, s)| (i + 1, s)).collect();
    let options = WeldOptions {
        angles: TorchAngles { work_rad: 0.0, travel_rad: 0.0 },
        approach_mm: 50.0,
        speed_mm_s: 8.0,
        approach_speed_mm_s: 100.0,
        tool: Tool::new("torch", &iso_from_kuka(TORCH_FRAME), None),
    };
    let plan = weld_plan(&numbered, &options).context("planning the welds")?;
    let targets = plan.plan().resolve()?;
    let arm = Arm::named(ROBOT).map_err(anyhow::Error::msg)?;
    let reach = check_plan(&arm, &targets, &ReachOptions { base_from_robot, ..ReachOptions::default() });
    let dir = out.join("weld");
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    std::fs::write(dir.join("weld_plan.json"), serde_json::to_string_pretty(&plan)?).context("writing weld/weld_plan.json")?;
    std::fs::write(dir.join("reach.json"), serde_json::to_string_pretty(&reach)?).context("writing weld/reach.json")?;
    for file in export_krl_in_base(&plan.plan(), &base_from_robot.inverse())? {
        std::fs::write(dir.join(&file.name), &file.text).with_context(|| format!("writing weld/{}", file.name))?;
    }
    Ok(WeldProgram { base_from_robot, plan: Some(plan), reach: Some(reach), seconds: started.elapsed().as_secs_f64() })
}

/// True when the seams file parses and lists no seam.
fn no_seams(text: &str) -> bool {
    serde_json::from_str::<serde_json::Value>(text).ok().and_then(|v| v["seams"].as_array().map(Vec::is_empty)).unwrap_or(false)
}

/// The summary's `weld_program` section: robot, frames, options, per-seam and total figures,
/// every unreachable target (index, seam, role, reason) and every flip.
pub fn weld_summary(program: &WeldProgram) -> serde_json::Value {
    let (Some(plan), Some(reach)) = (&program.plan, &program.reach) else {
        return serde_json::json!({ "status": "no seams: no weld program", "targets": 0, "files": [] });
    };
    let unreachable: Vec<serde_json::Value> = reach
        .unreachable
        .iter()
        .map(|u| {
            let t = &plan.targets[u.index];
            serde_json::json!({ "index": u.index, "seam": t.source, "role": t.role, "reason": u.reason, "detail": u.detail })
        })
        .collect();
    let seams: Vec<serde_json::Value> = plan
        .seams
        .iter()
        .map(|s| {
            let of_seam = |i: &usize| plan.targets[*i].source == s.seam;
            let indices: Vec<usize> = (0..plan.targets.len()).filter(of_seam).collect();
            let bad = reach.unreachable.iter().filter(|u| of_seam(&u.index)).count();
            serde_json::json!({
                "seam": s.seam,
                "targets": indices.len(),
                "reachable": indices.len() - bad,
                "unreachable": bad,
                "flips": reach.flips.iter().filter(|f| of_seam(&f.to)).count(),
                "length_mm": s.length_mm,
                "extrapolated_points": s.extrapolated,
            })
        })
        .collect();
    let count = |role: Role| plan.targets.iter().filter(|t| t.role == role).count();
    serde_json::json!({
        "status": if reach.all_reachable { "every target reachable" } else { "some targets unreachable (listed; the program holds them all)" },
        "method": "swath plan weld (torch on the bisector of the two normals, work and travel angle 0°, 50 mm approach and retreat), \
                   swath plan check (IK, joint limits, 5° wrist margin, flips over 90°), swath plan export --to krl",
        "robot": reach.robot,
        "base_from_robot_kuka": swath::geom::pose::kuka_from_iso(&program.base_from_robot),
        "base_from_robot": "the cell's: where the arm's root stands in the base frame (KRL BASE_PLAN is its inverse)",
        "torch_flange_from_tcp_kuka": TORCH_FRAME,
        "speed_mm_s": 8.0,
        "approach_speed_mm_s": 100.0,
        "targets": plan.targets.len(),
        "weld_targets": count(Role::Weld),
        "reachable": plan.targets.len() - reach.unreachable.len(),
        "unreachable": unreachable,
        "all_reachable": reach.all_reachable,
        "flips": reach.flips,
        "seams": seams,
        "seconds": program.seconds,
        "files": ["weld/weld_plan.json", "weld/reach.json", "weld/swath_plan.src", "weld/swath_plan.dat"],
    })
}

/// Prints the weld program's table (a row per seam, then the totals) and its unreachable
/// targets and flips, from the summary's `weld_program` section.
pub fn print_weld(section: &serde_json::Value) {
    let Some(seams) = section["seams"].as_array() else {
        crate::output::emit(&format!("\nweld program: {}\n", section["status"].as_str().unwrap_or("")));
        return;
    };
    crate::output::emit(&format!(
        "\nweld program (weld/swath_plan.src + .dat, KUKA KRL; weld/weld_plan.json, weld/reach.json) on the {}: {}\n",
        section["robot"].as_str().unwrap_or(""),
        section["status"].as_str().unwrap_or("")
    ));
    let mut t = Table::new(&["seam", "targets", "reachable", "unreachable", "flips", "length mm"]);
    for s in seams {
        let length = s["length_mm"].as_f64().map_or(String::new(), |v| format!("{v:.1}"));
        t.row(&[
            s["seam"].to_string(),
            s["targets"].to_string(),
            s["reachable"].to_string(),
            s["unreachable"].to_string(),
            s["flips"].to_string(),
            length,
        ]);
    }
    let unreachable = section["unreachable"].as_array().map_or(0, Vec::len);
    let flips = section["flips"].as_array().map_or(0, Vec::len);
    t.row(&[
        "all".into(),
        section["targets"].to_string(),
        section["reachable"].to_string(),
        unreachable.to_string(),
        flips.to_string(),
        String::new(),
    ]);
    t.print();
    for u in section["unreachable"].as_array().into_iter().flatten() {
        crate::output::emit(&format!(
            "unreachable: target {} (seam {}, {}): {}\n",
            u["index"],
            u["seam"],
            u["role"].as_str().unwrap_or(""),
            u["reason"].as_str().unwrap_or("")
        ));
    }
    for f in section["flips"].as_array().into_iter().flatten() {
        crate::output::emit(&format!(
            "flip between targets {} and {}: j{} moves {:.1}°\n",
            f["from"],
            f["to"],
            f["joint"],
            f["jump_deg"].as_f64().unwrap_or(f64::NAN)
        ));
    }
}
