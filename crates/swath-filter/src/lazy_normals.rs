//! Normals computed only where asked for, one grid cell at a time, and kept: ICP's
//! correspondences meet a part of the target (70 % of the source's points match on the
//! benchmark pair, fewer target cells), so the normals of the rest need not be estimated.
//!
//! The neighbour search and the per-cell batch are [`crate::estimate_normals`]'s own (the same
//! grid, candidates in the same order, the same PCA), so every normal asked for is bit for bit
//! the eager one. Which points get a normal at all (a finite position and orientation, and
//! three neighbours) is decided up front, cheaply: most points find three in their own cell.

use std::sync::OnceLock;

use swath_cloud::PointCloud;

use crate::error::Result;
use crate::grid::CellBatch;
use crate::normals::{cell_features, pca, Aim, NormalOptions, Search};
use crate::Neighbourhood;

/// Normals of a cloud, estimated per grid cell on first use (see the module doc). Cloud frame.
pub struct LazyNormals {
    /// The cloud's positions and sensor positions (what the normals read).
    cloud: PointCloud,
    search: Search,
    aim: Aim,
    /// Per occupied cell of the search grid, its members' oriented unit normals once computed.
    cells: Vec<OnceLock<Box<[[f32; 3]]>>>,
    /// Cloud index → (cell, place among its members); `u32::MAX` cell for invalid points.
    slot: Vec<(u32, u32)>,
    /// Cloud index → whether [`crate::estimate_normals`] gives it a finite normal.
    determined: Vec<bool>,
}

impl LazyNormals {
    /// Prepares the search over `cloud` with `options` (errors as [`crate::estimate_normals`]);
    /// no normal is computed yet.
    pub fn new(cloud: &PointCloud, options: &NormalOptions) -> Result<Self> {
        options.neighbourhood.validate()?;
        cloud.validate()?;
        let aim = Aim::new(cloud, options.orientation)?;
        let mut own = PointCloud::from_positions(cloud.positions.clone());
        own.sensor_position = cloud.sensor_position.clone();
        let search = Search::new(&own, options.neighbourhood)?;
        let mut slot = vec![(u32::MAX, 0u32); own.len()];
        let mut determined = vec![false; own.len()];
        let oriented = |i: usize| own.is_valid(i) && aim.toward(&own, i).is_some();
        let cells = match search.batched() {
            Some((grid, index, r2)) => {
                let cap3 = match options.neighbourhood {
                    Neighbourhood::Hybrid { .. } => None,
                    Neighbourhood::Nearest { .. } => Some(search.cap(index.len()).0 >= 3),
                };
                for cell in 0..grid.cell_count() {
                    let (points, members) = grid.cell_points(cell);
                    for (place, (p, &g)) in points.iter().zip(members).enumerate() {
                        let i = index[g as usize] as usize;
                        slot[i] = (cell as u32, place as u32);
                        determined[i] = oriented(i)
                            && cap3.unwrap_or_else(|| {
                                // Three within the radius (the point itself included): its own
                                // cell mostly holds them, else the whole search answers.
                                let near = |q: &[f32; 3]| (0..3).map(|a| (q[a] - p[a]) * (q[a] - p[a])).sum::<f32>() <= r2;
                                points.iter().filter(|q| near(q)).take(3).count() >= 3 || {
                                    let mut count = 0;
                                    grid.within(p, r2, |_, _| count += 1);
                                    count >= 3
                                }
                            });
                    }
                }
                (0..grid.cell_count()).map(|_| OnceLock::new()).collect()
            }
            None => {
                let enough = own.valid_count() >= 3;
                for (i, d) in determined.iter_mut().enumerate() {
                    *d = enough && oriented(i);
                }
                Vec::new()
            }
        };
        Ok(Self { cloud: own, search, aim, cells, slot, determined })
    }

    /// Number of points of the cloud.
    pub fn len(&self) -> usize {
        self.slot.len()
    }

    /// True for a cloud without points.
    pub fn is_empty(&self) -> bool {
        self.slot.is_empty()
    }

    /// True when point `i` gets a finite normal (as [`crate::estimate_normals`] gives it one).
    pub fn is_determined(&self, i: usize) -> bool {
        self.determined[i]
    }

