//! A height map: the mean height of the points in each cell of a uniform grid over the
//! cloud's x–y extent. Empty cells (shadows, gaps) are NaN. The points stay grouped by cell
//! for sub-cell work.

use crate::error::{Error, Result};

/// Most cells a height map may have (guards against a tiny cell over a huge cloud).
pub const MAX_CELLS: usize = 64_000_000;

/// Mean height per grid cell.
#[derive(Debug, Clone, PartialEq)]
pub struct HeightMap {
    /// Centre of cell (0, 0), mm.
    pub origin: [f64; 2],
    /// Cell side, mm.
    pub cell: f64,
    /// Cells along x.
    pub cols: usize,
    /// Cells along y (rows).
    pub rows: usize,
    /// Mean height, row-major (`row * cols + col`), mm; NaN where no point fell.
    pub z: Vec<f32>,
    /// The finite points grouped by cell: cell `i` holds `points[start[i]..start[i + 1]]`, mm.
    pub points: Vec<[f64; 3]>,
    /// Offsets into [`HeightMap::points`], one per cell plus one.
    pub start: Vec<usize>,
}

impl HeightMap {
    /// Grids the finite points of `positions` with square cells of side `cell` (mm, > 0).
    pub fn new(positions: &[[f32; 3]], cell: f64) -> Result<Self> {
        if !(cell.is_finite() && cell > 0.0) {
            return Err(Error::BadParameter(format!("cell must be > 0 mm, got {cell}")));
        }
        let finite: Vec<[f64; 3]> = positions
            .iter()
            .filter(|p| p.iter().all(|v| v.is_finite()))
            .map(|p| [f64::from(p[0]), f64::from(p[1]), f64::from(p[2])])
            .collect();
        if finite.len() < 3 {
            return Err(Error::BadCloud(format!("{} finite points; at least 3 are needed", finite.len())));
        }
        let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
        for p in &finite {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let cols = ((hi[0] - lo[0]) / cell).floor() as usize + 1;
        let rows = ((hi[1] - lo[1]) / cell).floor() as usize + 1;
        if cols.saturating_mul(rows) > MAX_CELLS {
            return Err(Error::BadParameter(format!(
                "a {cell} mm cell gives {cols} × {rows} cells (at most {MAX_CELLS}); use a larger --cell"
            )));
        }
        let origin = [lo[0] + 0.5 * cell, lo[1] + 0.5 * cell];
        let index = |p: &[f64; 3]| {
            let c = (((p[0] - lo[0]) / cell) as usize).min(cols - 1);
            let r = (((p[1] - lo[1]) / cell) as usize).min(rows - 1);
            r * cols + c
        };
        let mut sum = vec![0.0_f64; cols * rows];
        let mut start = vec![0_usize; cols * rows + 1];
        for p in &finite {
            let i = index(p);
            sum[i] += p[2];
            start[i + 1] += 1;
        }
        let z = sum.iter().zip(start.iter().skip(1)).map(|(s, n)| if *n == 0 { f32::NAN } else { (s / *n as f64) as f32 }).collect();
        for i in 0..cols * rows {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut points = vec![[0.0; 3]; finite.len()];
        for p in &finite {
            let i = index(p);
            points[fill[i]] = *p;
            fill[i] += 1;
        }
        Ok(Self { origin, cell, cols, rows, z, points, start })
    }

    /// The input's own spacing, mm: √(x–y extent area / finite points) — the side of the cell
    /// holding one point on average.
    pub fn own_spacing(positions: &[[f32; 3]]) -> Result<f64> {
        let finite: Vec<&[f32; 3]> = positions.iter().filter(|p| p.iter().all(|v| v.is_finite())).collect();
        if finite.len() < 3 {
            return Err(Error::BadCloud(format!("{} finite points; at least 3 are needed", finite.len())));
        }
        let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
        for p in &finite {
            for k in 0..2 {
                lo[k] = lo[k].min(f64::from(p[k]));
                hi[k] = hi[k].max(f64::from(p[k]));
            }
        }
        let area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
        if area.is_nan() || area <= 0.0 {
            return Err(Error::BadCloud("the points span no area in x–y".into()));
        }
        Ok((area / finite.len() as f64).sqrt())
    }

    /// Height of cell (`row`, `col`), mm (NaN when empty).
    pub fn at(&self, row: usize, col: usize) -> f32 {
        self.z[row * self.cols + col]
    }

    /// The points of cell (`row`, `col`), mm.
    pub fn points_in(&self, row: usize, col: usize) -> &[[f64; 3]] {
        let i = row * self.cols + col;
        &self.points[self.start[i]..self.start[i + 1]]
    }

    /// Centre of cell (`row`, `col`), mm.
    pub fn centre(&self, row: usize, col: usize) -> [f64; 2] {
        [self.origin[0] + col as f64 * self.cell, self.origin[1] + row as f64 * self.cell]
    }
}
