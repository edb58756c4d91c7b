//! A quick look at a cloud or a mesh: an orthographic, z-buffered picture coloured by height
//! (or any per-point value) on a rainbow or grey ramp, lit from the upper left (Lambert, from
//! the normals, the triangles' faces or the depth map), with a colour bar whose range is the
//! 1st–99th percentile of what is visible, so a few stray points cannot wash the ramp out.
//! Pure: returns RGB pixels; the CLI writes them as PNG or JPEG.

mod font;
mod legend;
mod raster;
mod shade;

use rayon::prelude::*;
use swath_cloud::PointCloud;
use swath_mesh::TriMesh;

use legend::{draw_legend, LEGEND_WIDTH, MIN_HEIGHT};
use raster::{Canvas, ScreenPoint};
use shade::{lambert, shade_from_depth};

/// Colour ramps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ramp {
    /// Blue → cyan → green → yellow → red.
    Rainbow,
    /// Black → white.
    Grey,
    /// For deviations against a tolerance, with the range set to `[0, 2 × tolerance]`: the
    /// colours of swath-deviation's [`swath_deviation::ColourScale`] (green within tolerance,
    /// yellow → red up to twice it), so a picture and a coloured PLY agree.
    Traffic,
}

/// How to look at the cloud.
#[derive(Debug, Clone, Copy)]
pub struct View {
    /// Image width including the colour bar, pixels (the height follows the cloud's aspect).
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
    /// The values at the low and high end of the colour bar (1st and 99th percentile of the
    /// visible pixels), in the coloured quantity's units.
    pub value_range: [f32; 2],
}

/// What the colours of a cloud show.
#[derive(Debug, Clone, Copy)]
pub struct Colouring<'a> {
    /// One value per point; `None`: the height, base Z in mm.
    pub values: Option<&'a [f32]>,
    /// The colour bar's title with its unit, e.g. `z mm`.
    pub label: &'a str,
    /// A fixed colour-bar range in the values' units; `None`: the 1st–99th percentile of what
    /// is visible.
    pub range: Option<[f32; 2]>,
}

impl<'a> Colouring<'a> {
    /// Colours by height (base Z, mm) over the visible 1st–99th percentile.
    pub const HEIGHT: Colouring<'static> = Colouring { values: None, label: "z mm", range: None };
}

/// Renders the valid points of `cloud`, shaded from their normals when the cloud has them,
/// else from the depth map.
pub fn render(cloud: &PointCloud, colouring: &Colouring, view: &View) -> Image {
    let valid: Vec<usize> = (0..cloud.len()).filter(|&i| cloud.is_valid(i)).collect();
    let eye = Eye::new(view);
    let seen: Vec<[f32; 3]> = valid.par_iter().map(|&i| eye.look(cloud.positions[i])).collect();
    let Some(frame) = Frame::fit(&seen, view.width_px) else { return blank(view.width_px) };
    let mut canvas = Canvas::new(frame.plot_width, frame.height);
    let size = ((0.25 * (frame.plot_width * frame.height) as f64 / seen.len() as f64).sqrt().round() as usize).clamp(1, 6);
    for (k, &i) in valid.iter().enumerate() {
        let value = colouring.values.map_or(cloud.positions[i][2], |v| v[i]);
        let shade = cloud.normals.as_ref().map_or(f32::NAN, |n| lambert(eye.look(n[i])));
        canvas.splat(frame.place(seen[k]), size, value, shade);
    }
    finish(canvas, &frame, colouring, view.ramp)
}

/// Renders the triangles of `mesh` filled, coloured by height (base Z, mm) and lit by their
/// face normals.
pub fn render_mesh(mesh: &TriMesh, view: &View) -> Image {
    render_mesh_coloured(mesh, &Colouring::HEIGHT, view)
}

