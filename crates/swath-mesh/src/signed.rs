//! Signed point-to-mesh distances (mesh frame, mm): positive outside, along the reference's
//! outward normal (triangles counter-clockwise seen from outside), negative inside.
//!
//! The sign comes from the angle-weighted pseudo-normal of the closest feature (Bærentzen &
//! Aanæs 2005, "Signed distance computation using the angle weighted pseudonormal"): the face
//! normal when the closest point lies inside a triangle, the sum of the two adjacent face
//! normals on an edge, and the incidence-angle-weighted sum of the surrounding face normals at a
//! vertex. For a closed, consistently oriented mesh `(p − q) · n` then has the right sign for
//! every query point `p` and its closest point `q`, also near edges and corners where the
//! nearest triangle's own normal would give the wrong one.
//!
//! Vertices are welded by exact position first, so triangle soups (STL files) get the same
//! pseudo-normals as indexed meshes.

use std::collections::HashMap;

use rayon::prelude::*;

use crate::bvh::Raycaster;
use crate::error::Result;
use crate::primitives::{cross, dot, normalized, sub};
use crate::TriMesh;

/// Barycentric coordinates below this (relative) count as zero: the closest point lies on an
/// edge or at a vertex. The closest-point routine returns edge and vertex points exactly, so
/// only rounding has to be absorbed.
const ON_FEATURE: f64 = 1e-9;

/// Points per parallel work item (consecutive points share their search bound).
const CHUNK_POINTS: usize = 4096;

/// The closest point of a mesh with its sign.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignedClosest {
    /// Signed distance, mm: positive outside (along the outward pseudo-normal), negative inside.
    pub distance_mm: f64,
    /// The closest surface point, mesh frame, mm.
    pub point: [f64; 3],
    /// Index of the triangle that holds it.
    pub triangle: u32,
    /// Unit outward normal of that triangle (what a point-to-plane residual uses).
    pub face_normal: [f64; 3],
    /// Unit angle-weighted pseudo-normal at the closest feature (face, edge or vertex).
    pub pseudo_normal: [f64; 3],
}

/// A mesh prepared for signed distance queries: its BVH and the pseudo-normals of every face,
/// edge and vertex (f64, mesh frame).
#[derive(Debug, Clone)]
pub struct SignedMesh {
    caster: Raycaster,
    /// f64 corners of every triangle, mm.
    corners: Vec<[[f64; 3]; 3]>,
    /// Unit face normals (zero for a degenerate triangle).
    face_normals: Vec<[f64; 3]>,
    /// Per triangle, the unit pseudo-normal of edge k = (corner k, corner k+1).
    edge_normals: Vec<[[f64; 3]; 3]>,
    /// Per triangle, the unit pseudo-normal of corner k's (welded) vertex.
    vertex_normals: Vec<[[f64; 3]; 3]>,
}

impl SignedMesh {
    /// Prepares `mesh` (mm). Errors as [`Raycaster::new`] does: no triangles, a bad index or a
    /// non-finite vertex.
    pub fn new(mesh: &TriMesh) -> Result<Self> {
        let caster = Raycaster::new(mesh)?;
        let (welded, vertex_count) = weld(mesh);
        let corners: Vec<[[f64; 3]; 3]> = mesh.triangles.iter().map(|t| t.map(|i| mesh.vertices[i as usize].map(f64::from))).collect();
        let face_normals: Vec<[f64; 3]> =
            corners.iter().map(|&[a, b, c]| normalized(cross(sub(b, a), sub(c, a))).unwrap_or([0.0; 3])).collect();
        let mut vertex_sum = vec![[0.0f64; 3]; vertex_count];
        let mut edge_sum: HashMap<(u32, u32), [f64; 3]> = HashMap::with_capacity(mesh.triangles.len() * 2);
        for (t, tri) in welded.iter().enumerate() {
            let n = face_normals[t];
            for k in 0..3 {
                let angle = corner_angle(corners[t], k);
                add(&mut vertex_sum[tri[k] as usize], n, angle);
                add(edge_sum.entry(edge_key(tri[k], tri[(k + 1) % 3])).or_default(), n, 1.0);
            }
        }
        let unit = |v: [f64; 3]| normalized(v).unwrap_or([0.0; 3]);
        let edge_normals = welded
            .iter()
            .map(|tri| [0, 1, 2].map(|k| unit(edge_sum.get(&edge_key(tri[k], tri[(k + 1) % 3])).copied().unwrap_or_default())))
            .collect();
        let vertex_normals = welded.iter().map(|tri| tri.map(|v| unit(vertex_sum[v as usize]))).collect();
        Ok(Self { caster, corners, face_normals, edge_normals, vertex_normals })
    }

    /// The BVH behind the queries (for unsigned queries and ray casts on the same mesh).
    pub fn raycaster(&self) -> &Raycaster {
        &self.caster
    }

    /// The signed closest point to `point` (mm), or `None` for a non-finite point.
    pub fn closest(&self, point: [f64; 3]) -> Option<SignedClosest> {
        self.closest_from(point, None).map(|(c, _)| c)
    }

