//! `swath filter voxel|sor|radius|crop IN --out OUT`: the filters of swath-filter on one cloud
//! file, every attribute kept, written binary little-endian PLY (or the format `--out` names).

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Result};
use nalgebra::{Rotation3, Translation3, UnitQuaternion};
use swath_cloud::PointCloud;
use swath_filter::{OrientedBox, RadiusOptions, StatisticalOptions};
use swath_geom::Iso3;

use crate::cmd::inputs::{parse_xyz, read_with_progress};
use crate::output::{bytes_bar, count_bar, print_json, Table};

/// The filters.
#[derive(Debug, clap::Subcommand)]
pub enum FilterCommand {
    /// Voxel downsampling: one point per occupied voxel (grid from half a voxel below the cloud's minimum, as Open3D).
    Voxel(VoxelArgs),
    /// Statistical outlier removal: drop points whose mean distance to their neighbours is unusual.
    Sor(SorArgs),
    /// Radius outlier removal: drop points with too few neighbours within a radius.
    Radius(RadiusArgs),
    /// Keep the points inside an oriented box.
    Crop(CropArgs),
}

/// Input and output of every filter.
#[derive(Debug, clap::Args)]
pub struct Io {
    /// Input cloud file (.ply .pcd .xyz .txt .csv .xml; a mesh gives its vertices).
    input: PathBuf,
    /// Output cloud file; its extension picks the format.
    #[arg(long)]
    out: PathBuf,
    /// Write ASCII instead of binary where the format has both.
    #[arg(long)]
    ascii: bool,
}

/// Arguments of `swath filter voxel`.
#[derive(Debug, clap::Args)]
pub struct VoxelArgs {
    #[command(flatten)]
    io: Io,
    /// Voxel edge, mm.
    #[arg(long, allow_hyphen_values = true)]
    size: f64,
}

/// Arguments of `swath filter sor`.
#[derive(Debug, clap::Args)]
pub struct SorArgs {
    #[command(flatten)]
    io: Io,
    /// Neighbours per point, the point itself not counted.
    #[arg(long, default_value_t = 20)]
    nb: usize,
    /// Threshold in standard deviations above the mean neighbour distance.
    #[arg(long = "std", default_value_t = 2.0, allow_hyphen_values = true)]
    std_ratio: f64,
}

/// Arguments of `swath filter radius`.
#[derive(Debug, clap::Args)]
pub struct RadiusArgs {
    #[command(flatten)]
    io: Io,
    /// Search radius, mm.
    #[arg(long, allow_hyphen_values = true)]
    radius: f64,
    /// Other points needed within the radius to keep a point.
    #[arg(long)]
    min_points: usize,
}

/// Arguments of `swath filter crop`.
#[derive(Debug, clap::Args)]
pub struct CropArgs {
    #[command(flatten)]
    io: Io,
    /// Box centre X,Y,Z, mm, in the cloud's frame.
    #[arg(long, allow_hyphen_values = true)]
    center: String,
    /// Half edge lengths A,B,C along the box's own axes, mm.
    #[arg(long, allow_hyphen_values = true)]
    half_extents: String,
    /// Box rotation R,P,Y in degrees: rotation = Rz(Y)·Ry(P)·Rx(R) (box axes in the cloud's frame).
    #[arg(long, allow_hyphen_values = true)]
    rpy_deg: Option<String>,
}

