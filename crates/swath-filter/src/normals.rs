//! PCA normals, oriented toward each point's recorded sensor position, with the covariance
//! eigenvalues and surface variation of every point's neighbourhood.
//!
//! For each finite point: its neighbours ([`Neighbourhood`], the point itself included), their
//! covariance (f64, about their centroid), its eigenvalues `λ0 ≤ λ1 ≤ λ2` (mm²) and the
//! eigenvector of `λ0` as the normal, flipped so that it points toward the sensor position the
//! point was measured from. On merged multi-sweep data this is what keeps every normal on its
//! own sweep's side; orienting toward one camera location (Open3D's
//! `orient_normals_towards_camera_location`) turns those of the other sweeps the wrong way.
//! Surface variation is `λ0 / (λ0 + λ1 + λ2)` (0 on a plane, 1/3 for isotropic scatter).
//!
//! NaN points are skipped: they get NaN features, and are no one's neighbour. A point with
//! fewer than three neighbours (possible with a hybrid radius), or whose sensor position is not
//! finite, also gets NaN features; [`Features::undetermined`] counts them all.

use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use rayon::prelude::*;
use swath_cloud::{PointCloud, Scalar};

use crate::eigen3::smallest_eigen;
use crate::error::{Error, Result};
use crate::grid::CellGrid;
use crate::neighbours::{Neighbourhood, PointTree};

/// Which way a normal is turned.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Orientation {
    /// Toward each point's `sensor_position`; an error when the cloud has none.
    Sensor,
    /// Toward each point's `sensor_position` when the cloud has them, else toward this viewpoint
    /// (mm, the cloud's frame).
    SensorOr([f64; 3]),
    /// Toward this viewpoint for every point (mm, the cloud's frame), whatever the cloud holds.
    Viewpoint([f64; 3]),
}

/// Options of [`estimate_normals`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalOptions {
    /// The neighbours of each point.
    pub neighbourhood: Neighbourhood,
    /// Which way normals point.
    pub orientation: Orientation,
}

/// Per-point features, one entry per point of the cloud (NaN where undetermined).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Features {
    /// Unit normals, oriented (see the module doc).
    pub normals: Vec<[f32; 3]>,
    /// Covariance eigenvalues `[λ0, λ1, λ2]`, ascending, mm².
    pub eigenvalues: Vec<[f32; 3]>,
    /// `λ0 / (λ0 + λ1 + λ2)`.
    pub surface_variation: Vec<f32>,
    /// Points without features: NaN positions or fewer than three neighbours.
    pub undetermined: usize,
}

