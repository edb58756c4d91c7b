//! swath-capture's [`Capture`] as the scanner device's [`Store`].

use std::path::Path;

use swath_capture::{Capture, CaptureError};
use swath_cloud::{PointCloud, Profile};
use swath_geom::Iso3;

use super::store::{ExportFormat, ExportSummary, PoseSample, Store, StoreError, StoreStats};

fn failed(e: CaptureError) -> StoreError {
    match e {
        e @ CaptureError::DiskCapReached { .. } => StoreError::DiskCap(e.to_string()),
        e => StoreError::Failed(e.to_string()),
    }
}

impl From<CaptureError> for StoreError {
    fn from(e: CaptureError) -> Self {
        failed(e)
    }
}

impl Store for Capture {
    fn push_pose(&mut self, pose: &PoseSample) -> Result<(), StoreError> {
        Capture::push_pose(self, *pose).map_err(failed)
    }

    fn push_profile(&mut self, profile: Profile) -> Result<(), StoreError> {
        Capture::push_profile(self, &profile).map_err(failed)
    }

    fn stats(&self) -> StoreStats {
        let s = Capture::stats(self);
        StoreStats {
            profiles: s.profiles as u64,
            points: s.points,
            poses: s.poses as u64,
            interpolation_gaps: s.interpolation_gaps as u64,
            seq_gaps: s.seq_gaps as u64,
            unposed_profiles: s.unposed_profiles as u64,
            bytes_in_memory: s.bytes_in_memory as u64,
            bytes_on_disk: s.bytes_on_disk,
        }
    }

    fn export(&mut self, dir: &Path, formats: &[ExportFormat]) -> Result<ExportSummary, StoreError> {
        let r = Capture::export(self, dir, formats).map_err(failed)?;
        Ok(ExportSummary {
            files: r.files,
            profiles: r.profiles as u64,
            unposed_profiles: r.unposed_profiles as u64,
            seq_gaps: r.seq_gaps as u64,
            points: r.points as u64,
        })
    }

    fn record(&mut self, path: &Path) -> Result<(), StoreError> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| StoreError::Failed(format!("{}: {e}", dir.display())))?;
        }
        Capture::record(self, path).map_err(failed)
    }

    fn clear(&mut self) {
        Capture::clear(self);
    }

    fn single_line(&self, profile: &Profile, base_from_tcp: &Iso3) -> Result<Vec<[f32; 3]>, StoreError> {
        let cloud = Capture::single_line(self, profile, base_from_tcp).map_err(failed)?;
        Ok(cloud.positions.into_iter().filter(|p| p.iter().all(|v| v.is_finite())).collect())
    }

    fn voxelled_cloud(&self, voxel_mm: f64) -> Result<PointCloud, StoreError> {
        // Capture::for_each_posed_chunk is the export's own mapping (one copy of it).
        let mut merged = PointCloud::default();
        Capture::for_each_posed_chunk(self, |_, chunk| {
            if chunk.valid_count() > 0 {
                let voxelled = swath_filter::voxel_downsample(chunk, voxel_mm).map_err(|e| StoreError::Failed(format!("voxel: {e}")))?;
                merged.append(&voxelled);
            }
            Ok::<(), StoreError>(())
        })?;
        Ok(merged)
    }
}
