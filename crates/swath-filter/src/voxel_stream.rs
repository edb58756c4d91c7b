//! The voxel aggregates in two streaming passes over the points, for
//! [`crate::voxel_downsample`]: no point is visited out of cloud order.
//!
//! Pass 1, per chunk of the numbering (`voxel_group`): sums of positions, sensor positions,
//! normals, intensity, width and named scalars per local key, and point counts per
//! (voxel, scan id) — then the chunks' sums are added per voxel, in chunk order. Pass 2, per
//! chunk again: the point nearest its voxel's centroid (smallest squared distance, then scan id,
//! then index), the chunks' winners compared per voxel. Gathering each voxel's points instead
//! (after a sort or a counting sort) reads every column in random order: on the demo's 18.7 M
//! points that was most of the operation.
//!
//! Sums are f64 of f32 values: exact for coordinates of one cloud (their binary exponents span
//! far fewer than the 29 spare bits of an f64), so the order of addition does not change them.

use rayon::prelude::*;
use swath_cloud::PointCloud;

use crate::key_hash::KeyMap;
use crate::voxel::Voxel;
use crate::voxel_group::{Numbering, NONE};

/// Running sums of one voxel (or of one chunk's share of it).
#[derive(Clone, Copy, Default)]
struct Sums {
    count: u64,
    position: [f64; 3],
    sensor: [f64; 3],
    normal: [f64; 3],
    intensity: u64,
    width: u64,
}

impl Sums {
    fn add(&mut self, other: &Sums) {
        self.count += other.count;
        for k in 0..3 {
            self.position[k] += other.position[k];
            self.sensor[k] += other.sensor[k];
            self.normal[k] += other.normal[k];
        }
        self.intensity += other.intensity;
        self.width += other.width;
    }
}

/// One chunk's pass-1 results, by local key number.
struct ChunkSums {
    sums: Vec<Sums>,
    /// Named scalars' sums, `scalars[s][local]`.
    scalars: Vec<Vec<f64>>,
    /// `(rank << 16 | scan, points)`.
    scans: Vec<(u64, u32)>,
}

/// The point of a voxel nearest its centroid: (squared distance, scan id, index), least wins.
type Nearest = (f32, u16, u32);

/// The voxels, in rank order, and each named scalar's per-voxel mean.
pub(crate) fn stream_voxels(cloud: &PointCloud, numbering: &Numbering) -> (Vec<Voxel>, Vec<Vec<f32>>) {
    let Numbering { chunk_len, local, chunks, distinct } = numbering;
    let chunk_len = *chunk_len;
    let range = |c: usize| c * chunk_len..((c + 1) * chunk_len).min(local.len());
    let parts: Vec<ChunkSums> =
        (0..chunks.len()).into_par_iter().map(|c| chunk_sums(cloud, &local[range(c)], range(c).start, &chunks[c].ranks)).collect();

    let mut totals = vec![Sums::default(); *distinct];
    let mut scalar_totals = vec![vec![0.0f64; *distinct]; cloud.scalars.len()];
    for (part, keys) in parts.iter().zip(chunks) {
        for (l, &rank) in keys.ranks.iter().enumerate() {
            totals[rank as usize].add(&part.sums[l]);
            for (total, sums) in scalar_totals.iter_mut().zip(&part.scalars) {
                total[rank as usize] += sums[l];
            }
        }
    }
    let scans = mode_scans(parts.into_iter().flat_map(|p| p.scans).collect(), *distinct);
    let centroids: Vec<[f32; 3]> = totals.par_iter().map(|t| mean3(&t.position, t.count)).collect();

    let winners: Vec<Vec<Nearest>> = (0..chunks.len())
        .into_par_iter()
        .map(|c| chunk_nearest(cloud, &local[range(c)], range(c).start, &chunks[c].ranks, &centroids))
        .collect();
    let mut nearest = vec![(f32::INFINITY, u16::MAX, u32::MAX); *distinct];
    for (w, keys) in winners.iter().zip(chunks) {
        for (l, &rank) in keys.ranks.iter().enumerate() {
            let best = &mut nearest[rank as usize];
            if less(&w[l], best) {
                *best = w[l];
            }
        }
    }

    let voxels = (0..*distinct)
        .into_par_iter()
        .map(|v| {
            let t = &totals[v];
            let n = t.count as f64;
            let normal = {
                let m = mean3(&t.normal, t.count);
                let len = m.iter().map(|x| x * x).sum::<f32>().sqrt();
                if len > 1e-6 {
                    m.map(|x| x / len)
                } else {
                    [f32::NAN; 3]
                }
            };
            Voxel {
                position: centroids[v],
                sensor: mean3(&t.sensor, t.count),
                normal,
                intensity: (t.intensity as f64 / n).round() as u16,
                width: (t.width as f64 / n).round() as u16,
                scan: scans[v],
                nearest: nearest[v].2,
            }
        })
        .collect();
    let scalars =
        scalar_totals.into_iter().map(|s| s.iter().zip(&totals).map(|(sum, t)| (sum / t.count as f64) as f32).collect()).collect();
    (voxels, scalars)
}

