//! Voxel downsampling: one point per occupied voxel.
//!
//! The grid is anchored **half a voxel below the cloud's minimum corner**, exactly as Open3D
//! 0.20's `voxel_down_sample` does (`voxel_min_bound = min_bound − size / 2`): voxel
//! `(i, j, k)` covers `origin + [i, j, k]·size … origin + [i+1, j+1, k+1]·size` with
//! `origin = min − size/2`, so the same cloud gives the same voxels (and count) as Open3D.
//! The origin matters: the twin's demo faces lie on multiples of 0.5 mm, and the cloud's
//! minimum lies on such a face; a grid with a boundary on a face (anchored at the frame origin,
//! or at the minimum itself) cuts its noisy points into two layers of voxels — 208 k instead of
//! Open3D's 161 k points on the demo's `cloud.ply` at 0.5 mm.
//!
//! Per voxel: the centroid of the positions; the mean of the sensor positions, intensity,
//! width, every named scalar, and the normals (re-normalised; NaN when they cancel); the most
//! common scan id (ties: the smallest); the `row` / `col` of the point nearest the centroid
//! (ties: the smallest scan id, then the smallest index) — from the cloud's `row` / `col`
//! columns, or from its grid when it is organised without them. NaN points are skipped.
//! The output is unorganised, ordered by voxel (x fastest, then y, then z).
//!
//! Speed: one key per point computed in parallel; per-chunk hash maps number the distinct keys
//! and only those are sorted (`voxel_group`); then two streaming passes over the points sum
//! each voxel's attributes and find its nearest point (`voxel_stream`). When there is nearly a
//! voxel per point, a stable counting sort groups the points instead and each voxel's points
//! are gathered. No per-point or per-voxel allocation.

use rayon::prelude::*;
use swath_cloud::{PointCloud, Scalar};

use crate::error::{positive, Error, Result};
use crate::voxel_group::{group_by_key, number_keys, Groups, Numbering, NO_KEY};
use crate::voxel_stream::stream_voxels;

/// One finite point of a voxel: scan id and cloud index (ordered by both, in that order).
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
struct Entry {
    scan: u16,
    index: u32,
}

/// The aggregates of one voxel (see the module doc): centroid, mean sensor position (mm),
/// re-normalised mean normal, rounded mean intensity and width, most common scan id, and the
/// cloud index of the point nearest the centroid.
#[derive(Clone, Copy)]
pub(crate) struct Voxel {
    pub position: [f32; 3],
    pub sensor: [f32; 3],
    pub normal: [f32; 3],
    pub intensity: u16,
    pub width: u16,
    pub scan: u16,
    pub nearest: u32,
}

/// Downsamples `cloud` to one point per occupied voxel of edge `size_mm` (see the module doc
/// for the grid origin and what each attribute becomes). Errors: `size_mm` not finite or ≤ 0,
/// no finite point, a grid too fine for 64-bit keys, columns of the wrong length.
pub fn voxel_downsample(cloud: &PointCloud, size_mm: f64) -> Result<PointCloud> {
    positive("voxel size", size_mm)?;
    cloud.validate()?;
    if u32::try_from(cloud.len()).is_err() {
        return Err(Error::InvalidParameter { name: "points", value: cloud.len().to_string(), rule: "at most 2^32 points" });
    }
    let bounds = finite_bounds(cloud).ok_or(Error::EmptyCloud { stage: "voxel downsampling", total: cloud.len() })?;
    let min = bounds.min.map(|v| f64::from(v) - size_mm / 2.0);
    let extent_mm = [0, 1, 2].map(|k| f64::from(bounds.max[k]) - f64::from(bounds.min[k]));
    let dims = extent_mm.map(|e| (e / size_mm).floor() + 2.0);
    // 2^63 cells at most (f64 rounding keeps us clear of u64::MAX).
    if dims.iter().product::<f64>() >= 9.2e18 {
        return Err(Error::GridTooLarge { size: size_mm, extent_mm });
    }
    let [nx, ny, nz] = dims.map(|d| d as u64);
    // Open3D's cell: floor((p − origin) / size), in f64. `p − origin ≥ size/2 > 0`, so the
    // truncating cast is that floor (without a libm call per coordinate on baseline x86-64).
    let key_of = |i: usize| {
        let p = &cloud.positions[i];
        if !p.iter().all(|v| v.is_finite()) {
            return NO_KEY;
        }
        let cell = |k: usize, n: u64| (((f64::from(p[k]) - min[k]) / size_mm) as u64).min(n - 1);
        cell(0, nx) + nx * (cell(1, ny) + ny * cell(2, nz))
    };
    let numbering = number_keys(cloud.len(), key_of);
    let local_keys: usize = numbering.chunks.iter().map(|c| c.ranks.len()).sum();
    let (voxels, scalars) = if local_keys <= cloud.len() / 8 {
        stream_voxels(cloud, &numbering)
    } else {
        // Nearly a voxel per point: per-key sums would outweigh the points; gather instead.
        gathered_voxels(cloud, &numbering)
    };
    Ok(assemble(cloud, &voxels, scalars))
}

