//! FANUC TP (ASCII `.ls`): `L P[i] V mm/sec FINE` per target, positions in `/POS` as X Y Z
//! (mm) and W P R (degrees; R = Rz(R)·Ry(P)·Rx(W)) in user frame 0 (the robot base) with tool
//! frames 1, 2, … in the order the plan uses its tools. FANUC's tool frames are taught on the
//! controller: the frame the plan expects for each UTOOL is stated in a remark. The
//! configuration is `N U T, 0, 0, 0` (no reachability check yet).

use std::fmt::Write;

use swath_geom::pose::fanuc_from_iso;
use swath_geom::Iso3;

use super::{Moves, ProgramFile, PROGRAM_NAME};

/// The program of the plan's moves.
pub fn fanuc(moves: &Moves) -> ProgramFile {
    let name = PROGRAM_NAME.to_ascii_uppercase();
    let mut main = Vec::new();
    main.push("UFRAME_NUM=0 ;".to_string());
    let mut tool = usize::MAX;
    for (i, m) in moves.moves.iter().enumerate() {
        if m.tool != tool {
            tool = m.tool;
            let t = moves.tools[tool];
            main.push(format!("! UTOOL {}: {} = {} ;", tool + 1, t.name, wpr_text(&t.flange_from_tcp)));
            main.push(format!("UTOOL_NUM={} ;", tool + 1));
        }
        main.push(format!("L P[{}] {}mm/sec FINE ;", i + 1, m.speed_mm_s.round().max(1.0)));
    }
    let mut s = String::new();
    let _ = writeln!(s, "/PROG  {name}\n/ATTR\nCOMMENT\t\t= \"Swath plan\";\nLINE_COUNT\t= {};\nPROTECT\t\t= READ_WRITE;", main.len());
    let _ = writeln!(s, "DEFAULT_GROUP\t= 1,*,*,*,*;\n/MN");
    for (k, line) in main.iter().enumerate() {
        let _ = writeln!(s, "{:>4}:  {line}", k + 1);
    }
    let _ = writeln!(s, "/POS");
    for (i, m) in moves.moves.iter().enumerate() {
        let [x, y, z, w, p, r] = fanuc_from_iso(&m.target.base_from_tcp);
        let _ = writeln!(s, "P[{}]{{\n   GP1:\n\tUF : 0, UT : {},\t\tCONFIG : 'N U T, 0, 0, 0',", i + 1, m.tool + 1);
        let _ = writeln!(s, "\tX = {x:.4}  mm,\tY = {y:.4}  mm,\tZ = {z:.4}  mm,\n\tW = {w:.6} deg,\tP = {p:.6} deg,\tR = {r:.6} deg\n}};");
    }
    let _ = writeln!(s, "/END");
    ProgramFile { name: format!("{PROGRAM_NAME}.ls"), text: s }
}

/// `X …, Y …, Z … mm, W …, P …, R … deg` for a remark.
fn wpr_text(pose: &Iso3) -> String {
    let [x, y, z, w, p, r] = fanuc_from_iso(pose);
    format!("X {x:.4}, Y {y:.4}, Z {z:.4} mm, W {w:.6}, P {p:.6}, R {r:.6} deg")
}
