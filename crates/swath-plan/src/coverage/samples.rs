//! Evenly spaced surface samples: every mesh triangle is split at the midpoint of its longest
//! edge, again and again, until no edge is longer than twice the spacing; every piece is one
//! sample at its centroid, weighted by its area (so the areas add up to the mesh's exactly).
//! A right isosceles piece with legs √2·spacing has the area spacing²: about one sample per
//! spacing² on well-shaped triangles; long slivers keep some of their thinness as they split and
//! give up to ~4.5 per spacing² (a 200 × 5 mm right triangle at 1 mm: 2232 samples on 500 mm²).

use swath_mesh::TriMesh;

use crate::error::{Error, Result};

/// Most samples one mesh may give (a guard against a spacing far too fine for the part).
pub const MAX_SAMPLES: usize = 20_000_000;

/// The surface samples of a mesh (base frame, mm): centroid, unit face normal (as the triangle
/// is wound), area and the triangle each piece comes from.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceSamples {
    /// Centroid of every piece, mm.
    pub points: Vec<[f64; 3]>,
    /// Unit normal of the triangle every piece lies on.
    pub normals: Vec<[f64; 3]>,
    /// Area of every piece, mm².
    pub areas: Vec<f64>,
    /// Index of the mesh triangle every piece lies on.
    pub triangles: Vec<u32>,
    /// The spacing asked for, mm.
    pub spacing_mm: f64,
}

impl SurfaceSamples {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// True when there is none.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Total area, mm².
    pub fn area_mm2(&self) -> f64 {
        self.areas.iter().sum()
    }
}

/// The samples of `mesh` at `spacing_mm` (see the module docs).
///
/// # Errors
/// [`Error::Input`] for a spacing that is not finite and > 0, a mesh without triangles (or only
/// degenerate ones), a vertex index out of range, a non-finite vertex, or more than
/// [`MAX_SAMPLES`] samples.
pub fn surface_samples(mesh: &TriMesh, spacing_mm: f64) -> Result<SurfaceSamples> {
    check_mesh(mesh, spacing_mm)?;
    let estimate = estimated_pieces(mesh, spacing_mm);
    if estimate > MAX_SAMPLES as f64 {
        return Err(input(
            "spacing",
            format!("{spacing_mm} mm gives about {estimate:.0} samples (at most {MAX_SAMPLES}): use a coarser spacing"),
        ));
    }
    let mut s = SurfaceSamples { points: Vec::new(), normals: Vec::new(), areas: Vec::new(), triangles: Vec::new(), spacing_mm };
    for_each_piece(mesh, spacing_mm, |t, [a, b, c]| {
        let (n, area) = normal_and_area(a, b, c);
        s.points.push([0, 1, 2].map(|k| (a[k] + b[k] + c[k]) / 3.0));
        s.normals.push(n);
        s.areas.push(area);
        s.triangles.push(t);
    });
    if s.is_empty() {
        return Err(input("mesh", "has no triangle with an area"));
    }
    Ok(s)
}

/// The pieces as a mesh of their own (three unshared vertices each, in sample order), for a
/// picture or a PLY coloured per sample.
pub fn pieces_mesh(mesh: &TriMesh, spacing_mm: f64) -> Result<TriMesh> {
    check_mesh(mesh, spacing_mm)?;
    let mut out = TriMesh::default();
    for_each_piece(mesh, spacing_mm, |_, corners| {
        let first = out.vertices.len() as u32;
        out.vertices.extend(corners.map(|c| c.map(|v| v as f32)));
        out.triangles.push([first, first + 1, first + 2]);
    });
    Ok(out)
}

/// Calls `f(triangle, corners)` for every piece, in mesh order then depth first; degenerate
/// (zero-area) triangles give none.
fn for_each_piece(mesh: &TriMesh, spacing_mm: f64, mut f: impl FnMut(u32, [[f64; 3]; 3])) {
    let longest = 2.0 * spacing_mm;
    let mut stack = Vec::new();
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let corners = tri.map(|i| mesh.vertices[i as usize].map(f64::from));
        if normal_and_area(corners[0], corners[1], corners[2]).1 <= 0.0 {
            continue;
        }
        stack.push(corners);
        while let Some(c) = stack.pop() {
            let lengths = [0, 1, 2].map(|k| dist(c[k], c[(k + 1) % 3]));
            let k = (0..3).fold(0, |best, k| if lengths[k] > lengths[best] { k } else { best });
            if lengths[k] <= longest {
                f(t as u32, c);
                continue;
            }
            let (a, b, o) = (c[k], c[(k + 1) % 3], c[(k + 2) % 3]);
            let m = [0, 1, 2].map(|i| 0.5 * (a[i] + b[i]));
            stack.push([m, b, o]);
            stack.push([a, m, o]);
        }
    }
}

