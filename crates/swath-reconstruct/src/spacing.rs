//! Median point spacing of an organised sweep, along its rows and across them (mm): the scale
//! the grid mesher's default edge limit is derived from.

use rayon::prelude::*;

use crate::regrid::Organised;

/// Median distances between grid neighbours, mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spacing {
    /// Between samples `c` and `c + 1` of one profile (along the laser line).
    pub along_row_mm: f32,
    /// Between profiles `r` and `r + 1` at the same sample (across the lines, the motion).
    pub across_rows_mm: f32,
    /// Neighbour pairs the medians were taken over (both ends valid).
    pub pairs: usize,
}

/// At most this many rows are sampled (evenly) for each median.
const SAMPLED_ROWS: usize = 64;

fn distance(a: &[f32; 3], b: &[f32; 3]) -> f32 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn median(values: &mut [f32]) -> Option<f32> {
    if values.is_empty() {
        return None;
    }
    let mid = values.len() / 2;
    let (_, m, _) = values.select_nth_unstable_by(mid, f32::total_cmp);
    Some(*m)
}

/// Median along-row and across-row spacing over up to 64 evenly spaced rows, neighbours
/// with both ends finite; `None` when no such pair exists in either direction.
pub fn median_spacing(grid: &Organised<'_>) -> Option<Spacing> {
    let (rows, cols) = (grid.rows, grid.cols);
    let step = rows.div_ceil(SAMPLED_ROWS).max(1);
    let p = &grid.positions;
    let pairs = |r: usize, across: bool| -> Vec<f32> {
        (0..cols)
            .filter_map(|c| {
                let a = &p[r * cols + c];
                let b =
                    if across { (r + 1 < rows).then(|| &p[(r + 1) * cols + c])? } else { (c + 1 < cols).then(|| &p[r * cols + c + 1])? };
                let d = distance(a, b);
                d.is_finite().then_some(d)
            })
            .collect()
    };
    let sampled: Vec<usize> = (0..rows).step_by(step).collect();
    let mut along: Vec<f32> = sampled.par_iter().flat_map_iter(|&r| pairs(r, false)).collect();
    let mut across: Vec<f32> = sampled.par_iter().flat_map_iter(|&r| pairs(r, true)).collect();
    let n = along.len() + across.len();
    let along_row_mm = median(&mut along);
    let across_rows_mm = median(&mut across);
    match (along_row_mm, across_rows_mm) {
        (None, None) => None,
        (a, b) => {
            let (a, b) = (a.or(b).unwrap_or(0.0), b.or(a).unwrap_or(0.0));
            Some(Spacing { along_row_mm: a, across_rows_mm: b, pairs: n })
        }
    }
}
