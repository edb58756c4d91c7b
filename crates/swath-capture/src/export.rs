//! Export: the capture posed in the world frame, written as clouds and the grid mesh.
//!
//! Posing is [`Capture::for_each_posed_chunk`] (`posed.rs`, the one mapping, shared with
//! [`Capture::posed_cloud`]): swath-acquire's robot mode with the settings `swath build`
//! derives from the cell, chunks of about [`CaptureConfig::export_chunk_bytes`](crate::CaptureConfig),
//! so a spilled capture is never loaded whole. The cloud is organised (rows = profiles in
//! arrival order, columns = samples); a profile with no pose bracket within the gap limit
//! stays a row of NaN (swath-acquire's row mask) and is listed in
//! [`ExportReport::unposed_rows`] — kept, flagged, never dropped or invented.
//!
//! The STL is swath-reconstruct's organised-grid mesh ([`swath_reconstruct::mesh_grid`]),
//! meshed chunk by chunk with one row of overlap; the edge limit found on the first chunk
//! (the median-spacing rule) is used for all of them, so a capture of one chunk gives exactly
//! `mesh_grid` of the whole cloud.

use std::path::{Path, PathBuf};
use std::str::FromStr;

use serde::Serialize;
use swath_cloud::{Grid, PointCloud};
use swath_reconstruct::{mesh_grid, GridMeshOptions};

use crate::capture::Capture;
use crate::error::{CaptureError, Result};
use crate::writers::ChunkFile;

/// A file format of [`Capture::export`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ExportFormat {
    /// `cloud.txt`: text columns with a header line.
    Txt,
    /// `cloud.pcd`: PCD v0.7, binary.
    Pcd,
    /// `cloud.ply`: binary little-endian PLY with sensor positions.
    Ply,
    /// `mesh.stl`: binary STL of the organised-grid mesh.
    Stl,
}

impl ExportFormat {
    /// All four, in the order files are written.
    pub const ALL: [ExportFormat; 4] = [ExportFormat::Ply, ExportFormat::Pcd, ExportFormat::Txt, ExportFormat::Stl];

    /// The format's name on the wire and on the command line (`"txt"`, `"pcd"`, `"ply"`, `"stl"`).
    pub fn name(self) -> &'static str {
        match self {
            ExportFormat::Txt => "txt",
            ExportFormat::Pcd => "pcd",
            ExportFormat::Ply => "ply",
            ExportFormat::Stl => "stl",
        }
    }

    /// The format called exactly `name` (lower case, as [`ExportFormat::name`] gives it), if any.
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|f| f.name() == name)
    }

    /// The file the format is written to in the export directory.
    pub fn file_name(self) -> &'static str {
        match self {
            ExportFormat::Txt => "cloud.txt",
            ExportFormat::Pcd => "cloud.pcd",
            ExportFormat::Ply => "cloud.ply",
            ExportFormat::Stl => "mesh.stl",
        }
    }
}

impl FromStr for ExportFormat {
    type Err = CaptureError;

    /// `"txt"`, `"pcd"`, `"ply"` or `"stl"` (case-insensitive).
    fn from_str(s: &str) -> Result<Self> {
        match s.to_ascii_lowercase().as_str() {
            "txt" => Ok(ExportFormat::Txt),
            "pcd" => Ok(ExportFormat::Pcd),
            "ply" => Ok(ExportFormat::Ply),
            "stl" => Ok(ExportFormat::Stl),
            _ => Err(CaptureError::UnknownFormat(s.to_string())),
        }
    }
}

/// What an export wrote.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct ExportReport {
    /// The files written.
    pub files: Vec<PathBuf>,
    /// Profiles exported (= rows of the organised cloud).
    pub profiles: usize,
    /// Profiles without a pose (NaN rows).
    pub unposed_profiles: usize,
    /// Rows of those profiles (0-based, arrival order).
    pub unposed_rows: Vec<usize>,
    /// Runs of missing pose sequence numbers (0 when no pose was lost).
    pub seq_gaps: usize,
    /// Pose sequence numbers missing.
    pub missing_poses: u64,
    /// Jumps in the profiles' sequence numbers.
    pub profile_seq_gaps: usize,
    /// Points with a finite world position.
    pub points: usize,
    /// Samples per profile (columns of the organised cloud).
    pub columns: usize,
    /// Triangles of `mesh.stl`, when written.
    pub triangles: Option<u64>,
}

