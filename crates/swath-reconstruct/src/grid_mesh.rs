//! Organised-grid meshing from profile order: the fast surface of one profiler sweep.
//!
//! Every 2 × 2 cell of grid neighbours `(r, c) (r, c+1) (r+1, c) (r+1, c+1)` with four valid
//! points gives two triangles split along its shorter diagonal; with three valid points, the
//! one triangle they span. A triangle is dropped when
//! * any edge is longer than the edge limit (default: [`GridMeshOptions::edge_factor`] × the
//!   larger of the median along-row and across-row spacing, see [`crate::spacing`]) — depth
//!   jumps between a part and what lies behind it are not bridged;
//! * the cloud has sensor positions and the angle between the triangle's normal and the ray
//!   from its centroid to the sensor exceeds the view-angle limit (grazing or back-facing).
//!
//! Vertices are welded: one per valid sample, in grid order, indexed into that compacted list
//! ([`GridMesh::vertex_source`] maps each back to its point in the input cloud). All
//! triangles share one winding of the grid, so the mesh is consistently oriented by
//! construction and edge-manifold (a grid edge borders at most two cells, a diagonal one).
//! With sensor positions the winding is the one whose normals face the sensor for most
//! triangles; without, it is `(c+1 − c) × (r+1 − r)`. Parallel over rows (rayon); the only
//! allocations are per row and for the outputs.

use rayon::prelude::*;
use swath_cloud::PointCloud;
use swath_mesh::TriMesh;

use crate::error::{Error, Result};
use crate::regrid::{organised, Organised};
use crate::spacing::{median_spacing, Spacing};

/// Limits of the grid mesher.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridMeshOptions {
    /// Longest triangle edge kept, mm; `None` = `edge_factor` × the larger median spacing.
    pub max_edge_mm: Option<f32>,
    /// Multiple of the median spacing used when `max_edge_mm` is `None` (> 0; default 4: a
    /// surface inclined up to ≈ 75° to the sensor still meshes, a jump of a few spacings does not).
    pub edge_factor: f32,
    /// Largest angle between a triangle's normal and its ray to the sensor, degrees, in
    /// (0, 90]; applied only when the cloud has sensor positions; `None` = no limit. Default 80.
    pub max_view_angle_deg: Option<f64>,
}

impl Default for GridMeshOptions {
    fn default() -> Self {
        Self { max_edge_mm: None, edge_factor: 4.0, max_view_angle_deg: Some(80.0) }
    }
}

/// A sweep's grid mesh and what limited it.
#[derive(Debug, Clone)]
pub struct GridMesh {
    /// The mesh, in the cloud's frame, mm: welded vertices, triangles facing the sensor.
    pub mesh: TriMesh,
    /// For each vertex, the index of its point in the input cloud.
    pub vertex_source: Vec<u32>,
    /// Grid rows × columns meshed.
    pub grid: (usize, usize),
    /// The edge limit applied, mm.
    pub max_edge_mm: f32,
    /// Median spacing of the sweep (`None` when no two neighbours are valid).
    pub spacing: Option<Spacing>,
    /// True when the view-angle limit was applied (a limit was set and the cloud has sensor positions).
    pub view_angle_checked: bool,
    /// Candidate triangles dropped for a too-long edge.
    pub dropped_long_edge: usize,
    /// Candidate triangles dropped for the view angle (including back-facing ones).
    pub dropped_view_angle: usize,
    /// Candidate triangles dropped as degenerate (zero area).
    pub dropped_degenerate: usize,
}

impl GridMeshOptions {
    fn validate(&self) -> Result<()> {
        if let Some(e) = self.max_edge_mm {
            if !(e.is_finite() && e > 0.0) {
                return Err(Error::BadParameter { what: "maximum edge (mm)", value: e.into(), why: "must be finite and > 0".into() });
            }
        }
        if !(self.edge_factor.is_finite() && self.edge_factor > 0.0) {
            let why = "must be finite and > 0".into();
            return Err(Error::BadParameter { what: "edge factor", value: self.edge_factor.into(), why });
        }
        if let Some(a) = self.max_view_angle_deg {
            if !(a > 0.0 && a <= 90.0) {
                return Err(Error::BadParameter { what: "maximum view angle (degrees)", value: a, why: "must be in (0, 90]".into() });
            }
        }
        Ok(())
    }
}

