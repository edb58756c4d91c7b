//! A quick look at a cloud: an orthographic, z-buffered picture coloured by height (or any
//! per-point value), in a rainbow or grey ramp — what a person wants to see before reading
//! numbers. Pure: returns RGB pixels; the CLI writes them as PNG.

use rayon::prelude::*;
use swath_cloud::PointCloud;

/// Colour ramps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ramp {
    /// Blue → cyan → green → yellow → red.
    Rainbow,
    /// Black → white.
    Grey,
}

/// How to look at the cloud.
#[derive(Debug, Clone, Copy)]
pub struct View {
    /// Image width, pixels (the height follows the cloud's aspect).
    pub width_px: usize,
    /// Rotation about the vertical (base Z) axis, radians.
    pub yaw_rad: f64,
    /// Tilt of the view down from the horizontal, radians (π/2 looks straight down).
    pub pitch_rad: f64,
    /// Colour ramp.
    pub ramp: Ramp,
}

impl Default for View {
    /// An oblique view from the front left, 1200 px wide, rainbow.
    fn default() -> Self {
        Self { width_px: 1200, yaw_rad: -0.6, pitch_rad: 0.6, ramp: Ramp::Rainbow }
    }
}

/// An RGB image, row-major, 3 bytes per pixel.
#[derive(Debug, Clone)]
pub struct Image {
    /// Width, pixels.
    pub width: usize,
    /// Height, pixels.
    pub height: usize,
    /// Pixels, RGB8.
    pub rgb: Vec<u8>,
}

/// Renders the valid points of `cloud` coloured by `values` (one per point; `None`: by height z).
pub fn render(cloud: &PointCloud, values: Option<&[f32]>, view: &View) -> Image {
    let (cy, sy, cp, sp) = (view.yaw_rad.cos() as f32, view.yaw_rad.sin() as f32, view.pitch_rad.cos() as f32, view.pitch_rad.sin() as f32);
    // Screen axes: u to the right, v up, depth towards the viewer.
    let project = |p: &[f32; 3]| {
        let x = cy * p[0] - sy * p[1];
        let y = sy * p[0] + cy * p[1];
        let v = cp * p[2] - sp * y;
        let depth = sp * p[2] + cp * y;
        (x, v, -depth)
    };
    let valid: Vec<usize> = (0..cloud.len()).filter(|&i| cloud.is_valid(i)).collect();
    let blank = Image { width: view.width_px.max(1), height: 1, rgb: vec![255; 3 * view.width_px.max(1)] };
    if valid.is_empty() {
        return blank;
    }
    let value_of = |i: usize| values.map_or(cloud.positions[i][2], |v| v[i]);
    let (lo, hi) = percentile_range(valid.iter().map(|&i| value_of(i)).filter(|v| v.is_finite()).collect());
    let screen: Vec<(f32, f32, f32)> = valid.par_iter().map(|&i| project(&cloud.positions[i])).collect();
    let (umin, umax, vmin, vmax) =
        screen.iter().fold((f32::MAX, f32::MIN, f32::MAX, f32::MIN), |(a, b, c, d), &(u, v, _)| (a.min(u), b.max(u), c.min(v), d.max(v)));
    let width = view.width_px.max(16);
    let scale = (width - 1) as f32 / (umax - umin).max(1e-6);
    let height = (((vmax - vmin) * scale) as usize + 1).clamp(16, 4 * width);
    let mut depth = vec![f32::INFINITY; width * height];
    let mut rgb = vec![255u8; 3 * width * height];
    for (k, &(u, v, d)) in screen.iter().enumerate() {
        let px = ((u - umin) * scale) as usize;
        let py = height - 1 - (((v - vmin) * scale) as usize).min(height - 1);
        let at = py * width + px.min(width - 1);
        if d < depth[at] {
            depth[at] = d;
            let t = ((value_of(valid[k]) - lo) / (hi - lo).max(1e-9)).clamp(0.0, 1.0);
            rgb[3 * at..3 * at + 3].copy_from_slice(&colour(t, view.ramp));
        }
    }
    Image { width, height, rgb }
}

/// 1st and 99th percentiles, so a few outliers do not wash out the ramp.
fn percentile_range(mut v: Vec<f32>) -> (f32, f32) {
    if v.is_empty() {
        return (0.0, 1.0);
    }
    v.sort_unstable_by(f32::total_cmp);
    (v[v.len() / 100], v[(v.len() * 99 / 100).min(v.len() - 1)])
}

/// Colour of `t` ∈ [0, 1] on the ramp.
pub fn colour(t: f32, ramp: Ramp) -> [u8; 3] {
    match ramp {
        Ramp::Grey => {
            let g = (40.0 + 215.0 * t) as u8;
            [g, g, g]
        }
        Ramp::Rainbow => {
            let h = 4.0 * (1.0 - t); // 4 = blue, 0 = red
            let (r, g, b) = match h as u32 {
                0 => (1.0, h, 0.0),
                1 => (2.0 - h, 1.0, 0.0),
                2 => (0.0, 1.0, h - 2.0),
                _ => (0.0, (4.0 - h).max(0.0), 1.0),
            };
            [(255.0 * r) as u8, (255.0 * g) as u8, (255.0 * b) as u8]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramp_ends_are_blue_and_red() {
        assert_eq!(colour(0.0, Ramp::Rainbow), [0, 0, 255]);
        assert_eq!(colour(1.0, Ramp::Rainbow), [255, 0, 0]);
        assert_eq!(colour(0.5, Ramp::Rainbow), [0, 255, 0]);
    }

    #[test]
    fn nearer_points_hide_farther_ones() {
        // Two points on one line of sight seen from straight above: the higher one wins.
        let cloud = PointCloud::from_positions(vec![[0.0, 0.0, 0.0], [0.0, 0.0, 10.0], [100.0, 100.0, 5.0]]);
        let view = View { width_px: 32, yaw_rad: 0.0, pitch_rad: std::f64::consts::FRAC_PI_2, ramp: Ramp::Rainbow };
        let image = render(&cloud, None, &view);
        // Seen from above, base −Y is screen up: the two stacked points land in the top-left pixel.
        assert_eq!(&image.rgb[..3], &colour(1.0, Ramp::Rainbow)[..], "the top point (z = 10, red) is drawn");
    }
}
