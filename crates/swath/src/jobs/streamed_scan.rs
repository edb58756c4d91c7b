//! The steel-node job streamed to disk: each sweep is simulated, acquired, scored, written to
//! `sweep_i.ply` and dropped before the next one starts, so memory holds one sweep (plus the
//! distances for the overall accuracy); `cloud.ply` is then joined from the sweep files
//! ([`crate::jobs::ply_concat`]) without loading them.

use std::path::{Path, PathBuf};
use std::time::Instant;

use swath_io::WriteOptions;
use swath_twin::distance::{stats, DistanceStats};

use crate::error::Result;
use crate::jobs::ply_concat::concatenate_ply;
use crate::jobs::steel_node_scan::{run_sweep, PreparedScene, Reference, ScanJob, StageSeconds, SweepResult};

/// What one sweep left behind once its cloud is on disk.
#[derive(Debug, Clone)]
pub struct SweepSummary {
    /// Index of the sweep (its scan id).
    pub index: usize,
    /// Profiles taken.
    pub profiles: usize,
    /// Profiles that could not be posed.
    pub unposed_profiles: usize,
    /// Poses the robot streamed.
    pub pose_samples: usize,
    /// Points of the organised cloud (rows × samples).
    pub points: usize,
    /// Valid points (those written to the sweep's file).
    pub valid_points: usize,
    /// Distances of the valid points to the true surface, mm.
    pub accuracy: DistanceStats,
    /// The same with the reference acquisition, if any.
    pub reference_accuracy: Option<DistanceStats>,
    /// Time per stage.
    pub seconds: StageSeconds,
    /// Seconds spent writing the sweep's file.
    pub write_seconds: f64,
    /// The sweep's file.
    pub file: PathBuf,
}

/// The whole streamed scan.
#[derive(Debug, Clone)]
pub struct StreamedScan {
    /// Every sweep, in order.
    pub sweeps: Vec<SweepSummary>,
    /// Accuracy of all valid points of all sweeps, mm.
    pub accuracy: DistanceStats,
    /// The same with the reference acquisition (every `step`-th profile), if any.
    pub reference_accuracy: Option<DistanceStats>,
}

/// Runs every sweep of `job` (with an optional `reference` acquisition to compare), writing
/// sweep `i` to `out_dir/sweep_i.ply` (valid points, binary little-endian, sensor positions
/// included) as soon as it is done; `on_sweep` sees each result before it is dropped.
pub fn scan_to_files(
    job: &ScanJob,
    prepared: &PreparedScene,
    reference: Option<&Reference>,
    out_dir: &Path,
    on_sweep: &mut dyn FnMut(&SweepResult),
) -> Result<StreamedScan> {
    let mut sweeps = Vec::with_capacity(job.paths.len());
    let mut all = Vec::new();
    let mut all_reference = Vec::new();
    for index in 0..job.paths.len() {
        let mut result = run_sweep(job, prepared, index, reference)?;
        let t = Instant::now();
        let file = out_dir.join(format!("sweep_{index}.ply"));
        swath_io::write_cloud_file(&file, &result.cloud.compacted(), &WriteOptions::default())?;
        let write_seconds = t.elapsed().as_secs_f64();
        on_sweep(&result);
        all.extend(result.distances_mm.iter().copied().filter(|d| !d.is_nan()));
        let reference_accuracy = result.reference_accuracy.take().map(|(summary, distances)| {
            all_reference.extend(distances);
            summary
        });
        sweeps.push(summarise(&result, reference_accuracy, write_seconds, file));
    }
    let reference_accuracy = reference.map(|_| stats(&all_reference));
    Ok(StreamedScan { sweeps, accuracy: stats(&all), reference_accuracy })
}

fn summarise(r: &SweepResult, reference_accuracy: Option<DistanceStats>, write_seconds: f64, file: PathBuf) -> SweepSummary {
    SweepSummary {
        index: r.index,
        profiles: r.report.profiles,
        unposed_profiles: r.report.unposed.len(),
        pose_samples: r.pose_samples,
        points: r.cloud.len(),
        valid_points: r.report.points_valid,
        accuracy: r.accuracy,
        reference_accuracy,
        seconds: r.seconds,
        write_seconds,
        file,
    }
}

impl StreamedScan {
    /// Valid points of all sweeps.
    pub fn valid_points(&self) -> u64 {
        self.sweeps.iter().map(|s| s.valid_points as u64).sum()
    }

    /// Joins the sweep files into one PLY at `path` (see [`concatenate_ply`]); returns its
    /// vertex count.
    pub fn join_into(&self, path: &Path) -> Result<u64> {
        let parts: Vec<&Path> = self.sweeps.iter().map(|s| s.file.as_path()).collect();
        concatenate_ply(&parts, path)
    }
}
