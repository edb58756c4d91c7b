//! Border points of one component, row by row, to a fraction of a cell.
//!
//! Along each grid row, where a cell of the component meets a cell outside it, the border is
//! located on the points of those two cells: between the outermost point at or above the
//! threshold and the next point below it (their midpoint; its y is the part point's), or,
//! where nothing below the threshold follows (a shadow), half a point spacing beyond the
//! outermost part point. A step edge is thus found to within half the input's spacing,
//! independently of the cell and of where the threshold sits on the wall.

use crate::heightmap::HeightMap;

/// One border point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BorderPoint {
    /// Position, mm.
    pub xy: [f64; 2],
    /// Grid row it was found on.
    pub row: usize,
    /// Height of the part next to it: the cell `inset` cells inside along the row (NaN when
    /// that cell is not part of the component), mm.
    pub height: f64,
}

/// The border points of the component labelled `label`, row by row, in row order and within
/// a row by x. `inset` is how many cells inside the border the part's height is read;
/// `half_gap` is half the input's point spacing, mm.
pub fn row_crossings(map: &HeightMap, labels: &[u32], label: u32, threshold: f32, inset: usize, half_gap: f64) -> Vec<BorderPoint> {
    let mut out = Vec::new();
    let member = |r: usize, c: usize| labels[r * map.cols + c] == label;
    for r in 0..map.rows {
        for c in 0..map.cols.saturating_sub(1) {
            let (a, b) = (member(r, c), member(r, c + 1));
            if a == b {
                continue;
            }
            let (inside, outside) = if a { (c, c + 1) } else { (c + 1, c) };
            let xy =
                locate(map.points_in(r, inside), map.points_in(r, outside), if a { 1.0 } else { -1.0 }, f64::from(threshold), half_gap)
                    .unwrap_or_else(|| {
                        let (ci, co) = (map.centre(r, inside), map.centre(r, outside));
                        [0.5 * (ci[0] + co[0]), ci[1]]
                    });
            let step = if a { -1_isize } else { 1 };
            let probe = inside as isize + step * inset as isize;
            let height = if probe >= 0 && (probe as usize) < map.cols && member(r, probe as usize) {
                f64::from(map.at(r, probe as usize))
            } else {
                f64::NAN
            };
            out.push(BorderPoint { xy, row: r, height });
        }
    }
    out
}

/// The border between the points of an inside and an outside cell; `dir` is +1 when the
/// outside lies toward +x. None when the cells hold no point at or above the threshold.
fn locate(inside: &[[f64; 3]], outside: &[[f64; 3]], dir: f64, threshold: f64, half_gap: f64) -> Option<[f64; 2]> {
    let all = || inside.iter().chain(outside);
    let part = all().filter(|p| p[2] >= threshold).max_by(|p, q| (dir * p[0]).total_cmp(&(dir * q[0])))?;
    let next = all().filter(|p| p[2] < threshold && dir * p[0] > dir * part[0]).min_by(|p, q| (dir * p[0]).total_cmp(&(dir * q[0])));
    Some(match next {
        Some(n) => [0.5 * (part[0] + n[0]), part[1]],
        None => [part[0] + dir * half_gap, part[1]],
    })
}
