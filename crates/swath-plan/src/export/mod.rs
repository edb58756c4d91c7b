//! Robot programs from a plan, one module per language, each a pure function from the plan to
//! the files' text (the CLI writes them):
//!
//! | [`Robot`] | files | moves | pose | tool |
//! |---|---|---|---|---|
//! | `krl` | `swath_plan.src` + `.dat` | `LIN` (or `CIRC` through the aux point) to `FRAME`s, `$VEL.CP` (m/s) | X Y Z mm, A B C deg | `$TOOL` frame, `$BASE` = robot base |
//! | `rapid` | `swath_plan.mod` | `MoveL` to `robtarget`s, `speeddata`, `fine` | mm, quaternion q1 = w | `tooldata` (needs the mass) |
//! | `urscript` | `swath_plan.script` | `movel(p[…], a=1.2, v=…)` (m/s, UR's default a) | metres, rotation vector | `set_tcp(p[…])` |
//! | `fanuc` | `swath_plan.ls` | `L P[i] …mm/sec FINE` | X Y Z mm, W P R deg | `UTOOL_NUM`, the frame in a remark |
//! | `csv` | `swath_plan.csv` | one row per target | mm, quaternion w x y z | its name |
//!
//! Every pose is `base_from_tcp` in the robot's base frame. The programs take no
//! configuration (arm/wrist flags): KRL moves to `FRAME`s, RAPID runs with `ConfL \Off`, UR
//! solves the nearest; FANUC's `.ls` needs one and gets `N U T, 0, 0, 0` (reachability checks
//! are later work).

pub mod csv;
pub mod fanuc;
pub mod krl;
pub mod rapid;
pub mod urscript;

use crate::error::{Error, Result};
use crate::plan::{Plan, ResolvedTarget, ResolvedTool};

/// The program's name (file stem, KRL `DEF`, RAPID module, FANUC `/PROG`).
pub const PROGRAM_NAME: &str = "swath_plan";

/// A robot language to export to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Robot {
    /// KUKA KRL (`.src` + `.dat`).
    Krl,
    /// ABB RAPID (`.mod`).
    Rapid,
    /// Universal Robots URScript (`.script`).
    Urscript,
    /// FANUC TP, ASCII (`.ls`).
    Fanuc,
    /// Plain CSV, one row per target.
    Csv,
}

impl Robot {
    /// The language's name in messages (`KRL`, `RAPID`, …).
    pub fn label(self) -> &'static str {
        match self {
            Robot::Krl => "KRL",
            Robot::Rapid => "RAPID",
            Robot::Urscript => "URScript",
            Robot::Fanuc => "FANUC TP",
            Robot::Csv => "CSV",
        }
    }
}

/// One file of a program: its name (no directory) and its text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ProgramFile {
    /// File name, e.g. `swath_plan.src`.
    pub name: String,
    /// The file's text.
    pub text: String,
}

/// The program for `plan` in `robot`'s language.
///
/// # Errors
/// [`Error::PlanField`] for a pose that is not rigid; [`Error::Export`] when a target has no
/// speed or no tool (not for CSV) or RAPID's tool has no mass.
pub fn export(plan: &Plan, robot: Robot) -> Result<Vec<ProgramFile>> {
    let targets = plan.resolve()?;
    match robot {
        Robot::Csv => Ok(vec![csv::csv(&targets)]),
        Robot::Krl => krl::krl(&moves(&targets, robot)?),
        Robot::Rapid => rapid::rapid(&moves(&targets, robot)?),
        Robot::Urscript => Ok(vec![urscript::urscript(&moves(&targets, robot)?)]),
        Robot::Fanuc => Ok(vec![fanuc::fanuc(&moves(&targets, robot)?)]),
    }
}

/// KUKA KRL for `plan` whose base frame stands at `robot_from_base` in the robot's root frame
/// (mm): `BASE_PLAN` is that frame, the targets stay in the plan's frame ([`krl::krl_in_base`]).
///
/// # Errors
/// As [`export`].
pub fn export_krl_in_base(plan: &Plan, robot_from_base: &swath_geom::Iso3) -> Result<Vec<ProgramFile>> {
    let targets = plan.resolve()?;
    krl::krl_in_base(&moves(&targets, Robot::Krl)?, robot_from_base)
}

/// A target with everything a robot move needs.
#[derive(Debug, Clone, Copy)]
pub struct Move<'a> {
    /// The target.
    pub target: &'a ResolvedTarget,
    /// TCP speed, mm/s.
    pub speed_mm_s: f64,
    /// Index of the tool in [`Moves::tools`].
    pub tool: usize,
}

/// A plan's moves and its distinct tools, in order of first use.
#[derive(Debug, Clone)]
pub struct Moves<'a> {
    /// One per target.
    pub moves: Vec<Move<'a>>,
    /// The distinct tools.
    pub tools: Vec<&'a ResolvedTool>,
}

/// Every target's speed and tool, or an error naming the first target without them.
fn moves(targets: &[ResolvedTarget], robot: Robot) -> Result<Moves<'_>> {
    let missing = |i: usize, what: &str| Error::Export {
        robot: robot.label(),
        message: format!("target {i} has no {what}; give it in the script (`speed V`, `tool NAME FRAME`) or in PLAN.json"),
    };
    let mut tools: Vec<&ResolvedTool> = Vec::new();
    let mut moves = Vec::with_capacity(targets.len());
    for (i, target) in targets.iter().enumerate() {
        let speed_mm_s = target.speed_mm_s.ok_or_else(|| missing(i, "speed_mm_s"))?;
        let tool = target.tool.as_ref().ok_or_else(|| missing(i, "tool"))?;
        let index = match tools.iter().position(|t| *t == tool) {
            Some(k) => k,
            None => {
                tools.push(tool);
                tools.len() - 1
            }
        };
        moves.push(Move { target, speed_mm_s, tool: index });
    }
    Ok(Moves { moves, tools })
}
