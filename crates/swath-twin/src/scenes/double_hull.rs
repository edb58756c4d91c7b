//! `double-hull`: one cell of a ship's double hull with the gear of a welding crew in it — the
//! LiDAR scene.
//!
//! Base frame: origin at the centre of the floor plate's top face; x along the cell (length),
//! y across (width), z up. The cell (defaults of [`DoubleHullConfig`]) is 3200 long, 2400 wide
//! and 1600 high inside; both ends (x = ±1600) are open. A LiDAR is expected near the middle,
//! about (0, 0, 800) — the scan centre.
//!
//! * "floor" / "ceiling": 15 mm plates, z ∈ [−15, 0] and [1600, 1615], spanning the cell.
//! * "wall-port" / "wall-starboard": 12 mm plates at y ∈ [1200, 1212] and [−1212, −1200].
//! * "floor-stiffener-i" / "ceiling-stiffener-i": longitudinal flat bars (12 mm thick, 150 mm
//!   high) along x at y = −900, −300, 300, 900 (600 mm spacing), standing on the floor and
//!   hanging from the ceiling.
//! * "pipe-165": solid Ø 165 × 2970 mm along x, centre line at y = −1050, z = 82.5 (on the
//!   floor between the starboard wall and the outermost starboard stiffener).
//! * "pipe-115": solid Ø 115 × 1000 mm along y from y = 100 to 1100 at x = 1000, lying on the
//!   floor stiffeners (centre line z = 150 + 57.5).
//! * "robot-a" / "robot-b": 400 × 300 × 300 mm boxes on the floor at (−1000, 600) and (400, 0).
//! * "hose-feeder": a 500 × 400 × 350 box at (1000, −600) with a Ø 60 × 400 mm hose drum
//!   cylinder standing on it.
//! * "table": 800 × 500 × 30 mm top at z ∈ [750, 780] over (−300, −600), four 40 × 40 legs.
//!
//! Solid pipes stand in for real ones (a LiDAR sees only the outside). Every part is a closed
//! box or cylinder; parts touch but are not merged.

use super::at;
use crate::error::{Error, Result};
use crate::primitives::{box_mesh, cylinder};
use crate::scene::{Scene, SceneBuilder};
use std::f64::consts::FRAC_PI_2;
use swath_geom::{Iso3, Vector3};
use swath_mesh::TriMesh;

/// Cell size and stiffening of the double-hull scene (mm).
#[derive(Debug, Clone, PartialEq)]
pub struct DoubleHullConfig {
    /// Inside length along x, mm.
    pub length_mm: f64,
    /// Inside width along y, mm.
    pub width_mm: f64,
    /// Inside height along z, mm.
    pub height_mm: f64,
    /// Plate thickness of floor and ceiling, mm.
    pub plate_mm: f64,
    /// Plate thickness of the side walls, mm.
    pub wall_mm: f64,
    /// Spacing of the longitudinal stiffeners across y, mm (placed symmetrically about y = 0).
    pub stiffener_spacing_mm: f64,
    /// Height of a stiffener (flat bar), mm.
    pub stiffener_height_mm: f64,
    /// Thickness of a stiffener, mm.
    pub stiffener_thickness_mm: f64,
}

impl Default for DoubleHullConfig {
    fn default() -> Self {
        Self {
            length_mm: 3200.0,
            width_mm: 2400.0,
            height_mm: 1600.0,
            plate_mm: 15.0,
            wall_mm: 12.0,
            stiffener_spacing_mm: 600.0,
            stiffener_height_mm: 150.0,
            stiffener_thickness_mm: 12.0,
        }
    }
}

impl DoubleHullConfig {
    /// y positions of the stiffeners (mm): the offsets ±spacing/2, ±3·spacing/2, … inside the walls.
    pub fn stiffener_positions_mm(&self) -> Vec<f64> {
        let half = 0.5 * self.width_mm - self.stiffener_thickness_mm;
        let mut positions = Vec::new();
        let mut y = 0.5 * self.stiffener_spacing_mm;
        while y <= half {
            positions.extend([-y, y]);
            y += self.stiffener_spacing_mm;
        }
        positions.sort_by(f64::total_cmp);
        positions
    }

    fn validate(&self) -> Result<()> {
        let fields = [
            ("cell length (mm)", self.length_mm),
            ("cell width (mm)", self.width_mm),
            ("cell height (mm)", self.height_mm),
            ("plate thickness (mm)", self.plate_mm),
            ("wall thickness (mm)", self.wall_mm),
            ("stiffener spacing (mm)", self.stiffener_spacing_mm),
            ("stiffener height (mm)", self.stiffener_height_mm),
            ("stiffener thickness (mm)", self.stiffener_thickness_mm),
        ];
        for (what, value) in fields {
            if !(value > 0.0 && value.is_finite()) {
                return Err(Error::BadParameter { what: what.into(), value, why: "must be positive and finite".into() });
            }
        }
        if self.stiffener_height_mm >= 0.5 * self.height_mm {
            return Err(Error::BadParameter {
                what: "stiffener height (mm)".into(),
                value: self.stiffener_height_mm,
                why: format!("must be below half the cell height {} mm", self.height_mm),
            });
        }
        Ok(())
    }
}

