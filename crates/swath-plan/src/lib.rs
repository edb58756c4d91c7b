//! # swath-plan — scan trajectories and robot programs
//!
//! One job: turn what the user wants scanned into robot motion.
//!
//! * [`plan_from_script`] reads a trajectory script (docs/trajectory.md): `convention kuka`
//!   first, then `speed V` (mm/s), `tool NAME FRAME`, and motions — `line FROM TO`, `arc P1 P2
//!   P3`, `spherical CENTRE radius R phi A..B count N theta C..D count M sweep L` — each with
//!   `profiles N` or `profiles step S`. Poses are in the declared robot convention
//!   (swath-geom's parsing). Errors name the line and the column.
//! * [`Plan`] is PLAN.json: targets `base_from_tcp` (4×4 rows, base frame, mm), the profiles
//!   taken on the move into each, the speed (mm/s) and the tool (`flange_from_tcp`, mm).
//! * [`weld`] turns detected seams into torch paths, [`polish`] a part's measured rim into a
//!   polishing path (both PLAN.json, with a role per target).
//! * [`export`] writes a plan as KUKA KRL, ABB RAPID, URScript, FANUC TP or CSV.
//! * [`raster`] lays a grid over a plane, a cylinder or a mesh, projects it by ray casting and
//!   gives every point a tool frame (z into the surface, serpentine order, misses reported).
//! * [`collision`] checks the carried tool and sensor boxes against the part mesh and the cell's
//!   obstacles at every target and along every move (reported like unreachable targets).
//! * [`coverage`] judges which of a part's surface a plan measures (stand-off window, fan,
//!   incidence, camera, occlusion, point density) and [`coverage::auto`] picks sweeps to cover it.
//! * [`preview`] builds a picture's geometry: a dot at every scanner position, an arrow where it
//!   looks.
//!
//! Frames: `base` (the robot base), `flange`, `tcp` (for a scanner: its z axis is the view
//! direction, x the laser line). Lengths mm, angles radians inside; degrees, metres and
//! quaternions only in the script and the robot programs, where the robot speaks them.
//!
//! ```
//! let plan = swath_plan::plan_from_script(
//!     "convention kuka\nspeed 100\ntool scanner 0,0,0,0,0,0\n\
//!      spherical 600,0,0 radius 380 phi -40..40 count 3 theta -20..20 step 40 sweep 150 profiles 300\n",
//! )
//! .unwrap();
//! assert_eq!(plan.targets.len(), 12); // 6 sweeps, a start and an end each
//! ```

pub mod collision;
pub mod coverage;
pub mod error;
pub mod expand;
pub mod export;
pub mod families;
pub mod path_target;
pub mod plan;
pub mod polish;
pub mod preview;
pub mod raster;
pub mod robot;
pub mod script;
pub mod weld;

pub use error::{Error, Result};
pub use expand::plan_from_script;
pub use plan::{Motion, Plan, ResolvedTarget, ResolvedTool, Target, Tool};
