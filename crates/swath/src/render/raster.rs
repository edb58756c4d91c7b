//! The z-buffer: per pixel the nearest surface's depth, the value it is coloured by and its
//! shade (Lambert, or NaN until it is worked out from the depth map).

/// Screen position of a point: `u` right and `v` up in pixels, `depth` towards the viewer, mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScreenPoint {
    /// Pixels to the right of the left edge.
    pub u: f32,
    /// Pixels up from the bottom edge.
    pub v: f32,
    /// Distance towards the viewer, mm (larger is nearer).
    pub depth: f32,
}

/// Per-pixel buffers of the plot area.
#[derive(Debug, Clone)]
pub struct Canvas {
    /// Width, pixels.
    pub width: usize,
    /// Height, pixels.
    pub height: usize,
    /// Nearest depth per pixel (−∞ where nothing was drawn), mm towards the viewer.
    pub depth: Vec<f32>,
    /// The colouring value of the nearest surface.
    pub value: Vec<f32>,
    /// Lambert shade in [0, 1], NaN where it is to come from the depth map.
    pub shade: Vec<f32>,
}

impl Canvas {
    /// An empty canvas.
    pub fn new(width: usize, height: usize) -> Self {
        let n = width * height;
        Self { width, height, depth: vec![f32::NEG_INFINITY; n], value: vec![f32::NAN; n], shade: vec![f32::NAN; n] }
    }

    /// Index of pixel (`x`, `y`), `y` counted down from the top; `None` off the canvas.
    fn index(&self, x: i64, y: i64) -> Option<usize> {
        (x >= 0 && y >= 0 && (x as usize) < self.width && (y as usize) < self.height).then(|| y as usize * self.width + x as usize)
    }

    /// Keeps (`depth`, `value`, `shade`) at pixel (`x`, `y`) when it is nearer than what is there.
    fn put(&mut self, x: i64, y: i64, depth: f32, value: f32, shade: f32) {
        if let Some(i) = self.index(x, y) {
            if depth > self.depth[i] {
                self.depth[i] = depth;
                self.value[i] = value;
                self.shade[i] = shade;
            }
        }
    }

    /// A point drawn as a square of `size` pixels.
    pub fn splat(&mut self, p: ScreenPoint, size: usize, value: f32, shade: f32) {
        let (x0, y0) = (p.u.floor() as i64, (self.height as f32 - 1.0 - p.v).round() as i64);
        for dy in 0..size as i64 {
            for dx in 0..size as i64 {
                self.put(x0 + dx, y0 + dy, p.depth, value, shade);
            }
        }
    }

    /// A triangle filled by pixel centres, depth and value interpolated, one `shade`.
    pub fn triangle(&mut self, corners: [ScreenPoint; 3], values: [f32; 3], shade: f32) {
        let [a, b, c] = corners;
        let area = edge(a, b, c.u, c.v);
        if area.abs() < 1e-12 {
            return;
        }
        let top = |p: ScreenPoint| self.height as f32 - 1.0 - p.v;
        let (xmin, xmax) = (a.u.min(b.u).min(c.u).floor().max(0.0), a.u.max(b.u).max(c.u).ceil().min(self.width as f32 - 1.0));
        let (ymin, ymax) =
            (top(a).min(top(b)).min(top(c)).floor().max(0.0), top(a).max(top(b)).max(top(c)).ceil().min(self.height as f32 - 1.0));
        for y in ymin as i64..=ymax as i64 {
            let v = self.height as f32 - 1.0 - y as f32;
            for x in xmin as i64..=xmax as i64 {
                let u = x as f32 + 0.5;
                let w = [edge(b, c, u, v) / area, edge(c, a, u, v) / area, edge(a, b, u, v) / area];
                if w.iter().all(|&w| w >= 0.0) {
                    let depth = w[0] * a.depth + w[1] * b.depth + w[2] * c.depth;
                    let value = w[0] * values[0] + w[1] * values[1] + w[2] * values[2];
                    self.put(x, y, depth, value, shade);
                }
            }
        }
    }

    /// Whether anything was drawn at pixel `i`.
    pub fn covered(&self, i: usize) -> bool {
        self.depth[i] > f32::NEG_INFINITY
    }
}

/// Twice the signed area of (`a`, `b`, (`u`, `v`)).
fn edge(a: ScreenPoint, b: ScreenPoint, u: f32, v: f32) -> f32 {
    (b.u - a.u) * (v - a.v) - (b.v - a.v) * (u - a.u)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(u: f32, v: f32, depth: f32) -> ScreenPoint {
        ScreenPoint { u, v, depth }
    }

    #[test]
    fn a_triangle_covers_its_area_and_nothing_outside() {
        let mut canvas = Canvas::new(100, 100);
        canvas.triangle([at(10.0, 10.0, 0.0), at(90.0, 10.0, 0.0), at(10.0, 90.0, 0.0)], [1.0; 3], 1.0);
        let covered = (0..100 * 100).filter(|&i| canvas.covered(i)).count() as f64;
        let area = 0.5 * 80.0 * 80.0;
        assert!((covered - area).abs() < 0.03 * area, "{covered} pixels for an area of {area}");
        // (80, 80) from the bottom is beyond the hypotenuse u + v = 100.
        assert!(!canvas.covered((100 - 1 - 80) * 100 + 80));
        assert!(canvas.covered((100 - 1 - 20) * 100 + 20));
    }

    #[test]
    fn the_nearer_triangle_wins_whatever_the_drawing_order() {
        let far = [at(0.0, 0.0, -5.0), at(50.0, 0.0, -5.0), at(0.0, 50.0, -5.0)];
        let near = [at(0.0, 0.0, 5.0), at(50.0, 0.0, 5.0), at(0.0, 50.0, 5.0)];
        for order in [[far, near], [near, far]] {
            let mut canvas = Canvas::new(64, 64);
            for (k, corners) in order.iter().enumerate() {
                canvas.triangle(*corners, [corners[0].depth; 3], k as f32);
            }
            let i = (64 - 1 - 10) * 64 + 10;
            assert_eq!(canvas.value[i], 5.0, "the near triangle's value");
            assert_eq!(canvas.depth[i], 5.0);
        }
    }

    #[test]
    fn values_are_interpolated_across_the_triangle() {
        let mut canvas = Canvas::new(101, 101);
        canvas.triangle([at(0.0, 0.0, 0.0), at(100.0, 0.0, 0.0), at(0.0, 100.0, 0.0)], [0.0, 100.0, 0.0], 1.0);
        let i = (101 - 1 - 10) * 101 + 40; // u = 40.5
        assert!((canvas.value[i] - 40.5).abs() < 0.6, "{}", canvas.value[i]);
    }
}
