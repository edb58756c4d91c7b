//! `swath cell show`: the cell configuration in force, every frame named.

use std::path::PathBuf;

use anyhow::Result;
use swath_cell::CellConfig;
use swath_geom::pose::kuka_from_iso;
use swath_geom::{matrix_rows, Iso3};

use crate::cmd::inputs::load_cell;
use crate::output::{print_json, Table};

/// Cell subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum CellCommand {
    /// Print the cell configuration in force (the built-in simulated cell unless --cell is given).
    Show(ShowArgs),
}

/// Arguments of `swath cell show`.
#[derive(Debug, clap::Args)]
pub struct ShowArgs {
    /// Cell configuration file (TOML); see docs/cell.md.
    #[arg(long)]
    cell: Option<PathBuf>,
    /// Print the configuration as TOML (ready to edit and pass back with --cell).
    #[arg(long)]
    toml: bool,
}

/// Runs a cell subcommand.
pub fn run(command: &CellCommand, json: bool) -> Result<()> {
    let CellCommand::Show(args) = command;
    let cell = load_cell(args.cell.as_deref())?;
    if args.toml {
        crate::output::emit(&cell.to_toml_string()?);
    } else if json {
        print_json(&cell_json(&cell));
    } else {
        print_table(&cell);
    }
    Ok(())
}

fn frames(cell: &CellConfig) -> Vec<(String, Iso3)> {
    let mut out = vec![
        ("world_from_base".to_string(), cell.world_from_base),
        ("base_from_robot".to_string(), cell.base_from_robot),
        ("flange_from_tcp".to_string(), cell.flange_from_tcp),
        ("flange_from_sensor".to_string(), cell.flange_from_sensor),
        ("home_base_from_tcp".to_string(), cell.home_base_from_tcp),
    ];
    out.extend(cell.parts.iter().map(|p| (format!("base_from_part[{}]", p.name), p.base_from_part)));
    out
}

fn cell_json(cell: &CellConfig) -> serde_json::Value {
    let transforms: serde_json::Map<String, serde_json::Value> =
        frames(cell).into_iter().map(|(name, iso)| (name, serde_json::json!(matrix_rows(&iso)))).collect();
    serde_json::json!({
        "name": cell.name,
        "sensor_model": cell.sensor_model,
        "robot_convention": cell.robot_convention.to_string(),
        "pose_rate_hz": cell.pose_rate_hz,
        "time_offset_ms": cell.time_offset_ms,
        "transforms": transforms,
        "parts": cell.parts.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
    })
}

fn print_table(cell: &CellConfig) {
    let mut t = Table::new(&["setting", "value"]);
    t.row(&["name".to_string(), cell.name.clone()]);
    t.row(&["sensor model".to_string(), cell.sensor_model.clone()]);
    t.row(&["robot convention".to_string(), cell.robot_convention.to_string()]);
    t.row(&["pose stream Hz".to_string(), cell.pose_rate_hz.to_string()]);
    t.row(&["time offset ms".to_string(), cell.time_offset_ms.to_string()]);
    t.print();
    crate::output::emit("\n");
    let mut t = Table::new(&["transform", "X mm", "Y mm", "Z mm", "A deg", "B deg", "C deg"]);
    for (name, iso) in frames(cell) {
        let k = kuka_from_iso(&iso);
        let mut cells = vec![name];
        cells.extend(k.iter().map(|v| format!("{:.3}", v + 0.0)));
        t.row(&cells);
    }
    t.print();
    crate::output::emit("\n(KUKA XYZABC: R = Rz(A)·Ry(B)·Rx(C). `swath cell show --toml` prints an editable file; see docs/cell.md.)\n");
}
