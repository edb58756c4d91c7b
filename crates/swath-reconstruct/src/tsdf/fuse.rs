//! [`fuse_tsdf`]: several clouds with their sensor rays → one TSDF volume → one mesh.

use std::time::Instant;

use swath_cloud::PointCloud;
use swath_mesh::TriMesh;

use super::extract::extract;
use super::fragments::drop_small_fragments;
use super::integrate::integrate;
use super::options::TsdfOptions;
use super::volume::SparseVolume;
use crate::error::{Error, Result};

/// The fused mesh and what it took.
#[derive(Debug, Clone)]
pub struct TsdfMesh {
    /// Welded, edge-manifold mesh, triangles facing the sensors; same frame as the clouds, mm.
    pub mesh: TriMesh,
    /// Points integrated (finite, with a ray origin), over all clouds.
    pub points: usize,
    /// Blocks of 8³ samples allocated.
    pub blocks: usize,
    /// Samples some ray updated.
    pub observed_samples: usize,
    /// Bytes held by the volume at its largest.
    pub volume_bytes: usize,
    /// Disconnected pieces dropped as too small.
    pub dropped_fragments: usize,
    /// Seconds integrating and extracting.
    pub integrate_seconds: f64,
    /// Seconds extracting the surface and cleaning it.
    pub extract_seconds: f64,
}

/// Fuses `clouds` (each with sensor positions, or all given `options.viewpoint`; same frame, mm)
/// into one mesh. `progress(done, total)` is called after each cloud and after extraction
/// (`total` = clouds + 1).
pub fn fuse_tsdf(clouds: &[&PointCloud], options: &TsdfOptions, progress: &mut dyn FnMut(usize, usize)) -> Result<TsdfMesh> {
    let o = options.resolve()?;
    if clouds.iter().all(|c| c.is_empty()) {
        return Err(Error::EmptyCloud);
    }
    for (i, c) in clouds.iter().enumerate() {
        c.validate()?;
        if c.sensor_position.is_none() && options.viewpoint.is_none() && !c.is_empty() {
            return Err(Error::NoSensorPositions { cloud: i });
        }
    }
    let total = clouds.len() + 1;
    let started = Instant::now();
    let mut volume = SparseVolume::new(o.voxel);
    let mut points = 0;
    for (i, c) in clouds.iter().enumerate() {
        points += integrate(&mut volume, c, options.viewpoint, &o)?;
        progress(i + 1, total);
    }
    if points == 0 {
        return Err(Error::NoValidPoints { points: clouds.iter().map(|c| c.len()).sum() });
    }
    let integrate_seconds = started.elapsed().as_secs_f64();
    let started = Instant::now();
    let raw = extract(&volume, o.min_weight);
    let (mesh, dropped_fragments) = drop_small_fragments(&raw, options.min_fragment_triangles);
    progress(total, total);
    Ok(TsdfMesh {
        mesh,
        points,
        blocks: volume.blocks.len(),
        observed_samples: volume.observed_samples(),
        volume_bytes: volume.bytes(),
        dropped_fragments,
        integrate_seconds,
        extract_seconds: started.elapsed().as_secs_f64(),
    })
}
