//! `swath plan raster`: a raster tool path over a plane (`--plane "nx,ny,nz,d" --center X,Y,Z
//! --size W,H`), a cylinder (`--cylinder "px,py,pz,dx,dy,dz,r" --length L`) or a mesh (`--mesh
//! M.stl`, or a built-in scene) — a table, or `--json` PLAN.json with `skipped` (grid points
//! that did not project) and `skipped_segments`.

use anyhow::{bail, Context, Result};
use swath::plan::raster::{raster, Direction, Raster, RasterSpec, Surface};
use swath::plan::Tool;
use swath_geom::pose::iso_from_kuka;
use swath_geom::Vector3;

use crate::cmd::inputs::load_scene;
use crate::output::{print_json, Table};

/// Arguments of `swath plan raster`.
#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("surface").required(true).args(["plane", "cylinder", "mesh"])))]
pub struct RasterArgs {
    /// The plane n·p + d = 0, base frame, mm: "nx,ny,nz,d"; the tool stays on the side n points
    /// to. Needs --center and --size.
    #[arg(long, allow_hyphen_values = true)]
    plane: Option<String>,
    /// A cylinder, base frame, mm: "px,py,pz,dx,dy,dz,r" (axis point, axis direction, radius),
    /// rastered from outside over its whole circumference. Needs --length.
    #[arg(long, allow_hyphen_values = true)]
    cylinder: Option<String>,
    /// A mesh (STL, PLY, OBJ; base frame, mm) or a built-in twin scene (nde-plate, …), rastered
    /// by rays cast along --view.
    #[arg(long)]
    mesh: Option<String>,
    /// Grid centre X,Y,Z, mm: for a plane where it projects onto the plane; for a mesh (default:
    /// the middle of its bounding box).
    #[arg(long, allow_hyphen_values = true)]
    center: Option<String>,
    /// Grid size W,H, mm: W along the travel direction, H across (a mesh's default: its extent).
    #[arg(long, allow_hyphen_values = true)]
    size: Option<String>,
    /// Cylinder: the length rastered along the axis, centred at the axis point, mm.
    #[arg(long, allow_hyphen_values = true)]
    length: Option<f64>,
    /// Distance between raster lines, mm (and between points along a line unless --step).
    #[arg(long, allow_hyphen_values = true)]
    spacing: f64,
    /// Distance between points along a line, mm (default: --spacing).
    #[arg(long, allow_hyphen_values = true)]
    step: Option<f64>,
    /// TCP distance from the surface along its normal, mm.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    standoff: f64,
    /// Border left free on every side (cylinder: at both ends), mm.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    margin: f64,
    /// Travel direction of the lines: a vector "dx,dy,dz" (plane, mesh; default base x projected
    /// onto the surface) or axial / around (cylinder; default axial).
    #[arg(long, allow_hyphen_values = true)]
    direction: Option<String>,
    /// Mesh: the ray direction "dx,dy,dz" (where the tool looks), default 0,0,-1 (from above).
    #[arg(long, allow_hyphen_values = true)]
    view: Option<String>,
    /// TCP speed written on every target, mm/s (robot programs need one).
    #[arg(long, allow_hyphen_values = true)]
    speed: Option<f64>,
    /// The tool's name, written on every target with --tool-frame (robot programs need one).
    #[arg(long, requires = "tool_frame")]
    tool: Option<String>,
    /// The tool's flange_from_tcp as a KUKA pose "x,y,z,a,b,c" (mm, degrees).
    #[arg(long, requires = "tool", allow_hyphen_values = true)]
    tool_frame: Option<String>,
    /// The tool's mass, kg (RAPID's tooldata needs it).
    #[arg(long, requires = "tool", allow_hyphen_values = true)]
    tool_mass: Option<f64>,
    /// The part mesh (STL, PLY, OBJ; base frame, mm) or a built-in scene, checked for
    /// collisions with the carried tool and sensor before the plan is written.
    #[arg(long)]
    part: Option<String>,
    #[command(flatten)]
    gate: crate::cmd::plan_gate::GateArgs,
}

/// Runs `swath plan raster`.
pub fn run(args: &RasterArgs, json: bool) -> Result<()> {
    let direction = parse_direction(args.direction.as_deref())?;
    let spec = RasterSpec {
        spacing_mm: args.spacing,
        step_mm: args.step,
        standoff_mm: args.standoff,
        margin_mm: args.margin,
        direction,
        speed_mm_s: args.speed,
        tool: tool(args)?,
    };
    let surface = surface(args, &direction)?;
    let r = raster(&surface, &spec)?;
    let targets = r.plan.resolve()?;
    let verdict = args.gate.check(&targets, args.part.as_deref())?;
    if json {
        let mut value = raster_json(&r)?;
        crate::cmd::plan_gate::annotate(&mut value, verdict.as_ref())?;
        print_json(&value);
    } else {
        summary(&r).print();
        crate::cmd::plan_gate::print_failures(verdict.as_ref());
    }
    crate::cmd::plan_gate::exit_if_failed(verdict.as_ref(), targets.len());
    Ok(())
}

