//! The simulated steel-node cell: `cells/steel-node.toml` (compiled in, so the binaries need
//! no file) and the twin's steel-node scene placed where that cell says the part stands.
//!
//! One source of truth for the part's pose: the cell's part `"steel-node"`, whose frame is the
//! centre of the HEA 200 beam's bottom face (x across the flanges, y along the beam, z up; the
//! top flange's top face at z = 190 mm). The twin builds its scene with that frame at base
//! (800, 0, 0) ([`TWIN_BASE_FROM_PART`]); [`steel_node_scene`] moves the whole scene so the frame
//! lands on the cell's `base_from_part` instead. The committed cell file puts it at (800, 0, 0),
//! so there the scene is exactly the twin's.

use swath_cell::CellConfig;
use swath_geom::{Iso3, Point3};
use swath_twin::Scene;

use crate::error::{Error, Result};

/// The text of `cells/steel-node.toml`.
pub const STEEL_NODE_CELL_TOML: &str = include_str!("../../../cells/steel-node.toml");

/// Name of the steel-node part in the cell file.
pub const STEEL_NODE_PART: &str = "steel-node";

/// Where the twin's own steel-node scene has the part frame: base (800, 0, 0), axes as base, mm.
pub const TWIN_BASE_FROM_PART: [f64; 3] = [800.0, 0.0, 0.0];

/// The steel-node cell configuration (`cells/steel-node.toml`).
pub fn steel_node_cell() -> Result<CellConfig> {
    Ok(CellConfig::from_toml_str(STEEL_NODE_CELL_TOML, "cells/steel-node.toml")?)
}

/// The twin's steel-node scene placed by `cell`'s part `"steel-node"` (base frame, mm); an error
/// when the cell has no such part.
pub fn steel_node_scene(cell: &CellConfig) -> Result<Scene> {
    let part = cell.part(STEEL_NODE_PART).ok_or_else(|| {
        let names: Vec<&str> = cell.parts.iter().map(|p| p.name.as_str()).collect();
        Error::bad_config(
            &format!("cell '{}': part \"{STEEL_NODE_PART}\" (parts: {})", cell.name, names.join(", ")),
            f64::NAN,
            "the steel-node scene is placed by it",
        )
    })?;
    let [x, y, z] = TWIN_BASE_FROM_PART;
    let base_from_twin = part.base_from_part * Iso3::translation(x, y, z).inverse();
    Ok(place_scene(swath_twin::builtin_scene("steel-node")?, &base_from_twin))
}

/// The scene called `name` as the cell places it: `"steel-node"` by [`steel_node_scene`], any
/// other built-in scene where the twin builds it (base frame, mm).
pub fn cell_scene(name: &str, cell: &CellConfig) -> Result<Scene> {
    if name == STEEL_NODE_PART {
        steel_node_scene(cell)
    } else {
        Ok(swath_twin::builtin_scene(name)?)
    }
}

