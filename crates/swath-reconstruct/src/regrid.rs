//! A sweep's organised grid: as the profiler wrote it, or rebuilt from per-point `row` / `col`.
//!
//! Organised clouds are borrowed as they are (point `r · cols + c` is sample `c` of profile
//! `r`). An unorganised cloud that remembers `row` and `col` (what `compacted` and most
//! writers keep) is scattered back into a NaN-filled grid of `(max row + 1) × (max col + 1)`.

use std::borrow::Cow;

use rayon::prelude::*;
use swath_cloud::PointCloud;

use crate::error::{Error, Result};

/// Most grid cells a regridded sweep may span (guards against a stray huge row or col).
pub const MAX_CELLS: usize = 1 << 31;

/// Marks a grid cell with no point in [`Organised::source`].
pub const EMPTY: u32 = u32::MAX;

/// One sweep on its rows × cols grid; invalid or empty cells are NaN.
#[derive(Debug, Clone)]
pub struct Organised<'a> {
    /// Rows (profiles).
    pub rows: usize,
    /// Columns (samples per profile).
    pub cols: usize,
    /// Position of every cell, mm, row-major; NaN where there is no valid point.
    pub positions: Cow<'a, [[f32; 3]]>,
    /// Sensor origin of every cell, mm, same frame, when the cloud has it.
    pub sensor_positions: Option<Cow<'a, [[f32; 3]]>>,
    /// Index into the source cloud of each cell's point ([`EMPTY`] for none); `None` when the
    /// cloud was organised already (cell `i` is point `i`).
    pub source: Option<Vec<u32>>,
}

impl Organised<'_> {
    /// Index in the source cloud of the point in cell `cell`, if any.
    pub fn source_index(&self, cell: usize) -> Option<usize> {
        match &self.source {
            None => Some(cell),
            Some(s) => (s[cell] != EMPTY).then_some(s[cell] as usize),
        }
    }
}

fn finite(p: &[f32; 3]) -> bool {
    p.iter().all(|v| v.is_finite())
}

/// The organised grid of `cloud` (see the module docs). Errors on an empty or all-NaN cloud,
/// an unorganised cloud without `row` / `col`, two points in one cell, or inconsistent columns.
pub fn organised(cloud: &PointCloud) -> Result<Organised<'_>> {
    cloud.validate()?;
    if cloud.is_empty() {
        return Err(Error::EmptyCloud);
    }
    if !cloud.positions.iter().any(finite) {
        return Err(Error::NoValidPoints { points: cloud.len() });
    }
    if let Some(g) = cloud.grid {
        return Ok(Organised {
            rows: g.rows,
            cols: g.cols,
            positions: Cow::Borrowed(&cloud.positions),
            sensor_positions: cloud.sensor_position.as_deref().map(Cow::Borrowed),
            source: None,
        });
    }
    let (Some(row), Some(col)) = (&cloud.row, &cloud.col) else { return Err(Error::NoGrid) };
    let valid = || (0..cloud.len()).filter(|&i| finite(&cloud.positions[i]));
    let (rows, cols) = (0..cloud.len())
        .into_par_iter()
        .filter(|&i| finite(&cloud.positions[i]))
        .map(|i| (row[i] as usize + 1, col[i] as usize + 1))
        .reduce(|| (0, 0), |a, b| (a.0.max(b.0), a.1.max(b.1)));
    if rows.saturating_mul(cols) > MAX_CELLS {
        return Err(Error::BadParameter {
            what: "grid cells (rows × cols from row/col)",
            value: rows as f64 * cols as f64,
            why: format!("{rows} × {cols} exceeds {MAX_CELLS}; is row/col really a profile index and a sample index?"),
        });
    }
    let mut source = vec![EMPTY; rows * cols];
    for i in valid() {
        let cell = row[i] as usize * cols + col[i] as usize;
        if source[cell] != EMPTY {
            return Err(Error::DuplicateCell { row: row[i], col: col[i], first: source[cell] as usize, second: i });
        }
        source[cell] = i as u32;
    }
    let gather = |values: &[[f32; 3]]| -> Vec<[f32; 3]> {
        source.par_iter().map(|&s| if s == EMPTY { [f32::NAN; 3] } else { values[s as usize] }).collect()
    };
    let positions = gather(&cloud.positions);
    let sensor_positions = cloud.sensor_position.as_deref().map(|s| Cow::Owned(gather(s)));
    Ok(Organised { rows, cols, positions: Cow::Owned(positions), sensor_positions, source: Some(source) })
}

#[cfg(test)]
mod tests {
    use super::*;
    use swath_cloud::Grid;

    fn organised_cloud() -> PointCloud {
        let mut c = PointCloud::from_positions(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [f32::NAN; 3], [1.0, 1.0, 0.0]]);
        c.grid = Some(Grid { rows: 2, cols: 2 });
        c
    }

    #[test]
    fn compacted_cloud_regrids_to_the_same_cells() {
        let c = organised_cloud();
        let loose = c.compacted();
        let g = organised(&loose).expect("regrids");
        assert_eq!((g.rows, g.cols), (2, 2));
        assert_eq!(g.source.as_deref(), Some(&[0, 1, EMPTY, 2][..]));
        assert_eq!(g.positions[3], [1.0, 1.0, 0.0]);
        assert!(g.positions[2][0].is_nan());
    }

    #[test]
    fn bad_clouds_get_clear_errors() {
        assert_eq!(organised(&PointCloud::default()).unwrap_err(), Error::EmptyCloud);
        let all_nan = PointCloud::from_positions(vec![[f32::NAN; 3]; 3]);
        assert_eq!(organised(&all_nan).unwrap_err(), Error::NoValidPoints { points: 3 });
        let loose = PointCloud::from_positions(vec![[0.0; 3]; 3]);
        assert_eq!(organised(&loose).unwrap_err(), Error::NoGrid);
        assert!(Error::NoGrid.to_string().contains("row/col"));
        let mut twice = organised_cloud().compacted();
        twice.append(&organised_cloud().compacted());
        assert!(matches!(organised(&twice).unwrap_err(), Error::DuplicateCell { row: 0, col: 0, first: 0, second: 3 }));
    }
}
