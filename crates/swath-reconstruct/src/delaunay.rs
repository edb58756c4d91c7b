//! 2.5D Delaunay meshing of a height field (spade): the points projected onto the plane across
//! the view direction, triangulated there (Delaunay in 2D), the triangles lifted back to the
//! points' 3D positions. Triangles with an edge longer than a limit are dropped, so gaps in the
//! data (a depth jump, an occluded strip, the space between parts) are not bridged.
//!
//! The view direction ("up") is the mean direction from the points to their sensor positions
//! when the cloud has them, else +z of the cloud's frame; triangles face up. Meant for what one
//! sensor direction sees as a height field (a plate, a weld bead, the top of a part); walls
//! parallel to the view direction come out as long thin triangles, dropped by the limit.

use spade::{DelaunayTriangulation, HasPosition, Point2, Triangulation};
use swath_cloud::PointCloud;
use swath_mesh::TriMesh;

use crate::{Error, Result};

/// Parameters of [`mesh_delaunay`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DelaunayOptions {
    /// Longest edge a kept triangle may have, 3D, mm; `None`: [`AUTO_EDGE_FACTOR`] × the median
    /// edge of the whole triangulation.
    pub max_edge_mm: Option<f32>,
    /// Direction the height field is seen from (any length, in the cloud's frame); `None`: the
    /// mean point-to-sensor direction, or +z without sensor positions.
    pub up: Option<[f32; 3]>,
}

/// The automatic edge limit in median Delaunay edges.
pub const AUTO_EDGE_FACTOR: f32 = 3.0;

/// Twice a triangle's area over its longest edge squared below which it is degenerate.
pub const DEGENERATE: f32 = 1e-4;

/// A height-field mesh and what was dropped.
#[derive(Debug, Clone)]
pub struct DelaunayMesh {
    /// Welded mesh over the used points (their 3D positions, mm), triangles facing `up`.
    pub mesh: TriMesh,
    /// For each mesh vertex, the index of its point in the input cloud.
    pub vertex_source: Vec<u32>,
    /// The edge limit applied, mm.
    pub max_edge_mm: f32,
    /// The view direction used (unit).
    pub up: [f32; 3],
    /// Triangles of the 2D triangulation dropped for an edge over the limit.
    pub dropped_long_edge: usize,
    /// Triangles dropped as degenerate (three points on one line in 3D: twice the area below
    /// [`DEGENERATE`] × the longest edge squared), e.g. slivers along a straight border.
    pub dropped_degenerate: usize,
    /// Valid points that shared their projected position with another and were left out.
    pub duplicates: usize,
}

/// One projected point and its index in the cloud.
struct Projected {
    at: Point2<f64>,
    index: u32,
}

impl HasPosition for Projected {
    type Scalar = f64;
    fn position(&self) -> Point2<f64> {
        self.at
    }
}

