//! PLY (Stanford polygon format): ASCII, binary little-endian and binary big-endian.
//!
//! Vertex properties map onto [`PointCloud`](swath_cloud::PointCloud) columns (through the shared column codec): `x y z` → positions (mm), `nx ny nz` →
//! normals, `intensity` / `width` / `scan_id` (any integer type) → u16 columns, `row` / `col`
//! (any integer type) → u32 columns, `sensor_x sensor_y sensor_z` → sensor positions (mm);
//! every other property, and a built-in name stored with a float type, becomes a named
//! [`swath_cloud::Scalar`]. A `face` element (`vertex_indices` or `vertex_index` lists,
//! polygons fan-triangulated) gives the triangles of a mesh. An organised grid is written as
//! `obj_info organised <rows> <cols>` and read back from that line (or a comment saying the
//! same). Other elements are skipped, as are face properties other than the index list.
//!
//! Binary bodies are decoded column by column from one byte slice with rayon, and written by
//! filling one buffer per block of records: no allocation per point. Files: `header.rs` (the
//! header), `body.rs` (a body in memory), `stream.rs` (reading a file in blocks on two
//! threads), `write.rs` (the writer).

mod body;
mod header;
mod stream;
mod write;

pub use body::{read_ply, read_ply_with_progress, PlyData};
pub use header::PlyEncoding;
pub use stream::read_ply_stream;
pub use write::{ply_bytes, write_ply};
