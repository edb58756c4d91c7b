//! Built-in scenes: they build, every part is a closed outward-oriented 2-manifold whose volume
//! matches the analytic volume of its (tessellated) true shape, and the dimensions they claim
//! are the catalogue values. Volumes and closedness are computed here, independently of the
//! builders (divergence theorem, directed-edge counts).

use std::collections::HashMap;
use std::f64::consts::PI;
use swath_mesh::TriMesh;
use swath_twin::scene::{builtin_scene, builtin_scene_names, Scene};
use swath_twin::Error;

/// Signed volume (mm³) of the triangles `range` of `mesh`: Σ a·(b×c)/6, f64, about the first
/// vertex of the range to keep the products small.
fn signed_volume(mesh: &TriMesh, range: std::ops::Range<usize>) -> f64 {
    let v = |i: u32| mesh.vertices[i as usize].map(f64::from);
    let origin = v(mesh.triangles[range.start][0]);
    mesh.triangles[range]
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| {
                let p = v(i);
                [p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]]
            });
            (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0
        })
        .sum()
}

/// Number of directed edges of `range` that are not matched by exactly one opposite edge (0 for
/// a closed, consistently oriented 2-manifold; repeated directed edges also count).
fn unmatched_edges(mesh: &TriMesh, range: std::ops::Range<usize>) -> usize {
    let mut count: HashMap<(u32, u32), i32> = HashMap::new();
    for t in &mesh.triangles[range] {
        for k in 0..3 {
            *count.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
        }
    }
    count.iter().filter(|(&(a, b), &n)| n != 1 || count.get(&(b, a)).copied() != Some(1)).count()
}