impl Features {
    /// Names of the scalars [`Features::attach`] adds with `with_eigenvalues`.
    pub const SCALAR_NAMES: [&'static str; 4] = ["lambda0", "lambda1", "lambda2", "surface_variation"];

    /// Stores the normals in `cloud.normals`, and with `with_eigenvalues` the eigenvalues and
    /// surface variation as the scalars [`Features::SCALAR_NAMES`] (replacing same-named ones).
    pub fn attach(self, cloud: &mut PointCloud, with_eigenvalues: bool) {
        if with_eigenvalues {
            cloud.scalars.retain(|s| !Self::SCALAR_NAMES.contains(&s.name.as_str()));
            for k in 0..3 {
                let values = self.eigenvalues.iter().map(|e| e[k]).collect();
                cloud.scalars.push(Scalar { name: Self::SCALAR_NAMES[k].to_string(), values });
            }
            cloud.scalars.push(Scalar { name: Self::SCALAR_NAMES[3].to_string(), values: self.surface_variation });
        }
        cloud.normals = Some(self.normals);
    }
}

/// Normals, eigenvalues and surface variation of every point of `cloud` (see the module doc).
/// Errors: bad neighbourhood (k < 3, radius ≤ 0), no finite point, [`Orientation::Sensor`] on a
/// cloud without sensor positions, a non-finite viewpoint, columns of the wrong length.
pub fn estimate_normals(cloud: &PointCloud, options: &NormalOptions) -> Result<Features> {
    options.neighbourhood.validate()?;
    cloud.validate()?;
    let sensors = cloud.sensor_position.as_deref();
    let viewpoint = match options.orientation {
        Orientation::Sensor if sensors.is_none() => {
            return Err(Error::MissingAttribute {
                stage: "normals",
                attribute: "sensor positions (sensor_x/y/z)",
                hint: "give a viewpoint to orient the normals toward instead",
            })
        }
        Orientation::Sensor => None,
        Orientation::SensorOr(v) => sensors.is_none().then_some(v),
        Orientation::Viewpoint(v) => Some(v),
    };
    if let Some(v) = viewpoint.filter(|v| !v.iter().all(|x| x.is_finite())) {
        return Err(Error::InvalidParameter { name: "viewpoint", value: format!("{v:?}"), rule: "must be finite" });
    }
    let search = Search::new(cloud, options.neighbourhood)?;
    // The direction a point's normal is turned toward (None: not finite, no features).
    let toward = |i: usize| -> Option<Vector3<f64>> {
        let t = match (viewpoint, sensors) {
            (Some(v), _) => v,
            (None, Some(s)) => s[i].map(f64::from),
            (None, None) => return None,
        };
        t.iter().all(|v| v.is_finite()).then(|| Vector3::from(t) - Vector3::from(cloud.positions[i].map(f64::from)))
    };
    let oriented = |normal: Vector3<f64>, to_sensor: Vector3<f64>| -> [f32; 3] {
        let sign = if normal.dot(&to_sensor) < 0.0 { -1.0 } else { 1.0 };
        (normal * sign).map(|v| v as f32).into()
    };
    let per_point: Vec<Option<PointFeatures>> = if let Some((grid, index, r2)) = search.batched() {
        let mut per_point = vec![None; cloud.len()];
        for (i, features) in by_cells(cloud, &search, grid, index, r2, &toward, &oriented) {
            per_point[i as usize] = features;
        }
        per_point
    } else {
        (0..cloud.len())
            .into_par_iter()
            .map_init(Vec::new, |found, i| {
                let p = cloud.positions[i];
                if !p.iter().all(|v| v.is_finite()) {
                    return None;
                }
                let to_sensor = toward(i)?;
                let (normal, eigenvalues) = pca(cloud, &search, &p, found)?;
                Some((oriented(normal, to_sensor), eigenvalues))
            })
            .collect()
    };
    let undetermined = per_point.iter().filter(|f| f.is_none()).count();
    let nan = [f32::NAN; 3];
    Ok(Features {
        normals: per_point.par_iter().map(|f| f.map_or(nan, |f| f.0)).collect(),
        eigenvalues: per_point.par_iter().map(|f| f.map_or(nan, |f| f.1)).collect(),
        surface_variation: per_point
            .par_iter()
            .map(|f| {
                f.map_or(f32::NAN, |(_, e)| {
                    let sum = e[0] + e[1] + e[2];
                    if sum > 0.0 {
                        e[0] / sum
                    } else {
                        0.0
                    }
                })
            })
            .collect(),
        undetermined,
    })
}

/// The neighbour search: a [`CellGrid`] of radius-wide cells over the finite points (a bounded
/// search: hybrid 1.5 mm / 30 normals of 91 k points took 0.12 s against 0.28 s with kiddo's
/// `within`, the same normals; BENCHMARKS.md, "Registration, pairwise"). For k nearest the
/// radius is the k-d tree's hint (about k points or a few more around most points): where the
/// grid finds at least k within it those are the k nearest, elsewhere the tree answers.
enum Search {
    Nearest { tree: PointTree, k: usize, grid: Option<CellGrid>, index: Vec<u32>, r2: f32 },
    Grid { grid: CellGrid, index: Vec<u32>, r2: f32, max_nn: usize },
}

impl Search {
    fn new(cloud: &PointCloud, hood: Neighbourhood) -> Result<Self> {
        match hood {
            Neighbourhood::Nearest { k } => {
                let tree = PointTree::new(cloud, "normals")?;
                let radius = tree.knn_radius_hint(&cloud.positions, k) as f32;
                let index = tree.indices().to_vec();
                let points: Vec<[f32; 3]> = index.iter().map(|&i| cloud.positions[i as usize]).collect();
                let grid = (radius > 0.0).then(|| CellGrid::new(&points, radius));
                Ok(Self::Nearest { tree, k, grid, index, r2: radius * radius })
            }
            Neighbourhood::Hybrid { radius_mm, max_nn } => {
                if u32::try_from(cloud.len()).is_err() {
                    return Err(Error::InvalidParameter { name: "points", value: cloud.len().to_string(), rule: "at most 2^32 points" });
                }
                let index: Vec<u32> = (0..cloud.len()).filter(|&i| cloud.is_valid(i)).map(|i| i as u32).collect();
                if index.is_empty() {
                    return Err(Error::EmptyCloud { stage: "normals", total: cloud.len() });
                }
                let points: Vec<[f32; 3]> = index.iter().map(|&i| cloud.positions[i as usize]).collect();
                let r2 = (radius_mm * radius_mm) as f32;
                Ok(Self::Grid { grid: CellGrid::new(&points, radius_mm as f32), index, r2, max_nn })
            }
        }
    }

