//! Format dispatch by file extension, and the path-based `*_file` helpers around the sans-IO
//! parsers and writers of each format module.
//!
//! Readers take the whole path; binary PLY vertex data is streamed in blocks so a large file
//! needs little more memory than the cloud itself. Writers stream through a buffered file.
//! The `_with_progress` variants call `progress(done_bytes, total_bytes)` at most a few hundred
//! times per file.

use std::fs::File;
use std::io::{BufWriter, Read, Write};
use std::path::Path;

use swath_cloud::PointCloud;
use swath_mesh::TriMesh;

use crate::error::{Error, Result};
use crate::model::Model;
use crate::ply::PlyEncoding;
use crate::progress::Throttle;
use crate::{model, obj, pcd, ply, stl, xyz};

/// The file formats Swath reads and writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Stanford PLY (`.ply`).
    Ply,
    /// PCL point cloud data (`.pcd`).
    Pcd,
    /// Text columns (`.xyz`, `.txt`, `.csv`, `.pts`).
    Xyz,
    /// Stereolithography triangles (`.stl`).
    Stl,
    /// Wavefront OBJ (`.obj`).
    Obj,
    /// The modelling system's XML model file (`.xml`, `.swm`).
    Model,
}

/// Extensions known to [`Format::from_path`].
const KNOWN: &str = ".ply .pcd .xyz .txt .csv .pts .stl .obj .xml .swm";

impl Format {
    /// The format named by `path`'s extension (case-insensitive); [`Error::UnknownFormat`]
    /// for any other extension.
    pub fn from_path(path: &Path) -> Result<Format> {
        let extension = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
        Ok(match extension.as_str() {
            "ply" => Format::Ply,
            "pcd" => Format::Pcd,
            "xyz" | "txt" | "csv" | "pts" => Format::Xyz,
            "stl" => Format::Stl,
            "obj" => Format::Obj,
            "xml" | "swm" => Format::Model,
            _ => return Err(Error::UnknownFormat { extension, known: KNOWN, path: path.display().to_string() }),
        })
    }

    /// True when the format can hold triangles.
    pub fn holds_meshes(self) -> bool {
        matches!(self, Format::Ply | Format::Stl | Format::Obj | Format::Model)
    }
}

/// How to write a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct WriteOptions {
    /// Text instead of binary where the format has both (PLY, PCD, STL).
    pub ascii: bool,
}

/// Everything read from a file, for `swath info` and `swath convert`.
#[derive(Debug, Clone, PartialEq)]
pub struct Loaded {
    /// The points (a mesh file gives its vertices), mm.
    pub cloud: PointCloud,
    /// The triangles, when the file holds a mesh.
    pub mesh: Option<TriMesh>,
    /// The format read.
    pub format: Format,
    /// Format details, e.g. `binary_little_endian 1.0`.
    pub detail: String,
}

/// The vertices of `mesh` (with its normals) as a cloud.
pub fn cloud_of_mesh(mesh: &TriMesh) -> PointCloud {
    PointCloud { normals: mesh.vertex_normals.clone(), ..PointCloud::from_positions(mesh.vertices.clone()) }
}

fn read_bytes(path: &Path, progress: &mut dyn FnMut(u64, u64)) -> Result<Vec<u8>> {
    let mut file = File::open(path).map_err(|e| Error::io("open", path, e))?;
    let total = file.metadata().map_err(|e| Error::io("read", path, e))?.len();
    let mut bytes = Vec::with_capacity(total as usize);
    let mut throttle = Throttle::new(total, progress);
    let chunk = (total / 100).max(1 << 20);
    loop {
        let got = Read::by_ref(&mut file).take(chunk).read_to_end(&mut bytes).map_err(|e| Error::io("read", path, e))?;
        throttle.report(bytes.len() as u64);
        if got == 0 {
            return Ok(bytes);
        }
    }
}

/// Reads any supported file: its points, its triangles if any, and a format description.
pub fn read_any_file(path: &Path) -> Result<Loaded> {
    read_any_file_with_progress(path, &mut |_, _| {})
}

/// [`read_any_file`] with progress reports in bytes read.
pub fn read_any_file_with_progress(path: &Path, progress: &mut dyn FnMut(u64, u64)) -> Result<Loaded> {
    let format = Format::from_path(path)?;
    let name = path.display().to_string();
    let mesh_loaded = |mesh: TriMesh, detail: String| Loaded { cloud: cloud_of_mesh(&mesh), mesh: Some(mesh), format, detail };
    Ok(match format {
        Format::Ply => {
            let mut file = File::open(path).map_err(|e| Error::io("open", path, e))?;
            let total = file.metadata().map_err(|e| Error::io("read", path, e))?.len();
            let data = ply::read_ply_stream(&mut file, total, &name, progress)?;
            let detail = data.detail();
            let mesh = data.triangles.map(|triangles| TriMesh {
                vertices: data.cloud.positions.clone(),
                triangles,
                vertex_normals: data.cloud.normals.clone(),
            });
            Loaded { cloud: data.cloud, mesh, format, detail }
        }
        Format::Pcd => {
            let data = pcd::read_pcd(&read_bytes(path, progress)?, &name)?;
            let detail = data.detail();
            Loaded { cloud: data.cloud, mesh: None, format, detail }
        }
        Format::Xyz => {
            let cloud = xyz::read_xyz(&read_bytes(path, progress)?, &name)?;
            Loaded { cloud, mesh: None, format, detail: "text columns".into() }
        }
        Format::Stl => {
            let data = stl::read_stl(&read_bytes(path, progress)?, &name)?;
            let detail = if data.ascii { "ascii" } else { "binary" }.to_string();
            mesh_loaded(data.mesh, detail)
        }
        Format::Obj => mesh_loaded(obj::read_obj(&read_bytes(path, progress)?, &name)?, "wavefront obj".into()),
        Format::Model => {
            let m = model::read_model(&read_bytes(path, progress)?, &name)?;
            let detail = format!("model v{}, {} metadata entries, {} trajectory poses", m.version, m.metadata.len(), m.trajectory.len());
            let cloud = m.to_cloud();
            let mesh = (!m.triangles.is_empty()).then(|| m.to_mesh());
            Loaded { cloud, mesh, format, detail }
        }
    })
}

