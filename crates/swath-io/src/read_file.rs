//! Reading a file by path, whatever its format: [`read_any_file`] and its narrower forms.
//!
//! Binary PLY vertex data is streamed in blocks so a large file needs little more memory than
//! the cloud itself; other formats are read whole, then parsed. The `_with_progress` variants
//! call `progress(done_bytes, total_bytes)` at most a few hundred times per file.

use std::fs::File;
use std::io::Read;
use std::path::Path;

use swath_cloud::PointCloud;
use swath_geom::Iso3;
use swath_mesh::TriMesh;

use crate::error::{Error, Result};
use crate::format::Format;
use crate::loaded::Loaded;
use crate::progress::Throttle;
use crate::{model, obj, pcd, ply, stl, xyz};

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

/// Reads any supported file: its points with every attribute, its triangles if any, a format
/// description, and what else the format carries (the model file's metadata and trajectory,
/// a PCD file's viewpoint), so a conversion can keep it or say that it drops it.
pub fn read_any_file(path: &Path) -> Result<Loaded> {
    read_any_file_with_progress(path, &mut |_, _| {})
}

/// A [`Loaded`] of `cloud` and `triangles` (a mesh only when there are triangles).
fn loaded(cloud: PointCloud, triangles: Vec<[u32; 3]>, format: Format, detail: String) -> Loaded {
    let mesh =
        (!triangles.is_empty()).then(|| TriMesh { vertices: cloud.positions.clone(), triangles, vertex_normals: cloud.normals.clone() });
    Loaded { cloud, mesh, format, detail, metadata: Vec::new(), trajectory: Vec::new(), viewpoint: None }
}

/// [`read_any_file`] with progress reports in bytes read.
pub fn read_any_file_with_progress(path: &Path, progress: &mut dyn FnMut(u64, u64)) -> Result<Loaded> {
    let format = Format::from_path(path)?;
    let name = path.display().to_string();
    let mesh_loaded = |mesh: TriMesh, detail: String| loaded(cloud_of_mesh(&mesh), mesh.triangles, format, detail);
    Ok(match format {
        Format::Ply => {
            let mut file = File::open(path).map_err(|e| Error::io("open", path, e))?;
            let total = file.metadata().map_err(|e| Error::io("read", path, e))?.len();
            let data = ply::read_ply_stream(&mut file, total, &name, progress)?;
            let detail = data.detail();
            loaded(data.cloud, data.triangles.unwrap_or_default(), format, detail)
        }
        Format::Pcd => {
            let data = pcd::read_pcd(&read_bytes(path, progress)?, &name)?;
            let detail = data.detail();
            let viewpoint = (data.viewpoint != Iso3::identity()).then_some(data.viewpoint);
            Loaded { viewpoint, ..loaded(data.cloud, Vec::new(), format, detail) }
        }
        Format::Xyz => loaded(xyz::read_xyz(&read_bytes(path, progress)?, &name)?, Vec::new(), format, "text columns".into()),
        Format::Stl => {
            let data = stl::read_stl(&read_bytes(path, progress)?, &name)?;
            mesh_loaded(data.mesh, if data.ascii { "ascii" } else { "binary" }.to_string())
        }
        Format::Obj => mesh_loaded(obj::read_obj(&read_bytes(path, progress)?, &name)?, "wavefront obj".into()),
        Format::Model => {
            let m = model::read_model(&read_bytes(path, progress)?, &name)?;
            let detail = format!("model v{}, {} metadata entries, {} trajectory poses", m.version, m.metadata.len(), m.trajectory.len());
            Loaded { metadata: m.metadata, trajectory: m.trajectory, ..loaded(m.cloud, m.triangles, format, detail) }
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
        what: format!("reading a mesh from a {} file without triangles", loaded.format.name()),
        source_name: path.display().to_string(),
    })
}
