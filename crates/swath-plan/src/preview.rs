//! The geometry of a plan's preview picture: a dot (a small octahedron) at every target's
//! TCP position and an arrow along its view direction (TCP z), optionally with the part's
//! mesh, as one triangle mesh with a value per vertex telling the three apart
//! ([`PART`], [`DOT`], [`ARROW`]). Sizes follow the scene's extent (mm).

use swath_geom::{Iso3, Vector3};
use swath_mesh::TriMesh;

use crate::plan::ResolvedTarget;

/// Vertex value of the part's mesh.
pub const PART: f32 = 0.0;
/// Vertex value of a scanner-position dot.
pub const DOT: f32 = 1.0;
/// Vertex value of a view arrow.
pub const ARROW: f32 = 2.0;

/// A preview: the mesh and one value per vertex.
#[derive(Debug, Clone, PartialEq)]
pub struct Preview {
    /// Part, dots and arrows, mm in the base frame.
    pub mesh: TriMesh,
    /// [`PART`], [`DOT`] or [`ARROW`] per vertex.
    pub values: Vec<f32>,
    /// The arrows' length, mm.
    pub arrow_mm: f64,
}

/// The preview of `targets` over `part` (when given). Arrows are `arrow_mm` long, or 15 %
/// of the scene's extent when `None`.
pub fn preview(targets: &[ResolvedTarget], part: Option<&TriMesh>, arrow_mm: Option<f64>) -> Preview {
    let extent = scene_extent_mm(targets, part).max(1.0);
    let arrow_mm = arrow_mm.unwrap_or(0.15 * extent);
    let mut p =
        Preview { mesh: TriMesh { vertices: Vec::new(), triangles: Vec::new(), vertex_normals: None }, values: Vec::new(), arrow_mm };
    if let Some(part) = part {
        p.mesh.vertices.extend_from_slice(&part.vertices);
        p.mesh.triangles.extend_from_slice(&part.triangles);
        p.values.resize(part.vertices.len(), PART);
    }
    for t in targets {
        dot(&mut p, &t.base_from_tcp, 0.012 * extent);
        arrow(&mut p, &t.base_from_tcp, arrow_mm, 0.004 * extent);
    }
    p
}

/// Diagonal of the box around the targets' positions and the part's vertices, mm.
fn scene_extent_mm(targets: &[ResolvedTarget], part: Option<&TriMesh>) -> f64 {
    let positions = targets.iter().map(|t| t.base_from_tcp.translation.vector);
    let vertices =
        part.into_iter().flat_map(|m| m.vertices.iter().map(|v| Vector3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2]))));
    let (lo, hi) =
        positions.chain(vertices).fold((Vector3::repeat(f64::MAX), Vector3::repeat(f64::MIN)), |(lo, hi), p| (lo.inf(&p), hi.sup(&p)));
    if lo.x > hi.x {
        return 0.0;
    }
    (hi - lo).norm()
}

/// An octahedron of `radius_mm` at the TCP.
fn dot(p: &mut Preview, base_from_tcp: &Iso3, radius_mm: f64) {
    let c = base_from_tcp.translation.vector;
    let corners: Vec<Vector3> =
        [Vector3::x(), -Vector3::x(), Vector3::y(), -Vector3::y(), Vector3::z(), -Vector3::z()].iter().map(|d| c + d * radius_mm).collect();
    let faces = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]];
    push(p, &corners, &faces, DOT);
}

/// A square shaft along the TCP's z axis, `length_mm` long (the last quarter a pyramid head).
fn arrow(p: &mut Preview, base_from_tcp: &Iso3, length_mm: f64, half_width_mm: f64) {
    let at = |x: f64, y: f64, z: f64| base_from_tcp * swath_geom::Point3::new(x, y, z);
    let (w, head, neck) = (half_width_mm, 3.0 * half_width_mm, 0.75 * length_mm);
    let ring = |z: f64, r: f64| [at(r, r, z), at(-r, r, z), at(-r, -r, z), at(r, -r, z)];
    let mut corners: Vec<Vector3> = Vec::with_capacity(13);
    for ring in [ring(0.0, w), ring(neck, w), ring(neck, head)] {
        corners.extend(ring.iter().map(|q| q.coords));
    }
    corners.push(at(0.0, 0.0, length_mm).coords);
    let mut faces: Vec<[u32; 3]> = Vec::new();
    for k in 0..4u32 {
        let n = (k + 1) % 4;
        faces.extend([[k, n, 4 + n], [k, 4 + n, 4 + k]]); // shaft side
        faces.push([8 + k, 8 + n, 12]); // head side
    }
    faces.extend([[8, 9, 10], [8, 10, 11]]); // the head's base
    push(p, &corners, &faces, ARROW);
}

fn push(p: &mut Preview, corners: &[Vector3], faces: &[[u32; 3]], value: f32) {
    let base = p.mesh.vertices.len() as u32;
    p.mesh.vertices.extend(corners.iter().map(|v| [v.x as f32, v.y as f32, v.z as f32]));
    p.mesh.triangles.extend(faces.iter().map(|f| f.map(|k| base + k)));
    p.values.resize(p.mesh.vertices.len(), value);
}

#[cfg(test)]
mod tests {
    use super::*;
    use swath_geom::UnitQuat;

    #[test]
    fn each_target_gets_a_dot_at_its_tcp_and_an_arrow_along_its_view() {
        let looking_down = UnitQuat::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
        let targets: Vec<ResolvedTarget> = [0.0, 100.0]
            .iter()
            .map(|&x| ResolvedTarget {
                circ_aux_mm: None,
                base_from_tcp: Iso3::from_parts(swath_geom::Vector3::new(x, 0.0, 400.0).into(), looking_down),
                profiles: 0,
                speed_mm_s: None,
                tool: None,
            })
            .collect();
        let p = preview(&targets, None, Some(50.0));
        assert_eq!(p.mesh.vertices.len(), 2 * (6 + 13));
        assert_eq!(p.values.len(), p.mesh.vertices.len());
        assert_eq!(p.values.iter().filter(|v| **v == DOT).count(), 12);
        // The arrow's tip (its last vertex) is 50 mm below the TCP: the view is base −z.
        let tip = p.mesh.vertices[6 + 12];
        let off = (tip[0].powi(2) + tip[1].powi(2) + (tip[2] - 350.0).powi(2)).sqrt();
        assert!(off < 1e-4, "tip {tip:?}"); // mm (f32 storage)
        assert!(p.mesh.triangles.iter().flatten().all(|&k| (k as usize) < p.mesh.vertices.len()));
    }
}
