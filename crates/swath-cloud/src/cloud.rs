//! Point clouds as structure of arrays.

use crate::error::{Error, Result};

/// Rows × columns of an organised cloud: rows are profiles, columns are samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Grid {
    /// Number of rows (profiles).
    pub rows: usize,
    /// Number of columns (samples per profile).
    pub cols: usize,
}

/// A named per-point `f32` attribute beyond the built-in ones (e.g. `distance_mm`).
#[derive(Debug, Clone, PartialEq)]
pub struct Scalar {
    /// Attribute name as written to files.
    pub name: String,
    /// One value per point.
    pub values: Vec<f32>,
}

/// Axis-aligned bounds of the valid points, mm.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Bounds {
    /// Smallest x, y, z.
    pub min: [f32; 3],
    /// Largest x, y, z.
    pub max: [f32; 3],
}

/// A point cloud, structure of arrays; positions in mm in the frame the producer names.
///
/// Every optional column, when present, has exactly one entry per point. In an organised
/// cloud (`grid` set) point `r * cols + c` is sample `c` of profile `r`, and invalid points
/// have NaN positions; an unorganised cloud holds valid points only, and may carry `row` /
/// `col` to remember where each came from.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PointCloud {
    /// Positions, mm.
    pub positions: Vec<[f32; 3]>,
    /// Unit normals.
    pub normals: Option<Vec<[f32; 3]>>,
    /// Reflected intensity (sensor units).
    pub intensity: Option<Vec<u16>>,
    /// Reflection (beam) width (sensor units).
    pub width: Option<Vec<u16>>,
    /// Which scan (sweep) each point came from.
    pub scan_id: Option<Vec<u16>>,
    /// Profile index within its scan.
    pub row: Option<Vec<u32>>,
    /// Sample index within its profile.
    pub col: Option<Vec<u32>>,
    /// Position of the sensor origin when the point was measured, mm, same frame as `positions`.
    pub sensor_position: Option<Vec<[f32; 3]>>,
    /// Further named scalars.
    pub scalars: Vec<Scalar>,
    /// Organised dimensions, when the cloud keeps the profiler's grid.
    pub grid: Option<Grid>,
}

impl PointCloud {
    /// An unorganised cloud of the given positions.
    pub fn from_positions(positions: Vec<[f32; 3]>) -> Self {
        Self { positions, ..Self::default() }
    }

    /// Number of points (valid or not in an organised cloud).
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    /// True when there are no points.
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// True when point `i` has a finite position.
    pub fn is_valid(&self, i: usize) -> bool {
        self.positions[i].iter().all(|v| v.is_finite())
    }

    /// Number of points with a finite position.
    pub fn valid_count(&self) -> usize {
        self.positions.iter().filter(|p| p.iter().all(|v| v.is_finite())).count()
    }

    /// Bounds of the valid points, or `None` when there are none.
    pub fn bounds(&self) -> Option<Bounds> {
        let mut min = [f32::INFINITY; 3];
        let mut max = [f32::NEG_INFINITY; 3];
        let mut any = false;
        for p in self.positions.iter().filter(|p| p.iter().all(|v| v.is_finite())) {
            any = true;
            for k in 0..3 {
                min[k] = min[k].min(p[k]);
                max[k] = max[k].max(p[k]);
            }
        }
        any.then_some(Bounds { min, max })
    }

    /// Names of the attributes present besides positions, in file order
    /// (`normal`, `intensity`, `width`, `scan_id`, `row`, `col`, `sensor_position`, then scalars).
    pub fn attribute_names(&self) -> Vec<String> {
        let mut names = Vec::new();
        let flags = [
            ("normal", self.normals.is_some()),
            ("intensity", self.intensity.is_some()),
            ("width", self.width.is_some()),
            ("scan_id", self.scan_id.is_some()),
            ("row", self.row.is_some()),
            ("col", self.col.is_some()),
            ("sensor_position", self.sensor_position.is_some()),
        ];
        names.extend(flags.iter().filter(|(_, on)| *on).map(|(n, _)| n.to_string()));
        names.extend(self.scalars.iter().map(|s| s.name.clone()));
        names
    }

    /// Checks that every column has one entry per point and that the grid fits.
    pub fn validate(&self) -> Result<()> {
        let n = self.len();
        let check = |attribute: &str, got: usize| {
            if got == n {
                Ok(())
            } else {
                Err(Error::AttributeLength { attribute: attribute.to_string(), expected: n, got })
            }
        };
        let lens = [
            ("normal", self.normals.as_ref().map(Vec::len)),
            ("intensity", self.intensity.as_ref().map(Vec::len)),
            ("width", self.width.as_ref().map(Vec::len)),
            ("scan_id", self.scan_id.as_ref().map(Vec::len)),
            ("row", self.row.as_ref().map(Vec::len)),
            ("col", self.col.as_ref().map(Vec::len)),
            ("sensor_position", self.sensor_position.as_ref().map(Vec::len)),
        ];
        for (name, len) in lens {
            if let Some(len) = len {
                check(name, len)?;
            }
        }
        for s in &self.scalars {
            check(&s.name, s.values.len())?;
        }
        if let Some(g) = self.grid {
            if g.rows * g.cols != n {
                return Err(Error::GridMismatch { rows: g.rows, cols: g.cols, points: n });
            }
        }
        Ok(())
    }

