//! The cell's collision bodies (docs/cell.md, `[collision]`): the boxes the robot carries (the
//! sensor's housing, the torch), each fixed to the flange, the sensor or the TCP frame, and the
//! static obstacles of the cell (boxes, or meshes from files) in the robot base frame. Sizes are
//! full edge lengths in mm; a box's pose places its centre and axes.
//!
//! Without a `[collision]` table (or without its `bodies`) the cell carries
//! [`CollisionBodies::twin_default`]: a profiler housing the size of an LJ-X8400 head behind
//! the sensor's window and the last 150 mm of a torch behind the TCP; no obstacles unless
//! listed. `bodies = []` carries nothing.

use std::path::PathBuf;

use swath_geom::Iso3;

use crate::error::{Error, Result};
use crate::transform::TransformToml;

/// The frame a carried body is fixed to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BodyFrame {
    /// The flange (`flange_from_body`).
    Flange,
    /// The sensor (`sensor_from_body`; placed through the cell's `flange_from_sensor`).
    Sensor,
    /// The TCP of the active tool (`tcp_from_body`; moves with the plan's tool).
    Tcp,
}

/// A box the robot carries.
#[derive(Debug, Clone, PartialEq)]
pub struct CarriedBody {
    /// Its name in reports (`sensor`, `torch`).
    pub name: String,
    /// The frame it is fixed to.
    pub frame: BodyFrame,
    /// The box's centre and axes in that frame, mm.
    pub frame_from_body: Iso3,
    /// Edge lengths along the box's x, y, z, mm.
    pub size_mm: [f64; 3],
}

/// What a static obstacle is.
#[derive(Debug, Clone, PartialEq)]
pub enum ObstacleShape {
    /// A box: its centre and axes in the base frame and its edge lengths (mm).
    Box {
        /// `base_from_box`, mm.
        base_from_box: Iso3,
        /// Edge lengths along the box's x, y, z, mm.
        size_mm: [f64; 3],
    },
    /// A mesh file (STL, PLY, OBJ; mm) placed by `base_from_mesh`; a relative path is taken
    /// from the cell file's folder.
    Mesh {
        /// The file, as written in the cell file.
        path: PathBuf,
        /// `base_from_mesh`, mm.
        base_from_mesh: Iso3,
    },
}

/// A static obstacle of the cell.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticObstacle {
    /// Its name in reports (`fixture`, `table`).
    pub name: String,
    /// Its shape and place.
    pub shape: ObstacleShape,
}

/// Every collision body of a cell.
#[derive(Debug, Clone, PartialEq)]
pub struct CollisionBodies {
    /// What the robot carries.
    pub carried: Vec<CarriedBody>,
    /// What stands still in the cell.
    pub obstacles: Vec<StaticObstacle>,
}

impl Default for CollisionBodies {
    /// [`CollisionBodies::twin_default`].
    fn default() -> Self {
        Self::twin_default()
    }
}

impl CollisionBodies {
    /// The twin's steel-node cell: a profiler housing 70 × 150 × 100 mm (x along the laser
    /// line, y along the triangulation base, z from the flange to the window; roughly an
    /// LJ-X8400 head — give your head's drawing in the cell file) whose window face is the
    /// sensor frame's origin, and a torch box 30 × 30 × 150 mm on the TCP axis ending 15 mm
    /// before the TCP (the free wire stick-out, which touches the work by design).
    pub fn twin_default() -> Self {
        Self {
            carried: vec![
                CarriedBody {
                    name: "sensor".into(),
                    frame: BodyFrame::Sensor,
                    frame_from_body: Iso3::translation(0.0, 0.0, -50.0),
                    size_mm: [70.0, 150.0, 100.0],
                },
                CarriedBody {
                    name: "torch".into(),
                    frame: BodyFrame::Tcp,
                    frame_from_body: Iso3::translation(0.0, 0.0, -90.0),
                    size_mm: [30.0, 30.0, 150.0],
                },
            ],
            obstacles: Vec::new(),
        }
    }
}