    /// The oriented unit normal of point `i` (NaN where undetermined), computing its cell's
    /// normals on first use; the same as [`crate::estimate_normals`]'s.
    pub fn normal(&self, i: usize) -> [f32; 3] {
        let nan = [f32::NAN; 3];
        let (cell, place) = self.slot[i];
        if cell == u32::MAX {
            return nan;
        }
        let Some(once) = self.cells.get(cell as usize) else {
            // No grid (k nearest without a radius hint): answered per point, not kept.
            let p = self.cloud.positions[i];
            let mut found = Vec::new();
            let to_sensor = self.aim.toward(&self.cloud, i);
            return match (to_sensor, pca(&self.cloud, &self.search, &p, &mut found)) {
                (Some(t), Some((normal, _))) => crate::normals::oriented(normal, t),
                _ => nan,
            };
        };
        once.get_or_init(|| self.compute(cell as usize))[place as usize]
    }

    /// How many of the grid's cells have their normals computed, of how many.
    pub fn computed_cells(&self) -> (usize, usize) {
        (self.cells.iter().filter(|c| c.get().is_some()).count(), self.cells.len())
    }

    /// The normals of one cell's members, in their order.
    fn compute(&self, cell: usize) -> Box<[[f32; 3]]> {
        let Some((grid, index, r2)) = self.search.batched() else { return Box::new([]) };
        let mut batch = CellBatch::default();
        grid.fill_batch(cell, &mut batch);
        let features = cell_features(&self.cloud, &self.search, &mut batch, index, r2, &self.aim);
        features.into_iter().map(|(_, f)| f.map_or([f32::NAN; 3], |f| f.0)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{estimate_normals, Orientation};

    /// Every lazily computed normal is the eager one bit for bit, and the points said to get a
    /// normal are those the eager estimate gives a finite one: a dense patch, sparse outliers
    /// (fewer than three neighbours), a NaN point and NaN sensor positions, both neighbourhoods.
    #[test]
    fn lazy_normals_are_the_eager_ones() {
        let mut state = 5u64;
        let mut next = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 40) as f32 / (1u64 << 24) as f32
        };
        let mut points: Vec<[f32; 3]> = (0..3000).map(|_| [10.0 * next(), 10.0 * next(), 0.3 * next()]).collect();
        points.extend((0..30).map(|_| [100.0 * next(), 100.0 * next(), 30.0 + 50.0 * next()]));
        points.push([f32::NAN, 0.0, 0.0]);
        let mut cloud = PointCloud::from_positions(points);
        let mut sensors: Vec<[f32; 3]> = (0..cloud.len()).map(|i| [5.0, 5.0, if i % 2 == 0 { 100.0 } else { -100.0 }]).collect();
        sensors[7] = [f32::NAN; 3];
        cloud.sensor_position = Some(sensors);
        for hood in [Neighbourhood::Nearest { k: 20 }, Neighbourhood::Hybrid { radius_mm: 0.8, max_nn: 30 }] {
            let options = NormalOptions { neighbourhood: hood, orientation: Orientation::Sensor };
            let eager = estimate_normals(&cloud, &options).expect("eager");
            let lazy = LazyNormals::new(&cloud, &options).expect("lazy");
            assert_eq!(lazy.computed_cells().0, 0);
            // Ask in reverse so cells are computed from their last member first.
            for i in (0..cloud.len()).rev() {
                let (want, got) = (eager.normals[i], lazy.normal(i));
                assert_eq!(want.map(f32::to_bits), got.map(f32::to_bits), "{hood:?} {i}");
                assert_eq!(lazy.is_determined(i), want[0].is_finite(), "{hood:?} {i}");
            }
            assert!(eager.undetermined >= 2, "{hood:?}: the case of no normal is covered (the NaN point, the NaN sensor position)");
            let (done, all) = lazy.computed_cells();
            assert_eq!(done, all);
        }
    }

    /// Asking for one point computes only its cell.
    #[test]
    fn one_normal_computes_one_cell() {
        let points: Vec<[f32; 3]> = (0..400).map(|i| [(i % 20) as f32 * 0.25, (i / 20) as f32 * 0.25, 0.0]).collect();
        let options = NormalOptions {
            neighbourhood: Neighbourhood::Hybrid { radius_mm: 1.0, max_nn: 30 },
            orientation: Orientation::Viewpoint([0.0, 0.0, 10.0]),
        };
        let lazy = LazyNormals::new(&PointCloud::from_positions(points), &options).expect("lazy");
        let n = lazy.normal(210);
        assert!((n[2] - 1.0).abs() < 1e-6, "{n:?}");
        let (done, all) = lazy.computed_cells();
        assert_eq!(done, 1);
        assert!(all >= 16, "{all}");
    }
}
