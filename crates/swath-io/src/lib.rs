//! # swath-io — file formats
//!
//! Readers and writers for every format Swath speaks, each in its own module. Parsers work on
//! bytes in memory (sans-IO: the caller owns the file); the `*_file` helpers read or write a
//! path. Every malformed input gives an [`Error::Malformed`] naming the source, the line or
//! byte offset, and what was expected — never a panic. Conversions keep everything the target
//! format can hold; what it cannot hold is named ([`Loaded::losses`], [`Error::WouldLose`])
//! and dropped only on request ([`Loaded::drop_unheld`]).
//!
//! | module | what |
//! |---|---|
//! | [`ply`] | PLY: ASCII, binary little-endian and binary big-endian, any vertex properties, faces (header, body, streamed reader, writer) |
//! | [`pcd`] | PCL's PCD, ASCII and binary |
//! | [`xyz`] | XYZ / TXT / CSV columns |
//! | [`stl`] | STL, binary and ASCII |
//! | [`obj`] | Wavefront OBJ (write meshes and clouds with normals, read meshes) |
//! | [`model`] | the 3D-modelling system's XML model file with Base64 buffers (every attribute, grid, trajectory, metadata) |
//! | [`scan_yaml`] | OpenCV FileStorage YAML scan lines (real data) |
//! | [`pose_text`] | whitespace-separated pose text files (real data) |
//! | [`ascan`] | ultrasonic A-scan CSV (real data) |
//! | [`colours`] | per-vertex RGB colours as the `red green blue` scalars (PLY `uchar` properties) |
//! | [`lms400`] | SICK LMS400 scan records of SICK's Scandata Recorder (real data) |
//! | [`lms400_cloud`] | LMS400 records → organised cloud in the scanner's frame; along-belt positions from an encoder or a matched scanner |
//! | [`recording`] | plain-text recordings: profile CSV and pose CSV |
//! | [`format`](mod@format) | which format a path names ([`Format`]) and what each can hold |
//! | `loaded` | what a file holds once read ([`Loaded`]) and what a format would lose of it ([`Loss`]) |
//! | `read_file` | [`read_any_file`] and the other path-based readers |
//! | `write_file` | [`write_loaded_file`], [`write_cloud_file`], [`write_mesh_file`], [`write_coloured_mesh_file`]: path-based writers that refuse to lose data |
//! | `columns` | the column codec PLY, PCD and XYZ share: field types, name → column mapping, parallel record decoding and encoding |
//! | `progress` | the progress throttle behind every `_with_progress` function |
//! | [`error`] | the error type |
//!
//! Modules depend one way: the format modules use `columns`, `progress` and `error` only;
//! `read_file` / `write_file` use the format modules; nothing uses them back.

pub mod ascan;
pub mod colours;
mod columns;
pub mod error;
pub mod format;
pub mod lms400;
pub mod lms400_cloud;
mod loaded;
pub mod model;
pub mod obj;
pub mod pcd;
pub mod ply;
pub mod pose_text;
mod progress;
mod read_file;
pub mod recording;
pub mod scan_yaml;
pub mod stl;
mod write_file;
pub mod xyz;

pub use colours::{set_vertex_colours, vertex_colours};
pub use error::{Error, Location, Result};
pub use format::Format;
pub use loaded::{describe_losses, Loaded, Loss};
pub use model::Model;
pub use read_file::{cloud_of_mesh, read_any_file, read_any_file_with_progress, read_cloud_file, read_mesh_file};
pub use write_file::{
    write_cloud_file, write_cloud_file_with_progress, write_coloured_mesh_file, write_loaded_file, write_loaded_file_with_progress,
    write_mesh_file, write_mesh_file_with_progress, WriteOptions,
};
