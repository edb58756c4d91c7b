//! `swath render CLOUD --out PICTURE.png`: look at a cloud — coloured by height, reflected
//! intensity, reflection width or scan, in a rainbow or grey ramp.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use swath::render::{render, Image, Ramp, View};
use swath_cloud::PointCloud;

use crate::output::print_json;

/// What the colour shows.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum ColourBy {
    /// Height (base Z), mm.
    Height,
    /// Reflected intensity.
    Intensity,
    /// Reflection (beam) width.
    Width,
    /// Scan (sweep) id.
    Scan,
}

/// Arguments of `swath render`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The cloud to draw (any format `swath info` reads).
    cloud: PathBuf,
    /// The PNG to write.
    #[arg(long)]
    out: PathBuf,
    /// What the colour shows.
    #[arg(long, value_enum, default_value = "height")]
    by: ColourBy,
    /// Grey ramp instead of rainbow.
    #[arg(long)]
    grey: bool,
    /// Picture width, pixels.
    #[arg(long, default_value_t = 1200)]
    width: usize,
    /// View direction: rotation about the vertical, degrees.
    #[arg(long, default_value_t = -35.0, allow_hyphen_values = true)]
    yaw_deg: f64,
    /// View direction: tilt down from the horizontal, degrees (90 = from above).
    #[arg(long, default_value_t = 35.0, allow_hyphen_values = true)]
    pitch_deg: f64,
}

/// Runs `swath render`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    let cloud = crate::cmd::convert::read_with_progress(&args.cloud, json)?.cloud;
    let view = View {
        width_px: args.width.clamp(16, 8192),
        yaw_rad: args.yaw_deg.to_radians(),
        pitch_rad: args.pitch_deg.to_radians(),
        ramp: if args.grey { Ramp::Grey } else { Ramp::Rainbow },
    };
    let image = draw(&cloud, args.by, &view)?;
    write_png(&args.out, &image)?;
    if json {
        print_json(
            &serde_json::json!({ "out": args.out.display().to_string(), "width": image.width, "height": image.height, "points": cloud.valid_count() }),
        );
    }
    Ok(())
}

/// The picture of `cloud` coloured `by`.
pub fn draw(cloud: &PointCloud, by: ColourBy, view: &View) -> Result<Image> {
    let values: Option<Vec<f32>> = match by {
        ColourBy::Height => None,
        ColourBy::Intensity => {
            Some(cloud.intensity.as_ref().context("the cloud has no intensity")?.iter().map(|&v| f32::from(v)).collect())
        }
        ColourBy::Width => Some(cloud.width.as_ref().context("the cloud has no reflection width")?.iter().map(|&v| f32::from(v)).collect()),
        ColourBy::Scan => Some(cloud.scan_id.as_ref().context("the cloud has no scan id")?.iter().map(|&v| f32::from(v)).collect()),
    };
    if cloud.valid_count() == 0 {
        bail!("the cloud has no valid points to draw");
    }
    Ok(render(cloud, values.as_deref(), view))
}

/// Writes an RGB image as PNG.
pub fn write_png(path: &Path, image: &Image) -> Result<()> {
    let file = std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), image.width as u32, image.height as u32);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().with_context(|| format!("writing {}", path.display()))?;
    writer.write_image_data(&image.rgb).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}
