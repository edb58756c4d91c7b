//! The capture posed in the world frame, chunk by chunk: the one mapping that
//! [`Capture::export`] writes and [`Capture::posed_cloud`] keeps in memory.
//!
//! Posing is swath-acquire's robot mode with the settings `swath build` derives from the cell
//! ([`build_config`](crate::build_config)): the pose stream converted to `base_from_flange`
//! ([`swath_acquire::sync::flange_buffer`]), each profile posed at `t + δ`
//! ([`swath_acquire::sync::row_pose`]) and mapped ([`swath_acquire::sync::map_rows`]), sensor
//! positions kept. Chunks hold about [`CaptureConfig::export_chunk_bytes`](crate::CaptureConfig)
//! of raw profiles, so a spilled capture is never loaded whole unless a caller keeps every chunk.

use swath_acquire::sync::{flange_buffer, map_rows, row_pose};
use swath_cloud::PointCloud;

use crate::capture::Capture;
use crate::error::{CaptureError, Result};

/// What posing the whole capture gave.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Posed {
    /// Rows (profiles, 0-based arrival order) without a pose bracket within the gap limit: NaN rows.
    pub unposed_rows: Vec<usize>,
    /// Points with a finite world position.
    pub points: usize,
    /// Samples per profile (columns of every chunk).
    pub columns: usize,
}

impl Capture {
    /// Poses the profiles in arrival order, chunk by chunk, and hands each chunk to `visit` with
    /// the row its first profile has in the whole capture: an organised cloud (rows = profiles,
    /// columns = samples) in the world frame, mm, with sensor positions; unposed profiles are
    /// rows of NaN. A `visit` error stops the walk and is returned (any error type a
    /// [`CaptureError`] converts into).
    ///
    /// # Errors
    /// [`CaptureError::Empty`]; reading the spill file; posing or mapping; `visit`'s error.
    pub fn for_each_posed_chunk<E: From<CaptureError>>(
        &self,
        mut visit: impl FnMut(usize, &PointCloud) -> Result<(), E>,
    ) -> Result<Posed, E> {
        let Some(layout) = self.store.layout().filter(|_| !self.is_empty()) else { return Err(CaptureError::Empty.into()) };
        let config = &self.acquire;
        let buffer = flange_buffer(&self.poses.poses, config, config.pose_buffer.capacity.max(self.poses.poses.len()))
            .map_err(CaptureError::from)?;
        let rows = self.len();
        let chunk_rows = (self.config.export_chunk_bytes / layout.record_bytes().max(1)).max(1);
        let mut posed = Posed { columns: layout.samples, ..Posed::default() };
        for start in (0..rows).step_by(chunk_rows) {
            let end = (start + chunk_rows).min(rows);
            let profiles = self.store.read(start, end).map_err(E::from)?;
            let row_poses = profiles.iter().map(|p| row_pose(&buffer, p.stamp_nanos, config)).collect();
            let (cloud, report) =
                map_rows(&profiles, row_poses, config.with_sensor_position, config.scan_id).map_err(CaptureError::from)?;
            posed.unposed_rows.extend(report.unposed.iter().map(|u| start + u.row));
            posed.points += report.points_valid;
            visit(start, &cloud)?;
        }
        Ok(posed)
    }

    /// The whole capture posed in memory (see [`Capture::for_each_posed_chunk`]): the organised
    /// cloud `cloud.ply` of [`Capture::export`] holds, world frame, mm, with sensor positions.
    /// It takes about 24 bytes a sample (positions and sensor positions, f32) plus the
    /// intensity and width columns, so a caller that only needs a reduced cloud should reduce
    /// each chunk instead.
    ///
    /// # Errors
    /// As [`Capture::for_each_posed_chunk`].
    pub fn posed_cloud(&self) -> Result<(PointCloud, Posed)> {
        let mut whole = PointCloud::default();
        let posed = self.for_each_posed_chunk(|_, chunk| {
            whole.append(chunk);
            Ok::<(), CaptureError>(())
        })?;
        Ok((whole, posed))
    }
}
