//! A trajectory script expanded into a [`Plan`]: the commands in order, the `convention`
//! first, then `speed` and `tool` in force for the motions that follow them.
//!
//! ```
//! let script = "convention kuka\nspeed 100 # mm/s\ntool scanner 0,0,0,0,0,0\n\
//!               line 500,0,400,0,0,180 700,0,400 profiles 400\n";
//! let plan = swath_plan::plan_from_script(script).unwrap();
//! assert_eq!(plan.targets.len(), 2);
//! assert_eq!(plan.targets[1].profiles, 400);
//! assert_eq!(plan.targets[1].pose[0][3], 700.0);
//! ```

use swath_geom::pose::Convention;

use crate::error::{Error, Result};
use crate::families::arc::arc_waypoints;
use crate::families::line::line_waypoints;
use crate::families::spherical::{spherical_waypoints, SphericalFamily};
use crate::families::{FamilyError, Waypoint};
use crate::plan::{Plan, Target, Tool};
use crate::script::clauses::{ClauseValue, Clauses, ProfileCount};
use crate::script::lex::{script_lines, ScriptLine, Word};
use crate::script::values::{pose, pose_or_position, position, positive};

/// What the commands so far have set.
#[derive(Debug, Default)]
struct State {
    convention: Option<Convention>,
    speed_mm_s: Option<f64>,
    tool: Option<Tool>,
    targets: Vec<Target>,
}

/// Expands a trajectory script into its plan (targets `base_from_tcp`, mm, base frame).
///
/// # Errors
/// [`Error::Script`] with the line and column of the first word at fault: a first command
/// other than `convention`, an unknown command, a malformed number, pose or range, a missing or
/// repeated clause, a motion before `speed` or `tool`, a view not perpendicular to the motion,
/// or a script without any motion.
pub fn plan_from_script(text: &str) -> Result<Plan> {
    let mut state = State::default();
    for line in script_lines(text) {
        state.command(&line)?;
    }
    if state.targets.is_empty() {
        let line = text.lines().count().max(1);
        return Err(Error::script(line, 1, "the script has no motion (`line`, `arc` or `spherical`)"));
    }
    Ok(Plan { targets: state.targets })
}

impl State {
    fn command(&mut self, l: &ScriptLine) -> Result<()> {
        let head = l.words[0];
        let args = &l.words[1..];
        let convention = match (head.text, self.convention) {
            ("convention", None) => return self.convention(l),
            ("convention", Some(c)) => {
                return Err(Error::script(l.line, head.column, format!("the convention is already {c}; a script has one")))
            }
            (_, None) => {
                return Err(Error::script(
                    l.line,
                    head.column,
                    format!("the first command must be `convention NAME` ({}), got '{}'", Convention::list(), head.text),
                ))
            }
            (_, Some(c)) => c,
        };
        match head.text {
            "speed" => {
                let v = exactly(l, 1, "speed V (mm/s)")?;
                self.speed_mm_s = Some(positive(&v[0], l.line, "speed (mm/s)")?);
                Ok(())
            }
            "tool" => self.tool(l, convention),
            "line" | "arc" | "spherical" => {
                let (speed_mm_s, tool) = self.motion_settings(l)?;
                let waypoints = match head.text {
                    "line" => line(l, args, convention)?,
                    "arc" => arc(l, args, convention)?,
                    _ => spherical(l, args, convention)?,
                };
                let made = waypoints.iter().map(|w| {
                    let target = Target::new(&w.base_from_tcp, w.profiles, Some(speed_mm_s), Some(tool.clone()));
                    match w.aux_mm {
                        Some(aux) => target.circ(aux),
                        None => target,
                    }
                });
                self.targets.extend(made);
                Ok(())
            }
            other => Err(Error::script(
                l.line,
                head.column,
                format!("unknown command '{other}': expected convention, speed, tool, line, arc or spherical"),
            )),
        }
    }

    fn convention(&mut self, l: &ScriptLine) -> Result<()> {
        let v = exactly(l, 1, "convention NAME")?;
        let c: Convention = v[0].text.parse().map_err(|_| {
            Error::script(l.line, v[0].column, format!("unknown convention '{}': expected {}", v[0].text, Convention::list()))
        })?;
        self.convention = Some(c);
        Ok(())
    }

    fn tool(&mut self, l: &ScriptLine, convention: Convention) -> Result<()> {
        if l.words.len() < 3 {
            return Err(Error::script(
                l.line,
                l.words[0].column,
                format!("expected `tool NAME FRAME [mass KG]` (FRAME: flange_from_tcp as a {convention} pose)"),
            ));
        }
        let flange_from_tcp = pose(&l.words[2], l.line, convention)?;
        let clauses = Clauses::parse(&l.words[3..], l.line, &["mass"])?;
        let mass_kg = match clauses.get("mass") {
            Some(ClauseValue::Positive(m)) => Some(*m),
            _ => None,
        };
        self.tool = Some(Tool::new(l.words[1].text, &flange_from_tcp, mass_kg));
        Ok(())
    }