    /// The grid, the cloud index of each grid slot and the squared search radius, when the
    /// search runs through a grid (then [`by_cells`] answers every point).
    fn batched(&self) -> Option<(&CellGrid, &[u32], f32)> {
        match self {
            Self::Grid { grid, index, r2, .. } => Some((grid, index, *r2)),
            Self::Nearest { grid: Some(grid), index, r2, .. } => Some((grid, index, *r2)),
            Self::Nearest { grid: None, .. } => None,
        }
    }

    /// How many of the neighbours within the radius are kept, and whether fewer than that
    /// means asking the tree (k nearest) or is the answer (hybrid).
    fn cap(&self, points: usize) -> (usize, bool) {
        match self {
            Self::Grid { max_nn, .. } => (*max_nn, false),
            Self::Nearest { k, .. } => ((*k).min(points).max(1), true),
        }
    }

    /// As [`PointTree::neighbours`] (hybrid: the points within the radius, cut to the `max_nn`
    /// nearest, in no particular order; k nearest through the radius hint).
    fn neighbours(&self, p: &[f32; 3], found: &mut Vec<(f32, usize)>) {
        match self {
            Self::Grid { grid, index, r2, max_nn } => {
                found.clear();
                grid.within(p, *r2, |d2, i| found.push((d2, index[i] as usize)));
                if found.len() > *max_nn {
                    found.select_nth_unstable_by(max_nn - 1, |a, b| a.0.total_cmp(&b.0));
                    found.truncate(*max_nn);
                }
            }
            Self::Nearest { tree, k, grid, index, r2 } => {
                let want = (*k).min(index.len()).max(1);
                if let Some(grid) = grid {
                    found.clear();
                    grid.within(p, *r2, |d2, i| found.push((d2, index[i] as usize)));
                    if found.len() >= want {
                        found.select_nth_unstable_by(want - 1, |a, b| a.0.total_cmp(&b.0));
                        found.truncate(want);
                        return;
                    }
                }
                tree.neighbours(p, Neighbourhood::Nearest { k: *k }, found)
            }
        }
    }
}

/// One point's oriented unit normal and ascending covariance eigenvalues (mm²).
type PointFeatures = ([f32; 3], [f32; 3]);

/// Features `(cloud index, Some((oriented normal, eigenvalues)))` of every finite point through
/// the grid's cell batches (the same neighbours as [`Search::neighbours`]: those within the
/// radius, cut to the cap; k nearest with fewer than k within the radius ask the tree).
fn by_cells(
    cloud: &PointCloud,
    search: &Search,
    grid: &CellGrid,
    index: &[u32],
    r2: f32,
    toward: &(impl Fn(usize) -> Option<Vector3<f64>> + Sync),
    oriented: &(impl Fn(Vector3<f64>, Vector3<f64>) -> [f32; 3] + Sync),
) -> Vec<(u32, Option<PointFeatures>)> {
    let (cap, tree_below_cap) = search.cap(index.len());
    grid.par_cells(|batch| {
        let mut out = Vec::with_capacity(batch.members.len());
        let mut fallback = Vec::new();
        for m in 0..batch.members.len() {
            let (p, i) = (batch.members[m], index[batch.member_index[m] as usize]);
            let found = &mut batch.scratch;
            found.clear();
            for (slot, q) in batch.candidates.iter().enumerate() {
                let d = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
                let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
                if d2 <= r2 {
                    found.push((d2, slot as u32));
                }
            }
            let Some(to_sensor) = toward(i as usize) else {
                out.push((i, None));
                continue;
            };
            let features = if found.len() >= cap || !tree_below_cap {
                if found.len() > cap {
                    found.select_nth_unstable_by(cap - 1, |a, b| a.0.total_cmp(&b.0));
                    found.truncate(cap);
                }
                pca_of(&p, found.iter().map(|&(_, slot)| batch.candidates[slot as usize]))
            } else {
                search.neighbours(&p, &mut fallback);
                pca_of(&p, fallback.iter().map(|&(_, j)| cloud.positions[j]))
            };
            out.push((i, features.map(|(normal, values)| (oriented(normal, to_sensor), values))));
        }
        out
    })
}

/// Unit normal (smallest-eigenvalue eigenvector) and ascending eigenvalues of the covariance of
/// `p`'s neighbours (k nearest through a radius search of `radius_hint` mm first); `None` with
/// fewer than three neighbours.
fn pca(cloud: &PointCloud, search: &Search, p: &[f32; 3], found: &mut Vec<(f32, usize)>) -> Option<(Vector3<f64>, [f32; 3])> {
    search.neighbours(p, found);
    pca_of(p, found.iter().map(|&(_, j)| cloud.positions[j]))
}

/// [`pca`] of the given neighbour positions (mm).
fn pca_of(p: &[f32; 3], neighbours: impl Iterator<Item = [f32; 3]>) -> Option<(Vector3<f64>, [f32; 3])> {
    // Accumulate about the query point (not the origin) so f64 sums stay exact far from it.
    let origin = Vector3::from(p.map(f64::from));
    let (mut n, mut sum, mut outer) = (0usize, Vector3::zeros(), Matrix3::zeros());
    for q in neighbours {
        let d = Vector3::from(q.map(f64::from)) - origin;
        n += 1;
        sum += d;
        outer += d * d.transpose();
    }
    if n < 3 {
        return None;
    }
    let mean = sum / n as f64;
    let covariance = outer / n as f64 - mean * mean.transpose();
    let upper: [[f64; 3]; 3] = std::array::from_fn(|r| std::array::from_fn(|c| covariance[(r, c)]));
    let (normal, values) = match smallest_eigen(&upper) {
        Some((values, normal)) => (Vector3::from(normal), values),
        None => {
            // λ0 (nearly) double or a degenerate matrix: the iterative solver decides.
            let eigen = SymmetricEigen::new(covariance);
            let mut order = [0usize, 1, 2];
            order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));
            (eigen.eigenvectors.column(order[0]).normalize(), order.map(|k| eigen.eigenvalues[k]))
        }
    };
    let values = values.map(|v| v.max(0.0) as f32);
    Some((normal, values))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cell batches give every point the normal and eigenvalues its own search gives (k
    /// nearest, with the tree's fallback for sparse points, and hybrid).
    #[test]
    fn cell_batches_match_the_per_point_search() {
        let mut state = 11u64;
        let mut next = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 40) as f32 / (1u64 << 24) as f32
        };
        let mut points: Vec<[f32; 3]> = (0..3000).map(|_| [10.0 * next(), 10.0 * next(), 0.3 * next()]).collect();
        points.extend((0..30).map(|_| [100.0 * next(), 100.0 * next(), 30.0 + 50.0 * next()]));
        points.push([f32::NAN, 0.0, 0.0]);
        let cloud = PointCloud::from_positions(points);
        for hood in [Neighbourhood::Nearest { k: 20 }, Neighbourhood::Hybrid { radius_mm: 0.8, max_nn: 30 }] {
            let options = NormalOptions { neighbourhood: hood, orientation: Orientation::Viewpoint([5.0, 5.0, 100.0]) };
            let features = estimate_normals(&cloud, &options).expect("normals");
            let search = Search::new(&cloud, hood).expect("search");
            assert!(search.batched().is_some());
            let mut found = Vec::new();
            for (i, p) in cloud.positions.iter().enumerate() {
                let Some((normal, values)) = pca(&cloud, &search, p, &mut found).filter(|_| p[0].is_finite()) else {
                    assert!(features.normals[i][0].is_nan(), "{hood:?} {i}");
                    continue;
                };
                let n = features.normals[i];
                let dot = f64::from(n[0]) * normal[0] + f64::from(n[1]) * normal[1] + f64::from(n[2]) * normal[2];
                assert!(dot.abs() > 0.999_999, "{hood:?} {i}: {dot}");
                for (got, want) in features.eigenvalues[i].iter().zip(values) {
                    assert!((got - want).abs() <= 1e-6 * (1.0 + want.abs()), "{hood:?} {i}");
                }
            }
        }
    }

    /// The grid's k nearest are the k-d tree's, where the hinted radius holds k points (a dense
    /// patch) and where it does not (sparse outliers fall back to the tree).
    #[test]
    fn grid_k_nearest_are_the_tree_k_nearest() {
        let mut state = 7u64;
        let mut next = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 40) as f32 / (1u64 << 24) as f32
        };
        let mut points: Vec<[f32; 3]> = (0..4000).map(|_| [10.0 * next(), 10.0 * next(), 0.2 * next()]).collect();
        points.extend((0..40).map(|_| [100.0 * next(), 100.0 * next(), 30.0 + 50.0 * next()]));
        points.push([f32::NAN, 0.0, 0.0]);
        let cloud = PointCloud::from_positions(points);
        let k = 20;
        let search = Search::new(&cloud, Neighbourhood::Nearest { k }).expect("search");
        let tree = PointTree::new(&cloud, "test").expect("tree");
        let (mut got, mut want) = (Vec::new(), Vec::new());
        for p in cloud.positions.iter().filter(|p| p[0].is_finite()) {
            search.neighbours(p, &mut got);
            tree.neighbours(p, Neighbourhood::Nearest { k }, &mut want);
            let mut a: Vec<usize> = got.iter().map(|h| h.1).collect();
            let mut b: Vec<usize> = want.iter().map(|h| h.1).collect();
            a.sort_unstable();
            b.sort_unstable();
            assert_eq!(a, b, "at {p:?}");
        }
    }
}
