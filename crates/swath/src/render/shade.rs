//! Light on the picture: Lambert shading from a surface normal, or from the depth map where
//! the points carry no normals.

/// Direction towards the light in view coordinates (right, up, towards the viewer): from the
/// upper left, in front.
const LIGHT: [f32; 3] = [-0.37, 0.56, 0.74];

/// Ambient share of the brightness: surfaces turned away from the light are dimmed, not black.
const AMBIENT: f32 = 0.35;

/// Lambert shade in [0, 1] of a surface with the view-frame normal `n` (either side lit).
pub fn lambert(n: [f32; 3]) -> f32 {
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if len.is_nan() || len <= 0.0 {
        return 1.0;
    }
    let cos = (n[0] * LIGHT[0] + n[1] * LIGHT[1] + n[2] * LIGHT[2]).abs() / len;
    AMBIENT + (1.0 - AMBIENT) * cos
}

/// Fills the NaN shades of `depth` (row-major, `width` wide, −∞ = empty; `mm_per_px` the pixel
/// size) from the depth map's slope: n ∝ (−∂d/∂u, −∂d/∂v, 1). A neighbour farther than
/// `max_step_px` pixel sizes in depth is another surface and is not used.
pub fn shade_from_depth(depth: &[f32], width: usize, mm_per_px: f32, shade: &mut [f32]) {
    let max_step = 8.0 * mm_per_px;
    let height = depth.len() / width.max(1);
    let at = |x: usize, y: usize| depth[y * width + x];
    let slope = |d: f32, before: Option<f32>, after: Option<f32>| {
        let near = |o: Option<f32>| o.filter(|o| o.is_finite() && (o - d).abs() <= max_step);
        match (near(before), near(after)) {
            (Some(b), Some(a)) => (a - b) / (2.0 * mm_per_px),
            (Some(b), None) => (d - b) / mm_per_px,
            (None, Some(a)) => (a - d) / mm_per_px,
            (None, None) => 0.0,
        }
    };
    for y in 0..height {
        for x in 0..width {
            let i = y * width + x;
            let d = depth[i];
            if !d.is_finite() || !shade[i].is_nan() {
                continue;
            }
            let du = slope(d, x.checked_sub(1).map(|x| at(x, y)), (x + 1 < width).then(|| at(x + 1, y)));
            // Rows count down the screen, v up: the row below is v − 1.
            let dv = slope(d, (y + 1 < height).then(|| at(x, y + 1)), y.checked_sub(1).map(|y| at(x, y)));
            shade[i] = lambert([-du, -dv, 1.0]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn facing_the_light_is_brightest_and_edge_on_is_ambient() {
        assert!((lambert(LIGHT) - 1.0).abs() < 1e-3);
        let edge_on = [LIGHT[1], -LIGHT[0], 0.0]; // ⟂ LIGHT
        assert!((lambert(edge_on) - AMBIENT).abs() < 1e-6);
        assert!(lambert([0.0, 0.0, 1.0]) > lambert([1.0, 0.0, 0.3]), "turned away from the upper-left light is darker");
    }

    #[test]
    fn a_slope_from_depth_matches_the_slope_of_its_normal() {
        // A plane rising 0.5 mm per pixel to the right (1 mm pixels): normal ∝ (−0.5, 0, 1).
        let width = 8;
        let depth: Vec<f32> = (0..width * 4).map(|i| 0.5 * (i % width) as f32).collect();
        let mut shade = vec![f32::NAN; depth.len()];
        shade_from_depth(&depth, width, 1.0, &mut shade);
        let expect = lambert([-0.5, 0.0, 1.0]);
        assert!(shade.iter().all(|s| (s - expect).abs() < 1e-6), "{shade:?} vs {expect}");
        assert!(expect > lambert([0.0, 0.0, 1.0]), "this slope turns towards the light on the left");
    }
}