/// The TOML shape of `[collision]`.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct CollisionToml {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    bodies: Option<Vec<BodyToml>>,
    #[serde(default)]
    obstacles: Vec<ObstacleToml>,
}

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct BodyToml {
    name: String,
    frame: BodyFrame,
    pose: TransformToml,
    size_mm: [f64; 3],
}

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct ObstacleToml {
    name: String,
    pose: TransformToml,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    size_mm: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    mesh: Option<PathBuf>,
}

impl CollisionToml {
    /// The bodies this table describes, every size, pose and name checked.
    pub(crate) fn to_bodies(&self) -> Result<CollisionBodies> {
        let mut names = std::collections::BTreeSet::new();
        let mut unique = |kind: &str, name: &str| {
            if name.trim().is_empty() {
                return Err(Error::bad_value(&format!("collision.{kind}.name"), "\"\"", "every body needs a name"));
            }
            if !names.insert(name.to_string()) {
                return Err(Error::bad_value(&format!("collision.{kind}.name"), name, "names must be unique"));
            }
            Ok(())
        };
        let Some(bodies) = &self.bodies else {
            let carried = CollisionBodies::twin_default().carried;
            return Ok(CollisionBodies { carried, obstacles: self.obstacles_checked(&mut unique)? });
        };
        let mut carried = Vec::new();
        for b in bodies {
            unique("bodies", &b.name)?;
            let key = format!("collision.bodies.{}", b.name);
            carried.push(CarriedBody {
                name: b.name.clone(),
                frame: b.frame,
                frame_from_body: b.pose.to_iso(&format!("{key}.pose"))?,
                size_mm: size(&key, b.size_mm)?,
            });
        }
        Ok(CollisionBodies { carried, obstacles: self.obstacles_checked(&mut unique)? })
    }

    /// The obstacles, each name checked by `unique`.
    fn obstacles_checked(&self, unique: &mut impl FnMut(&str, &str) -> Result<()>) -> Result<Vec<StaticObstacle>> {
        let mut obstacles = Vec::new();
        for o in &self.obstacles {
            unique("obstacles", &o.name)?;
            let key = format!("collision.obstacles.{}", o.name);
            let pose = o.pose.to_iso(&format!("{key}.pose"))?;
            let shape = match (&o.size_mm, &o.mesh) {
                (Some(s), None) => ObstacleShape::Box { base_from_box: pose, size_mm: size(&key, *s)? },
                (None, Some(path)) => ObstacleShape::Mesh { path: path.clone(), base_from_mesh: pose },
                _ => return Err(Error::bad_value(&key, &o.name, "give exactly one of size_mm (a box) or mesh (a file)")),
            };
            obstacles.push(StaticObstacle { name: o.name.clone(), shape });
        }
        Ok(obstacles)
    }

    /// The table of `bodies` (poses as `xyz_mm` + `rpy_deg`).
    pub(crate) fn from_bodies(bodies: &CollisionBodies) -> Self {
        let carried = bodies
            .carried
            .iter()
            .map(|b| BodyToml {
                name: b.name.clone(),
                frame: b.frame,
                pose: TransformToml::from_iso(&b.frame_from_body),
                size_mm: b.size_mm,
            })
            .collect();
        let obstacles = bodies
            .obstacles
            .iter()
            .map(|o| match &o.shape {
                ObstacleShape::Box { base_from_box, size_mm } => {
                    ObstacleToml { name: o.name.clone(), pose: TransformToml::from_iso(base_from_box), size_mm: Some(*size_mm), mesh: None }
                }
                ObstacleShape::Mesh { path, base_from_mesh } => ObstacleToml {
                    name: o.name.clone(),
                    pose: TransformToml::from_iso(base_from_mesh),
                    size_mm: None,
                    mesh: Some(path.clone()),
                },
            })
            .collect();
        Self { bodies: Some(carried), obstacles }
    }
}