/// Renders the triangles of `mesh` filled and lit by their face normals, coloured by
/// `colouring` (values one per vertex, interpolated across each triangle).
pub fn render_mesh_coloured(mesh: &TriMesh, colouring: &Colouring, view: &View) -> Image {
    let eye = Eye::new(view);
    let seen: Vec<[f32; 3]> = mesh.vertices.iter().map(|&p| eye.look(p)).collect();
    let Some(frame) = Frame::fit(&seen, view.width_px) else { return blank(view.width_px) };
    let mut canvas = Canvas::new(frame.plot_width, frame.height);
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|k| k as usize);
        if [a, b, c].iter().any(|&k| k >= seen.len()) {
            continue;
        }
        let normal = cross(sub(seen[b], seen[a]), sub(seen[c], seen[a]));
        let corners = [a, b, c].map(|k| frame.place(seen[k]));
        let values = [a, b, c].map(|k| colouring.values.map_or(mesh.vertices[k][2], |v| v.get(k).copied().unwrap_or(f32::NAN)));
        canvas.triangle(corners, values, lambert(normal));
    }
    finish(canvas, &frame, colouring, view.ramp)
}

/// The viewing rotation: base coordinates → (right, up, towards the viewer), mm.
struct Eye {
    cy: f32,
    sy: f32,
    cp: f32,
    sp: f32,
}

impl Eye {
    fn new(view: &View) -> Self {
        let (sy, cy) = view.yaw_rad.sin_cos();
        let (sp, cp) = view.pitch_rad.sin_cos();
        Self { cy: cy as f32, sy: sy as f32, cp: cp as f32, sp: sp as f32 }
    }

    /// A position or direction in view coordinates.
    fn look(&self, p: [f32; 3]) -> [f32; 3] {
        let x = self.cy * p[0] - self.sy * p[1];
        let y = self.sy * p[0] + self.cy * p[1];
        [x, self.cp * p[2] - self.sp * y, self.sp * p[2] + self.cp * y]
    }
}

/// Where the view-coordinate box lands in the picture.
struct Frame {
    umin: f32,
    vmin: f32,
    scale: f32,
    margin: f32,
    plot_width: usize,
    height: usize,
}

impl Frame {
    /// Fits the (finite) view-coordinate points into a plot `width_px` minus the legend wide.
    fn fit(seen: &[[f32; 3]], width_px: usize) -> Option<Self> {
        let finite = seen.iter().filter(|p| p.iter().all(|c| c.is_finite()));
        let (umin, umax, vmin, vmax) =
            finite.fold((f32::MAX, f32::MIN, f32::MAX, f32::MIN), |(a, b, c, d), p| (a.min(p[0]), b.max(p[0]), c.min(p[1]), d.max(p[1])));
        if umin > umax {
            return None;
        }
        let plot_width = width_px.saturating_sub(LEGEND_WIDTH).max(16);
        let margin = 6.0;
        let usable = plot_width as f32 - 1.0 - 2.0 * margin;
        let scale = (usable / (umax - umin).max(1e-6)).min(3.0 * usable / (vmax - vmin).max(1e-6));
        let height = (((vmax - vmin) * scale + 2.0 * margin) as usize + 1).max(MIN_HEIGHT);
        let vpad = (height as f32 - 1.0 - (vmax - vmin) * scale) / 2.0;
        Some(Self { umin, vmin: vmin - vpad / scale, scale, margin, plot_width, height })
    }

    /// A view-coordinate point in pixels.
    fn place(&self, p: [f32; 3]) -> ScreenPoint {
        ScreenPoint { u: (p[0] - self.umin) * self.scale + self.margin, v: (p[1] - self.vmin) * self.scale, depth: p[2] }
    }
}

/// Colours and lights the canvas, and adds the colour bar.
fn finish(mut canvas: Canvas, frame: &Frame, colouring: &Colouring, ramp: Ramp) -> Image {
    let mut shade = std::mem::take(&mut canvas.shade);
    shade_from_depth(&canvas.depth, canvas.width, 1.0 / frame.scale, &mut shade);
    let [lo, hi] = colouring.range.unwrap_or_else(|| robust_range(&canvas));
    let width = canvas.width + LEGEND_WIDTH;
    let mut image = Image { width, height: canvas.height, rgb: vec![255; 3 * width * canvas.height], value_range: [lo, hi] };
    for i in (0..canvas.depth.len()).filter(|&i| canvas.covered(i)) {
        let t = if hi > lo { ((canvas.value[i] - lo) / (hi - lo)).clamp(0.0, 1.0) } else { 0.5 };
        let lit = colour(t, ramp).map(|c| (f32::from(c) * shade[i]).round() as u8);
        let at = 3 * ((i / canvas.width) * width + i % canvas.width);
        image.rgb[at..at + 3].copy_from_slice(&lit);
    }
    draw_legend(&mut image, canvas.width, [lo, hi], colouring.label, ramp);
    image
}

