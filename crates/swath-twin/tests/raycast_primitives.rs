//! Primitives under the ray caster: a subdivided box is watertight for oblique rays aimed
//! exactly at its grid lines and vertices; the icosphere keeps its chordal-error promise; the
//! open plane patch has exactly its rim as boundary; the leaning tube sits on its cut plane.

use std::collections::HashMap;
use swath_geom::Iso3;
use swath_mesh::TriMesh;
use swath_twin::primitives::{box_mesh, leaning_tube, plane_patch, rectilinear_solid, sphere};
use swath_twin::Raycaster;

#[test]
fn oblique_rays_onto_box_grid_lines_never_miss() {
    // 100 mm cube at (800, 0, 50), faces gridded every 10 mm; seen from (650, −120, 230) its
    // faces x = 750, y = −50 and z = 100 face the origin, so every point on them is an entry.
    // Targets: every grid line of those faces at 0.5 mm pitch, including their shared edges.
    let cube = box_mesh([100.0; 3], 10.0).expect("valid").transformed(&Iso3::translation(800.0, 0.0, 50.0));
    let caster = Raycaster::new(&cube).expect("valid");
    let origin = [650.0, -120.0, 230.0];
    let (mut rays, mut misses) = (0usize, 0usize);
    for line in 0..=10 {
        for step in 0..=200 {
            let (a, b) = (750.0 + 10.0 * f64::from(line), 750.0 + 0.5 * f64::from(step));
            let (c, d) = (-50.0 + 10.0 * f64::from(line), -50.0 + 0.5 * f64::from(step));
            let (e, f) = (10.0 * f64::from(line), 0.5 * f64::from(step));
            let targets = [
                [750.0, c, f],
                [750.0, d, e], // x = 750 face, lines z = const and y = const
                [a, -50.0, f],
                [b, -50.0, e], // y = −50 face
                [a, d, 100.0],
                [b, c, 100.0], // z = 100 face
            ];
            // Points also on a hidden face (x = 850, y = 50, z = 0) lie on the silhouette, where a
            // grazing ray may rightly miss; the edges between visible faces stay in.
            for t in targets.into_iter().filter(|t| t[0] != 850.0 && t[1] != 50.0 && t[2] != 0.0) {
                let dir = [t[0] - origin[0], t[1] - origin[1], t[2] - origin[2]];
                let expected = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
                rays += 1;
                match caster.cast(origin, dir, 1e4) {
                    Some(hit) => assert!((hit.distance_mm - expected).abs() < 1e-9, "{t:?}: {} vs {expected} mm", hit.distance_mm),
                    None => misses += 1,
                }
            }
        }
    }
    assert!(rays > 10_000, "{rays} rays");
    assert_eq!(misses, 0, "{misses} of {rays} rays slipped through the box's edges");
}

#[test]
fn icosphere_meets_its_chordal_error_bound() {
    let mesh = sphere(40.0, 0.005).expect("valid");
    assert_eq!(mesh.triangles.len(), 20 * 4usize.pow(6), "6 subdivisions of the icosahedron");
    let v = |i: u32| mesh.vertices[i as usize].map(f64::from);
    for p in &mesh.vertices {
        let r = p.iter().map(|&c| f64::from(c).powi(2)).sum::<f64>().sqrt();
        assert!((r - 40.0).abs() < 1e-5, "vertex radius {r} mm");
    }
    let mut worst: f64 = 0.0;
    for t in &mesh.triangles {
        let [a, b, c] = t.map(v);
        let (ab, ac) = ([b[0] - a[0], b[1] - a[1], b[2] - a[2]], [c[0] - a[0], c[1] - a[1], c[2] - a[2]]);
        let n = [ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2], ab[0] * ac[1] - ab[1] * ac[0]];
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        let plane_distance = (n[0] * a[0] + n[1] * a[1] + n[2] * a[2]) / len;
        assert!(plane_distance > 0.0, "triangle faces inwards");
        worst = worst.max(40.0 - plane_distance);
    }
    assert!(worst <= 0.005, "chordal error {worst} mm");
    assert!(worst > 0.001, "finer than needed would waste triangles: {worst} mm");
}

#[test]
fn plane_patch_boundary_is_exactly_its_rim() {
    let patch = plane_patch(30.0, 20.0, 5.0).expect("valid");
    assert_eq!(patch.triangles.len(), 2 * 6 * 4);
    let mut undirected: HashMap<(u32, u32), u32> = HashMap::new();
    for t in &patch.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *undirected.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let rim = undirected.values().filter(|&&n| n == 1).count();
    assert_eq!(rim, 2 * (6 + 4), "rim edges of a 6 × 4 grid");
    assert!(undirected.values().all(|&n| n <= 2));
    assert!(patch.triangles.iter().enumerate().all(|(i, _)| patch.face_normal(i) == [0.0, 0.0, 1.0]));
}

#[test]
fn leaning_tube_foot_lies_on_the_cut_plane() {
    let lean = std::f64::consts::FRAC_PI_4;
    let tube = leaning_tube(21.25, 18.75, 150.0, lean, 64).expect("valid");
    let zs: Vec<f64> = tube.vertices.iter().map(|v| f64::from(v[2])).collect();
    let on_plane = zs.iter().filter(|z| z.abs() < 1e-5).count();
    assert_eq!(on_plane, 2 * 64, "outer and inner foot rings lie on z = 0");
    assert!(zs.iter().all(|&z| z > -1e-5), "nothing below the cut plane");
    // The foot ellipse reaches R / cos(lean) along y.
    let max_y_foot = tube.vertices.iter().filter(|v| v[2].abs() < 1e-5).map(|v| f64::from(v[1])).fold(f64::MIN, f64::max);
    assert!((max_y_foot - 21.25 / lean.cos()).abs() < 1e-4, "{max_y_foot} mm");
}

#[test]
fn bad_primitive_parameters_are_errors() {
    assert!(rectilinear_solid([&[0.0, 1.0], &[1.0, 0.0], &[0.0, 1.0]], |_| true).is_err());
    assert!(leaning_tube(10.0, 9.0, 5.0, 1.0, 32).is_err(), "top end would cut the foot plane");
    assert!(box_mesh([1.0, 1.0, f64::NAN], 1.0).is_err());
    assert!(Raycaster::new(&TriMesh { vertices: vec![[0.0; 3]; 2], triangles: vec![[0, 1, 2]], vertex_normals: None }).is_err());
    let nan_vertex = TriMesh {
        vertices: vec![[f32::NAN, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        triangles: vec![[0, 1, 2]],
        vertex_normals: None,
    };
    assert!(Raycaster::new(&nan_vertex).is_err());
}