/// Runs `swath filter …`.
pub fn run(command: &FilterCommand, json: bool) -> Result<()> {
    let started = Instant::now();
    let (io, name) = match command {
        FilterCommand::Voxel(a) => (&a.io, "voxel"),
        FilterCommand::Sor(a) => (&a.io, "sor"),
        FilterCommand::Radius(a) => (&a.io, "radius"),
        FilterCommand::Crop(a) => (&a.io, "crop"),
    };
    let bounds = match command {
        FilterCommand::Crop(a) => Some(crop_box(a)?),
        _ => None,
    };
    let cloud = read_with_progress(&io.input, json)?.cloud;
    let read_s = started.elapsed().as_secs_f64();
    let bar = count_bar(0, name, json);
    let out = match (command, bounds) {
        (FilterCommand::Voxel(a), _) => swath_filter::voxel_downsample(&cloud, a.size)?,
        (FilterCommand::Sor(a), _) => {
            swath_filter::remove_statistical_outliers(&cloud, &StatisticalOptions { k: a.nb, std_ratio: a.std_ratio })?
        }
        (FilterCommand::Radius(a), _) => {
            swath_filter::remove_radius_outliers(&cloud, &RadiusOptions { radius_mm: a.radius, min_neighbours: a.min_points })?
        }
        (FilterCommand::Crop(_), Some(b)) => swath_filter::crop(&cloud, &b)?,
        (FilterCommand::Crop(_), None) => bail!("crop: no box"),
    };
    bar.finish_and_clear();
    let op_s = started.elapsed().as_secs_f64() - read_s;
    write_cloud(&io.out, &out, io.ascii, json)?;
    let times = Times { read_s, op_s, seconds: started.elapsed().as_secs_f64() };
    report(name, &io.input, &io.out, &cloud, &out, &times, json);
    Ok(())
}

/// The box of `swath filter crop`'s flags.
fn crop_box(a: &CropArgs) -> Result<OrientedBox> {
    let centre = parse_xyz(&a.center, "--center")?;
    let half = parse_xyz(&a.half_extents, "--half-extents")?;
    if half.iter().any(|h| *h <= 0.0) {
        bail!("--half-extents must all be > 0 mm, got '{}'", a.half_extents);
    }
    let rpy = match &a.rpy_deg {
        Some(text) => parse_xyz(text, "--rpy-deg")?,
        None => swath_geom::Point3::origin(),
    };
    let rotation = Rotation3::from_euler_angles(rpy.x.to_radians(), rpy.y.to_radians(), rpy.z.to_radians());
    let cloud_from_box = Iso3::from_parts(Translation3::from(centre.coords), UnitQuaternion::from_rotation_matrix(&rotation));
    Ok(OrientedBox { cloud_from_box, half_extents_mm: [half.x, half.y, half.z] })
}

/// Writes `cloud` to `path` (format by extension) with a progress bar.
pub fn write_cloud(path: &Path, cloud: &PointCloud, ascii: bool, json: bool) -> Result<()> {
    let bar = bytes_bar(0, "writing", json);
    let mut progress = |done: u64, total: u64| {
        bar.set_length(total);
        bar.set_position(done);
    };
    swath_io::write_cloud_file_with_progress(path, cloud, &swath_io::WriteOptions { ascii }, &mut progress)?;
    bar.finish_and_clear();
    Ok(())
}

/// Valid points of a cloud (an organised cloud counts only its finite samples).
pub fn valid_points(cloud: &PointCloud) -> usize {
    cloud.valid_count()
}

/// Where a command's time went, s: reading, the operation, and all (start to written file).
pub struct Times {
    /// Reading the input.
    pub read_s: f64,
    /// The operation itself.
    pub op_s: f64,
    /// Everything, writing included.
    pub seconds: f64,
}

fn report(name: &str, input: &Path, output: &Path, before: &PointCloud, after: &PointCloud, times: &Times, json: bool) {
    let (n_in, n_out) = (valid_points(before), valid_points(after));
    if json {
        print_json(&serde_json::json!({
            "filter": name,
            "input": input.display().to_string(),
            "output": output.display().to_string(),
            "points_in": n_in,
            "points_out": n_out,
            "organised": after.grid.is_some(),
            "attributes": after.attribute_names(),
            "read_s": times.read_s,
            "op_s": times.op_s,
            "seconds": times.seconds,
        }));
    } else {
        let mut t = Table::new(&["", "value"]);
        t.row(&["filter".to_string(), name.to_string()]);
        t.row(&["input".to_string(), input.display().to_string()]);
        t.row(&["output".to_string(), output.display().to_string()]);
        t.row(&["points in".to_string(), n_in.to_string()]);
        t.row(&["points out".to_string(), n_out.to_string()]);
        t.row(&["seconds (read, operation)".to_string(), format!("{:.3} ({:.3}, {:.3})", times.seconds, times.read_s, times.op_s)]);
        t.print();
    }
}