/// Lexicographic "less" of two nearest-point candidates.
fn less(a: &Nearest, b: &Nearest) -> bool {
    a.0 < b.0 || (a.0 == b.0 && (a.1, a.2) < (b.1, b.2))
}

fn mean3(sum: &[f64; 3], count: u64) -> [f32; 3] {
    sum.map(|s| (s / count as f64) as f32)
}

fn add3(sum: &mut [f64; 3], v: &[f32; 3]) {
    sum.iter_mut().zip(v).for_each(|(s, &x)| *s += f64::from(x));
}

/// Pass 1 over one chunk (`ids`: local numbers of points `first..`).
fn chunk_sums(cloud: &PointCloud, ids: &[u32], first: usize, ranks: &[u32]) -> ChunkSums {
    let mut sums = vec![Sums::default(); ranks.len()];
    let mut scalars = vec![vec![0.0f64; ranks.len()]; cloud.scalars.len()];
    let mut scan_slot: KeyMap<u64, u32> = KeyMap::default();
    let mut scans: Vec<(u64, u32)> = Vec::new();
    let mut last = (u64::MAX, 0usize);
    for (j, &l) in ids.iter().enumerate() {
        if l == NONE {
            continue;
        }
        let (i, l) = (first + j, l as usize);
        let s = &mut sums[l];
        s.count += 1;
        add3(&mut s.position, &cloud.positions[i]);
        if let Some(v) = &cloud.sensor_position {
            add3(&mut s.sensor, &v[i]);
        }
        if let Some(v) = &cloud.normals {
            add3(&mut s.normal, &v[i]);
        }
        if let Some(v) = &cloud.intensity {
            s.intensity += u64::from(v[i]);
        }
        if let Some(v) = &cloud.width {
            s.width += u64::from(v[i]);
        }
        for (sum, column) in scalars.iter_mut().zip(&cloud.scalars) {
            sum[l] += f64::from(column.values[i]);
        }
        if let Some(v) = &cloud.scan_id {
            let key = u64::from(ranks[l]) << 16 | u64::from(v[i]);
            if key != last.0 {
                let fresh = scans.len() as u32;
                let slot = *scan_slot.entry(key).or_insert(fresh);
                if slot == fresh {
                    scans.push((key, 0));
                }
                last = (key, slot as usize);
            }
            scans[last.1].1 += 1;
        }
    }
    ChunkSums { sums, scalars, scans }
}

/// The most common scan id of every voxel (ties: the smallest; 0 without scan ids), from the
/// chunks' `(rank << 16 | scan, points)` counts.
fn mode_scans(mut counts: Vec<(u64, u32)>, voxels: usize) -> Vec<u16> {
    counts.par_sort_unstable_by_key(|c| c.0);
    let mut best = vec![(0u16, 0u64); voxels];
    let mut i = 0;
    while i < counts.len() {
        let key = counts[i].0;
        let mut points = 0u64;
        while i < counts.len() && counts[i].0 == key {
            points += u64::from(counts[i].1);
            i += 1;
        }
        let b = &mut best[(key >> 16) as usize];
        if points > b.1 {
            // Ascending scans within a voxel: a later scan wins only with more points.
            *b = ((key & 0xffff) as u16, points);
        }
    }
    best.into_iter().map(|b| b.0).collect()
}

/// Pass 2 over one chunk: each local key's point nearest its voxel's centroid.
fn chunk_nearest(cloud: &PointCloud, ids: &[u32], first: usize, ranks: &[u32], centroids: &[[f32; 3]]) -> Vec<Nearest> {
    let mut best = vec![(f32::INFINITY, u16::MAX, u32::MAX); ranks.len()];
    let scans = cloud.scan_id.as_deref();
    for (j, &l) in ids.iter().enumerate() {
        if l == NONE {
            continue;
        }
        let i = first + j;
        let (p, c) = (cloud.positions[i], centroids[ranks[l as usize] as usize]);
        let d2: f32 = (0..3).map(|k| (p[k] - c[k]).powi(2)).sum();
        let candidate = (d2, scans.map_or(0, |s| s[i]), i as u32);
        if less(&candidate, &best[l as usize]) {
            best[l as usize] = candidate;
        }
    }
    best
}
