//! Scenes: one triangle mesh in the robot base frame (mm) with per-triangle materials and the
//! named parts it is made of, each with its pose and true dimensions (the ground truth that
//! measurements are checked against).
//!
//! Built-in scenes come from [`builtin_scene`] (see [`crate::scenes`] for each one's geometry
//! and placement); any user mesh (STL/PLY read elsewhere) becomes a scene via
//! [`Scene::from_mesh`]; [`SceneBuilder`] assembles new ones part by part.

use crate::error::{Error, Result};
use std::ops::Range;
use swath_geom::Iso3;
use swath_mesh::Raycaster;
use swath_mesh::TriMesh;

/// A surface material as the simulated sensors see it.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// Name, e.g. "steel".
    pub name: String,
    /// Diffuse albedo, 0…1.
    pub reflectance: f32,
}

/// One named part of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// Name, unique within the scene, e.g. "hea200".
    pub name: String,
    /// Pose of the part's own frame (as documented by the scene) in the base frame, mm.
    pub base_from_part: Iso3,
    /// The part's triangles: a range of indices into the scene mesh's `triangles`.
    pub triangles: Range<usize>,
    /// True (design) dimensions, mm unless the name says otherwise, e.g. ("radius_mm", 50.0).
    pub dimensions: Vec<(String, f64)>,
}

/// A scene: the mesh every simulated sensor ray casts, in the robot base frame (mm).
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Scene name, e.g. "steel-node".
    pub name: String,
    /// All parts' triangles, base frame, mm (each part's vertices are its own).
    pub mesh: TriMesh,
    /// Index into `materials` of every triangle of `mesh`.
    pub triangle_material: Vec<u16>,
    /// Materials referred to by `triangle_material`.
    pub materials: Vec<Material>,
    /// The parts, in mesh order; their triangle ranges tile `mesh.triangles`.
    pub parts: Vec<Part>,
    /// The natural scan centre (what a sensor should look at), base frame, mm.
    pub scan_center: [f64; 3],
}

/// Reflectance given to the single material of a scene made by [`Scene::from_mesh`].
pub const DEFAULT_REFLECTANCE: f32 = 0.5;

impl Scene {
    /// A one-part scene from a user mesh given in its own (part) frame: the mesh is mapped into
    /// the base frame by `base_from_part`, gets one material ("default", reflectance 0.5) and a
    /// scan centre at the centre of its bounds. An empty mesh gives a scene whose
    /// [`Scene::raycaster`] errors.
    pub fn from_mesh(name: impl Into<String>, mesh: TriMesh, base_from_part: Iso3) -> Self {
        let name = name.into();
        let mesh = mesh.transformed(&base_from_part);
        let scan_center = mesh.bounds().map(|(lo, hi)| [0, 1, 2].map(|k| 0.5 * (f64::from(lo[k]) + f64::from(hi[k])))).unwrap_or([0.0; 3]);
        let part = Part { name: name.clone(), base_from_part, triangles: 0..mesh.triangles.len(), dimensions: Vec::new() };
        Scene {
            name,
            triangle_material: vec![0; mesh.triangles.len()],
            materials: vec![Material { name: "default".into(), reflectance: DEFAULT_REFLECTANCE }],
            parts: vec![part],
            mesh,
            scan_center,
        }
    }

    /// A BVH ray caster over the scene mesh (base frame, mm); errors on an empty or invalid mesh.
    pub fn raycaster(&self) -> Result<Raycaster> {
        Raycaster::new(&self.mesh).map_err(|e| match e {
            swath_mesh::Error::EmptyMesh { vertices, .. } => swath_mesh::Error::EmptyMesh { name: self.name.clone(), vertices }.into(),
            other => other.into(),
        })
    }

    /// The natural scan centre, base frame, mm.
    pub fn center(&self) -> [f64; 3] {
        self.scan_center
    }

