//! Tool centres around a clockwise rim: each border point moved outward along its 2D normal by
//! the centre distance d = R − contact offset. A vertex's normal is the bisector of its two
//! edges' outward normals (the tool touches the vertex, its nearest point of the rim); at a
//! convex vertex where the edges turn by more than `max_turn_rad` the tool rolls around it —
//! several centres, the normal turned from one edge's to the other's in equal steps — so the
//! straight moves between centres stay within d(1 − cos(step/2)) of it.

use crate::error::{Error, Result};

/// A tool centre (x, y mm), the border point it touches (index) and its outward unit normal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Tool centre, mm.
    pub centre: [f64; 2],
    /// The border point touched.
    pub point: usize,
    /// Outward unit normal at the contact.
    pub normal: [f64; 2],
}

/// Border points without repeats (consecutive ones closer than 1e-9 mm, the last against the
/// first); an error when fewer than three are left or the border is not clockwise.
pub fn clean_border(border: &[[f64; 2]]) -> Result<Vec<(usize, [f64; 2])>> {
    let mut out: Vec<(usize, [f64; 2])> = Vec::with_capacity(border.len());
    for (i, p) in border.iter().enumerate() {
        if !(p[0].is_finite() && p[1].is_finite()) {
            return Err(bad(&format!("border[{i}]"), "is not finite"));
        }
        if out.last().is_none_or(|(_, q)| dist(*p, *q) > 1e-9) {
            out.push((i, *p));
        }
    }
    while out.len() > 1 && dist(out[0].1, out[out.len() - 1].1) <= 1e-9 {
        out.pop();
    }
    if out.len() < 3 {
        return Err(bad("border", &format!("{} distinct point(s); a rim needs at least 3", out.len())));
    }
    let area = signed_area(&out);
    if area >= 0.0 {
        return Err(bad("border", &format!("is not clockwise seen from above (signed area {area:.3} mm² ≥ 0)")));
    }
    Ok(out)
}

/// The contacts of a clockwise `border` (from [`clean_border`]) at centre distance `d` mm.
pub fn contacts(border: &[(usize, [f64; 2])], d: f64, max_turn_rad: f64) -> Result<Vec<Contact>> {
    let n = border.len();
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let (index, p) = border[k];
        let prev = edge_normal(border[(k + n - 1) % n].1, p);
        let next = edge_normal(p, border[(k + 1) % n].1);
        let turn = (prev[0] * next[1] - prev[1] * next[0]).atan2(prev[0] * next[0] + prev[1] * next[1]);
        let normals = if turn < -max_turn_rad {
            let steps = (turn.abs() / max_turn_rad).ceil() as usize;
            (0..=steps).map(|j| rotate(prev, turn * j as f64 / steps as f64)).collect()
        } else {
            let sum = [prev[0] + next[0], prev[1] + next[1]];
            let len = sum[0].hypot(sum[1]);
            if len < 1e-9 {
                return Err(bad(&format!("border[{index}]"), "the rim turns back on itself here"));
            }
            vec![[sum[0] / len, sum[1] / len]]
        };
        out.extend(normals.into_iter().map(|m| Contact { centre: [p[0] + d * m[0], p[1] + d * m[1]], point: index, normal: m }));
    }
    Ok(out)
}

/// Outward unit normal of the edge a → b of a clockwise border: (−t_y, t_x).
fn edge_normal(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    let (tx, ty) = (b[0] - a[0], b[1] - a[1]);
    let len = tx.hypot(ty);
    [-ty / len, tx / len]
}

fn rotate(v: [f64; 2], angle: f64) -> [f64; 2] {
    let (s, c) = angle.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

fn signed_area(points: &[(usize, [f64; 2])]) -> f64 {
    let n = points.len();
    0.5 * (0..n).map(|k| {
        let (a, b) = (points[k].1, points[(k + 1) % n].1);
        a[0] * b[1] - b[0] * a[1]
    }).sum::<f64>()
}

/// Shortest distance from `c` to the closed polygon through `border`, mm.
pub fn distance_to_border(c: [f64; 2], border: &[(usize, [f64; 2])]) -> f64 {
    let n = border.len();
    (0..n).map(|k| segment_distance(c, border[k].1, border[(k + 1) % n].1)).fold(f64::INFINITY, f64::min)
}

fn segment_distance(c: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
    let len2 = ex * ex + ey * ey;
    let s = if len2 > 0.0 { (((c[0] - a[0]) * ex + (c[1] - a[1]) * ey) / len2).clamp(0.0, 1.0) } else { 0.0 };
    dist(c, [a[0] + s * ex, a[1] + s * ey])
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn bad(field: &str, message: &str) -> Error {
    Error::Input { input: "measurement", field: field.into(), message: message.into() }
}