/// The bounds of the finite points (in parallel; [`PointCloud::bounds`] is one thread).
fn finite_bounds(cloud: &PointCloud) -> Option<swath_cloud::Bounds> {
    let (min, max) = cloud
        .positions
        .par_iter()
        .filter(|p| p.iter().all(|v| v.is_finite()))
        .fold(
            || ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]),
            |(lo, hi), p| (std::array::from_fn(|k| lo[k].min(p[k])), std::array::from_fn(|k| hi[k].max(p[k]))),
        )
        .reduce(
            || ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]),
            |a, b| (std::array::from_fn(|k| a.0[k].min(b.0[k])), std::array::from_fn(|k| a.1[k].max(b.1[k]))),
        );
    (min[0] <= max[0]).then_some(swath_cloud::Bounds { min, max })
}

/// The voxels and scalar means from each voxel's points gathered in (scan, index) order.
fn gathered_voxels(cloud: &PointCloud, numbering: &Numbering) -> (Vec<Voxel>, Vec<Vec<f32>>) {
    let (entries, runs) = grouped_entries(cloud, numbering);
    let voxels = runs.par_windows(2).map(|w| aggregate(cloud, &entries[w[0]..w[1]])).collect();
    let scalars = cloud
        .scalars
        .iter()
        .map(|s| {
            runs.par_windows(2)
                .map(|w| {
                    let run = &entries[w[0]..w[1]];
                    (run.iter().map(|e| f64::from(s.values[e.index as usize])).sum::<f64>() / run.len() as f64) as f32
                })
                .collect()
        })
        .collect();
    (voxels, scalars)
}

/// The finite points as entries grouped by voxel key ascending, each group sorted by
/// (scan, index), and the start of each group followed by the number of entries.
fn grouped_entries(cloud: &PointCloud, numbering: &Numbering) -> (Vec<Entry>, Vec<usize>) {
    let Groups { order, starts } = group_by_key(numbering);
    let scans = cloud.scan_id.as_deref();
    let mut entries: Vec<Entry> = order.par_iter().map(|&i| Entry { scan: scans.map_or(0, |s| s[i as usize]), index: i }).collect();
    drop(order);
    if scans.is_some() {
        // Within a group the indices ascend; only interleaved scans need a sort.
        let mut runs = Vec::with_capacity(starts.len().saturating_sub(1));
        let mut rest = entries.as_mut_slice();
        for w in starts.windows(2) {
            let (run, tail) = rest.split_at_mut(w[1] - w[0]);
            runs.push(run);
            rest = tail;
        }
        runs.par_iter_mut().filter(|run| !run.is_sorted()).for_each(|run| run.sort_unstable());
    }
    (entries, starts)
}

/// Mean of three-vectors of the points of a run, f64 accumulation.
fn mean3(values: &[[f32; 3]], run: &[Entry]) -> [f32; 3] {
    let mut sum = [0.0_f64; 3];
    for e in run {
        let v = values[e.index as usize];
        for k in 0..3 {
            sum[k] += f64::from(v[k]);
        }
    }
    sum.map(|s| (s / run.len() as f64) as f32)
}

/// Rounded mean of a `u16` column over a run.
fn mean_u16(values: &[u16], run: &[Entry]) -> u16 {
    let sum: u64 = run.iter().map(|e| u64::from(values[e.index as usize])).sum();
    ((sum as f64 / run.len() as f64).round()) as u16
}

/// The most common scan id of a run sorted by scan (ties: the smallest).
fn mode_scan(run: &[Entry]) -> u16 {
    let (mut best, mut best_count) = (run[0].scan, 0);
    let mut start = 0;
    for i in 1..=run.len() {
        if i == run.len() || run[i].scan != run[start].scan {
            if i - start > best_count {
                (best, best_count) = (run[start].scan, i - start);
            }
            start = i;
        }
    }
    best
}

fn aggregate(cloud: &PointCloud, run: &[Entry]) -> Voxel {
    let position = mean3(&cloud.positions, run);
    let nearest = run
        .iter()
        .map(|e| {
            let p = cloud.positions[e.index as usize];
            let d2: f32 = (0..3).map(|k| (p[k] - position[k]).powi(2)).sum();
            (d2, e.index)
        })
        .fold((f32::INFINITY, 0), |best, c| if c.0 < best.0 { c } else { best })
        .1;
    let normal = cloud.normals.as_deref().map_or([0.0; 3], |n| {
        let m = mean3(n, run);
        let len = m.iter().map(|v| v * v).sum::<f32>().sqrt();
        if len > 1e-6 {
            m.map(|v| v / len)
        } else {
            [f32::NAN; 3]
        }
    });
    Voxel {
        position,
        sensor: cloud.sensor_position.as_deref().map_or([0.0; 3], |s| mean3(s, run)),
        normal,
        intensity: cloud.intensity.as_deref().map_or(0, |v| mean_u16(v, run)),
        width: cloud.width.as_deref().map_or(0, |v| mean_u16(v, run)),
        scan: mode_scan(run),
        nearest,
    }
}

