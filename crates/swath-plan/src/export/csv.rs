//! Plain CSV: one row per target — position (mm), scalar-first unit quaternion, profiles,
//! speed (mm/s, empty when the plan has none) and tool name (empty when none).

use std::fmt::Write;

use swath_geom::pose::abb_from_iso;

use super::{ProgramFile, PROGRAM_NAME};
use crate::plan::ResolvedTarget;

/// The header line of the CSV.
pub const HEADER: &str = "index,x_mm,y_mm,z_mm,qw,qx,qy,qz,profiles,speed_mm_s,tool";

/// The CSV of the targets.
pub fn csv(targets: &[ResolvedTarget]) -> ProgramFile {
    let mut s = format!("{HEADER}\n");
    for (i, t) in targets.iter().enumerate() {
        let [x, y, z, w, qx, qy, qz] = abb_from_iso(&t.base_from_tcp);
        let speed = t.speed_mm_s.map(|v| v.to_string()).unwrap_or_default();
        let tool = t.tool.as_ref().map(|t| t.name.replace([',', '"', '\n'], "_")).unwrap_or_default();
        let _ = writeln!(s, "{i},{x:.4},{y:.4},{z:.4},{w:.9},{qx:.9},{qy:.9},{qz:.9},{},{speed},{tool}", t.profiles);
    }
    ProgramFile { name: format!("{PROGRAM_NAME}.csv"), text: s }
}
