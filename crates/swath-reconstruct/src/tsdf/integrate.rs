//! Integration of one cloud into the [`SparseVolume`] along its sensor rays.
//!
//! Every point `p` with ray origin `s` (its sensor position, or the viewpoint) updates the
//! samples within ± the truncation distance `t` of `p` along the ray `d = (p − s)/|p − s|` and
//! within the ray radius `r` of the ray. The signed distance of a sample `v` is positive toward
//! the sensor: `(v − p)·n` with the point's normal `n` turned toward the sensor when the cloud
//! has normals, else `−(v − p)·d` (along the ray). Its weight is `(1 − ℓ²/r²)` for lateral
//! distance `ℓ`, times a fall-off behind the surface (1 in front, 0 at `−t`).
//!
//! Parallel without locks: the rays are binned by the blocks their update box touches (one
//! parallel sort of `(block, ray)` pairs), then each block applies its rays on its own thread.

use rayon::prelude::*;
use swath_cloud::PointCloud;

use super::options::Resolved;
use super::volume::{local_index, SparseVolume, BLOCK};
use crate::error::{Error, Result};

/// Largest lattice index allowed on any axis (the vertex keys pack 20 bits per axis).
pub(crate) const MAX_LATTICE: i32 = (1 << 19) - 2 * BLOCK;

/// One ray: the point, the unit direction from the sensor, and the axis the signed distance is
/// measured along (toward the sensor).
#[derive(Debug, Clone, Copy)]
struct Ray {
    p: [f32; 3],
    d: [f32; 3],
    axis: [f32; 3],
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The ray of point `i`, or `None` for a non-finite point or one at its sensor.
fn ray(cloud: &PointCloud, i: usize, viewpoint: Option<[f32; 3]>) -> Option<Ray> {
    let p = cloud.positions[i];
    let s = cloud.sensor_position.as_ref().map(|s| s[i]).or(viewpoint)?;
    let v = [p[0] - s[0], p[1] - s[1], p[2] - s[2]];
    let len = dot(v, v).sqrt();
    if !(p.iter().chain(&s).all(|x| x.is_finite()) && len > 1e-6) {
        return None;
    }
    let d = v.map(|x| x / len);
    let toward_sensor = d.map(|x| -x);
    let axis = match cloud.normals.as_ref().map(|n| n[i]) {
        Some(n) if n.iter().all(|x| x.is_finite()) && dot(n, n) > 0.25 => {
            let n = n.map(|x| x / dot(n, n).sqrt());
            if dot(n, toward_sensor) >= 0.0 {
                n
            } else {
                n.map(|x| -x)
            }
        }
        _ => toward_sensor,
    };
    Some(Ray { p, d, axis })
}

/// Lattice box (inclusive) of the samples ray `r` may update.
fn lattice_box(r: &Ray, o: &Resolved) -> ([i32; 3], [i32; 3]) {
    let mut lo = [0; 3];
    let mut hi = [0; 3];
    for k in 0..3 {
        let a = r.p[k] - o.truncation * r.d[k];
        let b = r.p[k] + o.truncation * r.d[k];
        lo[k] = ((a.min(b) - o.radius) / o.voxel).ceil() as i32;
        hi[k] = ((a.max(b) + o.radius) / o.voxel).floor() as i32;
    }
    (lo, hi)
}

/// Integrates `cloud` into `volume`. Returns the number of rays used.
pub(crate) fn integrate(volume: &mut SparseVolume, cloud: &PointCloud, viewpoint: Option<[f32; 3]>, o: &Resolved) -> Result<usize> {
    let rays: Vec<Ray> = (0..cloud.len()).into_par_iter().filter_map(|i| ray(cloud, i, viewpoint)).collect();
    let limit = MAX_LATTICE as f32 * o.voxel;
    if let Some(r) = rays.iter().find(|r| r.p.iter().any(|x| x.abs() > limit - 2.0 * o.truncation)) {
        return Err(Error::BadParameter {
            what: "voxel (mm)",
            value: f64::from(o.voxel),
            why: format!("point {:?} mm is too far from the origin for this voxel size (limit ± {limit:.0} mm)", r.p),
        });
    }
    let mut pairs: Vec<([i32; 3], u32)> = rays
        .par_iter()
        .enumerate()
        .flat_map_iter(|(i, r)| {
            let (lo, hi) = lattice_box(r, o);
            let (blo, bhi) = (lo.map(|x| x.div_euclid(BLOCK)), hi.map(|x| x.div_euclid(BLOCK)));
            (blo[2]..=bhi[2]).flat_map(move |z| (blo[1]..=bhi[1]).flat_map(move |y| (blo[0]..=bhi[0]).map(move |x| ([x, y, z], i as u32))))
        })
        .collect();
    pairs.par_sort_unstable();
    // Which rays each block applies: ranges of `pairs`, by block index.
    let mut work: Vec<Option<(usize, usize)>> = vec![None; volume.blocks.len()];
    let mut start = 0;
    for group in pairs.chunk_by(|a, b| a.0 == b.0) {
        let b = volume.block_index(group[0].0);
        if b >= work.len() {
            work.resize(b + 1, None);
        }
        work[b] = Some((start, start + group.len()));
        start += group.len();
    }
    let voxel = o.voxel;
    let keys: Vec<[i32; 3]> = {
        let mut k = vec![[0; 3]; volume.blocks.len()];
        for (key, &i) in &volume.index {
            k[i as usize] = *key;
        }
        k
    };
    volume.blocks.par_iter_mut().enumerate().for_each(|(b, block)| {
        let Some((from, to)) = work.get(b).copied().flatten() else { return };
        let origin = keys[b].map(|x| x * BLOCK);
        for &(_, i) in &pairs[from..to] {
            let r = &rays[i as usize];
            let (lo, hi) = lattice_box(r, o);
            let lo = [0, 1, 2].map(|k| (lo[k] - origin[k]).max(0));
            let hi = [0, 1, 2].map(|k| (hi[k] - origin[k]).min(BLOCK - 1));
            for z in lo[2]..=hi[2] {
                for y in lo[1]..=hi[1] {
                    for x in lo[0]..=hi[0] {
                        let v = [origin[0] + x, origin[1] + y, origin[2] + z].map(|j| j as f32 * voxel);
                        let w = [v[0] - r.p[0], v[1] - r.p[1], v[2] - r.p[2]];
                        let along = dot(w, r.d);
                        if along.abs() > o.truncation {
                            continue;
                        }
                        let lateral2 = (dot(w, w) - along * along).max(0.0);
                        if lateral2 >= o.radius * o.radius {
                            continue;
                        }
                        let sdf = dot(w, r.axis).clamp(-o.truncation, o.truncation);
                        let behind = if sdf >= 0.0 { 1.0 } else { 1.0 + sdf / o.truncation };
                        let weight = (1.0 - lateral2 / (o.radius * o.radius)) * behind;
                        if weight > 0.0 {
                            let l = local_index([x, y, z]);
                            block.weighted_sdf[l] += weight * sdf;
                            block.weight[l] += weight;
                        }
                    }
                }
            }
        }
    });
    Ok(rays.len())
}