/// Reads the points of a cloud or mesh file (a mesh gives its vertices).
pub fn read_cloud_file(path: &Path) -> Result<PointCloud> {
    Ok(read_any_file(path)?.cloud)
}

/// Reads a mesh file (PLY with faces, STL, OBJ, model file with indices).
pub fn read_mesh_file(path: &Path) -> Result<TriMesh> {
    let loaded = read_any_file(path)?;
    loaded.mesh.ok_or_else(|| Error::Unsupported {
        what: format!("reading a mesh from a {:?} file without triangles", loaded.format),
        source_name: path.display().to_string(),
    })
}

fn create(path: &Path) -> Result<BufWriter<File>> {
    let file = File::create(path).map_err(|e| Error::io("create", path, e))?;
    Ok(BufWriter::with_capacity(1 << 20, file))
}

/// Writes `cloud` in the format of `path`'s extension, every attribute kept (a format that
/// cannot hold some column gives [`Error::Unsupported`] instead of dropping it).
pub fn write_cloud_file(path: &Path, cloud: &PointCloud, options: &WriteOptions) -> Result<()> {
    write_cloud_file_with_progress(path, cloud, options, &mut |_, _| {})
}

/// [`write_cloud_file`] with progress reports in bytes written.
pub fn write_cloud_file_with_progress(
    path: &Path,
    cloud: &PointCloud,
    options: &WriteOptions,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<()> {
    let format = Format::from_path(path)?;
    let name = path.display().to_string();
    // Check everything that can be checked before creating the file.
    let model = match format {
        Format::Stl => {
            return Err(Error::Unsupported { what: "writing a point cloud as STL (STL holds triangles only)".into(), source_name: name })
        }
        Format::Model => Some(Model::from_cloud(cloud, &name)?),
        Format::Obj => {
            obj::check_cloud(cloud, &name)?;
            None
        }
        _ => {
            crate::columns::check_writable(cloud, &name)?;
            None
        }
    };
    write_then_flush(path, |out| match (format, &model) {
        (Format::Ply, _) => ply::write_ply(out, &name, cloud, None, ply_encoding(options), progress),
        (Format::Pcd, _) => pcd::write_pcd(out, &name, cloud, &swath_geom::Iso3::identity(), options.ascii),
        (Format::Xyz, _) => xyz::write_xyz(out, &name, cloud, delimiter_for(path)),
        (Format::Obj, _) => obj::write_obj_cloud(out, &name, cloud),
        (_, Some(m)) => model::write_model(out, &name, m),
        (_, None) => Ok(()),
    })
}

/// Creates `path`, runs `write` into a buffered writer and flushes; on any error the partial
/// file is removed.
fn write_then_flush(path: &Path, write: impl FnOnce(&mut BufWriter<File>) -> Result<()>) -> Result<()> {
    let mut out = create(path)?;
    let result = write(&mut out).and_then(|()| out.flush().map_err(|e| Error::io("write", path, e)));
    if result.is_err() {
        drop(out);
        let _ = std::fs::remove_file(path);
    }
    result
}

/// Writes `mesh` in the format of `path`'s extension (PLY, STL, OBJ or model file).
pub fn write_mesh_file(path: &Path, mesh: &TriMesh, options: &WriteOptions) -> Result<()> {
    write_mesh_file_with_progress(path, mesh, options, &mut |_, _| {})
}

/// [`write_mesh_file`] with progress reports in bytes written (PLY only; others report at the end).
pub fn write_mesh_file_with_progress(
    path: &Path,
    mesh: &TriMesh,
    options: &WriteOptions,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<()> {
    let format = Format::from_path(path)?;
    let name = path.display().to_string();
    mesh.validate()?;
    let model = match format {
        Format::Pcd | Format::Xyz => {
            return Err(Error::Unsupported {
                what: format!("writing triangles to a {format:?} file (it holds points only)"),
                source_name: name,
            });
        }
        Format::Model => Some(Model::from_mesh(mesh, &name)?),
        _ => None,
    };
    write_then_flush(path, |out| {
        match (format, &model) {
            (Format::Ply, _) => ply::write_ply(out, &name, &cloud_of_mesh(mesh), Some(&mesh.triangles), ply_encoding(options), progress)?,
            (Format::Stl, _) => stl::write_stl(out, &name, mesh, options.ascii)?,
            (Format::Obj, _) => obj::write_obj_mesh(out, &name, mesh)?,
            (_, Some(m)) => model::write_model(out, &name, m)?,
            (_, None) => {}
        }
        progress(1, 1);
        Ok(())
    })
}

fn ply_encoding(options: &WriteOptions) -> PlyEncoding {
    if options.ascii {
        PlyEncoding::Ascii
    } else {
        PlyEncoding::BinaryLittleEndian
    }
}

fn delimiter_for(path: &Path) -> u8 {
    match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("csv") => b',',
        _ => b' ',
    }
}
