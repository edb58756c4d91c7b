//! Neighbourhoods and the k-d tree (kiddo `ImmutableKdTree<f32, 3>`) the filters share.

use std::num::NonZeroUsize;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use rayon::prelude::*;
use swath_cloud::PointCloud;

use crate::error::{positive, Error, Result};

/// Which neighbours of a point its features are computed from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Neighbourhood {
    /// The `k` nearest points (the point itself included), `k ≥ 3`.
    Nearest {
        /// Number of neighbours.
        k: usize,
    },
    /// At most `max_nn` nearest points within `radius_mm` (Open3D's hybrid search), `max_nn ≥ 3`.
    Hybrid {
        /// Search radius, mm, > 0.
        radius_mm: f64,
        /// Largest number of neighbours.
        max_nn: usize,
    },
}

impl Neighbourhood {
    /// Checks `k` / `max_nn ≥ 3` and `radius_mm > 0`.
    pub fn validate(&self) -> Result<()> {
        let (name, k) = match *self {
            Self::Nearest { k } => ("k", k),
            Self::Hybrid { radius_mm, max_nn } => {
                positive("radius", radius_mm)?;
                ("max_nn", max_nn)
            }
        };
        if k < 3 {
            return Err(Error::InvalidParameter { name, value: k.to_string(), rule: "must be at least 3 (a plane needs three points)" });
        }
        Ok(())
    }
}

/// A k-d tree over the finite points of a cloud; queries answer with cloud indices.
pub struct PointTree {
    tree: ImmutableKdTree<f32, 3>,
    /// Cloud index of each tree entry.
    index: Vec<u32>,
}

impl PointTree {
    /// Builds the tree over the finite points of `cloud` (NaN points are skipped).
    /// Errors when there is none, or when the cloud has more than 2³² points.
    pub fn new(cloud: &PointCloud, stage: &'static str) -> Result<Self> {
        if u32::try_from(cloud.len()).is_err() {
            return Err(Error::InvalidParameter { name: "points", value: cloud.len().to_string(), rule: "at most 2^32 points" });
        }
        let index: Vec<u32> = (0..cloud.len()).filter(|&i| cloud.is_valid(i)).map(|i| i as u32).collect();
        if index.is_empty() {
            return Err(Error::EmptyCloud { stage, total: cloud.len() });
        }
        let points: Vec<[f32; 3]> = index.iter().map(|&i| cloud.positions[i as usize]).collect();
        let tree = ImmutableKdTree::new_from_slice(&points).map_err(|e| Error::Tree(format!("{e:?}")))?;
        Ok(Self { tree, index })
    }

    /// Number of finite points in the tree.
    pub fn len(&self) -> usize {
        self.index.len()
    }

    /// True when the tree holds no point (never, for a tree `new` returned).
    pub fn is_empty(&self) -> bool {
        self.index.is_empty()
    }

    /// Cloud indices of the finite points, in tree order.
    pub fn indices(&self) -> &[u32] {
        &self.index
    }

    /// Fills `found` with `(squared distance mm², cloud index)` of the neighbours of `p`: for
    /// [`Neighbourhood::Nearest`] nearest first; for [`Neighbourhood::Hybrid`] in no particular
    /// order (the points within the radius streamed into `found`, cut to the `max_nn` nearest).
    /// Reusing one `found` per worker keeps the hybrid search free of allocation.
    pub fn neighbours(&self, p: &[f32; 3], hood: Neighbourhood, found: &mut Vec<(f32, usize)>) {
        found.clear();
        match hood {
            Neighbourhood::Nearest { k } => {
                let k = NonZeroUsize::new(k.min(self.len())).unwrap_or(NonZeroUsize::MIN);
                let hits = self.tree.query(p).nearest_n::<SquaredEuclidean<f32>>(k).execute();
                found.extend(hits.iter().map(|h| (h.distance, self.index[h.item as usize] as usize)));
            }
            Neighbourhood::Hybrid { radius_mm, max_nn } => {
                let r2 = (radius_mm * radius_mm) as f32;
                self.tree
                    .query(p)
                    .within::<SquaredEuclidean<f32>>(r2)
                    .unsorted()
                    .visit(|h| found.push((h.distance, self.index[h.item as usize] as usize)));
                if found.len() > max_nn {
                    found.select_nth_unstable_by(max_nn - 1, |a, b| a.0.total_cmp(&b.0));
                    found.truncate(max_nn);
                }
            }
        }
    }

    /// The `k` nearest points of `p` into `found` as `(squared distance mm², cloud index)`, in
    /// no particular order (the same points as [`Neighbourhood::Nearest`], up to ties at the
    /// k-th distance): a radius search of `radius_mm` first, cut to the `k` nearest when it
    /// holds at least `k` points — those are then the `k` nearest — else the k-nearest query.
    /// The radius search streams into `found` without allocating; kiddo's k-nearest query
    /// allocates and sorts per call. A radius that usually holds a few more than `k` points is
    /// fastest ([`PointTree::knn_radius_hint`]).
    pub fn nearest_with_radius_hint(&self, p: &[f32; 3], k: usize, radius_mm: f64, found: &mut Vec<(f32, usize)>) {
        let want = k.min(self.len());
        if radius_mm > 0.0 {
            self.neighbours(p, Neighbourhood::Hybrid { radius_mm, max_nn: want.max(1) }, found);
            if found.len() >= want {
                return;
            }
        }
        self.neighbours(p, Neighbourhood::Nearest { k }, found);
    }

    /// A search radius (mm) holding about `k` points or a few more around most points: 1.25 × the
    /// median distance to the k-th nearest point over up to 256 points spread through the tree.
    pub fn knn_radius_hint(&self, positions: &[[f32; 3]], k: usize) -> f64 {
        let step = (self.len() / 256).max(1);
        // In parallel: on the k-nearest normals' serial path (the grid waits for this radius).
        let mut kth: Vec<f32> = (0..self.len().div_ceil(step))
            .into_par_iter()
            .map_init(Vec::new, |found, s| {
                self.neighbours(&positions[self.index[s * step] as usize], Neighbourhood::Nearest { k }, found);
                found.last().map(|h| h.0)
            })
            .flatten()
            .collect();
        if kth.is_empty() {
            return 0.0;
        }
        let mid = kth.len() / 2;
        let (_, median, _) = kth.select_nth_unstable_by(mid, f32::total_cmp);
        1.25 * f64::from(median.max(0.0)).sqrt()
    }
}