/// 1st and 99th percentiles of the visible values, so a few outliers do not wash out the ramp.
fn robust_range(canvas: &Canvas) -> [f32; 2] {
    let mut v: Vec<f32> =
        (0..canvas.value.len()).filter(|&i| canvas.covered(i)).map(|i| canvas.value[i]).filter(|v| v.is_finite()).collect();
    if v.is_empty() {
        return [0.0, 1.0];
    }
    let n = v.len();
    let lo = *v.select_nth_unstable_by(n / 100, f32::total_cmp).1;
    let hi = *v.select_nth_unstable_by((n * 99 / 100).min(n - 1), f32::total_cmp).1;
    [lo, hi]
}

fn blank(width_px: usize) -> Image {
    let width = width_px.max(1);
    Image { width, height: 1, rgb: vec![255; 3 * width], value_range: [0.0, 1.0] }
}

fn sub(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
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
        // t = |d| / (2 × tolerance)
        Ramp::Traffic => swath_deviation::ColourScale::new(1.0).colour(2.0 * f64::from(t)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FROM_ABOVE: View =
        View { width_px: 64 + LEGEND_WIDTH, yaw_rad: 0.0, pitch_rad: std::f64::consts::FRAC_PI_2, ramp: Ramp::Rainbow };
    const HEIGHT: Colouring = Colouring::HEIGHT;

    #[test]
    fn ramp_ends_are_blue_and_red() {
        assert_eq!(colour(0.0, Ramp::Rainbow), [0, 0, 255]);
        assert_eq!(colour(1.0, Ramp::Rainbow), [255, 0, 0]);
        assert_eq!(colour(0.5, Ramp::Rainbow), [0, 255, 0]);
    }

    #[test]
    fn nearer_points_hide_farther_ones() {
        // Many points on one line of sight seen from straight above: the highest one wins the
        // pixel, and the grid's range (0…10) sets the colour bar.
        let mut points: Vec<[f32; 3]> = (0..=10).map(|z| [0.0, 0.0, z as f32]).collect();
        points.push([100.0, 100.0, 5.0]);
        let eye = Eye::new(&FROM_ABOVE);
        let frame = Frame::fit(&points.iter().map(|&p| eye.look(p)).collect::<Vec<_>>(), FROM_ABOVE.width_px).expect("frame");
        let mut canvas = Canvas::new(frame.plot_width, frame.height);
        for p in points.iter().rev() {
            canvas.splat(frame.place(eye.look(*p)), 1, p[2], 1.0);
        }
        let at = frame.place(eye.look([0.0, 0.0, 0.0]));
        let i = (frame.height - 1 - at.v.round() as usize) * frame.plot_width + at.u.floor() as usize;
        assert_eq!(canvas.value[i], 10.0, "the top point (z = 10) is the one drawn");
    }

    #[test]
    fn a_few_tall_points_do_not_take_the_colour_range() {
        let mut points: Vec<[f32; 3]> = (0..100).flat_map(|i| (0..100).map(move |j| [i as f32, j as f32, 0.1 * (i as f32)])).collect();
        points.extend((0..5).map(|k| [50.0 + k as f32 * 0.3, 50.0, 500.0]));
        let image = render(&PointCloud::from_positions(points), &HEIGHT, &FROM_ABOVE);
        let [lo, hi] = image.value_range;
        assert!(lo < 0.5 && (9.0..=10.0).contains(&hi), "range {lo}…{hi} mm follows the slope, not the 500 mm spikes");
    }

    #[test]
    fn a_mesh_is_drawn_as_filled_triangles_not_vertices() {
        // A 100 × 100 mm square of two triangles seen from above fills the plot's width.
        let mesh = TriMesh {
            vertices: vec![[0.0, 0.0, 0.0], [100.0, 0.0, 0.0], [100.0, 100.0, 0.0], [0.0, 100.0, 0.0]],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            vertex_normals: None,
        };
        let image = render_mesh(&mesh, &FROM_ABOVE);
        let plot = image.width - LEGEND_WIDTH;
        let coloured = (0..image.height)
            .flat_map(|y| (0..plot).map(move |x| (x, y)))
            .filter(|&(x, y)| image.rgb[3 * (y * image.width + x)..3 * (y * image.width + x) + 3] != [255, 255, 255])
            .count();
        let side = (plot - 12) as f64; // the plot's width less its margins
        assert!((coloured as f64 - side * side).abs() < 0.1 * side * side, "{coloured} pixels of ≈ {} expected", side * side);
    }

    #[test]
    fn the_face_turned_to_the_light_on_the_left_is_brighter() {
        // A roof along Y: the left face's normal leans to −X, towards the upper-left light.
        let mesh = TriMesh {
            vertices: vec![
                [0.0, 0.0, 0.0],
                [0.0, 100.0, 0.0],
                [50.0, 0.0, 30.0],
                [50.0, 100.0, 30.0],
                [100.0, 0.0, 0.0],
                [100.0, 100.0, 0.0],
            ],
            triangles: vec![[0, 2, 1], [1, 2, 3], [2, 4, 3], [3, 4, 5]],
            vertex_normals: None,
        };
        let view = View { ramp: Ramp::Grey, ..FROM_ABOVE };
        let image = render_mesh(&mesh, &view);
        let luminance = |x: usize| {
            let y = image.height / 2;
            image.rgb[3 * (y * image.width + x)..3 * (y * image.width + x) + 3].iter().map(|&c| f32::from(c)).sum::<f32>()
        };
        let plot = image.width - LEGEND_WIDTH;
        // Same height (same grey) at a quarter and three quarters across: only the light differs.
        assert!(luminance(plot / 4) > 1.2 * luminance(3 * plot / 4), "{} vs {}", luminance(plot / 4), luminance(3 * plot / 4));
    }

    #[test]
    fn traffic_ramp_is_green_to_the_tolerance_then_yellow_then_red() {
        use swath_deviation::colour::{GREEN, RED};
        assert_eq!(colour(0.0, Ramp::Traffic), GREEN);
        assert_eq!(colour(0.5, Ramp::Traffic), GREEN);
        let just_beyond = colour(0.501, Ramp::Traffic);
        assert!(just_beyond[0] >= 250 && just_beyond[1] >= 225, "yellow just beyond the tolerance: {just_beyond:?}");
        assert_eq!(colour(1.0, Ramp::Traffic), RED);
    }

    #[test]
    fn a_mesh_coloured_by_vertex_values_uses_them_and_the_fixed_range() {
        // The left edge's vertices carry 0, the right edge's 2: with the range fixed at 0…4 the
        // bar is 0…4 whatever is visible, and the left of the picture is greener than the right.
        let mesh = TriMesh {
            vertices: vec![[0.0, 0.0, 0.0], [100.0, 0.0, 0.0], [100.0, 100.0, 0.0], [0.0, 100.0, 0.0]],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            vertex_normals: None,
        };
        let values = [0.0, 4.0, 4.0, 0.0];
        let colouring = Colouring { values: Some(&values), label: "|d| mm", range: Some([0.0, 4.0]) };
        let view = View { ramp: Ramp::Traffic, ..FROM_ABOVE };
        let image = render_mesh_coloured(&mesh, &colouring, &view);
        assert_eq!(image.value_range, [0.0, 4.0]);
        let pixel = |x: usize| {
            let at = 3 * ((image.height / 2) * image.width + x);
            [image.rgb[at], image.rgb[at + 1], image.rgb[at + 2]]
        };
        let plot = image.width - LEGEND_WIDTH;
        let (left, right) = (pixel(8), pixel(plot - 9));
        assert!(left[1] > left[0] && right[0] > right[1], "left {left:?} green, right {right:?} red");
    }
}