    /// The speed and tool in force for a motion, or an error at the motion's keyword.
    fn motion_settings(&self, l: &ScriptLine) -> Result<(f64, Tool)> {
        let at = l.words[0].column;
        let speed = self.speed_mm_s.ok_or_else(|| Error::script(l.line, at, "no `speed V` (mm/s) before this motion"))?;
        let tool = self.tool.clone().ok_or_else(|| Error::script(l.line, at, "no `tool NAME FRAME` before this motion"))?;
        Ok((speed, tool))
    }
}

fn line(l: &ScriptLine, args: &[Word], convention: Convention) -> Result<Vec<Waypoint>> {
    let positional = at_least(l, 2, "line FROM TO profiles N")?;
    let from = pose(&positional[0], l.line, convention)?;
    let to = pose_or_position(&positional[1], l.line, convention)?;
    let clauses = Clauses::parse(&args[2..], l.line, &["profiles"])?;
    let profiles = profiles(&clauses, l, "line")?;
    line_waypoints(&from, &to, profiles).map(Vec::from).map_err(|e| family_error(l, e))
}

fn arc(l: &ScriptLine, args: &[Word], convention: Convention) -> Result<Vec<Waypoint>> {
    let positional = at_least(l, 3, "arc P1 P2 P3 profiles N")?;
    let p1 = pose(&positional[0], l.line, convention)?;
    let p2 = pose_or_position(&positional[1], l.line, convention)?;
    let p3 = pose_or_position(&positional[2], l.line, convention)?;
    let clauses = Clauses::parse(&args[3..], l.line, &["profiles", "segments"])?;
    let profiles = profiles(&clauses, l, "arc")?;
    let segments = match clauses.get("segments") {
        Some(ClauseValue::Count(k)) => Some(*k),
        _ => None,
    };
    arc_waypoints(&p1, &p2, &p3, profiles, segments).map_err(|e| family_error(l, e))
}

fn spherical(l: &ScriptLine, args: &[Word], convention: Convention) -> Result<Vec<Waypoint>> {
    let positional = at_least(l, 1, "spherical CENTRE radius R phi A..B count N theta C..D count M sweep L profiles P")?;
    let centre = position(&positional[0], l.line, convention)?;
    let clauses = Clauses::parse(&args[1..], l.line, &["radius", "phi", "theta", "sweep", "profiles"])?;
    let at = l.words[0].column;
    let mm = |name: &str| match clauses.require(name, l.line, at, "spherical")? {
        ClauseValue::Positive(v) => Ok(*v),
        _ => Err(Error::script(l.line, at, format!("`{name}` needs a length (mm)"))),
    };
    let angles = |name: &str| match clauses.require(name, l.line, at, "spherical")? {
        ClauseValue::Angles(v) => Ok(v.iter().map(|d| d.to_radians()).collect::<Vec<f64>>()),
        _ => Err(Error::script(l.line, at, format!("`{name}` needs angles (deg)"))),
    };
    let family =
        SphericalFamily { centre, radius_mm: mm("radius")?, phi_rad: angles("phi")?, theta_rad: angles("theta")?, sweep_mm: mm("sweep")? };
    Ok(spherical_waypoints(&family, profiles(&clauses, l, "spherical")?))
}

fn profiles(clauses: &Clauses, l: &ScriptLine, command: &str) -> Result<ProfileCount> {
    match clauses.require("profiles", l.line, l.words[0].column, command)? {
        ClauseValue::Profiles(p) => Ok(*p),
        _ => Err(Error::script(l.line, l.words[0].column, "`profiles` needs a count")),
    }
}

/// The command's words after the keyword, exactly `n` of them.
fn exactly<'a>(l: &'a ScriptLine, n: usize, usage: &str) -> Result<&'a [Word<'a>]> {
    let args = &l.words[1..];
    match args.len().cmp(&n) {
        std::cmp::Ordering::Equal => Ok(args),
        std::cmp::Ordering::Less => Err(Error::script(l.line, l.words[0].column, format!("expected `{usage}`"))),
        std::cmp::Ordering::Greater => Err(Error::script(l.line, args[n].column, format!("unexpected '{}' after `{usage}`", args[n].text))),
    }
}

/// The command's first `n` words after the keyword, which must all be there.
fn at_least<'a>(l: &'a ScriptLine, n: usize, usage: &str) -> Result<&'a [Word<'a>]> {
    let args = &l.words[1..];
    if args.len() < n {
        return Err(Error::script(l.line, l.words[0].column, format!("expected `{usage}`")));
    }
    Ok(&args[..n])
}

/// A family's error at the column of the positional word it names.
fn family_error(l: &ScriptLine, e: FamilyError) -> Error {
    let column = e.word.and_then(|w| l.words.get(w + 1)).map_or(l.words[0].column, |w| w.column);
    Error::script(l.line, column, e.message)
}
