//! `swath normals IN --radius R --max-nn K --out OUT`: PCA normals oriented toward each point's
//! recorded sensor position (`sensor_x/y/z`), written as `nx ny nz` with every other attribute
//! kept; `--eigenvalues` also writes `lambda0..2` and `surface_variation`.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{bail, Result};
use swath_filter::{Features, Neighbourhood, NormalOptions, Orientation};

use crate::cmd::filter::{valid_points, write_cloud};
use crate::cmd::inputs::{parse_xyz, read_with_progress};
use crate::output::{count_bar, print_json, Table};

/// Arguments of `swath normals`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Input cloud file.
    input: PathBuf,
    /// Output cloud file; its extension picks the format.
    #[arg(long)]
    out: PathBuf,
    /// Search radius, mm (hybrid search with --max-nn); without it the --max-nn nearest points.
    #[arg(long, allow_hyphen_values = true)]
    radius: Option<f64>,
    /// Largest number of neighbours (the point itself included).
    #[arg(long, default_value_t = 30)]
    max_nn: usize,
    /// Orient toward this point X,Y,Z (mm) when the cloud has no sensor positions.
    #[arg(long, allow_hyphen_values = true)]
    viewpoint: Option<String>,
    /// Also write the covariance eigenvalues (lambda0 ≤ lambda1 ≤ lambda2, mm²) and surface_variation.
    #[arg(long)]
    eigenvalues: bool,
    /// Write ASCII instead of binary where the format has both.
    #[arg(long)]
    ascii: bool,
}

/// Runs `swath normals`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    let started = Instant::now();
    let neighbourhood = match args.radius {
        Some(radius_mm) => Neighbourhood::Hybrid { radius_mm, max_nn: args.max_nn },
        None => Neighbourhood::Nearest { k: args.max_nn },
    };
    neighbourhood.validate()?;
    let orientation = match &args.viewpoint {
        Some(text) => Orientation::SensorOr(parse_xyz(text, "--viewpoint")?.coords.into()),
        None => Orientation::Sensor,
    };
    let mut cloud = read_with_progress(&args.input, json)?.cloud;
    if cloud.sensor_position.is_none() && args.viewpoint.is_none() {
        bail!("{} has no sensor positions (sensor_x/y/z) to orient the normals toward; pass --viewpoint X,Y,Z", args.input.display());
    }
    let read_s = started.elapsed().as_secs_f64();
    let bar = count_bar(0, "normals", json);
    let features = swath_filter::estimate_normals(&cloud, &NormalOptions { neighbourhood, orientation })?;
    bar.finish_and_clear();
    let op_s = started.elapsed().as_secs_f64() - read_s;
    let undetermined = features.undetermined;
    let nan_positions = cloud.len() - valid_points(&cloud);
    features.attach(&mut cloud, args.eigenvalues);
    write_cloud(&args.out, &cloud, args.ascii, json)?;
    let seconds = started.elapsed().as_secs_f64();
    let points = valid_points(&cloud);
    let lacking = undetermined - nan_positions;
    if json {
        print_json(&serde_json::json!({
            "input": args.input.display().to_string(),
            "output": args.out.display().to_string(),
            "points_in": points,
            "points_out": points,
            "without_normal": lacking,
            "oriented_toward": if cloud.sensor_position.is_some() { "sensor_position" } else { "viewpoint" },
            "attributes": cloud.attribute_names(),
            "scalars_added": if args.eigenvalues { Features::SCALAR_NAMES.to_vec() } else { Vec::new() },
            "read_s": read_s,
            "op_s": op_s,
            "seconds": seconds,
        }));
    } else {
        let mut t = Table::new(&["", "value"]);
        t.row(&["input".to_string(), args.input.display().to_string()]);
        t.row(&["output".to_string(), args.out.display().to_string()]);
        t.row(&["points".to_string(), points.to_string()]);
        t.row(&["without normal (< 3 neighbours)".to_string(), lacking.to_string()]);
        t.row(&["seconds (read, operation)".to_string(), format!("{seconds:.3} ({read_s:.3}, {op_s:.3})")]);
        t.print();
    }
    Ok(())
}
