//! The cell configuration in force as `Status` reports it: every frame as a KUKA pose (mm,
//! degrees) and a 4×4 matrix, so a client can aim the robot (e.g. at the home pose + 60 mm X).

use serde_json::{json, Map, Value};
use swath_cell::CellConfig;
use swath_geom::{matrix_rows, Iso3};

use crate::kuka::KukaPose;

fn frame(iso: &Iso3) -> Value {
    json!({"kuka": KukaPose::json(iso), "matrix": matrix_rows(iso)})
}

/// The cell as JSON: name, sensor model, convention, pose rate, time offset (ms), frames, parts,
/// and the TOML text that reproduces it.
pub fn cell_json(cell: &CellConfig) -> Value {
    let mut frames = Map::new();
    frames.insert("world_from_base".into(), frame(&cell.world_from_base));
    frames.insert("base_from_robot".into(), frame(&cell.base_from_robot));
    frames.insert("flange_from_tcp".into(), frame(&cell.flange_from_tcp));
    frames.insert("flange_from_sensor".into(), frame(&cell.flange_from_sensor));
    frames.insert("home_base_from_tcp".into(), frame(&cell.home_base_from_tcp));
    if let Some(beam) = &cell.sensor_from_beam {
        frames.insert("sensor_from_beam".into(), frame(beam));
    }
    let parts: Vec<Value> = cell.parts.iter().map(|p| json!({"name": p.name, "base_from_part": frame(&p.base_from_part)})).collect();
    json!({
        "name": cell.name,
        "sensor_model": cell.sensor_model,
        "robot_convention": cell.robot_convention.to_string(),
        "pose_rate_hz": cell.pose_rate_hz,
        "time_offset_ms": cell.time_offset_ms,
        "frames": frames,
        "parts": parts,
        "toml": cell.to_toml_string().unwrap_or_default(),
    })
}
