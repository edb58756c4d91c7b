//! Writing a file by path in the format its extension names, keeping everything the format
//! can hold and refusing (before the file is created) when something would be lost.
//!
//! Writers stream through a buffered file; on any error the partial file is removed. The
//! `_with_progress` variants call `progress(done_bytes, total_bytes)` at most a few hundred
//! times per file (PLY) or once at the end (other formats).

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use swath_cloud::PointCloud;
use swath_geom::Iso3;
use swath_mesh::TriMesh;

use crate::colours::set_vertex_colours;
use crate::columns::check_writable;
use crate::error::{Error, Result};
use crate::format::Format;
use crate::loaded::{describe_losses, Loaded, Parts};
use crate::model::Model;
use crate::ply::PlyEncoding;
use crate::read_file::cloud_of_mesh;
use crate::{model, obj, pcd, ply, stl, xyz};

/// How to write a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct WriteOptions {
    /// Text instead of binary where the format has both (PLY, PCD, STL).
    pub ascii: bool,
}

/// Writes everything `loaded` holds (points, attributes, grid, triangles, trajectory,
/// metadata, viewpoint) in the format of `path`'s extension. When the format cannot hold
/// some of it the result is [`Error::WouldLose`] naming what: call
/// [`Loaded::drop_unheld`] first to drop it on purpose.
pub fn write_loaded_file(path: &Path, loaded: &Loaded, options: &WriteOptions) -> Result<()> {
    write_loaded_file_with_progress(path, loaded, options, &mut |_, _| {})
}

/// [`write_loaded_file`] with progress reports in bytes written.
pub fn write_loaded_file_with_progress(
    path: &Path,
    loaded: &Loaded,
    options: &WriteOptions,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<()> {
    write_parts(path, Parts::of_loaded(loaded), options, progress)
}

/// Writes `cloud` in the format of `path`'s extension, every attribute kept (a format that
/// cannot hold some column gives [`Error::WouldLose`] instead of dropping it).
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
    write_parts(path, Parts::of(cloud, &[]), options, progress)
}

/// Writes `mesh` in the format of `path`'s extension (PLY, STL, OBJ or model file; PCD and XYZ
/// would lose the triangles and give [`Error::WouldLose`]).
pub fn write_mesh_file(path: &Path, mesh: &TriMesh, options: &WriteOptions) -> Result<()> {
    write_mesh_file_with_progress(path, mesh, options, &mut |_, _| {})
}

/// [`write_mesh_file`] with progress reports in bytes written.
pub fn write_mesh_file_with_progress(
    path: &Path,
    mesh: &TriMesh,
    options: &WriteOptions,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<()> {
    mesh.validate()?;
    write_parts(path, Parts::of(&cloud_of_mesh(mesh), &mesh.triangles), options, progress)
}

/// Writes `mesh` with one RGB colour per vertex (`colours[i]` for `mesh.vertices[i]`) in the
/// format of `path`'s extension: PLY keeps them as `red green blue` uchar vertex properties
/// (the model file as scalar columns); STL and OBJ cannot hold them and give
/// [`Error::WouldLose`].
pub fn write_coloured_mesh_file(path: &Path, mesh: &TriMesh, colours: &[[u8; 3]], options: &WriteOptions) -> Result<()> {
    mesh.validate()?;
    let mut cloud = cloud_of_mesh(mesh);
    set_vertex_colours(&mut cloud, colours)?;
    write_parts(path, Parts::of(&cloud, &mesh.triangles), options, &mut |_, _| {})
}

/// Checks everything that can be checked, then creates the file and writes `parts`.
fn write_parts(path: &Path, parts: Parts, options: &WriteOptions, progress: &mut dyn FnMut(u64, u64)) -> Result<()> {
    let format = Format::from_path(path)?;
    let name = path.display().to_string();
    check(format, &parts, &name)?;
    let model = (format == Format::Model).then(|| Model {
        metadata: parts.metadata.to_vec(),
        trajectory: parts.trajectory.to_vec(),
        ..Model::new(parts.cloud.clone(), parts.triangles.to_vec())
    });
    let mesh = || TriMesh {
        vertices: parts.cloud.positions.clone(),
        triangles: parts.triangles.to_vec(),
        vertex_normals: parts.cloud.normals.clone(),
    };
    let (cloud, triangles) = (parts.cloud, parts.triangles);
    write_then_flush(path, |out| {
        match (format, &model) {
            (Format::Ply, _) => {
                let faces = (!triangles.is_empty()).then_some(triangles);
                return ply::write_ply(out, &name, cloud, faces, ply_encoding(options), progress);
            }
            (Format::Pcd, _) => pcd::write_pcd(out, &name, cloud, parts.viewpoint.unwrap_or(&Iso3::identity()), options.ascii)?,
            (Format::Xyz, _) => xyz::write_xyz(out, &name, cloud, delimiter_for(path))?,
            (Format::Stl, _) => stl::write_stl(out, &name, &TriMesh { vertex_normals: None, ..mesh() }, options.ascii)?,
            (Format::Obj, _) => obj::write_obj_mesh(out, &name, &mesh())?,
            (_, Some(m)) => model::write_model(out, &name, m)?,
            (_, None) => {}
        }
        progress(1, 1);
        Ok(())
    })
}

/// Refuses what `format` cannot write: a consistent cloud, valid triangles, scalar names the
/// text headers can carry, STL only with triangles, and nothing the format would lose.
fn check(format: Format, parts: &Parts, name: &str) -> Result<()> {
    let cloud = parts.cloud;
    match format {
        Format::Ply | Format::Pcd | Format::Xyz => check_writable(cloud, name)?,
        _ => cloud.validate()?,
    }
    if let Some((t, &v)) =
        parts.triangles.iter().enumerate().find_map(|(t, tri)| tri.iter().find(|&&v| v as usize >= cloud.len()).map(|v| (t, v)))
    {
        return Err(Error::Mesh(swath_mesh::BadTriangle { triangle: t, vertex: v, vertices: cloud.len() }));
    }
    if format == Format::Stl && parts.triangles.is_empty() {
        return Err(Error::Unsupported {
            what: "writing points without triangles as STL (STL holds triangles only; write PLY, PCD or XYZ)".into(),
            source_name: name.into(),
        });
    }
    let lost = parts.losses(format);
    if lost.is_empty() {
        Ok(())
    } else {
        Err(Error::WouldLose { path: name.into(), format: format.name(), lost: describe_losses(&lost) })
    }
}

/// Creates `path`, runs `write` into a buffered writer and flushes; on any error the partial
/// file is removed.
fn write_then_flush(path: &Path, write: impl FnOnce(&mut BufWriter<File>) -> Result<()>) -> Result<()> {
    let file = File::create(path).map_err(|e| Error::io("create", path, e))?;
    let mut out = BufWriter::with_capacity(1 << 20, file);
    let result = write(&mut out).and_then(|()| out.flush().map_err(|e| Error::io("write", path, e)));
    if result.is_err() {
        drop(out);
        let _ = std::fs::remove_file(path);
    }
    result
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
