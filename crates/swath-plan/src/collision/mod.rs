//! Collisions of the bodies the robot carries (the tool, the sensor: oriented boxes on the
//! flange) with the part mesh and the cell's static obstacles (boxes or meshes, base frame), at
//! every target and along the move between consecutive targets ([`path`]). The arm's links are
//! not checked.
//!
//! Exact in f64 (mm): each carried box against each nearby triangle by the separating-axis test
//! and, when apart, the exact box–triangle distance ([`obb`]); the nearby triangles come from
//! swath-mesh's own BVH ([`swath_mesh::Raycaster::for_each_in_box`]). Why not parry3d: it is
//! not in the workspace (a large dependency for one query), its queries are f32 (~6e-5 mm at
//! 800 mm from the origin) and our BVH already holds every part mesh exactly; a box against a
//! triangle is short, textbook maths (Ericson, Real-Time Collision Detection) tested against
//! closed-form cases. Two boxes that meet are judged by their own 15-axis test (so a box wholly
//! inside another counts); apart, by the distance to the obstacle's 12 triangles.
//!
//! Frames: carried bodies are placed by `flange_from_body` (a flange body) or `tcp_from_body`
//! (a body on the tool's TCP, e.g. a torch nozzle, moved with each target's tool); obstacles
//! and the part are in the plan's base frame.

pub mod obb;
pub mod path;

use swath_geom::Iso3;
use swath_mesh::{Raycaster, TriMesh};

use crate::error::{Error, Result};
use obb::Obb;

pub use path::{check_collisions, CollisionOptions, CollisionReport};

/// Where a carried body is fixed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Attach {
    /// On the flange: its frame is `flange_from_body`.
    Flange,
    /// On the TCP of each target's tool: its frame is `tcp_from_body`.
    Tcp,
}

/// A box the robot carries (the sensor's housing, the tool).
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// Its name in reports (`sensor`, `torch`).
    pub name: String,
    /// What its frame is fixed to.
    pub attach: Attach,
    /// The box's centre and axes in the attach frame (`flange_from_body` or `tcp_from_body`), mm.
    pub attach_from_body: Iso3,
    /// Half edge lengths along the box's x, y, z, mm.
    pub half_mm: [f64; 3],
}

/// A static obstacle in the plan's base frame: a box or a triangle mesh (the part).
#[derive(Debug, Clone)]
pub struct Obstacle {
    /// Its name in reports (`part`, `fixture`).
    pub name: String,
    pub(crate) shape: Shape,
}

/// What an obstacle is made of.
#[derive(Debug, Clone)]
pub(crate) enum Shape {
    /// A triangle mesh behind the BVH.
    Mesh(Box<Raycaster>),
    /// A box: the box and its 12 triangles (f64, base frame).
    Solid(Obb, Box<[[[f64; 3]; 3]; 12]>),
}

impl Body {
    /// A carried box of edge lengths `size_mm` (mm) at `attach_from_body`.
    ///
    /// # Errors
    /// [`Error::Input`] naming the body when a size is not finite and > 0 or the frame is not
    /// finite.
    pub fn cuboid(name: &str, attach: Attach, attach_from_body: Iso3, size_mm: [f64; 3]) -> Result<Self> {
        check_box(name, &attach_from_body, size_mm)?;
        Ok(Self { name: name.to_string(), attach, attach_from_body, half_mm: size_mm.map(|s| s / 2.0) })
    }
}

impl Obstacle {
    /// A box obstacle of edge lengths `size_mm` at `base_from_box` (mm).
    ///
    /// # Errors
    /// [`Error::Input`] naming it when a size is not finite and > 0 or the pose is not finite.
    pub fn cuboid(name: &str, base_from_box: Iso3, size_mm: [f64; 3]) -> Result<Self> {
        check_box(name, &base_from_box, size_mm)?;
        let solid = Obb::new(base_from_box, size_mm.map(|s| s / 2.0));
        Ok(Self { name: name.to_string(), shape: Shape::Solid(solid, Box::new(box_triangles(&solid))) })
    }

    /// A mesh obstacle (base frame, mm), e.g. the part.
    ///
    /// # Errors
    /// [`Error::Input`] naming it when the mesh is empty or has a non-finite vertex.
    pub fn mesh(name: &str, mesh: &TriMesh) -> Result<Self> {
        let triangles = Raycaster::new(mesh).map_err(|e| bad(name, "mesh", &e.to_string()))?;
        Ok(Self { name: name.to_string(), shape: Shape::Mesh(Box::new(triangles)) })
    }
}

fn check_box(name: &str, frame: &Iso3, size_mm: [f64; 3]) -> Result<()> {
    if let Some(s) = size_mm.iter().find(|s| !(s.is_finite() && **s > 0.0)) {
        return Err(bad(name, "size_mm", &format!("{s} in {size_mm:?}: every edge must be finite and > 0 mm")));
    }
    if !swath_geom::pose_is_finite(frame) {
        return Err(bad(name, "frame", "the pose is not finite"));
    }
    Ok(())
}

fn bad(name: &str, field: &str, message: &str) -> Error {
    Error::Input { input: "collision body", field: format!("{name}.{field}"), message: message.to_string() }
}

/// The 12 triangles of a box (outward normals), base frame, mm.
fn box_triangles(b: &Obb) -> [[[f64; 3]; 3]; 12] {
    let h = b.half_mm;
    let corner = |i: usize| {
        let local = nalgebra::Point3::new(sign(i, 0) * h[0], sign(i, 1) * h[1], sign(i, 2) * h[2]);
        let p = b.frame_from_box.transform_point(&local);
        [p.x, p.y, p.z]
    };
    // Corner i has bit k set at +h along k: z−, z+, y−, y+, x−, x+ faces, two triangles each.
    const FACES: [[usize; 3]; 12] = [
        [0, 2, 3],
        [0, 3, 1],
        [4, 5, 7],
        [4, 7, 6],
        [0, 1, 5],
        [0, 5, 4],
        [2, 6, 7],
        [2, 7, 3],
        [0, 4, 6],
        [0, 6, 2],
        [1, 3, 7],
        [1, 7, 5],
    ];
    FACES.map(|f| f.map(corner))
}

fn sign(i: usize, k: usize) -> f64 {
    if i >> k & 1 == 1 {
        1.0
    } else {
        -1.0
    }
}
