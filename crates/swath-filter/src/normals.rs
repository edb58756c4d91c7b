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
    let per_point: Vec<Option<([f32; 3], [f32; 3])>> = (0..cloud.len())
        .into_par_iter()
        .map_init(Vec::new, |found, i| {
            let p = cloud.positions[i];
            if !p.iter().all(|v| v.is_finite()) {
                return None;
            }
            let toward = match (viewpoint, sensors) {
                (Some(v), _) => v,
                (None, Some(s)) => s[i].map(f64::from),
                (None, None) => return None,
            };
            if !toward.iter().all(|v| v.is_finite()) {
                return None;
            }
            let (normal, eigenvalues) = pca(cloud, &search, &p, found)?;
            let to_sensor = Vector3::from(toward) - Vector3::from(p.map(f64::from));
            let sign = if normal.dot(&to_sensor) < 0.0 { -1.0 } else { 1.0 };
            Some(((normal * sign).map(|v| v as f32).into(), eigenvalues))
        })
        .collect();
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

/// Unit normal (smallest-eigenvalue eigenvector) and ascending eigenvalues of the covariance of
/// `p`'s neighbours (k nearest through a radius search of `radius_hint` mm first); `None` with
/// fewer than three neighbours.
fn pca(cloud: &PointCloud, search: &Search, p: &[f32; 3], found: &mut Vec<(f32, usize)>) -> Option<(Vector3<f64>, [f32; 3])> {
    // Accumulate about the query point (not the origin) so f64 sums stay exact far from it.
    let origin = Vector3::from(p.map(f64::from));
    let (mut n, mut sum, mut outer) = (0usize, Vector3::zeros(), Matrix3::zeros());
    search.neighbours(p, found);
    for &(_, j) in found.iter() {
        let d = Vector3::from(cloud.positions[j].map(f64::from)) - origin;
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
