//! Export files written chunk by chunk, byte for byte what swath-io writes for the whole cloud.
//!
//! Each chunk (a run of rows of the organised cloud) is encoded by swath-io's own writer; the
//! first chunk's header is kept with its counts rewritten for the whole cloud (PLY `element
//! vertex` and `obj_info organised`, PCD `WIDTH`/`HEIGHT`/`POINTS` and `# organised`, text
//! `# organised`), and every chunk's body is appended. Records are independent in all three
//! formats, so the file equals the one written from the whole cloud at once. Binary STL:
//! swath-io's 80-byte header, the triangle count patched at the end, triangles appended.

use std::fs::File;
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use swath_cloud::PointCloud;
use swath_geom::Iso3;
use swath_io::ply::{ply_bytes, PlyEncoding};
use swath_mesh::TriMesh;

use crate::error::{CaptureError, Result};
use crate::export::ExportFormat;

/// One export file being written.
pub(crate) struct ChunkFile {
    format: ExportFormat,
    path: PathBuf,
    out: BufWriter<File>,
    header_written: bool,
    triangles: u64,
}

fn io_error(path: &Path) -> impl Fn(std::io::Error) -> CaptureError + '_ {
    move |source| CaptureError::Write(swath_io::Error::Io { action: "write", path: path.display().to_string(), source })
}

/// The header title of swath-io's binary STL.
const STL_TITLE: &[u8] = b"binary STL written by swath (mm)";

impl ChunkFile {
    pub(crate) fn create(dir: &Path, format: ExportFormat) -> Result<Self> {
        let path = dir.join(format.file_name());
        let file = File::create(&path).map_err(|source| CaptureError::ExportDir { dir: dir.to_path_buf(), source })?;
        Ok(Self { format, path, out: BufWriter::with_capacity(1 << 20, file), header_written: false, triangles: 0 })
    }

    pub(crate) fn path(&self) -> &Path {
        &self.path
    }

    /// Appends the rows of `chunk` (organised, `cols` columns); `rows` = rows of the whole cloud.
    pub(crate) fn write_rows(&mut self, chunk: &PointCloud, rows: usize, cols: usize) -> Result<()> {
        let bytes = match self.format {
            ExportFormat::Ply => ply_bytes(chunk, None, PlyEncoding::BinaryLittleEndian)?,
            ExportFormat::Pcd => swath_io::pcd::pcd_bytes(chunk, &Iso3::identity(), false)?,
            ExportFormat::Txt => swath_io::xyz::xyz_bytes(chunk, b' ')?,
            ExportFormat::Stl => return Ok(()),
        };
        let split = header_end(self.format, &bytes).ok_or_else(|| {
            CaptureError::Write(swath_io::Error::Io {
                action: "write",
                path: self.path.display().to_string(),
                source: std::io::Error::other("swath-io wrote a header this exporter does not recognise"),
            })
        })?;
        let io = io_error(&self.path);
        if !self.header_written {
            let header = String::from_utf8_lossy(&bytes[..split]);
            self.out.write_all(rewrite_header(self.format, &header, rows, cols).as_bytes()).map_err(&io)?;
            self.header_written = true;
        }
        self.out.write_all(&bytes[split..]).map_err(io)
    }

    /// Appends a mesh's triangles (binary STL).
    pub(crate) fn write_mesh(&mut self, mesh: &TriMesh) -> Result<()> {
        self.start_stl()?;
        let bytes = swath_io::stl::stl_bytes(mesh, false)?;
        self.triangles += mesh.triangle_count() as u64;
        self.out.write_all(&bytes[84..]).map_err(io_error(&self.path))
    }

    fn start_stl(&mut self) -> Result<()> {
        if !self.header_written {
            let mut header = [b' '; 84];
            header[..STL_TITLE.len()].copy_from_slice(STL_TITLE);
            header[80..].fill(0);
            self.out.write_all(&header).map_err(io_error(&self.path))?;
            self.header_written = true;
        }
        Ok(())
    }

    /// Flushes (and for STL patches the triangle count); returns the triangles written.
    pub(crate) fn finish(mut self) -> Result<u64> {
        if self.format == ExportFormat::Stl {
            self.start_stl()?;
            let count = u32::try_from(self.triangles).map_err(|_| {
                CaptureError::Write(swath_io::Error::Unsupported {
                    what: format!("{} triangles in binary STL (at most 4294967295)", self.triangles),
                    source_name: self.path.display().to_string(),
                })
            })?;
            let io = io_error(&self.path);
            self.out.flush().map_err(&io)?;
            let file = self.out.get_mut();
            file.seek(SeekFrom::Start(80)).map_err(&io)?;
            file.write_all(&count.to_le_bytes()).map_err(&io)?;
        }
        self.out.flush().map_err(io_error(&self.path))?;
        Ok(self.triangles)
    }
}

/// Where the header of one of swath-io's outputs ends.
fn header_end(format: ExportFormat, bytes: &[u8]) -> Option<usize> {
    let find = |needle: &[u8]| bytes.windows(needle.len()).position(|w| w == needle).map(|i| i + needle.len());
    match format {
        ExportFormat::Ply => find(b"end_header\n"),
        ExportFormat::Pcd => {
            let at = find(b"\nDATA ")?;
            bytes[at..].iter().position(|&b| b == b'\n').map(|i| at + i + 1)
        }
        ExportFormat::Txt => {
            let first = bytes.iter().position(|&b| b == b'\n')?;
            bytes[first + 1..].iter().position(|&b| b == b'\n').map(|i| first + 1 + i + 1)
        }
        ExportFormat::Stl => Some(84),
    }
}

/// The header with its counts for `rows × cols` points.
fn rewrite_header(format: ExportFormat, header: &str, rows: usize, cols: usize) -> String {
    let points = rows * cols;
    let (height, width) = if rows > 1 { (rows, cols) } else { (1, points) };
    header
        .split_inclusive('\n')
        .map(|line| {
            let key = |prefix: &str| line.starts_with(prefix);
            match format {
                ExportFormat::Ply if key("obj_info organised ") => format!("obj_info organised {rows} {cols}\n"),
                ExportFormat::Ply if key("element vertex ") => format!("element vertex {points}\n"),
                ExportFormat::Pcd | ExportFormat::Txt if key("# organised ") => format!("# organised {rows} {cols}\n"),
                ExportFormat::Pcd if key("WIDTH ") => format!("WIDTH {width}\n"),
                ExportFormat::Pcd if key("HEIGHT ") => format!("HEIGHT {height}\n"),
                ExportFormat::Pcd if key("POINTS ") => format!("POINTS {points}\n"),
                _ => line.to_string(),
            }
        })
        .collect()
}
