//! Watertightness and accuracy of the f64 ray caster on grid-aligned meshes whose shared edges
//! and vertices are hit exactly by grids of rays (ground truth: ray–plane geometry).

use swath_mesh::Raycaster;
use swath_mesh::TriMesh;

/// A `cells`×`cells` grid of 1 mm squares (two triangles each, diagonal split) at z = 0 with its
/// lower corner at `corner` (mm), triangles counter-clockwise seen from +z.
fn grid_plane(corner: [f32; 2], cells: u32) -> TriMesh {
    let n = cells + 1;
    let mut mesh = TriMesh::default();
    for j in 0..n {
        for i in 0..n {
            mesh.vertices.push([corner[0] + i as f32, corner[1] + j as f32, 0.0]);
        }
    }
    for j in 0..cells {
        for i in 0..cells {
            let v = j * n + i;
            mesh.triangles.push([v, v + 1, v + n + 1]);
            mesh.triangles.push([v, v + n + 1, v + n]);
        }
    }
    mesh
}

#[test]
fn vertical_rays_on_every_edge_and_vertex_never_miss() {
    let caster = Raycaster::new(&grid_plane([800.0, -50.0], 100)).expect("valid grid");
    let steps = 400; // 0.25 mm pitch: every ray lies on a grid line, a diagonal, or a vertex
    let mut misses = 0usize;
    let mut rays = 0usize;
    for j in 0..=steps {
        for i in 0..=steps {
            let (x, y) = (800.0 + 0.25 * i as f64, -50.0 + 0.25 * j as f64);
            rays += 1;
            match caster.cast([x, y, 100.0], [0.0, 0.0, -1.0], 1000.0) {
                Some(hit) => {
                    assert!((hit.distance_mm - 100.0).abs() < 1e-9, "distance {} mm", hit.distance_mm); // mm
                    assert!((hit.point[0] - x).abs() < 1e-9 && (hit.point[1] - y).abs() < 1e-9 && hit.point[2].abs() < 1e-9);
                    assert_eq!(hit.normal, [0.0, 0.0, 1.0]);
                }
                None => misses += 1,
            }
        }
    }
    assert!(rays >= 100_000);
    assert_eq!(misses, 0, "{misses} of {rays} rays fell through shared edges");
}

#[test]
fn oblique_rays_aimed_at_grid_lines_hit_at_the_analytic_distance() {
    let caster = Raycaster::new(&grid_plane([0.0, 0.0], 40)).expect("valid grid");
    let origin = [-13.0, 7.0, 55.0];
    let mut misses = 0usize;
    let mut rays = 0usize;
    // Targets along every interior grid line (x = integer or y = integer) at 0.1 mm pitch; the
    // outer rim is left out, where a rounding-level miss is legitimate.
    for line in 1..40 {
        for s in 1..400 {
            for target in [[line as f64, 0.1 * s as f64, 0.0], [0.1 * s as f64, line as f64, 0.0]] {
                let d = [target[0] - origin[0], target[1] - origin[1], target[2] - origin[2]];
                let expected = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                rays += 1;
                match caster.cast(origin, d, 1000.0) {
                    Some(hit) => assert!((hit.distance_mm - expected).abs() < 1e-9, "{} vs {expected} mm", hit.distance_mm),
                    None => misses += 1,
                }
            }
        }
    }
    assert!(rays > 30_000);
    assert_eq!(misses, 0, "{misses} of {rays} oblique rays missed");
}

#[test]
fn rays_beside_or_beyond_the_mesh_miss() {
    let caster = Raycaster::new(&grid_plane([0.0, 0.0], 10)).expect("valid grid");
    assert!(caster.cast([10.001, 5.0, 1.0], [0.0, 0.0, -1.0], 10.0).is_none(), "outside the plate");
    assert!(caster.cast([5.0, 5.0, 1.0], [0.0, 0.0, -1.0], 0.999).is_none(), "beyond max range");
    assert!(caster.cast([5.0, 5.0, 1.0], [0.0, 0.0, 1.0], 10.0).is_none(), "pointing away");
    let from_below = caster.cast([5.0, 5.0, -2.0], [0.0, 0.0, 1.0], 10.0).expect("back face is hit");
    assert_eq!(from_below.normal, [0.0, 0.0, -1.0], "normal turned against the ray");
    assert!((from_below.distance_mm - 2.0).abs() < 1e-12);
}

#[test]
fn segment_blocking_ignores_its_end_points() {
    let caster = Raycaster::new(&grid_plane([0.0, 0.0], 10)).expect("valid grid");
    assert!(caster.segment_blocked([5.0, 5.0, 3.0], [5.0, 5.0, -3.0], 1e-3), "crosses the plate");
    assert!(!caster.segment_blocked([5.0, 5.0, 0.0], [5.0, 5.0, 30.0], 1e-3), "starts on the plate");
    assert!(!caster.segment_blocked([5.0, 5.0, 30.0], [5.0, 5.0, 0.0], 1e-3), "ends on the plate");
    assert!(!caster.segment_blocked([20.0, 5.0, 3.0], [20.0, 5.0, -3.0], 1e-3), "passes beside it");
}

#[test]
fn closest_points_match_plane_geometry() {
    let caster = Raycaster::new(&grid_plane([0.0, 0.0], 10)).expect("valid grid");
    let above = caster.closest_point([3.3, 4.4, 2.5]).expect("finite point");
    assert!((above.distance_mm - 2.5).abs() < 1e-12);
    // Beyond the corner (10, 10, 0): distance to that vertex.
    let corner = caster.closest_point([13.0, 14.0, 0.0]).expect("finite point");
    assert!((corner.distance_mm - 5.0).abs() < 1e-12);
    assert!(caster.closest_point([f64::NAN, 0.0, 0.0]).is_none());
}