fn scene(name: &str) -> Scene {
    builtin_scene(name).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn part_volume(scene: &Scene, part: &str) -> f64 {
    let p = scene.part(part).unwrap_or_else(|| panic!("{} has no part {part}", scene.name));
    assert_eq!(unmatched_edges(&scene.mesh, p.triangles.clone()), 0, "{}/{part} is not closed", scene.name);
    signed_volume(&scene.mesh, p.triangles.clone())
}

fn assert_rel(got: f64, expected: f64, rel: f64, what: &str) {
    assert!((got - expected).abs() <= rel * expected.abs(), "{what}: {got} vs {expected} (rel tol {rel})");
}

/// Area of a regular n-gon inscribed in a unit circle.
fn unit_ngon_area(n: u32) -> f64 {
    0.5 * f64::from(n) * (2.0 * PI / f64::from(n)).sin()
}

/// Area lost by drawing a quarter-circle fillet of radius r with n chords: n·r²/2·(φ − sin φ).
fn chord_loss(r: f64, n: u32) -> f64 {
    let phi = 0.5 * PI / f64::from(n);
    f64::from(n) * 0.5 * r * r * (phi - phi.sin())
}

#[test]
fn every_builtin_builds_closed_and_outward_with_materials() {
    for &name in builtin_scene_names() {
        let s = scene(name);
        assert_eq!(s.name, name);
        assert!(s.mesh.validate().is_ok());
        assert_eq!(s.triangle_material.len(), s.mesh.triangles.len(), "{name}");
        assert_eq!(s.triangle_reflectance().len(), s.mesh.triangles.len());
        assert!(s.triangle_reflectance().iter().all(|r| (0.0..=1.0).contains(r)));
        let mut next = 0;
        for part in &s.parts {
            assert_eq!(part.triangles.start, next, "{name}: parts must tile the mesh");
            next = part.triangles.end;
            assert!(part_volume(&s, &part.name) > 0.0, "{name}/{} is inward oriented", part.name);
        }
        assert_eq!(next, s.mesh.triangles.len());
        println!("{name}: {} triangles, {} parts", s.mesh.triangles.len(), s.parts.len());
        s.raycaster().unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

#[test]
fn unknown_scene_name_lists_the_known_ones() {
    match builtin_scene("moon-base") {
        Err(Error::UnknownScene { name, known }) => {
            assert_eq!(name, "moon-base");
            for n in builtin_scene_names() {
                assert!(known.contains(n), "{known} lacks {n}");
            }
        }
        other => panic!("expected UnknownScene, got {other:?}"),
    }
}

#[test]
fn steel_node_volumes_match_the_catalogue_sections() {
    let s = scene("steel-node");
    // HEA 200: A = 2·200·10 + 170·6.5 + (4 − π)·18² = 5383.1 mm² (53.8 cm² in the tables).
    let exact_area = 2.0 * 200.0 * 10.0 + 170.0 * 6.5 + (4.0 - PI) * 18.0 * 18.0;
    // Chords cut inside the fillet arcs, so the section gains four chord-segment areas.
    let polygon_area = exact_area + 4.0 * chord_loss(18.0, 8);
    assert_rel(part_volume(&s, "hea200"), polygon_area * 400.0, 1e-5, "HEA volume");
    assert_rel(part_volume(&s, "hea200"), 53.8e2 * 400.0, 0.002, "HEA volume vs 53.8 cm²");
    // SHS 40×40×3, r_o = 6, r_i = 3: 2t(B + H − 2t) − (4 − π)(r_o² − r_i²) = 420.8 mm² (4.21 cm²).
    let shs_exact = 2.0 * 3.0 * (80.0 - 6.0) - (4.0 - PI) * (36.0 - 9.0);
    let shs_polygon = shs_exact - 4.0 * chord_loss(6.0, 4) + 4.0 * chord_loss(3.0, 4);
    assert_rel(part_volume(&s, "shs40x40x3"), shs_polygon * 150.0, 1e-5, "SHS volume");
    // Four chords per corner arc cut 0.5 % off the exact section: within 1 % of the tables.
    assert_rel(part_volume(&s, "shs40x40x3"), 4.21e2 * 150.0, 0.01, "SHS volume vs 4.21 cm²");
    // RO 42.5×2.5 cut by a plane through its axis point: volume = section area × axis length.
    let ro_area = unit_ngon_area(96) * (21.25f64.powi(2) - 18.75f64.powi(2));
    assert_rel(part_volume(&s, "ro42.5x2.5"), ro_area * 150.0, 1e-5, "RO volume");
    assert_eq!(s.dimension("hea200", "root_radius_mm"), Some(18.0));
    assert_eq!(s.center(), [800.0, 0.0, 190.0]);
}

/// Distance (mm) to the first surface along a unit ray, failing the test on a miss.
fn ray(caster: &swath_mesh::Raycaster, origin: [f64; 3], dir: [f64; 3]) -> f64 {
    caster.cast(origin, dir, 1000.0).unwrap_or_else(|| panic!("ray from {origin:?} along {dir:?} missed")).distance_mm
}

#[test]
fn steel_node_walls_have_their_catalogue_thicknesses_measured_by_rays() {
    // Catalogue (EN 10365 / EN 10219): HEA 200 t_f = 10, t_w = 6.5 mm; SHS 40×40×3 wall 3 mm.
    let s = scene("steel-node");
    let c = s.raycaster().expect("bvh");
    // Flange at x = 705 (clear of the web): top face z = 190, underside z = 180.
    assert!((ray(&c, [705.0, 150.0, 500.0], [0.0, 0.0, -1.0]) - 310.0).abs() < 1e-6, "top of the beam at z = 190");
    assert!((ray(&c, [705.0, 150.0, 185.0], [0.0, 0.0, -1.0]) - 5.0).abs() < 1e-6, "flange 10 mm thick");
    // Web (centred on x = 800) at mid height: faces at x = 800 ∓ 3.25.
    let near = ray(&c, [600.0, 150.0, 95.0], [1.0, 0.0, 0.0]);
    let far = ray(&c, [1000.0, 150.0, 95.0], [-1.0, 0.0, 0.0]);
    assert!((400.0 - near - far - 6.5).abs() < 1e-6, "web {} mm thick", 400.0 - near - far);
    // SHS wall facing −x (outer face x = 780): 3 mm to the inner face.
    assert!((ray(&c, [770.0, -100.0, 265.0], [1.0, 0.0, 0.0]) - 10.0).abs() < 1e-6, "SHS outer face at x = 780");
    assert!((ray(&c, [780.5, -100.0, 265.0], [1.0, 0.0, 0.0]) - 2.5).abs() < 1e-6, "SHS wall 3 mm thick");
    let catalogue = [("hea200", "height_mm", 190.0), ("hea200", "flange_width_mm", 200.0), ("hea200", "web_thickness_mm", 6.5)];
    for (part, key, value) in catalogue.into_iter().chain([("hea200", "flange_thickness_mm", 10.0), ("shs40x40x3", "wall_mm", 3.0)]) {
        assert_eq!(s.dimension(part, key), Some(value), "{part} {key}");
    }
}

#[test]
fn steel_node_parts_sit_where_documented() {
    let s = scene("steel-node");
    let bounds = |part: &str| s.part_mesh(part).map(|m| bounds_of(&m));
    let (lo, hi) = bounds("hea200").expect("beam");
    assert_close3(lo, [700.0, -200.0, 0.0]);
    assert_close3(hi, [900.0, 200.0, 190.0]);
    let (lo, hi) = bounds("shs40x40x3").expect("shs");
    assert_close3(lo, [780.0, -120.0, 190.0]);
    assert_close3(hi, [820.0, -80.0, 340.0]);
    let (lo, _) = bounds("ro42.5x2.5").expect("ro");
    assert!((lo[2] - 190.0).abs() < 1e-4, "tube foot on the flange, got z = {}", lo[2]);
}

/// Bounds of the vertices the triangles use (mm).
fn bounds_of(mesh: &TriMesh) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for t in &mesh.triangles {
        for &i in t {
            let p = mesh.vertices[i as usize];
            for k in 0..3 {
                lo[k] = lo[k].min(f64::from(p[k]));
                hi[k] = hi[k].max(f64::from(p[k]));
            }
        }
    }
    (lo, hi)
}

fn assert_close3(got: [f64; 3], expected: [f64; 3]) {
    for k in 0..3 {
        assert!((got[k] - expected[k]).abs() < 1e-4, "{got:?} vs {expected:?}");
        // mm
    }
}

#[test]
fn ceramic_plates_have_their_true_dimensions() {
    let s = scene("ceramic-plates");
    assert_rel(part_volume(&s, "circular"), unit_ngon_area(256) * 50.0 * 50.0 * 94.4, 1e-5, "circular");
    // The ellipse polygon is the affine image (×45, ×30) of the regular 256-gon.
    assert_rel(part_volume(&s, "oval"), unit_ngon_area(256) * 45.0 * 30.0 * 19.0, 1e-5, "oval");
    // Documented: shortest centre-to-border distance 52.5 mm, longest (half diagonal) 85 mm.
    let half_y = (85.0f64 * 85.0 - 52.5 * 52.5).sqrt();
    assert_rel(part_volume(&s, "rectangular"), 105.0 * 2.0 * half_y * 17.0, 1e-5, "rectangular");
    let (lo, hi) = bounds_of(&s.part_mesh("rectangular").expect("rectangular"));
    let half = [0, 1, 2].map(|k| 0.5 * (hi[k] - lo[k]));
    assert!((half[0] - 52.5).abs() < 1e-4, "shortest centre-to-border distance {} mm", half[0]);
    assert!((half[0].hypot(half[1]) - 85.0).abs() < 1e-4, "half diagonal {} mm", half[0].hypot(half[1]));
    assert!((2.0 * half[2] - 17.0).abs() < 1e-4, "thickness {} mm", 2.0 * half[2]);
    assert_rel(part_volume(&s, "belt"), 1200.0 * 400.0 * 10.0, 1e-6, "belt");
    assert_eq!(s.dimension("circular", "radius_mm"), Some(50.0));
    assert_eq!(s.dimension("rectangular", "half_diagonal_mm"), Some(85.0));
}

#[test]
fn small_scenes_have_analytic_volumes() {
    assert_rel(part_volume(&scene("flat-plate"), "plate"), 300.0 * 300.0 * 5.0, 1e-6, "flat plate");
    let cuboid = scene("cuboid");
    assert_rel(part_volume(&cuboid, "cuboid"), 200.0 * 150.0 * 100.0, 1e-6, "cuboid");
    assert_rel(part_volume(&cuboid, "ground"), 2000.0 * 2000.0 * 20.0, 1e-6, "ground");
    // NDE plate minus the 200 × 20 × 2 slot.
    assert_rel(part_volume(&scene("nde-plate"), "plate"), 600.0 * 600.0 * 10.0 - 200.0 * 20.0 * 2.0, 1e-6, "nde plate");
}

#[test]
fn sphere_scene_volume_lies_between_the_inner_and_outer_ball() {
    let s = scene("sphere");
    let v = part_volume(&s, "sphere");
    let ball = |r: f64| 4.0 / 3.0 * PI * r.powi(3);
    // Inscribed polyhedron with chordal error ≤ 0.005 mm: between the balls of R − 0.005 and R.
    assert!(v > ball(40.0 - 0.005) && v < ball(40.0), "sphere volume {v} mm³");
    assert_rel(v, ball(40.0), 4e-4, "sphere volume");
    assert_rel(part_volume(&s, "post"), unit_ngon_area(48) * 100.0 * 65.0, 1e-5, "post");
}

#[test]
fn double_hull_is_a_closed_cell_of_the_documented_size() {
    let s = scene("double-hull");
    assert_rel(part_volume(&s, "floor"), 3200.0 * 2424.0 * 15.0, 1e-6, "floor plate");
    assert_rel(part_volume(&s, "wall-port"), 3200.0 * 12.0 * 1600.0, 1e-6, "wall");
    assert_rel(part_volume(&s, "pipe-165"), unit_ngon_area(96) * 82.5 * 82.5 * 2970.0, 1e-5, "pipe 165");
    assert_rel(part_volume(&s, "pipe-115"), unit_ngon_area(72) * 57.5 * 57.5 * 1000.0, 1e-5, "pipe 115");
    let stiffeners = s.parts.iter().filter(|p| p.name.starts_with("floor-stiffener")).count();
    assert_eq!(stiffeners, 4, "600 mm spacing across 2400 mm gives 4 floor stiffeners");
    let (lo, hi) = s.mesh.bounds().expect("non-empty");
    assert_close3(lo.map(f64::from), [-1600.0, -1212.0, -15.0]);
    assert_close3(hi.map(f64::from), [1600.0, 1212.0, 1615.0]);
}
