//! What a model file holds.

use swath_cloud::PointCloud;
use swath_geom::Iso3;
use swath_mesh::TriMesh;

/// The content of a model file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Model {
    /// `version` attribute of the root (`1`).
    pub version: String,
    /// `Metadata` entries as (key, value), in file order.
    pub metadata: Vec<(String, String)>,
    /// The vertices (positions mm) with every per-vertex attribute and the organised grid.
    pub cloud: PointCloud,
    /// Triangles as vertex-index triples (empty for a point cloud).
    pub triangles: Vec<[u32; 3]>,
    /// Sensor poses `world_from_sensor` by time stamp (ns), translation mm.
    pub trajectory: Vec<(i64, Iso3)>,
}

impl Model {
    /// A model of `cloud` (every attribute and the grid kept) and optional `triangles`.
    pub fn new(cloud: PointCloud, triangles: Vec<[u32; 3]>) -> Model {
        Model { version: "1".into(), cloud, triangles, ..Model::default() }
    }

    /// The vertices and triangles as a mesh (with the vertex normals when present).
    pub fn to_mesh(&self) -> TriMesh {
        TriMesh { vertices: self.cloud.positions.clone(), triangles: self.triangles.clone(), vertex_normals: self.cloud.normals.clone() }
    }

    /// A model of `mesh`: its vertices, normals and triangles.
    pub fn from_mesh(mesh: &TriMesh) -> Model {
        let cloud = PointCloud { normals: mesh.vertex_normals.clone(), ..PointCloud::from_positions(mesh.vertices.clone()) };
        Model::new(cloud, mesh.triangles.clone())
    }
}
