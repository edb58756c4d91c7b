//! ABB RAPID: one module `swath_plan.mod` with the tool's `tooldata`, a `robtarget` per
//! target (mm, quaternion q1 = w first, configuration ignored with `ConfL \Off`), a
//! `speeddata` per speed (TCP mm/s; reorientation 500 °/s as RAPID's v100 … v1000) and a
//! `MoveL … fine` per target in `wobj0`, the robot base.

use std::fmt::Write;

use swath_geom::pose::abb_from_iso;
use swath_geom::Iso3;

use super::{Moves, ProgramFile, Robot, PROGRAM_NAME};
use crate::error::{Error, Result};

/// The module of the plan's moves.
///
/// # Errors
/// [`Error::Export`] when a tool has no mass (RAPID's load data needs one).
pub fn rapid(moves: &Moves) -> Result<Vec<ProgramFile>> {
    let mut s = String::new();
    let _ = writeln!(s, "MODULE {PROGRAM_NAME}");
    let _ =
        writeln!(s, "  ! Swath plan: {} targets, base_from_tcp in the robot base (wobj0), mm, quaternions scalar first", moves.moves.len());
    for (k, tool) in moves.tools.iter().enumerate() {
        let mass = tool.mass_kg.ok_or_else(|| Error::Export {
            robot: Robot::Rapid.label(),
            message: format!(
                "tool '{}' has no mass; RAPID's tooldata needs it (`tool {} FRAME mass KG` in the script)",
                tool.name, tool.name
            ),
        })?;
        let [x, y, z, q1, q2, q3, q4] = abb_from_iso(&tool.flange_from_tcp);
        let _ = writeln!(
            s,
            "  PERS tooldata tool_{}:=[TRUE,[[{x:.4},{y:.4},{z:.4}],[{q1:.9},{q2:.9},{q3:.9},{q4:.9}]],[{mass},[0,0,0],[1,0,0,0],0,0,0]]; ! {}, load's centre of gravity at the flange",
            k + 1,
            tool.name
        );
    }
    let mut speeds: Vec<f64> = Vec::new();
    for m in &moves.moves {
        if !speeds.contains(&m.speed_mm_s) {
            speeds.push(m.speed_mm_s);
            let _ = writeln!(s, "  CONST speeddata speed_{}:=[{},500,5000,1000];", speeds.len(), m.speed_mm_s);
        }
    }
    for (i, m) in moves.moves.iter().enumerate() {
        let _ = writeln!(s, "  CONST robtarget p{}:={};", i + 1, robtarget(&m.target.base_from_tcp));
    }
    let _ = writeln!(s, "  PROC main()\n    ConfL \\Off;");
    for (i, m) in moves.moves.iter().enumerate() {
        let v = speeds.iter().position(|v| *v == m.speed_mm_s).unwrap_or(0) + 1;
        let _ = writeln!(s, "    MoveL p{}, speed_{v}, fine, tool_{} \\WObj:=wobj0; ! profiles {}", i + 1, m.tool + 1, m.target.profiles);
    }
    let _ = writeln!(s, "  ENDPROC\nENDMODULE");
    Ok(vec![ProgramFile { name: format!("{PROGRAM_NAME}.mod"), text: s }])
}

/// `[[x,y,z],[q1,q2,q3,q4],[0,0,0,0],[9E9,…]]`: mm to 0.1 µm, quaternion to 1e-9.
fn robtarget(pose: &Iso3) -> String {
    let [x, y, z, q1, q2, q3, q4] = abb_from_iso(pose);
    format!("[[{x:.4},{y:.4},{z:.4}],[{q1:.9},{q2:.9},{q3:.9},{q4:.9}],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]]")
}