    /// The points at `indices`, every column carried along; the result is unorganised.
    pub fn select(&self, indices: &[usize]) -> Self {
        fn pick<T: Copy>(col: &Option<Vec<T>>, idx: &[usize]) -> Option<Vec<T>> {
            col.as_ref().map(|v| idx.iter().map(|&i| v[i]).collect())
        }
        Self {
            positions: indices.iter().map(|&i| self.positions[i]).collect(),
            normals: pick(&self.normals, indices),
            intensity: pick(&self.intensity, indices),
            width: pick(&self.width, indices),
            scan_id: pick(&self.scan_id, indices),
            row: pick(&self.row, indices),
            col: pick(&self.col, indices),
            sensor_position: pick(&self.sensor_position, indices),
            scalars: self
                .scalars
                .iter()
                .map(|s| Scalar { name: s.name.clone(), values: indices.iter().map(|&i| s.values[i]).collect() })
                .collect(),
            grid: None,
        }
    }

    /// The valid points only, as an unorganised cloud. An organised cloud gains `row` / `col`
    /// columns (when it had none) so each point still knows its place in the grid.
    pub fn compacted(&self) -> Self {
        let keep: Vec<usize> = (0..self.len()).filter(|&i| self.is_valid(i)).collect();
        let mut out = self.select(&keep);
        if let Some(g) = self.grid {
            if out.row.is_none() {
                out.row = Some(keep.iter().map(|&i| (i / g.cols) as u32).collect());
            }
            if out.col.is_none() {
                out.col = Some(keep.iter().map(|&i| (i % g.cols) as u32).collect());
            }
        }
        out
    }

    /// Appends `other`'s points. Columns present in only one of the two are filled with
    /// defaults (zeros) for the other's points so nothing is lost; the result is unorganised
    /// unless both share the same column count and are organised.
    pub fn append(&mut self, other: &PointCloud) {
        let (n0, n1) = (self.len(), other.len());
        fn join<T: Copy + Default>(a: &mut Option<Vec<T>>, b: &Option<Vec<T>>, n0: usize, n1: usize) {
            match (a.as_mut(), b) {
                (Some(a), Some(b)) => a.extend_from_slice(b),
                (Some(a), None) => a.extend(std::iter::repeat_n(T::default(), n1)),
                (None, Some(b)) => {
                    let mut v = vec![T::default(); n0];
                    v.extend_from_slice(b);
                    *a = Some(v);
                }
                (None, None) => {}
            }
        }
        self.grid = match (self.grid, other.grid) {
            (Some(a), Some(b)) if a.cols == b.cols => Some(Grid { rows: a.rows + b.rows, cols: a.cols }),
            _ if n0 == 0 => other.grid,
            _ => None,
        };
        self.positions.extend_from_slice(&other.positions);
        join(&mut self.normals, &other.normals, n0, n1);
        join(&mut self.intensity, &other.intensity, n0, n1);
        join(&mut self.width, &other.width, n0, n1);
        join(&mut self.scan_id, &other.scan_id, n0, n1);
        join(&mut self.row, &other.row, n0, n1);
        join(&mut self.col, &other.col, n0, n1);
        join(&mut self.sensor_position, &other.sensor_position, n0, n1);
        for s in &other.scalars {
            match self.scalars.iter_mut().find(|m| m.name == s.name) {
                Some(mine) => mine.values.extend_from_slice(&s.values),
                None => {
                    let mut values = vec![0.0; n0];
                    values.extend_from_slice(&s.values);
                    self.scalars.push(Scalar { name: s.name.clone(), values });
                }
            }
        }
        for mine in &mut self.scalars {
            if mine.values.len() < n0 + n1 {
                mine.values.resize(n0 + n1, 0.0);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compacted_keeps_grid_position_of_valid_points() {
        let nan = f32::NAN;
        let mut c = PointCloud::from_positions(vec![[0.0, 0.0, 0.0], [nan, nan, nan], [1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
        c.grid = Some(Grid { rows: 2, cols: 2 });
        c.validate().unwrap();
        let u = c.compacted();
        assert_eq!(u.len(), 3);
        assert_eq!(u.row.as_deref(), Some(&[0, 1, 1][..]));
        assert_eq!(u.col.as_deref(), Some(&[0, 0, 1][..]));
        assert_eq!(u.positions[1], [1.0, 2.0, 3.0]);
    }

    #[test]
    fn append_fills_missing_columns_instead_of_dropping_them() {
        let mut a = PointCloud::from_positions(vec![[0.0; 3]]);
        let mut b = PointCloud::from_positions(vec![[1.0; 3], [2.0; 3]]);
        b.intensity = Some(vec![7, 8]);
        b.scalars.push(Scalar { name: "d".into(), values: vec![0.5, 0.25] });
        a.append(&b);
        a.validate().unwrap();
        assert_eq!(a.intensity.as_deref(), Some(&[0, 7, 8][..]));
        assert_eq!(a.scalars[0].values, vec![0.0, 0.5, 0.25]);
    }

    #[test]
    fn validate_reports_the_offending_column() {
        let mut c = PointCloud::from_positions(vec![[0.0; 3]; 3]);
        c.width = Some(vec![1, 2]);
        assert_eq!(c.validate(), Err(Error::AttributeLength { attribute: "width".into(), expected: 3, got: 2 }));
    }
}
