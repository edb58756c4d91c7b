//! The 3D-modelling system's XML model file: metadata, vertices, triangle indices, the
//! sensor trajectory and per-vertex reflected intensity / reflection width, plus Swath's own
//! buffers for every other per-vertex attribute and the organised grid (other readers skip
//! unknown elements, so the file stays readable by the modelling system).
//!
//! ```xml
//! <?xml version="1.0" encoding="UTF-8"?>
//! <Model version="1">
//!   <Metadata><Entry key="scanner">…</Entry>…</Metadata>
//!   <Vertices count="N" type="float32" components="3" encoding="base64">…</Vertices>
//!   <Indices count="M" type="uint32" components="3" encoding="base64">…</Indices>
//!   <Trajectory count="K">t_ns x y z qw qx qy qz per line (text)</Trajectory>
//!   <ReflectedIntensity count="N" type="uint16" encoding="base64">…</ReflectedIntensity>
//!   <ReflectionWidth count="N" type="uint16" encoding="base64">…</ReflectionWidth>
//!   <!-- Swath's buffers, one value per vertex -->
//!   <Normals count="N" type="float32" components="3" encoding="base64">…</Normals>
//!   <ScanId count="N" type="uint16" encoding="base64">…</ScanId>
//!   <Row count="N" type="uint32" encoding="base64">…</Row>
//!   <Col count="N" type="uint32" encoding="base64">…</Col>
//!   <SensorPositions count="N" type="float32" components="3" encoding="base64">…</SensorPositions>
//!   <Scalar name="distance_mm" count="N" type="float32" encoding="base64">…</Scalar>
//!   <Organised rows="R" cols="C"/>
//! </Model>
//! ```
//! Every block is optional; buffers are little-endian; positions in mm, trajectory stamps in
//! ns and poses `world_from_sensor` (translation mm, quaternion scalar first). The reader is a
//! small tolerant XML parser of its own: it skips `<?…?>`, comments and `<!DOCTYPE>`, takes
//! attributes in any order and white space inside Base64, decodes the five standard entities
//! and character references, and ignores unknown elements. `Vertices` may also be float64 and
//! `Indices` uint16; `Indices count` may count triangles or single indices.

mod content;
mod read;
mod write;
mod xml;

pub use content::Model;
pub use read::read_model;
pub use write::{model_bytes, write_model};
