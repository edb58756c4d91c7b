//! `swath render FILE --out PICTURE.png|.jpg`: look at a cloud — coloured by height, reflected
//! intensity, reflection width or scan — or a mesh as shaded triangles, with a colour bar.

use std::path::PathBuf;

use anyhow::Result;
use swath::render::{Ramp, View};

use crate::cmd::inputs::read_with_progress;
use crate::output::print_json;
use crate::picture::{draw_loaded, picture_format, write_picture, ColourBy};

/// Arguments of `swath render`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The cloud or mesh to draw (any format `swath info` reads).
    cloud: PathBuf,
    /// The picture to write: .png, or .jpg / .jpeg.
    #[arg(long)]
    out: PathBuf,
    /// What the colour shows (a mesh: height only).
    #[arg(long, value_enum, default_value = "height")]
    by: ColourBy,
    /// Grey ramp instead of rainbow.
    #[arg(long)]
    grey: bool,
    /// Picture width including the colour bar, pixels.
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
    picture_format(&args.out)?;
    let loaded = read_with_progress(&args.cloud, json)?;
    let view = View {
        width_px: args.width.clamp(160, 8192),
        yaw_rad: args.yaw_deg.to_radians(),
        pitch_rad: args.pitch_deg.to_radians(),
        ramp: if args.grey { Ramp::Grey } else { Ramp::Rainbow },
    };
    let image = draw_loaded(&loaded, args.by, &view)?;
    write_picture(&args.out, &image)?;
    if json {
        print_json(&serde_json::json!({
            "out": args.out.display().to_string(),
            "width": image.width,
            "height": image.height,
            "points": loaded.cloud.valid_count(),
            "triangles": loaded.mesh.as_ref().map_or(0, |m| m.triangle_count()),
            "colour_range": image.value_range,
        }));
    }
    Ok(())
}
