//! A cloud's level of detail: an octree whose nodes each hold a subsample of the points, the
//! way Potree organises them. The root holds at most one point per cell of a 128³ grid over
//! the bounding cube; a point already covered there passes to the child octant, whose grid has
//! half the spacing, and so on, until a node has few enough points to keep them all. The page
//! fetches nodes coarse to fine, largest on screen first, within a point budget.
//!
//! A node's chunk (little-endian): positions `f32` x y z (mm, the file's frame), then each
//! attribute of [`LodMeta::attributes`] in order (`u16` per point, or `u8` r g b for `rgb`),
//! each padded to 4 bytes.

pub mod build;
pub mod cache;

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::scene::Bounds;

/// Format version of the cache; a cache of another version is rebuilt.
pub const VERSION: u32 = 1;

/// What the cache was built from: the source file's size and modification time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stamp {
    /// Bytes.
    pub size: u64,
    /// Modification time, ns since the Unix epoch.
    pub mtime_ns: u128,
}

/// How an attribute's values are stored in a chunk.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Storage {
    /// One `u16` per point.
    U16,
    /// Three `u8` (r, g, b) per point.
    Rgb8,
}

/// One per-point attribute of the chunks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Attribute {
    /// `intensity`, `width`, `scan_id` or `rgb`.
    pub name: String,
    /// How it is stored.
    pub storage: Storage,
    /// Smallest value over the cloud (0 for `rgb`).
    pub min: f64,
    /// Largest value over the cloud (255 for `rgb`).
    pub max: f64,
    /// Unit for the legend.
    pub unit: String,
}

/// One octree node.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Node {
    /// Depth: 0 for the root.
    pub level: u32,
    /// The node's cube, mm.
    pub cube: Bounds,
    /// Points in its chunk.
    pub count: u32,
    /// Where its chunk starts in the chunk store, bytes.
    pub offset: u64,
    /// Its chunk's length, bytes.
    pub bytes: u64,
    /// Indices of its children in [`LodMeta::nodes`].
    pub children: Vec<u32>,
}

/// Everything about an octree but its chunks: what the page reads first.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LodMeta {
    /// [`VERSION`].
    pub version: u32,
    /// The source file it was built from.
    pub stamp: Stamp,
    /// Valid points (the sum of the node counts).
    pub count: usize,
    /// Tight bounds of the valid points, mm.
    pub bounds: Bounds,
    /// Grid cells per cube side in each node.
    pub grid: u32,
    /// Per-point attributes after the positions.
    pub attributes: Vec<Attribute>,
    /// The nodes, root first, parents before children.
    pub nodes: Vec<Node>,
}

/// Where the chunks are.
#[derive(Debug)]
pub enum Store {
    /// One file, chunks at their offsets.
    File(PathBuf),
    /// In memory, chunks at their offsets.
    Memory(Vec<u8>),
}

/// An octree ready to serve.
#[derive(Debug)]
pub struct Lod {
    /// The hierarchy.
    pub meta: LodMeta,
    /// The chunks.
    pub store: Store,
}

impl Lod {
    /// The chunk of node `k`, or `None` when there is no such node.
    ///
    /// # Errors
    /// The chunk file cannot be read.
    pub fn chunk(&self, k: usize) -> Result<Option<Vec<u8>>> {
        let Some(node) = self.meta.nodes.get(k) else { return Ok(None) };
        let (start, len) = (node.offset as usize, node.bytes as usize);
        match &self.store {
            Store::Memory(bytes) => Ok(bytes.get(start..start + len).map(<[u8]>::to_vec)),
            Store::File(path) => {
                use std::io::{Read, Seek, SeekFrom};
                let err = |source| Error::Cache { path: path.clone(), source };
                let mut file = std::fs::File::open(path).map_err(err)?;
                file.seek(SeekFrom::Start(node.offset)).map_err(err)?;
                let mut out = vec![0; len];
                file.read_exact(&mut out).map_err(err)?;
                Ok(Some(out))
            }
        }
    }
}
