//! The colour bar at the picture's right edge: the ramp from the low to the high end of the
//! colour range, round-numbered ticks, and the quantity with its unit on top.

use super::font::{lit, GLYPH};
use super::{colour, Image, Ramp};

/// Width of the legend strip, pixels.
pub const LEGEND_WIDTH: usize = 140;

/// Smallest picture height that holds the legend, pixels.
pub const MIN_HEIGHT: usize = 180;

/// Font pixels → image pixels.
const SCALE: usize = 2;

/// Top and bottom of the colour bar, and its left edge and width within the strip, pixels.
const BAR_TOP: usize = 44;
const BAR_BOTTOM_MARGIN: usize = 20;
const BAR_LEFT: usize = 12;
const BAR_WIDTH: usize = 18;

/// Draws the legend into the strip of `image` that starts at column `x0`.
pub fn draw_legend(image: &mut Image, x0: usize, range: [f32; 2], label: &str, ramp: Ramp) {
    let (top, bottom) = (BAR_TOP, image.height.saturating_sub(BAR_BOTTOM_MARGIN).max(BAR_TOP + 2));
    for y in top..=bottom {
        let t = (bottom - y) as f32 / (bottom - top) as f32;
        for x in x0 + BAR_LEFT..x0 + BAR_LEFT + BAR_WIDTH {
            set(image, x, y, colour(t, ramp));
        }
    }
    text(image, x0 + 6, 10, label);
    let [lo, hi] = range;
    for tick in ticks(lo, hi) {
        let t = if hi > lo { (tick.value - lo) / (hi - lo) } else { 0.5 };
        let y = bottom - (t * (bottom - top) as f32).round() as usize;
        for x in x0 + BAR_LEFT + BAR_WIDTH..x0 + BAR_LEFT + BAR_WIDTH + 5 {
            set(image, x, y, [0, 0, 0]);
        }
        text(image, x0 + BAR_LEFT + BAR_WIDTH + 8, y.saturating_sub(GLYPH.1 * SCALE / 2), &tick.label);
    }
}

/// One tick of the bar.
#[derive(Debug, Clone, PartialEq)]
pub struct Tick {
    /// Where it sits, in the coloured quantity's units.
    pub value: f32,
    /// What it says.
    pub label: String,
}

/// Ticks at round steps (1, 2 or 5 × 10ᵏ) inside [`lo`, `hi`], about five of them; one tick
/// when the range is empty.
pub fn ticks(lo: f32, hi: f32) -> Vec<Tick> {
    let span = f64::from(hi - lo);
    if span.is_nan() || span <= 0.0 {
        return vec![Tick { value: lo, label: format_tick(f64::from(lo), 0) }];
    }
    let raw = span / 5.0;
    let power = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0].into_iter().map(|m| m * power).find(|s| *s >= raw).unwrap_or(10.0 * power);
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    let first = (f64::from(lo) / step).ceil() as i64;
    let last = (f64::from(hi) / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).map(|v| Tick { value: v as f32, label: format_tick(v, decimals) }).collect()
}

fn format_tick(value: f64, decimals: usize) -> String {
    format!("{:.*}", decimals, value + 0.0)
}

/// Writes `s` with its top-left corner at (`x`, `y`) in black.
pub fn text(image: &mut Image, x: usize, y: usize, s: &str) {
    let advance = (GLYPH.0 + 1) * SCALE;
    for (k, c) in s.chars().enumerate() {
        for row in 0..GLYPH.1 {
            for col in 0..GLYPH.0 {
                if lit(c, col, row) {
                    for dy in 0..SCALE {
                        for dx in 0..SCALE {
                            set(image, x + k * advance + col * SCALE + dx, y + row * SCALE + dy, [0, 0, 0]);
                        }
                    }
                }
            }
        }
    }
}

fn set(image: &mut Image, x: usize, y: usize, rgb: [u8; 3]) {
    if x < image.width && y < image.height {
        let i = 3 * (y * image.width + x);
        image.rgb[i..i + 3].copy_from_slice(&rgb);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_inside_the_range() {
        let labels: Vec<String> = ticks(3.2, 27.9).into_iter().map(|t| t.label).collect();
        assert_eq!(labels, ["5", "10", "15", "20", "25"]);
        let t = ticks(-0.013, 0.021);
        assert_eq!(t.first().map(|t| t.label.as_str()), Some("-0.01"));
        assert_eq!(t.last().map(|t| t.label.as_str()), Some("0.02"));
        assert!(t.iter().all(|t| (-0.013..=0.021).contains(&t.value)));
        assert_eq!(ticks(7.0, 7.0).len(), 1);
    }

    #[test]
    fn the_bar_runs_from_the_low_colour_at_the_bottom_to_the_high_colour_at_the_top() {
        let mut image = Image { width: LEGEND_WIDTH, height: 300, rgb: vec![255; 3 * LEGEND_WIDTH * 300], value_range: [0.0, 1.0] };
        draw_legend(&mut image, 0, [0.0, 10.0], "z mm", Ramp::Rainbow);
        let pixel = |x: usize, y: usize| image.rgb[3 * (y * image.width + x)..3 * (y * image.width + x) + 3].to_vec();
        assert_eq!(pixel(BAR_LEFT + 2, BAR_TOP), colour(1.0, Ramp::Rainbow));
        assert_eq!(pixel(BAR_LEFT + 2, 300 - BAR_BOTTOM_MARGIN), colour(0.0, Ramp::Rainbow));
        let inked = image.rgb.chunks(3).filter(|p| p == &[0, 0, 0]).count();
        assert!(inked > 200, "label and tick numbers are written ({inked} black pixels)");
    }
}
