//! Scene items: one per file given to `swath view` — what `/api/scene` lists (name, kind,
//! count, bounds) and the data the page fetches for it (an octree, a mesh blob, an overlay).

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::lod::{self, Lod};
use crate::{mesh_blob, overlays};

/// What an item is, as `/api/scene` names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// Points (PLY/PCD/XYZ/model file without triangles).
    Cloud,
    /// Triangles (STL, OBJ, PLY or model file with faces).
    Mesh,
    /// Weld seams, `swath seams --json`: polylines.
    Seams,
    /// Obstacle boxes, `swath obstacles --json`: wireframes.
    Boxes,
    /// A plan's targets, PLAN.json: arrows.
    Path,
}

/// Axis-aligned bounds, mm, in the item's own frame (the input cloud's for seams and boxes,
/// the robot base for a plan).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Bounds {
    /// Smallest x, y, z.
    pub min: [f64; 3],
    /// Largest x, y, z.
    pub max: [f64; 3],
}

impl Bounds {
    /// The bounds of `points`, or `None` when there are no finite ones.
    pub fn of<I: IntoIterator<Item = [f64; 3]>>(points: I) -> Option<Bounds> {
        let mut b = Bounds { min: [f64::INFINITY; 3], max: [f64::NEG_INFINITY; 3] };
        let mut any = false;
        for p in points.into_iter().filter(|p| p.iter().all(|v| v.is_finite())) {
            any = true;
            for (k, v) in p.into_iter().enumerate() {
                b.min[k] = b.min[k].min(v);
                b.max[k] = b.max[k].max(v);
            }
        }
        any.then_some(b)
    }

    /// Cloud bounds (f32) as viewer bounds.
    pub fn from_cloud(b: swath_cloud::Bounds) -> Bounds {
        Bounds { min: b.min.map(f64::from), max: b.max.map(f64::from) }
    }
}

/// One line of `/api/scene`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ItemSummary {
    /// The file's name (without its folder).
    pub name: String,
    /// What it is.
    pub kind: Kind,
    /// Valid points of a cloud, vertices of a mesh, seams, boxes or plan targets.
    pub count: usize,
    /// Bounds of what is drawn, mm.
    pub bounds: Bounds,
    /// Triangles of a mesh.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub triangles: Option<usize>,
    /// Per-point attributes the page can colour by (cloud: `intensity`, `width`, `scan_id`,
    /// `rgb`; mesh: `rgb`).
    pub attributes: Vec<String>,
}

/// The data behind an item.
#[derive(Debug)]
pub enum Payload {
    /// A cloud's octree.
    Cloud(Lod),
    /// A mesh as [`mesh_blob`] encodes it.
    Mesh(Vec<u8>),
    /// Seams, boxes or a path as the JSON [`overlays`] makes.
    Overlay(serde_json::Value),
}

/// A loaded item: its summary and its data.
#[derive(Debug)]
pub struct Item {
    /// What `/api/scene` says of it.
    pub summary: ItemSummary,
    /// What the page fetches.
    pub payload: Payload,
}

/// How [`load_item`] treats clouds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LoadOptions {
    /// Read and write the level-of-detail cache beside the file (`FILE.swathlod/`).
    pub cache: bool,
}

impl Default for LoadOptions {
    fn default() -> Self {
        Self { cache: true }
    }
}

/// The file name of `path` for the scene list.
fn file_name(path: &Path) -> String {
    path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| path.display().to_string())
}

/// Reads one file as a scene item: `.json` as seams, obstacle boxes or a plan (by its keys),
/// anything else through swath-io as a mesh (when it has triangles) or a cloud (octree, from
/// the cache when it is current). `note` hears what takes time (reading, building the octree).
///
/// # Errors
/// The file cannot be read, its format is unknown, it holds nothing to draw, or a JSON file is
/// none of the three kinds.
pub fn load_item(path: &Path, options: LoadOptions, note: &mut dyn FnMut(&str)) -> Result<Item> {
    let name = file_name(path);
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("json")) {
        let o = overlays::read_overlay(path)?;
        let summary = ItemSummary { name, kind: o.kind, count: o.count, bounds: o.bounds, triangles: None, attributes: vec![] };
        return Ok(Item { summary, payload: Payload::Overlay(o.value) });
    }
    swath_io::Format::from_path(path)?;
    if options.cache {
        if let Some(lod) = lod::cache::load(path)? {
            note(&format!("{name}: level of detail from {}", lod::cache::dir_of(path).display()));
            return Ok(cloud_item(name, lod));
        }
    }
    note(&format!("reading {}", path.display()));
    let loaded = swath_io::read_any_file(path)?;
    if let Some(mesh) = &loaded.mesh {
        return mesh_item(path, name, mesh, &loaded.cloud);
    }
    let started = std::time::Instant::now();
    let built = lod::build::build(&loaded.cloud, lod::cache::stamp(path)?).ok_or_else(|| Error::unusable(path, "no valid points"))?;
    drop(loaded);
    let seconds = started.elapsed().as_secs_f64();
    let lod = if options.cache {
        match lod::cache::save(path, built) {
            Ok(lod) => {
                note(&format!("{name}: level of detail built in {seconds:.2} s, cached in {}", lod::cache::dir_of(path).display()));
                lod
            }
            Err(failed) => {
                let (built, e) = *failed;
                note(&format!("{name}: level of detail built in {seconds:.2} s, kept in memory ({e})"));
                built.into_memory()
            }
        }
    } else {
        built.into_memory()
    };
    Ok(cloud_item(name, lod))
}

fn cloud_item(name: String, lod: Lod) -> Item {
    let meta = &lod.meta;
    let attributes = meta.attributes.iter().map(|a| a.name.clone()).collect();
    let summary = ItemSummary { name, kind: Kind::Cloud, count: meta.count, bounds: meta.bounds, triangles: None, attributes };
    Item { summary, payload: Payload::Cloud(lod) }
}

fn mesh_item(path: &Path, name: String, mesh: &swath_mesh::TriMesh, cloud: &swath_cloud::PointCloud) -> Result<Item> {
    let bounds = Bounds::of(mesh.vertices.iter().map(|p| p.map(f64::from)))
        .ok_or_else(|| Error::unusable(path, "the mesh has no finite vertices"))?;
    let colours = swath_io::vertex_colours(cloud);
    let attributes = if colours.is_some() { vec!["rgb".to_string()] } else { vec![] };
    let blob = mesh_blob::encode(mesh, colours.as_deref()).map_err(|reason| Error::unusable(path, reason))?;
    let summary =
        ItemSummary { name, kind: Kind::Mesh, count: mesh.vertices.len(), bounds, triangles: Some(mesh.triangles.len()), attributes };
    Ok(Item { summary, payload: Payload::Mesh(blob) })
}