    /// Reflectance (0…1) of every triangle, in mesh order (what a simulated sensor needs);
    /// a triangle whose material index is out of range gets [`DEFAULT_REFLECTANCE`].
    pub fn triangle_reflectance(&self) -> Vec<f32> {
        self.triangle_material.iter().map(|&m| self.materials.get(m as usize).map_or(DEFAULT_REFLECTANCE, |mat| mat.reflectance)).collect()
    }

    /// The part called `name`, if any.
    pub fn part(&self, name: &str) -> Option<&Part> {
        self.parts.iter().find(|p| p.name == name)
    }

    /// The true dimension `key` (e.g. "radius_mm") of part `part`, if both exist.
    pub fn dimension(&self, part: &str, key: &str) -> Option<f64> {
        self.part(part)?.dimensions.iter().find(|(k, _)| k == key).map(|(_, v)| *v)
    }

    /// The triangles of part `name` alone as a mesh (base frame, mm; unused vertices kept).
    pub fn part_mesh(&self, name: &str) -> Option<TriMesh> {
        let part = self.part(name)?;
        let triangles = self.mesh.triangles.get(part.triangles.clone())?.to_vec();
        Some(TriMesh { vertices: self.mesh.vertices.clone(), triangles, vertex_normals: None })
    }
}

/// Assembles a [`Scene`] part by part, each given in its own frame and placed by `base_from_part`.
#[derive(Debug, Clone)]
pub struct SceneBuilder {
    scene: Scene,
}

impl SceneBuilder {
    /// An empty scene called `name`.
    pub fn new(name: impl Into<String>) -> Self {
        let scene = Scene {
            name: name.into(),
            mesh: TriMesh::default(),
            triangle_material: Vec::new(),
            materials: Vec::new(),
            parts: Vec::new(),
            scan_center: [0.0; 3],
        };
        Self { scene }
    }

    /// Adds a material (reflectance 0…1) and returns its index; errors outside [0, 1].
    pub fn material(&mut self, name: &str, reflectance: f32) -> Result<u16> {
        if !(0.0..=1.0).contains(&reflectance) {
            return Err(Error::BadParameter {
                what: format!("reflectance of material '{name}'"),
                value: f64::from(reflectance),
                why: "must lie in [0, 1]".into(),
            });
        }
        self.scene.materials.push(Material { name: name.into(), reflectance });
        Ok((self.scene.materials.len() - 1) as u16)
    }

    /// Appends part `name`: `mesh_in_part` (part frame, mm) mapped by `base_from_part`, all its
    /// triangles made of `material`, with its true `dimensions` (mm unless named otherwise).
    pub fn part(
        &mut self,
        name: &str,
        mesh_in_part: &TriMesh,
        base_from_part: Iso3,
        material: u16,
        dimensions: &[(&str, f64)],
    ) -> Result<&mut Self> {
        if material as usize >= self.scene.materials.len() {
            return Err(Error::BadParameter {
                what: format!("material index of part '{name}'"),
                value: f64::from(material),
                why: format!("the scene has {} materials", self.scene.materials.len()),
            });
        }
        mesh_in_part.validate().map_err(swath_mesh::Error::from)?;
        let start = self.scene.mesh.triangles.len();
        self.scene.mesh.append(&mesh_in_part.transformed(&base_from_part));
        let end = self.scene.mesh.triangles.len();
        self.scene.triangle_material.resize(end, material);
        self.scene.parts.push(Part {
            name: name.into(),
            base_from_part,
            triangles: start..end,
            dimensions: dimensions.iter().map(|(k, v)| ((*k).to_string(), *v)).collect(),
        });
        Ok(self)
    }

    /// The finished scene with its natural scan centre (base frame, mm).
    pub fn finish(mut self, scan_center: [f64; 3]) -> Scene {
        self.scene.scan_center = scan_center;
        self.scene
    }
}

/// Names accepted by [`builtin_scene`].
pub fn builtin_scene_names() -> &'static [&'static str] {
    crate::scenes::NAMES
}

/// The built-in scene called `name` (one of [`builtin_scene_names`]); an unknown name is an
/// error that lists the known ones.
pub fn builtin_scene(name: &str) -> Result<Scene> {
    crate::scenes::build(name)
}
