//! Tool centres round a clockwise rim, every one exactly d = R − contact offset from the rim
//! polygon (the tool overlaps the rim by the offset at its nearest point and nowhere more):
//!
//! 1. each border point's outward 2D normal: the chord from the point `window` mm of arc length
//!    before it to the one `window` mm after, turned outward (−t_y, t_x) — for a clean polygon
//!    with `window` under its spacing, the bisector of the two edges' normals;
//! 2. the centre p + d·n, pushed further along n until its distance to the polygon is d (a
//!    measured rim's jags and concave stretches narrower than the tool would otherwise be cut);
//! 3. between two centres the tool moves straight: where a chord's middle comes closer to the rim
//!    than d − `chord_tolerance`, a centre is added there (moved out from its nearest rim point
//!    to d), recursively — so round a corner the tool rolls on the vertex.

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
    /// How much farther than d the centre sits from its border point, mm: > 0 where the rim
    /// is jagged or concave at the tool's scale and the tool cannot touch that point.
    pub pushed_mm: f64,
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

/// How the contacts are made: the normal's arc-length window and the chord tolerance, mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactRule {
    /// Centre distance from the rim, R − δ, mm.
    pub distance_mm: f64,
    /// Arc length either side over which a border point's normal is taken, mm (0: the
    /// neighbours).
    pub window_mm: f64,
    /// The straight move between two centres stays within this of d from the rim, mm.
    pub chord_tolerance_mm: f64,
}

/// The contacts of a clockwise `border` (from [`clean_border`]) under `rule`, in border order.
///
/// # Errors
/// A border point whose window chord has no length, or a centre that cannot be placed d from
/// the rim (the rim folds back on itself there).
pub fn contacts(border: &[(usize, [f64; 2])], rule: &ContactRule) -> Result<Vec<Contact>> {
    let d = rule.distance_mm;
    let mut first = Vec::with_capacity(border.len());
    for k in 0..border.len() {
        let (index, p) = border[k];
        let (a, b) = window_ends(border, k, rule.window_mm);
        let t = [b[0] - a[0], b[1] - a[1]];
        let len = t[0].hypot(t[1]);
        if len.is_nan() || len <= 1e-12 {
            return Err(bad(&format!("border[{index}]"), "the rim turns back on itself here (no tangent)"));
        }
        let n = [-t[1] / len, t[0] / len];
        let centre = push_out([p[0] + d * n[0], p[1] + d * n[1]], n, border, d).map_err(|m| bad(&format!("border[{index}]"), &m))?;
        first.push(Contact { centre, point: index, normal: n, pushed_mm: dist(centre, p) - d });
    }
    let mut out = Vec::with_capacity(first.len() * 2);
    for k in 0..first.len() {
        out.push(first[k]);
        refine(first[k], first[(k + 1) % first.len()], border, rule, 0, &mut out);
    }
    Ok(out)
}

/// The border points at least `window` mm of arc length before and after point `k` (at least
/// the neighbours).
fn window_ends(border: &[(usize, [f64; 2])], k: usize, window: f64) -> ([f64; 2], [f64; 2]) {
    let n = border.len();
    let walk = |step: usize| {
        let (mut j, mut run) = (k, 0.0);
        for _ in 0..n / 2 {
            let next = (j + step) % n;
            run += dist(border[j].1, border[next].1);
            j = next;
            if run >= window {
                break;
            }
        }
        border[j].1
    };
    (walk(n - 1), walk(1))
}

/// `c` moved along `n` until it is `d` from the polygon (never closer; within 1e-9 mm).
fn push_out(mut c: [f64; 2], n: [f64; 2], border: &[(usize, [f64; 2])], d: f64) -> std::result::Result<[f64; 2], String> {
    for _ in 0..200 {
        let gap = d - distance_to_border(c, border);
        if gap <= 1e-10 {
            return Ok(c);
        }
        c = [c[0] + gap * n[0], c[1] + gap * n[1]];
    }
    Err(format!("the tool centre cannot be placed {d} mm from the rim along the normal"))
}

/// Adds centres between `a` and `b` where their chord's middle comes closer to the rim than
/// d − tolerance (at most 12 halvings deep).
fn refine(a: Contact, b: Contact, border: &[(usize, [f64; 2])], rule: &ContactRule, depth: u32, out: &mut Vec<Contact>) {
    let d = rule.distance_mm;
    let mid = [0.5 * (a.centre[0] + b.centre[0]), 0.5 * (a.centre[1] + b.centre[1])];
    let (gap, nearest) = nearest_on_border(mid, border);
    if depth >= 12 || gap >= d - rule.chord_tolerance_mm || gap < 1e-9 {
        return;
    }
    let u = [(mid[0] - nearest[0]) / gap, (mid[1] - nearest[1]) / gap];
    let Ok(centre) = push_out([nearest[0] + d * u[0], nearest[1] + d * u[1]], u, border, d) else {
        return;
    };
    let m = Contact { centre, point: a.point, normal: u, pushed_mm: 0.0 };
    refine(a, m, border, rule, depth + 1, out);
    out.push(m);
    refine(m, b, border, rule, depth + 1, out);
}

fn signed_area(points: &[(usize, [f64; 2])]) -> f64 {
    let n = points.len();
    0.5 * (0..n)
        .map(|k| {
            let (a, b) = (points[k].1, points[(k + 1) % n].1);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
}

/// Shortest distance from `c` to the closed polygon through `border`, mm.
pub fn distance_to_border(c: [f64; 2], border: &[(usize, [f64; 2])]) -> f64 {
    nearest_on_border(c, border).0
}

/// The distance from `c` to the closed polygon through `border` (mm) and its nearest point.
fn nearest_on_border(c: [f64; 2], border: &[(usize, [f64; 2])]) -> (f64, [f64; 2]) {
    let n = border.len();
    (0..n)
        .map(|k| segment_nearest(c, border[k].1, border[(k + 1) % n].1))
        .fold((f64::INFINITY, c), |best, x| if x.0 < best.0 { x } else { best })
}

fn segment_nearest(c: [f64; 2], a: [f64; 2], b: [f64; 2]) -> (f64, [f64; 2]) {
    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
    let len2 = ex * ex + ey * ey;
    let s = if len2 > 0.0 { (((c[0] - a[0]) * ex + (c[1] - a[1]) * ey) / len2).clamp(0.0, 1.0) } else { 0.0 };
    let q = [a[0] + s * ex, a[1] + s * ey];
    (dist(c, q), q)
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn bad(field: &str, message: &str) -> Error {
    Error::Input { input: "measurement", field: field.into(), message: message.into() }
}
