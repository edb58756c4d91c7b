//! Pictures of clouds and meshes: what to colour by, and writing PNG or JPEG by extension.

use std::path::Path;

use anyhow::{bail, Context, Result};
use swath::render::{render, render_mesh, Colouring, Image, View};
use swath_cloud::PointCloud;
use swath_io::Loaded;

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

/// Picture file formats, chosen by extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PictureFormat {
    /// `.png`, lossless.
    Png,
    /// `.jpg` / `.jpeg`, quality 90.
    Jpeg,
}

/// The picture format of `path`'s extension; any other extension is refused.
pub fn picture_format(path: &Path) -> Result<PictureFormat> {
    let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).unwrap_or_default();
    match ext.as_str() {
        "png" => Ok(PictureFormat::Png),
        "jpg" | "jpeg" => Ok(PictureFormat::Jpeg),
        _ => bail!("{}: a picture is written as .png, .jpg or .jpeg, not '.{ext}'", path.display()),
    }
}

/// The picture of a file read: a mesh as shaded triangles (coloured by height), a cloud as
/// points coloured `by`.
pub fn draw_loaded(loaded: &Loaded, by: ColourBy, view: &View) -> Result<Image> {
    match &loaded.mesh {
        Some(mesh) if mesh.triangle_count() > 0 => {
            if !matches!(by, ColourBy::Height) {
                bail!("a mesh is coloured by height only");
            }
            Ok(render_mesh(mesh, view))
        }
        _ => draw(&loaded.cloud, by, view),
    }
}

/// The picture of `cloud` coloured `by`.
pub fn draw(cloud: &PointCloud, by: ColourBy, view: &View) -> Result<Image> {
    let widen = |v: &Vec<u16>| v.iter().map(|&v| f32::from(v)).collect::<Vec<f32>>();
    let (values, label): (Option<Vec<f32>>, &str) = match by {
        ColourBy::Height => (None, "z mm"),
        ColourBy::Intensity => (Some(cloud.intensity.as_ref().map(widen).context("the cloud has no intensity")?), "intensity"),
        ColourBy::Width => (Some(cloud.width.as_ref().map(widen).context("the cloud has no reflection width")?), "width"),
        ColourBy::Scan => (Some(cloud.scan_id.as_ref().map(widen).context("the cloud has no scan id")?), "scan id"),
    };
    if cloud.valid_count() == 0 {
        bail!("the cloud has no valid points to draw");
    }
    Ok(render(cloud, &Colouring { values: values.as_deref(), label, range: None }, view))
}

/// Writes an RGB image as PNG or JPEG, by `path`'s extension.
pub fn write_picture(path: &Path, image: &Image) -> Result<()> {
    let context = || format!("writing {}", path.display());
    match picture_format(path)? {
        PictureFormat::Png => write_png(path, image).with_context(context),
        PictureFormat::Jpeg => {
            let (w, h) =
                (u16::try_from(image.width).context("too wide for JPEG")?, u16::try_from(image.height).context("too tall for JPEG")?);
            let encoder = jpeg_encoder::Encoder::new_file(path, 90).with_context(context)?;
            encoder.encode(&image.rgb, w, h, jpeg_encoder::ColorType::Rgb).with_context(context)
        }
    }
}

fn write_png(path: &Path, image: &Image) -> Result<()> {
    let file = std::fs::File::create(path)?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), image.width as u32, image.height as u32);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.write_header()?.write_image_data(&image.rgb)?;
    Ok(())
}
