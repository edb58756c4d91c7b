//! A target cloud prepared once for many registrations: its unit normals, the centroid the
//! solver linearises about, and (built on first use) a voxel grid for searches bounded by the
//! correspondence distance and a k-d tree for unbounded ones.

use std::sync::OnceLock;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use nalgebra::Vector3;
use swath_cloud::PointCloud;
use swath_filter::{estimate_normals, CellGrid, Neighbourhood, NormalOptions, Orientation};

use crate::error::{Error, Result};

/// The target's finite points (those with a finite normal when normals are needed) with their
/// normals; the search structures are built on first use, so preparing is cheap. Build it once with [`PreparedTarget::new`] and register any number
/// of sources onto it with [`crate::icp_prepared`]. Target frame, mm.
pub struct PreparedTarget {
    /// `None` if kiddo refused the points (it checks the index width, which `new` checked too).
    tree: OnceLock<Option<ImmutableKdTree<f32, 3>>>,
    /// Cells as wide as the first bounded search asked for.
    grid: OnceLock<CellGrid>,
    positions: Vec<[f32; 3]>,
    normals: Option<Vec<[f32; 3]>>,
    centroid: Vector3<f64>,
}

impl PreparedTarget {
    /// Prepares `target`; with `with_normals` also its unit normals: the cloud's own when it has
    /// them, else estimated from `neighbourhood` (oriented toward the sensor positions when the
    /// cloud has them; ICP and GICP do not need an orientation). Points without a finite
    /// position (or normal, when asked for) are left out.
    pub fn new(target: &PointCloud, with_normals: bool, neighbourhood: Neighbourhood) -> Result<Self> {
        if u32::try_from(target.len()).is_err() {
            return Err(Error::BadParameter { what: "target points", value: target.len() as f64, why: "at most 2^32 points".into() });
        }
        let empty = || Error::EmptyCloud { which: "target".into() };
        if target.valid_count() == 0 {
            return Err(empty());
        }
        let normals = if !with_normals {
            None
        } else if let Some(n) = target.normals.as_ref().filter(|n| n.len() == target.len()) {
            Some(n.clone())
        } else {
            let options = NormalOptions { neighbourhood, orientation: Orientation::SensorOr([0.0; 3]) };
            Some(estimate_normals(target, &options)?.normals)
        };
        let finite = |v: &[f32; 3]| v.iter().all(|c| c.is_finite());
        let keep: Vec<usize> =
            (0..target.len()).filter(|&i| target.is_valid(i) && normals.as_ref().is_none_or(|n| finite(&n[i]))).collect();
        if keep.is_empty() {
            return Err(empty());
        }
        let positions: Vec<[f32; 3]> = keep.iter().map(|&i| target.positions[i]).collect();
        let normals = normals.map(|n| keep.iter().map(|&i| unit(n[i])).collect());
        let sum = positions.iter().fold(Vector3::zeros(), |s, p| s + Vector3::from(p.map(f64::from)));
        let centroid = sum / positions.len() as f64;
        Ok(Self { tree: OnceLock::new(), grid: OnceLock::new(), positions, normals, centroid })
    }

    /// Number of points held.
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    /// Never true for a prepared target (it refuses empty clouds).
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// True when normals were prepared (needed by point-to-plane ICP and GICP).
    pub fn has_normals(&self) -> bool {
        self.normals.is_some()
    }

    /// Centroid of the held points, target frame, mm.
    pub fn centroid(&self) -> Vector3<f64> {
        self.centroid
    }

    /// The nearest held point to `p` (target frame, mm) as `(index, squared distance mm²)`.
    pub fn nearest(&self, p: &[f32; 3]) -> (usize, f32) {
        let tree = self.tree.get_or_init(|| ImmutableKdTree::new_from_slice(&self.positions).ok());
        if let Some(tree) = tree {
            let hit = tree.query(p).nearest_one::<SquaredEuclidean<f32>>().execute();
            return (hit.item as usize, hit.distance);
        }
        let d2 = |q: &[f32; 3]| (0..3).map(|a| (q[a] - p[a]) * (q[a] - p[a])).sum::<f32>();
        self.positions.iter().map(d2).enumerate().fold((0, f32::INFINITY), |best, (i, d)| if d < best.1 { (i, d) } else { best })
    }

    /// The nearest held point to `p` (target frame, mm) no farther than `max_mm` (finite, > 0)
    /// as `(index, squared distance mm²)`, or `None`. The first call builds a voxel grid with
    /// cells of `max_mm`; later calls with a larger bound fall back to the k-d tree.
    pub fn nearest_within(&self, p: &[f32; 3], max_mm: f32) -> Option<(usize, f32)> {
        self.nearest_within_from(p, max_mm, None)
    }

    /// [`PreparedTarget::nearest_within`] started from a guess `hint` (an index of a held point,
    /// such as the previous iteration's partner): the same answer, found sooner when the hint is
    /// near (the grid then visits only cells that can hold a nearer point).
    pub fn nearest_within_from(&self, p: &[f32; 3], max_mm: f32, hint: Option<usize>) -> Option<(usize, f32)> {
        let max2 = max_mm * max_mm;
        let grid = self.grid.get_or_init(|| CellGrid::new(&self.positions, max_mm));
        if max_mm <= grid.cell() {
            grid.nearest_within_from(p, max2, hint)
        } else {
            Some(self.nearest(p)).filter(|&(_, d2)| d2 <= max2)
        }
    }

    /// Position of held point `i`, mm.
    pub fn position(&self, i: usize) -> [f32; 3] {
        self.positions[i]
    }

    /// Unit normal of held point `i`, when normals were prepared.
    pub fn normal(&self, i: usize) -> Option<[f32; 3]> {
        self.normals.as_ref().map(|n| n[i])
    }
}

/// `v` scaled to unit length (normals read from files may not be).
fn unit(v: [f32; 3]) -> [f32; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n > 0.0 {
        [v[0] / n, v[1] / n, v[2] / n]
    } else {
        [f32::NAN; 3]
    }
}
