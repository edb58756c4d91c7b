//! The rim sent to the robot: the measured clockwise border resampled to a fixed count of points
//! evenly spaced by arc length along the closed polygon (last point back to the first), starting
//! at the border's first point and keeping its clockwise order.

/// `count` points at arc lengths k · L / count (k = 0 … count − 1) along the closed polygon
/// `border` of perimeter L, linearly interpolated on its edges, mm. A polygon of zero perimeter
/// gives `count` copies of its first point; an empty one, nothing.
pub fn resample_closed(border: &[[f64; 2]], count: usize) -> Vec<[f64; 2]> {
    let Some(&first) = border.first() else { return Vec::new() };
    let edges: Vec<([f64; 2], [f64; 2], f64)> = (0..border.len())
        .map(|i| {
            let (a, b) = (border[i], border[(i + 1) % border.len()]);
            (a, b, (b[0] - a[0]).hypot(b[1] - a[1]))
        })
        .collect();
    let perimeter: f64 = edges.iter().map(|e| e.2).sum();
    if perimeter <= 0.0 {
        return vec![first; count];
    }
    let mut out = Vec::with_capacity(count);
    let (mut edge, mut start) = (0_usize, 0.0_f64);
    for k in 0..count {
        let s = perimeter * k as f64 / count as f64;
        while edge + 1 < edges.len() && start + edges[edge].2 < s {
            start += edges[edge].2;
            edge += 1;
        }
        let (a, b, len) = edges[edge];
        let t = if len > 0.0 { ((s - start) / len).clamp(0.0, 1.0) } else { 0.0 };
        out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_every_half_side() {
        // A 2 × 2 square clockwise from (0, 0): (0,0) → (0,2) → (2,2) → (2,0); perimeter 8.
        let square = [[0.0, 0.0], [0.0, 2.0], [2.0, 2.0], [2.0, 0.0]];
        let got = resample_closed(&square, 8);
        let want = [[0.0, 0.0], [0.0, 1.0], [0.0, 2.0], [1.0, 2.0], [2.0, 2.0], [2.0, 1.0], [2.0, 0.0], [1.0, 0.0]];
        for (g, w) in got.iter().zip(want) {
            assert!((g[0] - w[0]).abs() < 1e-12 && (g[1] - w[1]).abs() < 1e-12, "{g:?} vs {w:?}");
        }
    }

    #[test]
    fn circle_points_stay_on_the_polygon() {
        // A 720-gon of radius 100: resampled points lie within the chord sagitta r(1 − cos(π/720)).
        let poly: Vec<[f64; 2]> = (0..720)
            .map(|i| {
                let a = -(i as f64) * std::f64::consts::TAU / 720.0;
                [100.0 * a.cos(), 100.0 * a.sin()]
            })
            .collect();
        let sagitta = 100.0 * (1.0 - (std::f64::consts::PI / 720.0).cos());
        for p in resample_closed(&poly, 37) {
            let r = p[0].hypot(p[1]);
            assert!(r <= 100.0 + 1e-9 && r >= 100.0 - sagitta - 1e-9, "r = {r}");
        }
    }
}
