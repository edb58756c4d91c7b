//! Ground-truth accuracy: unsigned distances from measured points to a scene's true surface.
//!
//! Points and scene share the robot base frame, mm. The distance maths is swath-mesh's
//! ([`swath_mesh::distance`], re-exported here); this module adds the scene.

use crate::error::Result;
use crate::scene::Scene;
pub use swath_mesh::distance::{distances_to_mesh, distances_to_surface, stats, DistanceStats};

/// [`distances_to_surface`] against a scene's whole mesh (base frame).
pub fn distances_to_scene(scene: &Scene, points: &[[f32; 3]]) -> Result<Vec<f32>> {
    Ok(distances_to_surface(&scene.raycaster()?, points))
}