fn size(key: &str, s: [f64; 3]) -> Result<[f64; 3]> {
    match s.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
        Some(v) => Err(Error::bad_value(&format!("{key}.size_mm"), v, format!("every edge of {s:?} must be finite and > 0 mm"))),
        None => Ok(s),
    }
}

#[cfg(test)]
mod tests {
    use crate::CellConfig;

    #[test]
    fn bodies_and_obstacles_read_from_toml_and_round_trip() {
        let text = r#"
[[collision.bodies]]
name = "sensor"
frame = "sensor"
pose = { xyz_mm = [0, 0, -40] }
size_mm = [60, 120, 80]

[[collision.obstacles]]
name = "table"
pose = { xyz_mm = [800, 0, -25] }
size_mm = [1200, 800, 50]

[[collision.obstacles]]
name = "fixture"
pose = { kuka = [900, 0, 0, 90, 0, 0] }
mesh = "fixture.stl"
"#;
        let cell = CellConfig::from_toml_str(text, "c.toml").expect("reads");
        assert_eq!(cell.collision.carried.len(), 1);
        assert_eq!(cell.collision.carried[0].size_mm, [60.0, 120.0, 80.0]);
        assert_eq!(cell.collision.obstacles.len(), 2);
        let back = CellConfig::from_toml_str(&cell.to_toml_string().expect("writes"), "back.toml").expect("reads back");
        assert_eq!(back.collision.carried, cell.collision.carried);
        assert_eq!(back.collision.obstacles[1], cell.collision.obstacles[1]);
        // Without a table, or with obstacles only: the twin's sensor housing and torch.
        let default = CellConfig::from_toml_str("", "empty.toml").expect("reads");
        assert_eq!(default.collision.carried.iter().map(|b| b.name.as_str()).collect::<Vec<_>>(), ["sensor", "torch"]);
        let obstacles_only =
            text.split("[[collision.obstacles]]").skip(1).map(|o| format!("[[collision.obstacles]]{o}")).collect::<String>();
        let cell = CellConfig::from_toml_str(&obstacles_only, "o.toml").expect("reads");
        assert_eq!((cell.collision.carried.len(), cell.collision.obstacles.len()), (2, 2));
        let none = CellConfig::from_toml_str("[collision]\nbodies = []\n", "n.toml").expect("reads");
        assert!(none.collision.carried.is_empty());
    }

    #[test]
    fn bad_bodies_are_refused_with_their_key() {
        let body = |size: &str| {
            format!("[[collision.bodies]]\nname = \"sensor\"\nframe = \"flange\"\npose = {{ xyz_mm = [0, 0, 0] }}\nsize_mm = {size}\n")
        };
        let e = CellConfig::from_toml_str(&body("[10, -5, 10]"), "c.toml").expect_err("negative").to_string();
        assert!(e.contains("collision.bodies.sensor.size_mm") && e.contains("-5"), "{e}");
        let e = CellConfig::from_toml_str(&body("[10, nan, 10]"), "c.toml").expect_err("nan").to_string();
        assert!(e.contains("collision.bodies.sensor.size_mm") && e.contains("NaN"), "{e}");
        let two = format!("{}{}", body("[1, 1, 1]"), body("[1, 1, 1]"));
        assert!(CellConfig::from_toml_str(&two, "c.toml").expect_err("twice").to_string().contains("unique"));
        let e = CellConfig::from_toml_str("[[collision.obstacles]]\nname = \"x\"\npose = { xyz_mm = [0, 0, 0] }\n", "c.toml")
            .expect_err("no shape")
            .to_string();
        assert!(e.contains("exactly one of size_mm"), "{e}");
        let e = CellConfig::from_toml_str(&body("[1, 1, 1]").replace("flange", "elbow"), "c.toml").expect_err("frame").to_string();
        assert!(e.contains("elbow"), "{e}");
    }
}