fn surface(args: &RasterArgs, direction: &Direction) -> Result<Surface> {
    let unused = |name: &str, given: bool, surface: &str| if given { bail!("--{name} is not used with --{surface}") } else { Ok(()) };
    if let Some(text) = &args.plane {
        unused("length", args.length.is_some(), "plane")?;
        unused("view", args.view.is_some(), "plane")?;
        let [nx, ny, nz, d] = numbers::<4>("plane", "nx,ny,nz,d", text)?;
        let center = args.center.as_deref().context("--plane needs --center X,Y,Z")?;
        let size = args.size.as_deref().context("--plane needs --size W,H")?;
        let [cx, cy, cz] = numbers::<3>("center", "X,Y,Z", center)?;
        return Ok(Surface::plane(Vector3::new(nx, ny, nz), d, Vector3::new(cx, cy, cz), numbers::<2>("size", "W,H", size)?)?);
    }
    if let Some(text) = &args.cylinder {
        for (name, given) in [("center", args.center.is_some()), ("size", args.size.is_some()), ("view", args.view.is_some())] {
            unused(name, given, "cylinder")?;
        }
        let [px, py, pz, dx, dy, dz, r] = numbers::<7>("cylinder", "px,py,pz,dx,dy,dz,r", text)?;
        let length = args.length.context("--cylinder needs --length L")?;
        return Ok(Surface::cylinder(Vector3::new(px, py, pz), Vector3::new(dx, dy, dz), r, length)?);
    }
    let spec = args.mesh.as_deref().context("give --plane, --cylinder or --mesh")?;
    unused("length", args.length.is_some(), "mesh")?;
    let mesh = load_scene(spec).with_context(|| format!("--mesh {spec}"))?.mesh;
    let view = args.view.as_deref().map(|v| numbers::<3>("view", "dx,dy,dz", v)).transpose()?.unwrap_or([0.0, 0.0, -1.0]);
    let center = args.center.as_deref().map(|c| numbers::<3>("center", "X,Y,Z", c)).transpose()?.map(Vector3::from);
    let size = args.size.as_deref().map(|s| numbers::<2>("size", "W,H", s)).transpose()?;
    Ok(Surface::mesh(&mesh, Vector3::from(view), center, size, direction)?)
}

/// The tool of --tool, --tool-frame (KUKA x,y,z,a,b,c) and --tool-mass.
fn tool(args: &RasterArgs) -> Result<Option<Tool>> {
    let (Some(name), Some(frame)) = (&args.tool, &args.tool_frame) else { return Ok(None) };
    let flange_from_tcp = iso_from_kuka(numbers::<6>("tool-frame", "x,y,z,a,b,c (mm, degrees)", frame)?);
    if let Some(m) = args.tool_mass.filter(|m| !(m.is_finite() && *m > 0.0)) {
        bail!("--tool-mass {m}: must be finite and > 0 kg");
    }
    Ok(Some(Tool::new(name, &flange_from_tcp, args.tool_mass)))
}

/// `axial`, `around` or a vector `dx,dy,dz`; absent: the surface's default.
fn parse_direction(text: Option<&str>) -> Result<Direction> {
    Ok(match text.map(str::trim) {
        None => Direction::Default,
        Some("axial") => Direction::Axial,
        Some("around") => Direction::Around,
        Some(v) => Direction::Vector(Vector3::from(numbers::<3>("direction", "dx,dy,dz (or axial / around)", v)?)),
    })
}

/// Exactly `N` comma-separated finite numbers, or an error naming the flag and the form.
fn numbers<const N: usize>(flag: &str, form: &str, text: &str) -> Result<[f64; N]> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != N {
        bail!("--{flag} \"{text}\": expected {N} numbers {form}, got {}", parts.len());
    }
    let mut out = [0.0; N];
    for (k, part) in parts.iter().enumerate() {
        out[k] = part
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .with_context(|| format!("--{flag} \"{text}\": number {} ('{part}') of {form} is not a finite number", k + 1))?;
    }
    Ok(out)
}

/// PLAN.json plus `skipped` (grid points) and `skipped_segments`.
fn raster_json(r: &Raster) -> Result<serde_json::Value> {
    let mut value = serde_json::to_value(&r.plan)?;
    value["skipped"] = r.skipped.into();
    value["grid_points"] = r.grid_points.into();
    value["lines"] = r.lines.into();
    value["skipped_segments"] =
        r.skipped_segments.iter().map(|s| serde_json::json!({ "line": s.line, "points": s.points, "from": s.from, "to": s.to })).collect();
    Ok(value)
}

fn summary(r: &Raster) -> Table {
    let mut t = Table::new(&["raster", "value"]);
    t.row(&["lines".to_string(), r.lines.to_string()]);
    t.row(&["grid points".to_string(), r.grid_points.to_string()]);
    t.row(&["targets".to_string(), r.plan.targets.len().to_string()]);
    t.row(&["skipped points".to_string(), r.skipped.to_string()]);
    for s in &r.skipped_segments {
        let p = |v: [f64; 3]| format!("({:.1}, {:.1}, {:.1})", v[0], v[1], v[2]);
        t.row(&[format!("skipped on line {}", s.line), format!("{} points {} … {}", s.points, p(s.from), p(s.to))]);
    }
    t
}
