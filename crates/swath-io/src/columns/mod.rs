//! The column codec shared by the PLY, PCD and XYZ modules: numeric field types, the mapping
//! of field names onto [`PointCloud`](swath_cloud::PointCloud) columns (`x y z` → positions,
//! `nx ny nz` / `normal_*` → normals, integer `intensity width scan_id` → u16, integer
//! `row col` → u32, `sensor_x sensor_y sensor_z` → sensor positions, anything else → a named
//! scalar), decoding fixed-size binary records column by column in parallel, and encoding
//! columns as binary records or text lines. No allocation per point.

mod decode;
mod encode;
mod types;

pub(crate) use decode::{CloudBuilder, VertexLayout};
pub(crate) use encode::{check_writable, encode_ascii, encode_binary, out_columns, OutCol};
pub(crate) use types::{canonical, parse_grid_note, ScalarType, TASK_RECORDS};