/// The rows `from..` of an organised cloud of `cols` columns, as produced by `map_rows`.
fn rows_from(cloud: &PointCloud, from: usize, cols: usize) -> PointCloud {
    let rows = cloud.grid.map_or(0, |g| g.rows);
    let at = from * cols;
    let tail = |v: &Option<Vec<u16>>| v.as_ref().map(|v| v[at..].to_vec());
    PointCloud {
        positions: cloud.positions[at..].to_vec(),
        intensity: tail(&cloud.intensity),
        width: tail(&cloud.width),
        scan_id: tail(&cloud.scan_id),
        sensor_position: cloud.sensor_position.as_ref().map(|v| v[at..].to_vec()),
        grid: Some(Grid { rows: rows - from, cols }),
        ..PointCloud::default()
    }
}

impl Capture {
    /// Writes the capture into `dir` (created if missing) in `formats` (repeats ignored): see
    /// the module docs. World frame, mm.
    ///
    /// # Errors
    /// [`CaptureError::Empty`] for a capture without profiles (no file is written);
    /// [`CaptureError::ExportDir`] when `dir` cannot be created or written; I/O and meshing
    /// errors. Files of a failed export are removed.
    pub fn export(&self, dir: &Path, formats: &[ExportFormat]) -> Result<ExportReport> {
        let Some(layout) = self.store.layout().filter(|_| !self.is_empty()) else { return Err(CaptureError::Empty) };
        std::fs::create_dir_all(dir).map_err(|source| CaptureError::ExportDir { dir: dir.to_path_buf(), source })?;
        let mut unique: Vec<ExportFormat> = Vec::new();
        for &f in formats {
            if !unique.contains(&f) {
                unique.push(f);
            }
        }
        let mut files = Vec::new();
        for &f in &unique {
            match ChunkFile::create(dir, f) {
                Ok(file) => files.push(file),
                Err(e) => {
                    files.iter().for_each(|f: &ChunkFile| drop(std::fs::remove_file(f.path())));
                    return Err(e);
                }
            }
        }
        let paths: Vec<PathBuf> = files.iter().map(|f| f.path().to_path_buf()).collect();
        let result = self.write_chunks(files, layout.samples);
        if result.is_err() {
            paths.iter().for_each(|p| drop(std::fs::remove_file(p)));
        }
        let (unposed_rows, points, triangles) = result?;
        let (seq_gaps, missing_poses) = self.poses.seq_gaps();
        Ok(ExportReport {
            files: paths,
            profiles: self.len(),
            unposed_profiles: unposed_rows.len(),
            unposed_rows,
            seq_gaps,
            missing_poses,
            profile_seq_gaps: self.profile_seq_gaps,
            points,
            columns: layout.samples,
            triangles,
        })
    }

    /// Poses (the one mapping, [`Capture::for_each_posed_chunk`]) and writes the profiles chunk
    /// by chunk: `(unposed rows, valid points, triangles)`.
    fn write_chunks(&self, mut files: Vec<ChunkFile>, cols: usize) -> Result<(Vec<usize>, usize, Option<u64>)> {
        let rows = self.len();
        let meshing = files.iter().any(|f| f.path().extension().is_some_and(|e| e == "stl"));
        let mut mesh_options = GridMeshOptions::default();
        let mut last_row: Option<PointCloud> = None;
        let posed = self.for_each_posed_chunk(|_, cloud| {
            for file in files.iter_mut() {
                file.write_rows(cloud, rows, cols)?;
            }
            if meshing {
                let mut mesh_cloud = last_row.take().unwrap_or_default();
                mesh_cloud.append(cloud);
                if mesh_cloud.valid_count() > 0 {
                    let mesh = mesh_grid(&mesh_cloud, &mesh_options)?;
                    if mesh.max_edge_mm > 0.0 {
                        mesh_options.max_edge_mm.get_or_insert(mesh.max_edge_mm);
                    }
                    for file in files.iter_mut() {
                        if file.path().extension().is_some_and(|e| e == "stl") {
                            file.write_mesh(&mesh.mesh)?;
                        }
                    }
                }
                last_row = Some(rows_from(cloud, cloud.grid.map_or(1, |g| g.rows) - 1, cols));
            }
            Ok::<(), CaptureError>(())
        })?;
        let mut triangles = None;
        for file in files {
            let is_stl = file.path().extension().is_some_and(|e| e == "stl");
            let n = file.finish()?;
            if is_stl {
                triangles = Some(n);
            }
        }
        Ok((posed.unposed_rows, posed.points, triangles))
    }
}