    fn closest_from(&self, point: [f64; 3], start: Option<usize>) -> Option<(SignedClosest, usize)> {
        if point.iter().any(|c| !c.is_finite()) {
            return None;
        }
        let (closest, slot) = self.caster.closest_from(point, start)?;
        let t = closest.triangle as usize;
        let pseudo_normal = self.pseudo_normal(t, closest.point);
        let sign = if dot(sub(point, closest.point), pseudo_normal) < 0.0 { -1.0 } else { 1.0 };
        let signed = SignedClosest {
            distance_mm: sign * closest.distance_mm,
            point: closest.point,
            triangle: closest.triangle,
            face_normal: self.face_normals[t],
            pseudo_normal,
        };
        Some((signed, slot))
    }

    /// Signed distances (mm) of a run of points (mesh frame, mm), written to `out` (NaN for a
    /// non-finite point). Each search starts from the previous point's triangle, as
    /// [`Raycaster::closest_distances`] does, so scan-ordered runs are fast.
    pub fn signed_distances_into(&self, points: &[[f32; 3]], out: &mut [f32]) {
        let mut previous = None;
        for (p, d) in points.iter().zip(out.iter_mut()) {
            match self.closest_from(p.map(f64::from), previous) {
                Some((c, slot)) => {
                    *d = c.distance_mm as f32;
                    previous = Some(slot);
                }
                None => *d = f32::NAN,
            }
        }
    }

    /// Signed distance (mm) of every point to the mesh, in parallel over fixed chunks (the result
    /// does not depend on the thread count); NaN for a non-finite point.
    pub fn signed_distances(&self, points: &[[f32; 3]]) -> Vec<f32> {
        let mut out = vec![0.0f32; points.len()];
        out.par_chunks_mut(CHUNK_POINTS).zip(points.par_chunks(CHUNK_POINTS)).for_each(|(o, p)| self.signed_distances_into(p, o));
        out
    }

    /// The pseudo-normal of the feature of triangle `t` that holds its surface point `q`.
    fn pseudo_normal(&self, t: usize, q: [f64; 3]) -> [f64; 3] {
        let [a, b, c] = self.corners[t];
        let bary = barycentric(q, a, b, c);
        let zero = bary.map(|x| x.abs() <= ON_FEATURE);
        match zero {
            // Two zero coordinates: at the corner with the other one.
            [false, true, true] => self.vertex_normals[t][0],
            [true, false, true] => self.vertex_normals[t][1],
            [true, true, false] => self.vertex_normals[t][2],
            // One zero coordinate: on the edge opposite that corner (edge k = corners k, k+1).
            [true, false, false] => self.edge_normals[t][1],
            [false, true, false] => self.edge_normals[t][2],
            [false, false, true] => self.edge_normals[t][0],
            _ => self.face_normals[t],
        }
    }
}

/// Signed distance (mm) of every point to `mesh` (see [`SignedMesh`]); errors on an empty or
/// invalid mesh.
pub fn signed_distances_to_mesh(mesh: &TriMesh, points: &[[f32; 3]]) -> Result<Vec<f32>> {
    Ok(SignedMesh::new(mesh)?.signed_distances(points))
}

/// Welded vertex index of every triangle corner (vertices equal bit for bit share one index)
/// and the number of welded vertices.
fn weld(mesh: &TriMesh) -> (Vec<[u32; 3]>, usize) {
    let mut index: HashMap<[u32; 3], u32> = HashMap::with_capacity(mesh.vertices.len());
    let welded_vertex: Vec<u32> = mesh
        .vertices
        .iter()
        .map(|v| {
            let key = v.map(|x| if x == 0.0 { 0 } else { x.to_bits() });
            let next = index.len() as u32;
            *index.entry(key).or_insert(next)
        })
        .collect();
    let triangles = mesh.triangles.iter().map(|t| t.map(|i| welded_vertex[i as usize])).collect();
    (triangles, index.len())
}

fn edge_key(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

fn add(sum: &mut [f64; 3], v: [f64; 3], weight: f64) {
    for k in 0..3 {
        sum[k] += weight * v[k];
    }
}

/// Interior angle (rad) of triangle `corners` at corner `k` (0 for a degenerate corner).
fn corner_angle(corners: [[f64; 3]; 3], k: usize) -> f64 {
    let p = corners[k];
    match (normalized(sub(corners[(k + 1) % 3], p)), normalized(sub(corners[(k + 2) % 3], p))) {
        (Some(u), Some(v)) => dot(u, v).clamp(-1.0, 1.0).acos(),
        _ => 0.0,
    }
}

/// Barycentric coordinates of `q` in triangle abc, scaled so they sum to 1 (all 1/3 for a
/// degenerate triangle, which then counts as its face).
fn barycentric(q: [f64; 3], a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [f64; 3] {
    let (v0, v1, v2) = (sub(b, a), sub(c, a), sub(q, a));
    let (d00, d01, d11, d20, d21) = (dot(v0, v0), dot(v0, v1), dot(v1, v1), dot(v2, v0), dot(v2, v1));
    let denom = d00 * d11 - d01 * d01;
    if denom <= 0.0 || !denom.is_finite() {
        return [1.0 / 3.0; 3];
    }
    let v = (d11 * d20 - d01 * d21) / denom;
    let w = (d00 * d21 - d01 * d20) / denom;
    [1.0 - v - w, v, w]
}