/// Meshes the valid points of `cloud` as a height field seen from `options.up`.
///
/// Errors: an empty cloud, no finite point, a bad edge limit or view direction, fewer than
/// three points off one line (nothing to triangulate).
pub fn mesh_delaunay(cloud: &PointCloud, options: &DelaunayOptions) -> Result<DelaunayMesh> {
    if cloud.is_empty() {
        return Err(Error::EmptyCloud);
    }
    if let Some(limit) = options.max_edge_mm.filter(|l| !(l.is_finite() && *l > 0.0)) {
        return Err(Error::BadParameter { what: "max edge (mm)", value: f64::from(limit), why: "must be finite and > 0".into() });
    }
    let valid: Vec<u32> = (0..cloud.len()).filter(|&i| cloud.is_valid(i)).map(|i| i as u32).collect();
    if valid.is_empty() {
        return Err(Error::NoValidPoints { points: cloud.len() });
    }
    let up = view_direction(cloud, &valid, options.up)?;
    let (u, v) = across(up);
    let dot = |a: [f32; 3], b: [f64; 3]| f64::from(a[0]) * b[0] + f64::from(a[1]) * b[1] + f64::from(a[2]) * b[2];
    let projected: Vec<Projected> = valid
        .iter()
        .map(|&i| {
            let p = cloud.positions[i as usize];
            Projected { at: Point2::new(dot(p, u), dot(p, v)), index: i }
        })
        .collect();
    let triangulation = DelaunayTriangulation::<Projected>::bulk_load(projected).map_err(|e| Error::BadParameter {
        what: "points",
        value: valid.len() as f64,
        why: format!("cannot be triangulated: {e:?}"),
    })?;
    let duplicates = valid.len() - triangulation.num_vertices();
    let vertex_source: Vec<u32> = triangulation.vertices().map(|h| h.data().index).collect();
    let vertices: Vec<[f32; 3]> = vertex_source.iter().map(|&i| cloud.positions[i as usize]).collect();
    let all: Vec<[u32; 3]> = triangulation.inner_faces().map(|f| f.vertices().map(|h| h.fix().index() as u32)).collect();
    if all.is_empty() {
        return Err(Error::BadParameter {
            what: "points",
            value: valid.len() as f64,
            why: "fewer than three distinct points off one line seen from the view direction: nothing to triangulate".into(),
        });
    }
    let longest = |t: &[u32; 3]| {
        let [a, b, c] = t.map(|i| vertices[i as usize]);
        distance(a, b).max(distance(b, c)).max(distance(c, a))
    };
    let degenerate = |t: &[u32; 3]| {
        let [a, b, c] = t.map(|i| vertices[i as usize]);
        let (e, f) = ([0, 1, 2].map(|k| b[k] - a[k]), [0, 1, 2].map(|k| c[k] - a[k]));
        let n = [e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0]];
        let long = longest(t);
        (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt() <= DEGENERATE * long * long
    };
    let max_edge_mm = match options.max_edge_mm {
        Some(limit) => limit,
        None => AUTO_EDGE_FACTOR * median_edge(&all, &vertices),
    };
    let short: Vec<[u32; 3]> = all.iter().filter(|t| longest(t) <= max_edge_mm).copied().collect();
    let triangles: Vec<[u32; 3]> = short.iter().filter(|t| !degenerate(t)).copied().collect();
    let (dropped_long_edge, dropped_degenerate) = (all.len() - short.len(), short.len() - triangles.len());
    let (mesh, kept) = TriMesh { vertices, triangles, vertex_normals: None }.without_unused_vertices();
    let vertex_source = kept.iter().map(|&old| vertex_source[old as usize]).collect();
    Ok(DelaunayMesh { mesh, vertex_source, max_edge_mm, up: up.map(|x| x as f32), dropped_long_edge, dropped_degenerate, duplicates })
}

/// The unit view direction: given, or the mean point-to-sensor direction, or +z.
fn view_direction(cloud: &PointCloud, valid: &[u32], given: Option<[f32; 3]>) -> Result<[f64; 3]> {
    let raw = match (given, &cloud.sensor_position) {
        (Some(up), _) => up.map(f64::from),
        (None, Some(sensors)) => {
            let mut sum = [0f64; 3];
            for &i in valid {
                let (p, s) = (cloud.positions[i as usize], sensors[i as usize]);
                let d = [0, 1, 2].map(|k| f64::from(s[k]) - f64::from(p[k]));
                let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                if n > 0.0 && n.is_finite() {
                    (0..3).for_each(|k| sum[k] += d[k] / n);
                }
            }
            sum
        }
        (None, None) => [0.0, 0.0, 1.0],
    };
    let n = (raw[0] * raw[0] + raw[1] * raw[1] + raw[2] * raw[2]).sqrt();
    if !(n.is_finite() && n > 1e-9) {
        return Err(Error::BadParameter { what: "view direction length", value: n, why: "must be finite and > 0".into() });
    }
    Ok(raw.map(|x| x / n))
}