/// A box of `size` (mm) whose bottom face centre is at (x, y, z) in the base frame.
fn box_on(size: [f64; 3], x: f64, y: f64, z: f64) -> Result<(TriMesh, Iso3)> {
    Ok((box_mesh(size, f64::INFINITY)?, at(x, y, z + 0.5 * size[2])))
}

/// Builds the scene for `config` (see the module docs; the gear keeps its default positions).
pub fn build(config: &DoubleHullConfig) -> Result<Scene> {
    config.validate()?;
    let mut scene = SceneBuilder::new("double-hull");
    let hull = scene.material("primed-steel", 0.45)?;
    let pipe = scene.material("pipe-steel", 0.4)?;
    let gear = scene.material("painted-gear", 0.6)?;
    let hose = scene.material("rubber-hose", 0.1)?;
    let c = config;
    let (l, w, h) = (c.length_mm, c.width_mm, c.height_mm);
    let plates = [
        ("floor", box_on([l, w + 2.0 * c.wall_mm, c.plate_mm], 0.0, 0.0, -c.plate_mm)?),
        ("ceiling", box_on([l, w + 2.0 * c.wall_mm, c.plate_mm], 0.0, 0.0, h)?),
        ("wall-port", box_on([l, c.wall_mm, h], 0.0, 0.5 * (w + c.wall_mm), 0.0)?),
        ("wall-starboard", box_on([l, c.wall_mm, h], 0.0, -0.5 * (w + c.wall_mm), 0.0)?),
    ];
    for (name, (mesh, pose)) in plates {
        scene.part(name, &mesh, pose, hull, &[("thickness_mm", if name.starts_with("wall") { c.wall_mm } else { c.plate_mm })])?;
    }
    let bar = [l, c.stiffener_thickness_mm, c.stiffener_height_mm];
    let bar_dims =
        [("height_mm", c.stiffener_height_mm), ("thickness_mm", c.stiffener_thickness_mm), ("spacing_mm", c.stiffener_spacing_mm)];
    for (i, y) in c.stiffener_positions_mm().into_iter().enumerate() {
        let (mesh, pose) = box_on(bar, 0.0, y, 0.0)?;
        scene.part(&format!("floor-stiffener-{i}"), &mesh, pose, hull, &bar_dims)?;
        let (mesh, pose) = box_on(bar, 0.0, y, h - c.stiffener_height_mm)?;
        scene.part(&format!("ceiling-stiffener-{i}"), &mesh, pose, hull, &bar_dims)?;
    }
    add_gear(&mut scene, c, pipe, gear, hose)?;
    Ok(scene.finish([0.0, 0.0, 0.5 * h]))
}

/// Pipes, robots, hose feeder and table (fixed positions, see the module docs).
fn add_gear(scene: &mut SceneBuilder, c: &DoubleHullConfig, pipe: u16, gear: u16, hose: u16) -> Result<()> {
    // Cylinders are built along +z and turned: Ry(+90°) maps z → x, Rx(−90°) maps z → y.
    let along_x = |x0: f64, y: f64, z: f64| Iso3::new(Vector3::new(x0, y, z), Vector3::y() * FRAC_PI_2);
    let along_y = |x: f64, y0: f64, z: f64| Iso3::new(Vector3::new(x, y0, z), Vector3::x() * -FRAC_PI_2);
    scene.part(
        "pipe-165",
        &cylinder(82.5, 2970.0, 96)?,
        along_x(-1485.0, -1050.0, 82.5),
        pipe,
        &[("diameter_mm", 165.0), ("length_mm", 2970.0)],
    )?;
    let z115 = c.stiffener_height_mm + 57.5;
    scene.part(
        "pipe-115",
        &cylinder(57.5, 1000.0, 72)?,
        along_y(1000.0, 100.0, z115),
        pipe,
        &[("diameter_mm", 115.0), ("length_mm", 1000.0)],
    )?;
    for (name, x, y) in [("robot-a", -1000.0, 600.0), ("robot-b", 400.0, 0.0)] {
        let (mesh, pose) = box_on([400.0, 300.0, 300.0], x, y, 0.0)?;
        scene.part(name, &mesh, pose, gear, &[("length_mm", 400.0), ("width_mm", 300.0), ("height_mm", 300.0)])?;
    }
    let (feeder, feeder_pose) = box_on([500.0, 400.0, 350.0], 1000.0, -600.0, 0.0)?;
    scene.part("hose-feeder", &feeder, feeder_pose, gear, &[("length_mm", 500.0), ("width_mm", 400.0), ("height_mm", 350.0)])?;
    scene.part(
        "hose-drum",
        &cylinder(30.0, 400.0, 48)?,
        at(1000.0, -600.0, 350.0),
        hose,
        &[("diameter_mm", 60.0), ("height_mm", 400.0)],
    )?;
    let (top, top_pose) = box_on([800.0, 500.0, 30.0], -300.0, -600.0, 750.0)?;
    scene.part("table-top", &top, top_pose, gear, &[("length_mm", 800.0), ("width_mm", 500.0), ("height_mm", 780.0)])?;
    for (i, (dx, dy)) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].into_iter().enumerate() {
        let (leg, leg_pose) = box_on([40.0, 40.0, 750.0], -300.0 + dx * 350.0, -600.0 + dy * 220.0, 0.0)?;
        scene.part(&format!("table-leg-{i}"), &leg, leg_pose, gear, &[("size_mm", 40.0), ("height_mm", 750.0)])?;
    }
    Ok(())
}