fn check_mesh(mesh: &TriMesh, spacing_mm: f64) -> Result<()> {
    if !(spacing_mm.is_finite() && spacing_mm > 0.0) {
        return Err(input("spacing", format!("{spacing_mm} mm must be finite and > 0")));
    }
    if mesh.triangles.is_empty() {
        return Err(input("mesh", format!("has no triangles ({} vertices)", mesh.vertices.len())));
    }
    mesh.validate().map_err(|e| input("mesh", e.to_string()))?;
    if let Some((i, v)) = mesh.vertices.iter().enumerate().find(|(_, v)| v.iter().any(|c| !c.is_finite())) {
        return Err(input("mesh", format!("vertex {i} is not finite: {v:?}")));
    }
    Ok(())
}

/// About how many pieces the mesh gives: area / (spacing² / 2) plus one per triangle.
fn estimated_pieces(mesh: &TriMesh, spacing_mm: f64) -> f64 {
    let area: f64 = mesh
        .triangles
        .iter()
        .map(|tri| {
            let [a, b, c] = tri.map(|i| mesh.vertices[i as usize].map(f64::from));
            normal_and_area(a, b, c).1
        })
        .sum();
    area / (0.5 * spacing_mm * spacing_mm) + mesh.triangles.len() as f64
}

/// Unit normal (by the winding; zero when degenerate) and area of a triangle.
pub(crate) fn normal_and_area(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> ([f64; 3], f64) {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if !(len > 0.0 && len.is_finite()) {
        return ([0.0; 3], 0.0);
    }
    (n.map(|x| x / len), 0.5 * len)
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn input(field: &str, message: impl Into<String>) -> Error {
    Error::Input { input: "coverage", field: field.to_string(), message: message.into() }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(size: f32) -> TriMesh {
        TriMesh {
            vertices: vec![[0.0, 0.0, 0.0], [size, 0.0, 0.0], [size, size, 0.0], [0.0, size, 0.0]],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            vertex_normals: None,
        }
    }

    #[test]
    fn samples_cover_the_area_exactly_at_about_one_per_spacing_squared() {
        let s = surface_samples(&square(100.0), 1.0).expect("a square samples");
        assert!((s.area_mm2() - 10_000.0).abs() < 1e-6, "area {}", s.area_mm2());
        let per_mm2 = s.len() as f64 / 10_000.0;
        assert!((0.5..=2.0).contains(&per_mm2), "{per_mm2} samples/mm²");
        assert!(s.normals.iter().all(|n| *n == [0.0, 0.0, 1.0]));
    }

    #[test]
    fn a_sliver_is_split_too() {
        let sliver = TriMesh {
            vertices: vec![[0.0, 0.0, 0.0], [200.0, 0.0, 0.0], [0.0, 5.0, 0.0]],
            triangles: vec![[0, 1, 2]],
            vertex_normals: None,
        };
        let s = surface_samples(&sliver, 1.0).expect("a sliver samples");
        assert!((s.area_mm2() - 500.0).abs() < 1e-9);
        assert!(s.len() >= 250 && s.len() <= 2500, "{} samples", s.len());
        assert_eq!(pieces_mesh(&sliver, 1.0).expect("pieces").triangles.len(), s.len());
    }

    #[test]
    fn bad_meshes_and_spacings_are_refused() {
        let empty = TriMesh::default();
        assert!(surface_samples(&empty, 1.0).unwrap_err().to_string().contains("no triangles"));
        assert!(surface_samples(&square(1.0), 0.0).unwrap_err().to_string().contains("spacing"));
        assert!(surface_samples(&square(1.0), f64::NAN).unwrap_err().to_string().contains("spacing"));
        let mut nan = square(1.0);
        nan.vertices[1][0] = f32::NAN;
        assert!(surface_samples(&nan, 1.0).unwrap_err().to_string().contains("not finite"));
        assert!(surface_samples(&square(1e5), 1e-3).unwrap_err().to_string().contains("coarser"));
    }
}
