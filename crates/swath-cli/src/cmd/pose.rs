//! `swath pose convert`: between robot pose conventions and 4×4 matrices.

use anyhow::{Context, Result};
use swath_geom::pose::{iso_from_values, values_from_iso, Convention};

use crate::output::{print_json, Table};

/// Pose subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum PoseCommand {
    /// Convert one pose between conventions: kuka (X Y Z A B C; mm, deg), fanuc (X Y Z W P R;
    /// mm, deg), abb (X Y Z q1 q2 q3 q4; mm, scalar-first quaternion), ur (X Y Z Rx Ry Rz;
    /// metres, rotation vector rad), urdf (x y z roll pitch yaw; metres, rad), matrix (16
    /// numbers, row-major, mm).
    Convert(ConvertArgs),
}

/// Arguments of `swath pose convert`.
#[derive(Debug, clap::Args)]
pub struct ConvertArgs {
    /// Convention of the input values.
    #[arg(long)]
    from: String,
    /// Convention to print.
    #[arg(long)]
    to: String,
    /// The values, in the `--from` convention's order and units: any f64 syntax (`-8.3e-17`,
    /// `2E2`), so a matrix printed by NumPy pastes as it is.
    #[arg(required = true, allow_negative_numbers = true, num_args = 1..)]
    values: Vec<f64>,
}

/// Runs a pose subcommand.
pub fn run(command: &PoseCommand, json: bool) -> Result<()> {
    match command {
        PoseCommand::Convert(args) => convert(args, json),
    }
}

fn convert(args: &ConvertArgs, json: bool) -> Result<()> {
    let from: Convention = args.from.parse().context("--from")?;
    let to: Convention = args.to.parse().context("--to")?;
    let pose = iso_from_values(from, &args.values).with_context(|| format!("reading the {} pose", from.name()))?;
    let values = values_from_iso(to, &pose);
    if to == Convention::Matrix {
        let rows: Vec<Vec<f64>> = values.chunks(4).map(<[f64]>::to_vec).collect();
        if json {
            print_json(&serde_json::json!({ "matrix": rows }));
        } else {
            let mut t = Table::new(&[]);
            for r in &rows {
                t.row(&r.iter().map(|v| format!("{v:.9}")).collect::<Vec<_>>());
            }
            t.print();
        }
    } else if json {
        print_json(&serde_json::json!({ "pose": values }));
    } else {
        let mut t = Table::new(&["value", to.name()]);
        for ((name, unit), v) in to.value_names().iter().zip(to.value_units()).zip(&values) {
            t.row(&[format!("{name} {unit}").trim_end().to_string(), format!("{v:.9}")]);
        }
        t.print();
    }
    Ok(())
}