/// One candidate triangle: vertex indices in grid winding and the signed cosine between its
/// normal and the ray to the sensor (NaN without sensor positions).
type Candidate = ([u32; 3], f32);

/// What one row of cells produced.
#[derive(Default)]
struct RowCells {
    triangles: Vec<Candidate>,
    long_edge: usize,
    degenerate: usize,
}

fn sub(a: &[f32; 3], b: &[f32; 3]) -> [f32; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn norm(v: &[f32; 3]) -> f32 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn cross(u: &[f32; 3], v: &[f32; 3]) -> [f32; 3] {
    [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
}

fn dot(u: &[f32; 3], v: &[f32; 3]) -> f32 {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

/// Meshes one sweep in profile order (see the module docs). Errors on an empty or all-NaN
/// cloud, an unorganised cloud without `row` / `col`, or limits out of range.
pub fn mesh_grid(cloud: &PointCloud, options: &GridMeshOptions) -> Result<GridMesh> {
    options.validate()?;
    let grid = organised(cloud)?;
    let spacing = median_spacing(&grid);
    let max_edge_mm =
        options.max_edge_mm.unwrap_or_else(|| spacing.map_or(0.0, |s| options.edge_factor * s.along_row_mm.max(s.across_rows_mm)));
    let (index, vertex_cells) = weld(&grid)?;
    let sensor = grid.sensor_positions.as_deref();
    let rows: Vec<RowCells> =
        (0..grid.rows.saturating_sub(1)).into_par_iter().map(|r| row_cells(&grid, &index, sensor, r, max_edge_mm)).collect();
    // The winding whose normals face the sensor for most triangles.
    let facing: i64 =
        rows.par_iter().map(|row| row.triangles.iter().map(|t| i64::from(t.1 > 0.0) - i64::from(t.1 < 0.0)).sum::<i64>()).sum();
    let sign = if facing < 0 { -1.0 } else { 1.0 };
    let view_angle_checked = sensor.is_some() && options.max_view_angle_deg.is_some();
    let min_cos = match (view_angle_checked, options.max_view_angle_deg) {
        (true, Some(a)) => a.to_radians().cos() as f32 - 1e-6,
        _ => f32::NEG_INFINITY,
    };
    let keep = |t: &Candidate| t.1.is_nan() || t.1 * sign >= min_cos;
    // Kept triangles per row, then every row writes its run of the pre-sized output.
    let kept: Vec<usize> = rows.par_iter().map(|row| row.triangles.iter().filter(|t| keep(t)).count()).collect();
    let mut triangles = vec![[0u32; 3]; kept.iter().sum()];
    let mut runs = Vec::with_capacity(rows.len());
    let mut rest = triangles.as_mut_slice();
    for &n in &kept {
        let (run, tail) = rest.split_at_mut(n);
        runs.push(run);
        rest = tail;
    }
    runs.into_par_iter().zip(rows.par_iter()).for_each(|(run, row)| {
        for (out, t) in run.iter_mut().zip(row.triangles.iter().filter(|t| keep(t))) {
            *out = if sign < 0.0 { [t.0[0], t.0[2], t.0[1]] } else { t.0 };
        }
    });
    let candidates: usize = rows.iter().map(|r| r.triangles.len()).sum();
    let vertices: Vec<[f32; 3]> = vertex_cells.par_iter().map(|&cell| grid.positions[cell as usize]).collect();
    let vertex_source: Vec<u32> =
        vertex_cells.par_iter().map(|&cell| grid.source_index(cell as usize).map_or(u32::MAX, |i| i as u32)).collect();
    Ok(GridMesh {
        dropped_view_angle: candidates - triangles.len(),
        mesh: TriMesh { vertices, triangles, vertex_normals: None },
        vertex_source,
        grid: (grid.rows, grid.cols),
        max_edge_mm,
        spacing,
        view_angle_checked,
        dropped_long_edge: rows.iter().map(|r| r.long_edge).sum(),
        dropped_degenerate: rows.iter().map(|r| r.degenerate).sum(),
    })
}

/// Vertex index of every grid cell (`u32::MAX` for invalid ones) and the cell of every vertex.
fn weld(grid: &Organised<'_>) -> Result<(Vec<u32>, Vec<u32>)> {
    let cols = grid.cols.max(1);
    let valid = |p: &[f32; 3]| p.iter().all(|v| v.is_finite());
    let counts: Vec<usize> = grid.positions.par_chunks(cols).map(|row| row.iter().filter(|p| valid(p)).count()).collect();
    let total: usize = counts.iter().sum();
    if total >= u32::MAX as usize || grid.positions.len() >= u32::MAX as usize {
        let why = format!("at most {} cells fit 32-bit vertex indices", u32::MAX - 1);
        return Err(Error::BadParameter { what: "grid cells", value: grid.positions.len() as f64, why });
    }
    let starts: Vec<u32> = counts.iter().scan(0u32, |acc, &n| Some(std::mem::replace(acc, *acc + n as u32))).collect();
    let mut index = vec![u32::MAX; grid.positions.len()];
    let mut vertex_cells = vec![0u32; total];
    // Row r's vertices are the contiguous run starting at starts[r]: split the outputs by row.
    let mut cell_rows = Vec::with_capacity(counts.len());
    let mut rest = vertex_cells.as_mut_slice();
    for &n in &counts {
        let (row, tail) = rest.split_at_mut(n);
        cell_rows.push(row);
        rest = tail;
    }
    index.par_chunks_mut(cols).zip(cell_rows).zip(starts.par_iter()).enumerate().for_each(|(r, ((out, cells), &start))| {
        let mut k = 0;
        for (c, o) in out.iter_mut().enumerate() {
            if valid(&grid.positions[r * cols + c]) {
                *o = start + k as u32;
                cells[k] = (r * cols + c) as u32;
                k += 1;
            }
        }
    });
    Ok((index, vertex_cells))
}

/// Candidate triangles of the cells between rows `r` and `r + 1`.
fn row_cells(grid: &Organised<'_>, index: &[u32], sensor: Option<&[[f32; 3]]>, r: usize, max_edge_mm: f32) -> RowCells {
    let cols = grid.cols;
    let p = &grid.positions;
    let mut out = RowCells { triangles: Vec::with_capacity(2 * cols), ..RowCells::default() };
    let max_edge2 = max_edge_mm * max_edge_mm;
    let push = |cells: [usize; 3], out: &mut RowCells| {
        let [a, b, c] = cells.map(|i| &p[i]);
        let (ab, bc, ca) = (sub(b, a), sub(c, b), sub(a, c));
        if !(dot(&ab, &ab) <= max_edge2 && dot(&bc, &bc) <= max_edge2 && dot(&ca, &ca) <= max_edge2) {
            out.long_edge += 1;
            return;
        }
        let n = cross(&ab, &sub(c, a));
        let area2 = norm(&n);
        if area2 <= 0.0 || !area2.is_finite() {
            out.degenerate += 1;
            return;
        }
        let cos = match sensor {
            Some(s) => {
                let centroid = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0, (a[2] + b[2] + c[2]) / 3.0];
                let ray = sub(&s[cells[0]], &centroid);
                dot(&n, &ray) / (area2 * norm(&ray))
            }
            None => f32::NAN,
        };
        out.triangles.push((cells.map(|i| index[i]), cos));
    };
    for c in 0..cols.saturating_sub(1) {
        let (c00, c01, c10, c11) = (r * cols + c, r * cols + c + 1, (r + 1) * cols + c, (r + 1) * cols + c + 1);
        let ok = [c00, c01, c10, c11].map(|i| index[i] != u32::MAX);
        match ok {
            [true, true, true, true] => {
                let (d0, d1) = (sub(&p[c00], &p[c11]), sub(&p[c01], &p[c10]));
                if dot(&d0, &d0) <= dot(&d1, &d1) {
                    push([c00, c01, c11], &mut out);
                    push([c00, c11, c10], &mut out);
                } else {
                    push([c00, c01, c10], &mut out);
                    push([c01, c11, c10], &mut out);
                }
            }
            [true, true, true, false] => push([c00, c01, c10], &mut out),
            [true, true, false, true] => push([c00, c01, c11], &mut out),
            [true, false, true, true] => push([c00, c11, c10], &mut out),
            [false, true, true, true] => push([c01, c11, c10], &mut out),
            _ => {}
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use swath_cloud::Grid;

    /// A rows × cols grid at 1 mm pitch on z = `height(r, c)`, sensor 100 mm above each point.
    fn cloud(rows: usize, cols: usize, height: impl Fn(usize, usize) -> f32) -> PointCloud {
        let mut positions = Vec::new();
        for r in 0..rows {
            for c in 0..cols {
                positions.push([c as f32, r as f32, height(r, c)]);
            }
        }
        let sensor = positions.iter().map(|p| [p[0], p[1], 100.0]).collect();
        PointCloud { positions, sensor_position: Some(sensor), grid: Some(Grid { rows, cols }), ..PointCloud::default() }
    }

    #[test]
    fn plane_gives_two_triangles_per_cell_facing_the_sensor() {
        let g = mesh_grid(&cloud(4, 5, |_, _| 0.0), &GridMeshOptions::default()).expect("meshed");
        assert_eq!(g.mesh.vertices.len(), 20);
        assert_eq!(g.mesh.triangles.len(), 2 * 3 * 4);
        assert_eq!(g.max_edge_mm, 4.0); // 4 × the 1 mm pitch
        for t in 0..g.mesh.triangles.len() {
            assert_eq!(g.mesh.face_normal(t), [0.0, 0.0, 1.0]);
        }
    }

    #[test]
    fn a_step_is_not_bridged_and_a_hole_leaves_one_triangle_per_corner_cell() {
        // Columns 0–2 at z = 0, columns 3–5 at z = 10: the cells between columns 2 and 3 go.
        let g = mesh_grid(&cloud(3, 6, |_, c| if c < 3 { 0.0 } else { 10.0 }), &GridMeshOptions::default()).expect("meshed");
        assert_eq!(g.mesh.triangles.len(), 2 * 2 * 4);
        assert_eq!(g.dropped_long_edge, 2 * 2);
        // One NaN in the middle of a 3 × 3 grid: each of the four cells keeps one triangle.
        let mut holed = cloud(3, 3, |_, _| 0.0);
        holed.positions[4] = [f32::NAN; 3];
        let g = mesh_grid(&holed, &GridMeshOptions::default()).expect("meshed");
        assert_eq!((g.mesh.vertices.len(), g.mesh.triangles.len()), (8, 4));
        assert_eq!(g.vertex_source, vec![0, 1, 2, 3, 5, 6, 7, 8]);
    }

    #[test]
    fn grazing_triangles_are_dropped_by_the_view_angle() {
        // The sensor looks along −z from far off to the side: 85° from the plane's normal.
        let mut c = cloud(3, 3, |_, _| 0.0);
        let tilt = 85f32.to_radians();
        c.sensor_position = Some(c.positions.iter().map(|p| [p[0] + 100.0 * tilt.sin(), p[1], 100.0 * tilt.cos()]).collect());
        let g = mesh_grid(&c, &GridMeshOptions::default()).expect("meshed");
        assert_eq!((g.mesh.triangles.len(), g.dropped_view_angle), (0, 8));
        let wide = GridMeshOptions { max_view_angle_deg: Some(86.0), ..GridMeshOptions::default() };
        assert_eq!(mesh_grid(&c, &wide).expect("meshed").mesh.triangles.len(), 8);
        // Without sensor positions the limit cannot apply, and the winding is the grid's.
        c.sensor_position = None;
        let g = mesh_grid(&c, &GridMeshOptions::default()).expect("meshed");
        assert!(!g.view_angle_checked);
        assert_eq!(g.mesh.face_normal(0), [0.0, 0.0, 1.0]);
    }

    #[test]
    fn limits_out_of_range_are_refused() {
        let c = cloud(2, 2, |_, _| 0.0);
        for bad in [
            GridMeshOptions { max_edge_mm: Some(0.0), ..GridMeshOptions::default() },
            GridMeshOptions { max_edge_mm: Some(f32::NAN), ..GridMeshOptions::default() },
            GridMeshOptions { edge_factor: -1.0, ..GridMeshOptions::default() },
            GridMeshOptions { max_view_angle_deg: Some(95.0), ..GridMeshOptions::default() },
            GridMeshOptions { max_view_angle_deg: Some(0.0), ..GridMeshOptions::default() },
        ] {
            assert!(matches!(mesh_grid(&c, &bad), Err(Error::BadParameter { .. })), "{bad:?}");
        }
        let all_nan = PointCloud { positions: vec![[f32::NAN; 3]; 4], grid: Some(Grid { rows: 2, cols: 2 }), ..PointCloud::default() };
        assert_eq!(mesh_grid(&all_nan, &GridMeshOptions::default()).unwrap_err(), Error::NoValidPoints { points: 4 });
        let loose = PointCloud::from_positions(vec![[0.0; 3]; 4]);
        assert_eq!(mesh_grid(&loose, &GridMeshOptions::default()).unwrap_err(), Error::NoGrid);
    }
}