/// The output cloud: the columns the input has, one entry per voxel.
fn assemble(cloud: &PointCloud, voxels: &[Voxel], scalars: Vec<Vec<f32>>) -> PointCloud {
    let column = |present: bool, f: &(dyn Fn(&Voxel) -> [f32; 3] + Sync)| present.then(|| voxels.par_iter().map(f).collect::<Vec<_>>());
    let small = |present: bool, f: &(dyn Fn(&Voxel) -> u16 + Sync)| present.then(|| voxels.par_iter().map(f).collect::<Vec<_>>());
    let cols = cloud.grid.map(|g| g.cols as u32);
    let row = match (&cloud.row, cols) {
        (Some(r), _) => Some(voxels.iter().map(|v| r[v.nearest as usize]).collect()),
        (None, Some(c)) => Some(voxels.iter().map(|v| v.nearest / c).collect()),
        _ => None,
    };
    let col = match (&cloud.col, cols) {
        (Some(cl), _) => Some(voxels.iter().map(|v| cl[v.nearest as usize]).collect()),
        (None, Some(c)) => Some(voxels.iter().map(|v| v.nearest % c).collect()),
        _ => None,
    };
    let scalars = cloud.scalars.iter().zip(scalars).map(|(s, values)| Scalar { name: s.name.clone(), values }).collect();
    PointCloud {
        positions: voxels.par_iter().map(|v| v.position).collect(),
        normals: column(cloud.normals.is_some(), &|v| v.normal),
        intensity: small(cloud.intensity.is_some(), &|v| v.intensity),
        width: small(cloud.width.is_some(), &|v| v.width),
        scan_id: small(cloud.scan_id.is_some(), &|v| v.scan),
        row,
        col,
        sensor_position: column(cloud.sensor_position.is_some(), &|v| v.sensor),
        scalars,
        grid: None,
    }
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use swath_cloud::{PointCloud, Scalar};

    use super::*;

    /// 200 k points in 7 chunks over a 20 mm cube (64 000 voxels of 0.5 mm, ~61 000 occupied), every column, scans interleaved at random,
    /// some NaN points: the streaming sums and the gathered runs must agree bit for bit.
    #[test]
    fn streaming_and_gathering_give_the_same_voxels() {
        let n = 200_000;
        let mut rng = ChaCha8Rng::seed_from_u64(8);
        let mut positions: Vec<[f32; 3]> = (0..n).map(|_| std::array::from_fn(|_| rng.random_range(100.0..120.0f32))).collect();
        positions[17] = [f32::NAN, 0.0, 0.0];
        let mut cloud = PointCloud::from_positions(positions);
        cloud.sensor_position = Some((0..n).map(|_| std::array::from_fn(|_| rng.random_range(-300.0..300.0f32))).collect());
        cloud.normals = Some((0..n).map(|_| std::array::from_fn(|_| rng.random_range(-1.0..1.0f32))).collect());
        cloud.intensity = Some((0..n).map(|_| rng.random_range(0..4096u16)).collect());
        cloud.width = Some((0..n).map(|_| rng.random_range(0..9u16)).collect());
        cloud.scan_id = Some((0..n).map(|_| rng.random_range(0..4u16)).collect());
        cloud.row = Some((0..n as u32).collect());
        cloud.col = Some((0..n as u32).map(|i| i * 3).collect());
        cloud.scalars = vec![Scalar { name: "q".into(), values: (0..n).map(|_| rng.random_range(0.0..1.0f32)).collect() }];
        let keys: Vec<u64> = cloud
            .positions
            .iter()
            .map(|p| if p[0].is_finite() { p.iter().fold(0u64, |k, &v| k * 64 + ((v - 100.0) / 0.5) as u64) } else { NO_KEY })
            .collect();
        let numbering = number_keys(keys.len(), |i| keys[i]);
        assert!(
            numbering.chunks.len() > 4 && numbering.distinct > 60_000,
            "{} chunks, {} voxels",
            numbering.chunks.len(),
            numbering.distinct
        );
        let (a, sa) = stream_voxels(&cloud, &numbering);
        let (b, sb) = gathered_voxels(&cloud, &numbering);
        let (a, b) = (assemble(&cloud, &a, sa), assemble(&cloud, &b, sb));
        let bits = |c: &PointCloud| {
            let f = |v: &[[f32; 3]]| v.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
            (f(&c.positions), f(c.normals.as_deref().unwrap_or(&[])), f(c.sensor_position.as_deref().unwrap_or(&[])))
        };
        assert_eq!(bits(&a), bits(&b));
        assert_eq!((&a.intensity, &a.width, &a.scan_id, &a.row, &a.col), (&b.intensity, &b.width, &b.scan_id, &b.row, &b.col));
        assert_eq!(a.scalars, b.scalars);
    }
}
