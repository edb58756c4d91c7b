//! URScript: `swath_plan.script`, one `def` (the controller runs it as it arrives) that sets the
//! TCP and moves linearly to every target: `movel(p[x, y, z, rx, ry, rz], a=1.2, v=…)` with
//! positions in metres, the rotation as a rotation vector in radians (swath-geom's, exact near
//! θ = π), speed in m/s and UR's default tool acceleration 1.2 m/s².

use std::fmt::Write;

use swath_geom::pose::ur_from_iso;
use swath_geom::Iso3;

use super::{Moves, ProgramFile, PROGRAM_NAME};

/// The tool acceleration every `movel` is given, m/s² (URScript's default).
pub const ACCELERATION_M_S2: f64 = 1.2;

/// The script of the plan's moves.
pub fn urscript(moves: &Moves) -> ProgramFile {
    let mut s = String::new();
    let _ = writeln!(s, "def {PROGRAM_NAME}():");
    let _ = writeln!(s, "  # Swath plan: {} targets, base_from_tcp in the robot base, metres and rotation vectors", moves.moves.len());
    let mut tool = usize::MAX;
    for m in &moves.moves {
        if m.tool != tool {
            tool = m.tool;
            let _ = writeln!(s, "  set_tcp({})  # {}", pose(&moves.tools[tool].flange_from_tcp), moves.tools[tool].name);
        }
        let _ = writeln!(
            s,
            "  movel({}, a={ACCELERATION_M_S2}, v={:.6})  # profiles {}",
            pose(&m.target.base_from_tcp),
            m.speed_mm_s / 1000.0,
            m.target.profiles
        );
    }
    let _ = writeln!(s, "end");
    ProgramFile { name: format!("{PROGRAM_NAME}.script"), text: s }
}

/// `p[x, y, z, rx, ry, rz]`: metres to 0.1 µm, radians to 1e-10.
fn pose(iso: &Iso3) -> String {
    let [x, y, z, rx, ry, rz] = ur_from_iso(iso);
    format!("p[{x:.7}, {y:.7}, {z:.7}, {rx:.10}, {ry:.10}, {rz:.10}]")
}
