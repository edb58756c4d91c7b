//! The browser viewer behind `swath view`: files become scene items ([`scene`]), large clouds a
//! level-of-detail octree of binary chunks cached beside the file ([`lod`]), and a small axum
//! server ([`server`]) hands the three.js page (built from `web/`, embedded in the binary) its
//! scene list, the octree's nodes, meshes and overlays. Lengths are mm in each file's own frame.

pub mod assets;
pub mod error;
pub mod lod;
pub mod mesh_blob;
pub mod overlays;
pub mod scene;
pub mod server;

pub use error::{Error, Result};
pub use scene::{load_item, Bounds, Item, ItemSummary, Kind};
pub use server::{serve, Server};
