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
//! Speed: one key per point computed in parallel, one parallel sort of `(key, scan, index)`
//! (packed in one `u64` when the three fit in 63 bits, as on the demo's clouds), one parallel
//! pass over the runs of equal keys; no per-point or per-voxel allocation.

use rayon::prelude::*;
use swath_cloud::{PointCloud, Scalar};

use crate::error::{positive, Error, Result};

/// One finite point's place in the sort: voxel key, scan id, cloud index.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
struct Entry {
    key: u64,
    scan: u16,
    index: u32,
}

/// The aggregates of one voxel.
#[derive(Clone, Copy)]
struct Voxel {
    position: [f32; 3],
    sensor: [f32; 3],
    normal: [f32; 3],
    intensity: u16,
    width: u16,
    scan: u16,
    nearest: u32,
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
    let bounds = cloud.bounds().ok_or(Error::EmptyCloud { stage: "voxel downsampling", total: cloud.len() })?;
    let min = bounds.min.map(|v| f64::from(v) - size_mm / 2.0);
    let extent_mm = [0, 1, 2].map(|k| f64::from(bounds.max[k]) - f64::from(bounds.min[k]));
    let dims = extent_mm.map(|e| (e / size_mm).floor() + 2.0);
    // 2^63 cells at most (f64 rounding keeps us clear of u64::MAX).
    if dims.iter().product::<f64>() >= 9.2e18 {
        return Err(Error::GridTooLarge { size: size_mm, extent_mm });
    }
    let [nx, ny, nz] = dims.map(|d| d as u64);
    let key_of = |p: &[f32; 3]| {
        let cell = |k: usize, n: u64| (((f64::from(p[k]) - min[k]) / size_mm).floor() as u64).min(n - 1);
        cell(0, nx) + nx * (cell(1, ny) + ny * cell(2, nz))
    };
    let key_bits = bits_for(nx * ny * nz - 1);
    let entries = sorted_entries(cloud, key_bits, &key_of);
    let runs = run_starts(&entries);
    let voxels: Vec<Voxel> = runs.par_windows(2).map(|w| aggregate(cloud, &entries[w[0]..w[1]])).collect();
    Ok(assemble(cloud, &entries, &runs, &voxels))
}

/// Number of bits needed to hold `max`.
fn bits_for(max: u64) -> u32 {
    u64::BITS - max.leading_zeros()
}

/// The finite points as entries sorted by (key, scan, index). When key, scan and index fit in
/// 63 bits they are sorted packed in one `u64` (half the memory traffic of the entries; NaN
/// points get `u64::MAX` and are cut off the end), otherwise as entries.
fn sorted_entries(cloud: &PointCloud, key_bits: u32, key_of: &(dyn Fn(&[f32; 3]) -> u64 + Sync)) -> Vec<Entry> {
    let scans = cloud.scan_id.as_deref();
    let scan_bits = bits_for(scans.map_or(0, |s| s.par_iter().copied().max().map_or(0, u64::from)));
    let index_bits = bits_for(cloud.len().saturating_sub(1) as u64);
    let finite = |p: &[f32; 3]| p.iter().all(|v| v.is_finite());
    if key_bits + scan_bits + index_bits <= 63 {
        let (scan_shift, key_shift) = (index_bits, index_bits + scan_bits);
        let mut packed: Vec<u64> =
            cloud
                .positions
                .par_iter()
                .enumerate()
                .map(|(i, p)| {
                    if finite(p) {
                        key_of(p) << key_shift | u64::from(scans.map_or(0, |s| s[i])) << scan_shift | i as u64
                    } else {
                        u64::MAX
                    }
                })
                .collect();
        packed.par_sort_unstable();
        let valid = packed.partition_point(|&e| e != u64::MAX);
        let index_mask = (1u64 << index_bits) - 1;
        let scan_mask = (1u64 << scan_bits) - 1;
        return packed[..valid]
            .par_iter()
            .map(|&e| Entry { key: e >> key_shift, scan: ((e >> scan_shift) & scan_mask) as u16, index: (e & index_mask) as u32 })
            .collect();
    }
    let mut entries: Vec<Entry> = cloud
        .positions
        .par_iter()
        .enumerate()
        .filter(|(_, p)| finite(p))
        .map(|(i, p)| Entry { key: key_of(p), scan: scans.map_or(0, |s| s[i]), index: i as u32 })
        .collect();
    entries.par_sort_unstable();
    entries
}

/// Start of each run of equal keys, followed by `entries.len()`.
fn run_starts(entries: &[Entry]) -> Vec<usize> {
    let mut starts: Vec<usize> = (0..entries.len()).filter(|&i| i == 0 || entries[i].key != entries[i - 1].key).collect();
    starts.push(entries.len());
    starts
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
fn assemble(cloud: &PointCloud, entries: &[Entry], runs: &[usize], voxels: &[Voxel]) -> PointCloud {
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
    let scalars = cloud
        .scalars
        .iter()
        .map(|s| Scalar {
            name: s.name.clone(),
            values: runs
                .par_windows(2)
                .map(|w| {
                    let run = &entries[w[0]..w[1]];
                    (run.iter().map(|e| f64::from(s.values[e.index as usize])).sum::<f64>() / run.len() as f64) as f32
                })
                .collect(),
        })
        .collect();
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