/// `scene` moved rigidly by `new_from_old`: mesh, part poses and scan centre.
pub fn place_scene(scene: Scene, new_from_old: &Iso3) -> Scene {
    let [cx, cy, cz] = scene.scan_center;
    let c = new_from_old * Point3::new(cx, cy, cz);
    Scene {
        mesh: scene.mesh.transformed(new_from_old),
        parts: scene.parts.into_iter().map(|p| swath_twin::Part { base_from_part: new_from_old * p.base_from_part, ..p }).collect(),
        scan_center: [c.x, c.y, c.z],
        ..scene
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use swath_geom::Vector3;
    use swath_twin::{ProfilerModel, SimulatedSensor, Surface};

    #[test]
    fn the_cell_file_puts_the_scene_where_the_twin_builds_it() {
        let cell = steel_node_cell().unwrap();
        let twin = swath_twin::builtin_scene("steel-node").unwrap();
        let placed = steel_node_scene(&cell).unwrap();
        assert_eq!(placed.mesh.vertices, twin.mesh.vertices);
        assert_eq!(placed.scan_center, [800.0, 0.0, 190.0]);
        // Moving the part in the cell moves the scene with it.
        let mut moved = cell.clone();
        moved.parts[0].base_from_part = Iso3::translation(900.0, 50.0, 10.0);
        let shifted = steel_node_scene(&moved).unwrap();
        assert_eq!(shifted.scan_center, [900.0, 50.0, 200.0]);
        assert!(steel_node_scene(&CellConfig::default()).is_err());
    }

    #[test]
    fn home_puts_the_sensor_380_mm_above_the_top_looking_down_with_the_line_along_y() {
        let cell = steel_node_cell().unwrap();
        let sensor = cell.base_from_sensor(&cell.home_base_from_tcp);
        let top_z = cell.part(STEEL_NODE_PART).unwrap().base_from_part.translation.z + 190.0;
        assert!((sensor.translation.z - top_z - 380.0).abs() < 1e-9, "{sensor}");
        assert!((sensor.rotation * Vector3::x() - Vector3::y()).norm() < 1e-12, "line along base +Y");
        assert!((sensor.rotation * Vector3::z() + Vector3::z()).norm() < 1e-12, "looking down");
        assert!((sensor.rotation * Vector3::y() - Vector3::x()).norm() < 1e-12, "+X moves across the line");
    }

    /// The true points of one profile at `base_from_tcp`, base frame, mm, and the profile's valid fraction.
    fn measure(cell: &CellConfig, caster: &swath_twin::Raycaster, surface: &Surface<'_>, base_from_tcp: &Iso3) -> (Vec<Point3>, f64) {
        let model = ProfilerModel { samples: 800, ..ProfilerModel::lj_x8400() };
        let sensor = cell.base_from_sensor(base_from_tcp);
        let profile = model.measure(surface, &sensor, 0, 0).unwrap();
        let points: Vec<Point3> = (0..profile.len())
            .filter(|&i| profile.is_valid(i))
            .map(|i| sensor * Point3::new(f64::from(profile.x_mm[i]), 0.0, f64::from(profile.z_mm[i])))
            .collect();
        assert!(points.iter().all(|p| caster.closest_point(p.coords.into()).unwrap().distance_mm < 0.15));
        let fraction = points.len() as f64 / profile.len() as f64;
        (points, fraction)
    }

    #[test]
    fn at_home_the_profiler_sees_the_part_and_a_60_mm_sweep_covers_it() {
        let cell = steel_node_cell().unwrap();
        let scene = steel_node_scene(&cell).unwrap();
        let caster = scene.raycaster().unwrap();
        let surface = Surface::from_scene(&caster, &scene).unwrap();
        let part_of = |p: &Point3| {
            let t = caster.closest_point(p.coords.into()).unwrap().triangle as usize;
            scene.parts.iter().position(|part| part.triangles.contains(&t)).unwrap()
        };
        let home = cell.home_base_from_tcp;
        let (points, valid) = measure(&cell, &caster, &surface, &home);
        assert!(valid > 0.95, "{valid} of the samples valid at home");
        assert!(points.iter().all(|p| part_of(p) == 0 && (p.z - 190.0).abs() < 0.1), "home sees the top flange");
        let mut seen = [0usize; 3];
        let (mut x_lo, mut x_hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for step in 0..=12 {
            let dx = 5.0 * f64::from(step);
            let pose = Iso3::translation(dx, 0.0, 0.0) * home;
            let (points, valid) = measure(&cell, &caster, &surface, &pose);
            assert!(valid > 0.5, "{valid} valid at +{dx} mm");
            for p in &points {
                seen[part_of(p)] += 1;
                (x_lo, x_hi) = (x_lo.min(p.x), x_hi.max(p.x));
            }
        }
        assert!(seen.iter().all(|&n| n > 20), "points per part (beam, post, tube) over the sweep: {seen:?}");
        assert!(x_lo < 770.1 && x_hi > 829.9, "sweep spans x {x_lo} … {x_hi} mm");
    }
}
