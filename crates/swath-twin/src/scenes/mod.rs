//! The built-in scenes, one file each, all in the robot base frame (x forward from the robot,
//! z up, mm) with the part's reference point near x = 800 mm, y = 0 at a sensible reach.
//!
//! | name             | what                                                     |
//! |------------------|----------------------------------------------------------|
//! | `steel-node`     | HEA 200 beam + SHS 40×40×3 post + RO 42.5×2.5 tube at 45° |
//! | `ceramic-plates` | circular, oval and rectangular ceramic plates on a belt  |
//! | `double-hull`    | a ship double-hull cell (LiDAR scene), origin floor centre |
//! | `nde-plate`      | 600×600×10 plate with a 2 mm slot milled in its back     |
//! | `sphere`         | R 40 sphere on a post on a base plate                    |
//! | `flat-plate`     | 300×300×5 plate                                          |
//! | `cuboid`         | 200×150×100 box on a ground slab                         |
//! | `tcp-marker`     | R 4 reflective disc on a dark 200×200×5 plate (TCP)      |

use crate::error::{Error, Result};
use crate::scene::Scene;
use swath_geom::Iso3;

pub mod ceramic_plates;
pub mod cuboid;
pub mod double_hull;
pub mod flat_plate;
pub mod nde_plate;
pub mod sphere;
pub mod steel_node;
pub mod tcp_marker;

/// Names of the built-in scenes, in the order of the table above.
pub const NAMES: &[&str] = &["steel-node", "ceramic-plates", "double-hull", "nde-plate", "sphere", "flat-plate", "cuboid", "tcp-marker"];

/// Builds the built-in scene `name`; unknown names list the known ones.
pub fn build(name: &str) -> Result<Scene> {
    match name {
        "steel-node" => steel_node::build(),
        "ceramic-plates" => ceramic_plates::build(),
        "double-hull" => double_hull::build(&double_hull::DoubleHullConfig::default()),
        "nde-plate" => nde_plate::build(),
        "sphere" => sphere::build(),
        "flat-plate" => flat_plate::build(),
        "cuboid" => cuboid::build(),
        "tcp-marker" => tcp_marker::build(),
        _ => Err(Error::UnknownScene { name: name.into(), known: NAMES.join(", ") }),
    }
}

/// A pure translation (mm).
pub(crate) fn at(x: f64, y: f64, z: f64) -> Iso3 {
    Iso3::translation(x, y, z)
}