/// Two unit vectors across `up` with (u, v, up) right-handed, so counter-clockwise in (u, v)
/// faces `up`.
fn across(up: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let helper = if up[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
    let cross = |a: [f64; 3], b: [f64; 3]| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let v = cross(up, helper);
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let v = v.map(|x| x / n);
    (cross(v, up), v)
}

fn distance(a: [f32; 3], b: [f32; 3]) -> f32 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// The median 3D length of the triangles' edges (each interior edge counted twice).
fn median_edge(triangles: &[[u32; 3]], vertices: &[[f32; 3]]) -> f32 {
    let mut lengths: Vec<f32> = triangles
        .iter()
        .flat_map(|t| {
            let [a, b, c] = t.map(|i| vertices[i as usize]);
            [distance(a, b), distance(b, c), distance(c, a)]
        })
        .collect();
    let mid = lengths.len() / 2;
    *lengths.select_nth_unstable_by(mid, f32::total_cmp).1
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(n: usize, step: f32, z: impl Fn(f32, f32) -> f32) -> PointCloud {
        let mut positions = Vec::new();
        for i in 0..n {
            for j in 0..n {
                let (x, y) = (i as f32 * step, j as f32 * step);
                positions.push([x, y, z(x, y)]);
            }
        }
        PointCloud::from_positions(positions)
    }

    #[test]
    fn a_plane_meshes_whole_facing_up() {
        let cloud = grid(20, 0.5, |x, y| 0.1 * x + 0.05 * y);
        let m = mesh_delaunay(&cloud, &DelaunayOptions::default()).expect("meshed");
        assert_eq!(m.mesh.vertices.len(), 400);
        assert_eq!(m.mesh.triangles.len(), 2 * 19 * 19);
        assert_eq!(m.dropped_long_edge, 0);
        for t in 0..m.mesh.triangles.len() {
            assert!(m.mesh.face_normal(t)[2] > 0.9);
        }
        // Sources point back at the same positions.
        for (v, &s) in m.mesh.vertices.iter().zip(&m.vertex_source) {
            assert_eq!(*v, cloud.positions[s as usize]);
        }
    }

    #[test]
    fn a_gap_wider_than_the_limit_is_not_bridged() {
        let mut cloud = grid(20, 0.5, |_, _| 0.0);
        cloud.positions.iter_mut().filter(|p| p[0] > 4.6).for_each(|p| p[0] += 5.0);
        let m = mesh_delaunay(&cloud, &DelaunayOptions::default()).expect("meshed");
        assert!(m.dropped_long_edge >= 19, "{}", m.dropped_long_edge);
        let longest = m
            .mesh
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.mesh.vertices[i as usize]);
                distance(a, b).max(distance(b, c)).max(distance(c, a))
            })
            .fold(0.0, f32::max);
        assert!(longest <= m.max_edge_mm && m.max_edge_mm < 2.0, "{longest} {}", m.max_edge_mm);
    }

    #[test]
    fn seen_from_below_the_triangles_face_down() {
        let cloud = grid(5, 1.0, |_, _| 0.0);
        let m = mesh_delaunay(&cloud, &DelaunayOptions { up: Some([0.0, 0.0, -2.0]), ..Default::default() }).expect("meshed");
        assert!((0..m.mesh.triangles.len()).all(|t| m.mesh.face_normal(t)[2] < -0.9));
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(matches!(mesh_delaunay(&PointCloud::default(), &DelaunayOptions::default()), Err(Error::EmptyCloud)));
        let nan = PointCloud::from_positions(vec![[f32::NAN; 3]; 4]);
        assert!(matches!(mesh_delaunay(&nan, &DelaunayOptions::default()), Err(Error::NoValidPoints { points: 4 })));
        let line = PointCloud::from_positions((0..10).map(|i| [i as f32, 0.0, 1.0]).collect());
        assert!(matches!(mesh_delaunay(&line, &DelaunayOptions::default()), Err(Error::BadParameter { .. })));
        let ok = grid(4, 1.0, |_, _| 0.0);
        for limit in [0.0, -1.0, f32::NAN] {
            let options = DelaunayOptions { max_edge_mm: Some(limit), ..Default::default() };
            assert!(matches!(mesh_delaunay(&ok, &options), Err(Error::BadParameter { .. })), "{limit}");
        }
        let options = DelaunayOptions { up: Some([0.0; 3]), ..Default::default() };
        assert!(matches!(mesh_delaunay(&ok, &options), Err(Error::BadParameter { .. })));
    }
}
