//! KUKA KRL: `swath_plan.src` (the moves: `LIN XPi`, or `CIRC XAi, XPi` for a target reached
//! by a circular move through its auxiliary point) and `swath_plan.dat` (the frames). Positions X Y Z
//! in mm, orientations A B C in degrees (R = Rz(A)·Ry(B)·Rx(C)), speeds `$VEL.CP` in m/s.
//! `BAS(#INITMOV, 0)` sets the controller's default accelerations, then `$BASE` is the robot
//! base (the plan's frame) and `$TOOL` the plan's `flange_from_tcp`.

use std::fmt::Write;

use swath_geom::pose::kuka_from_iso;
use swath_geom::Iso3;

use super::{Moves, ProgramFile, PROGRAM_NAME};
use crate::error::Result;

/// The `.src` and `.dat` files of the plan's moves, the plan's frame being the robot's root.
pub fn krl(moves: &Moves) -> Result<Vec<ProgramFile>> {
    krl_in_base(moves, &Iso3::identity())
}

/// The `.src` and `.dat` files of the plan's moves with `BASE_PLAN` = `robot_from_base`: the
/// plan's base frame in the robot's root frame (`$WORLD` = `$ROBROOT`, mm), so the targets stay
/// in the plan's frame.
pub fn krl_in_base(moves: &Moves, robot_from_base: &Iso3) -> Result<Vec<ProgramFile>> {
    Ok(vec![
        ProgramFile { name: format!("{PROGRAM_NAME}.src"), text: src(moves) },
        ProgramFile { name: format!("{PROGRAM_NAME}.dat"), text: dat(moves, robot_from_base) },
    ])
}

fn src(moves: &Moves) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "&ACCESS RVP\nDEF {PROGRAM_NAME}( )");
    let _ = writeln!(s, "  ; Swath plan: {} targets, base_from_tcp in the robot base, mm and degrees", moves.moves.len());
    let _ = writeln!(s, "  BAS(#INITMOV, 0) ; default velocities and accelerations for $ACC and $VEL.ORI");
    let _ = writeln!(s, "  $BASE = BASE_PLAN");
    let (mut speed, mut tool) = (f64::NAN, usize::MAX);
    for (i, m) in moves.moves.iter().enumerate() {
        if m.tool != tool {
            tool = m.tool;
            let _ = writeln!(s, "  $TOOL = TOOL_{} ; {}", tool + 1, moves.tools[tool].name);
        }
        if m.speed_mm_s != speed {
            speed = m.speed_mm_s;
            let _ = writeln!(s, "  $VEL.CP = {:.6} ; m/s ({speed} mm/s)", speed / 1000.0);
        }
        match m.target.circ_aux_mm {
            Some(_) => _ = writeln!(s, "  CIRC XA{0}, XP{0} ; profiles {1}", i + 1, m.target.profiles),
            None => _ = writeln!(s, "  LIN XP{} ; profiles {}", i + 1, m.target.profiles),
        }
    }
    let _ = writeln!(s, "END");
    s
}

fn dat(moves: &Moves, robot_from_base: &Iso3) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "&ACCESS RVP\nDEFDAT {PROGRAM_NAME} PUBLIC");
    let _ = writeln!(s, "  DECL FRAME BASE_PLAN={}", frame(robot_from_base));
    for (k, tool) in moves.tools.iter().enumerate() {
        let _ = writeln!(s, "  DECL FRAME TOOL_{}={} ; {}", k + 1, frame(&tool.flange_from_tcp), tool.name);
    }
    for (i, m) in moves.moves.iter().enumerate() {
        if let Some([x, y, z]) = m.target.circ_aux_mm {
            // CIRC takes the auxiliary point's position only; it is written with the end's
            // orientation.
            let aux = Iso3::from_parts(nalgebra::Translation3::new(x, y, z), m.target.base_from_tcp.rotation);
            let _ = writeln!(s, "  DECL FRAME XA{}={} ; CIRC auxiliary point", i + 1, frame(&aux));
        }
        let _ = writeln!(s, "  DECL FRAME XP{}={}", i + 1, frame(&m.target.base_from_tcp));
    }
    let _ = writeln!(s, "ENDDAT");
    s
}

/// `{X 1.0000,Y …,C …}`: mm to 0.1 µm, degrees to 1e-6.
fn frame(pose: &Iso3) -> String {
    let [x, y, z, a, b, c] = kuka_from_iso(pose);
    format!("{{X {x:.4},Y {y:.4},Z {z:.4},A {a:.6},B {b:.6},C {c:.6}}}")
}
