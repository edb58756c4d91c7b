//! Raster tool paths against independent maths: on a tilted plane, the twin's NDE plate (as its
//! analytic top face and as its mesh) and a cylinder, every target lies within 0.05 mm of the
//! true surface plus the stand-off and its z axis within 0.1° of the true inward normal; on a
//! tessellated cylinder, within the normal of the facet it lies on; a mesh with a hole gives
//! the skipped segments over the hole; bad settings are refused naming the setting.

use nalgebra::{Matrix3, Vector3};
use swath_plan::raster::{raster, Direction, Raster, RasterSpec, Surface};
use swath_plan::Target;
use swath_twin::scenes::nde_plate;

const DIST_MM: f64 = 0.05;
const ANGLE_DEG: f64 = 0.1;

fn spec(spacing: f64, standoff: f64, direction: Direction) -> RasterSpec {
    RasterSpec { spacing_mm: spacing, step_mm: None, standoff_mm: standoff, margin_mm: 0.0, direction, speed_mm_s: None, tool: None }
}

/// Position and rotation columns (x, y, z) of a target, read straight from its rows.
fn parts(t: &Target) -> (Vector3<f64>, [Vector3<f64>; 3]) {
    let m = &t.pose;
    let col = |c: usize| Vector3::new(m[0][c], m[1][c], m[2][c]);
    (col(3), [col(0), col(1), col(2)])
}

fn angle_deg(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    (a.dot(b) / (a.norm() * b.norm())).clamp(-1.0, 1.0).acos().to_degrees()
}

/// Every frame right-handed and orthonormal to 1e-9.
fn assert_rigid(r: &Raster) {
    for t in &r.plan.targets {
        let (_, [x, y, z]) = parts(t);
        let m = Matrix3::from_columns(&[x, y, z]);
        assert!((m.transpose() * m - Matrix3::identity()).norm() < 1e-9);
        assert!((m.determinant() - 1.0).abs() < 1e-9);
    }
}

/// Against a plane n·p + d = 0 (n unit): distance, normal and the tool on the +n side.
fn assert_on_plane(r: &Raster, n: &Vector3<f64>, d: f64, standoff: f64) -> (f64, f64) {
    let (mut worst_mm, mut worst_deg) = (0.0_f64, 0.0_f64);
    for t in &r.plan.targets {
        let (p, [_, _, z]) = parts(t);
        worst_mm = worst_mm.max((n.dot(&p) + d - standoff).abs());
        worst_deg = worst_deg.max(angle_deg(&z, &(-n)));
    }
    eprintln!("plane: worst {worst_mm:.3e} mm, {worst_deg:.3e}°");
    assert!(worst_mm < DIST_MM, "off the plane by {worst_mm} mm");
    assert!(worst_deg < ANGLE_DEG, "z off the normal by {worst_deg}°");
    (worst_mm, worst_deg)
}

#[test]
fn tilted_plane_grid_is_centred_serpentine_and_on_the_surface() {
    let n = Vector3::new(1.0, -2.0, 3.0).normalize();
    let d = -120.0 / 14f64.sqrt(); // the plane (1, −2, 3)·p − 120 = 0 with a unit normal
    let center = Vector3::new(40.0, 30.0, 80.0);
    let surface = Surface::plane(Vector3::new(1.0, -2.0, 3.0) * 2.5, -120.0 * 2.5, center, [100.0, 60.0]).unwrap();
    let r = raster(&surface, &spec(10.0, 7.0, Direction::Default)).unwrap();
    // 100 / 10 + 1 = 11 points a line, 60 / 10 + 1 = 7 lines.
    assert_eq!((r.lines, r.grid_points, r.plan.targets.len(), r.skipped), (7, 77, 77, 0));
    assert_rigid(&r);
    assert_on_plane(&r, &n, d, 7.0);
    // The grid's centre is where `center` projects onto the plane (+ the stand-off).
    let mean = r.plan.targets.iter().map(|t| parts(t).0).sum::<Vector3<f64>>() / 77.0;
    let expected = center - n * (n.dot(&center) + d) + n * 7.0;
    assert!((mean - expected).norm() < 1e-6, "{mean} vs {expected}");
    // x is base x projected onto the plane on even lines, reversed on odd ones; points 10 mm apart
    // along x, consecutive lines 10 mm apart.
    let u = (Vector3::x() - n * n.x).normalize();
    for (k, t) in r.plan.targets.iter().enumerate() {
        let (p, [x, _, _]) = parts(t);
        let sign = if (k / 11) % 2 == 0 { 1.0 } else { -1.0 };
        assert!((x - u * sign).norm() < 1e-9, "target {k}: x {x}");
        if k % 11 != 10 {
            let next = parts(&r.plan.targets[k + 1]).0;
            assert!(((next - p) - x * 10.0).norm() < 1e-9, "target {k} → {}", k + 1);
        } else if k + 1 < 77 {
            let next = parts(&r.plan.targets[k + 1]).0;
            assert!(((next - p).norm() - 10.0).abs() < 1e-9, "line change at {k}");
        }
    }
}

#[test]
fn nde_plate_top_face_analytic_and_meshed() {
    let top = nde_plate::THICKNESS_MM; // the top face is z = 10 (module docs)
    let center = Vector3::new(800.0, 0.0, top);
    let spec = RasterSpec { margin_mm: 20.0, step_mm: Some(4.0), ..spec(20.0, 15.0, Direction::Vector(Vector3::new(0.0, 1.0, 0.0))) };
    let plane = Surface::plane(Vector3::z(), -top, center, [600.0, 600.0]).unwrap();
    let analytic = raster(&plane, &spec).unwrap();
    // (600 − 40) / 4 + 1 = 141 points along y, (600 − 40) / 20 + 1 = 29 lines.
    assert_eq!((analytic.lines, analytic.plan.targets.len()), (29, 29 * 141));
    assert_on_plane(&analytic, &Vector3::z(), -top, 15.0);
    let scene = swath_twin::scene::builtin_scene("nde-plate").unwrap();
    let meshed = Surface::mesh(&scene.mesh, -Vector3::z(), Some(center), Some([600.0, 600.0]), &spec.direction).unwrap();
    let on_mesh = raster(&meshed, &spec).unwrap();
    assert_eq!(on_mesh.skipped, 0);
    let (mm, deg) = assert_on_plane(&on_mesh, &Vector3::z(), -top, 15.0);
    assert!(mm < 1e-4 && deg < 1e-6, "{mm} mm, {deg}°"); // f32 mesh vertices at z = 10 exactly
    assert_eq!(on_mesh.plan.targets.len(), analytic.plan.targets.len());
    for (a, b) in on_mesh.plan.targets.iter().zip(&analytic.plan.targets) {
        assert!((parts(a).0 - parts(b).0).norm() < 1e-4);
    }
}

/// Distance from the axis and the outward radial direction at `p`, by plain vector algebra.
fn radial(p: &Vector3<f64>, axis_point: &Vector3<f64>, axis: &Vector3<f64>) -> (f64, Vector3<f64>) {
    let v = p - axis_point;
    let perp = v - axis * axis.dot(&v);
    (perp.norm(), perp.normalize())
}

#[test]
fn cylinder_axial_and_around() {
    let axis_point = Vector3::new(500.0, -100.0, 300.0);
    let axis = Vector3::new(0.3, 0.2, 1.0).normalize();
    let (radius, length, standoff) = (60.0, 200.0, 12.0);
    let surface = Surface::cylinder(axis_point, axis * 3.0, radius, length).unwrap();
    for direction in [Direction::Default, Direction::Around] {
        let r = raster(&surface, &spec(10.0, standoff, direction)).unwrap();
        // ceil(2π·60 / 10) = 38 angles, 200 / 10 + 1 = 21 axial positions.
        assert_eq!((r.grid_points, r.plan.targets.len(), r.skipped), (38 * 21, 38 * 21, 0));
        assert_rigid(&r);
        let (mut worst_mm, mut worst_deg) = (0.0_f64, 0.0_f64);
        for t in &r.plan.targets {
            let (p, [x, _, z]) = parts(t);
            let (dist, out) = radial(&p, &axis_point, &axis);
            worst_mm = worst_mm.max((dist - radius - standoff).abs());
            worst_deg = worst_deg.max(angle_deg(&z, &(-out)));
            let along = axis.dot(&(p - axis_point));
            assert!(along.abs() <= 0.5 * length + 1e-9);
            let travel = if direction == Direction::Around { axis.cross(&out) } else { axis };
            assert!(x.cross(&travel).norm() < 1e-9, "x {x} not along the travel {travel}");
        }
        eprintln!("cylinder {direction:?}: worst {worst_mm:.3e} mm, {worst_deg:.3e}°");
        assert!(worst_mm < DIST_MM && worst_deg < ANGLE_DEG, "{direction:?}: {worst_mm} mm, {worst_deg}°");
    }
}

/// The triangle of `mesh` that `q` lies on (barycentric ≥ −1e-6, within `DIST_MM` of its plane)
/// and its unit winding normal.
fn facet_under(mesh: &swath_mesh::TriMesh, q: &Vector3<f64>) -> Option<Vector3<f64>> {
    mesh.triangles.iter().find_map(|t| {
        let [a, b, c] = t.map(|i| Vector3::from(mesh.vertices[i as usize].map(f64::from)));
        let n = (b - a).cross(&(c - a));
        let n = n.try_normalize(1e-12)?;
        if n.dot(&(q - a)).abs() > DIST_MM {
            return None;
        }
        let inside = [(a, b), (b, c), (c, a)].iter().all(|(p0, p1)| n.dot(&(p1 - p0).cross(&(q - p0))) >= -1e-6 * (p1 - p0).norm());
        inside.then_some(n)
    })
}

#[test]
fn tessellated_cylinder_targets_follow_their_facets() {
    let mesh = swath_twin::primitives::cylinder(50.0, 120.0, 48).unwrap(); // axis z, z = 0 … 120
    let view = Vector3::new(-1.0, 0.0, 0.0);
    let spec = RasterSpec { margin_mm: 5.0, ..spec(4.0, 10.0, Direction::Vector(Vector3::z())) };
    let surface = Surface::mesh(&mesh, view, None, None, &spec.direction).unwrap();
    let r = raster(&surface, &spec).unwrap();
    assert!(r.plan.targets.len() > 500, "{} targets", r.plan.targets.len());
    assert_rigid(&r);
    let mut worst_deg = 0.0_f64;
    for t in &r.plan.targets {
        let (p, [_, _, z]) = parts(t);
        let q = p + z * 10.0; // the surface point: the stand-off back along z
        let n = facet_under(&mesh, &q).unwrap_or_else(|| panic!("{q} is on no facet"));
        let outward = if n.x > 0.0 { n } else { -n }; // the rays come from +x
        worst_deg = worst_deg.max(angle_deg(&z, &(-outward)));
        assert!(q.x > 0.0);
    }
    eprintln!("tessellated cylinder: {} targets, worst {worst_deg:.3e}° off the facet normal", r.plan.targets.len());
    assert!(worst_deg < ANGLE_DEG, "{worst_deg}°");
}

/// A 120 × 120 mm sheet at z = 0 made of 3 × 3 cells, the middle cell (−12.5 … 12.5) missing.
fn sheet_with_hole() -> swath_mesh::TriMesh {
    let b = [-60.0_f32, -12.5, 12.5, 60.0];
    let mut vertices = Vec::new();
    for y in b {
        for x in b {
            vertices.push([x, y, 0.0]);
        }
    }
    let mut triangles = Vec::new();
    for j in 0..3u32 {
        for i in 0..3u32 {
            if (i, j) == (1, 1) {
                continue;
            }
            let v = |di: u32, dj: u32| (j + dj) * 4 + i + di;
            triangles.push([v(0, 0), v(1, 0), v(1, 1)]);
            triangles.push([v(0, 0), v(1, 1), v(0, 1)]);
        }
    }
    swath_mesh::TriMesh { vertices, triangles, vertex_normals: None }
}

#[test]
fn a_hole_gives_skipped_segments_not_targets() {
    let mesh = sheet_with_hole();
    let spec = spec(5.0, 3.0, Direction::Default);
    let surface = Surface::mesh(&mesh, -Vector3::z(), Some(Vector3::zeros()), Some([100.0, 100.0]), &spec.direction).unwrap();
    let r = raster(&surface, &spec).unwrap();
    // Grid −50 … 50 step 5: 21 × 21; over the hole x, y ∈ {−10, −5, 0, 5, 10}: 5 lines × 5.
    // Lines step along the tool's y = z × x = (−z) × x = −y: line 0 at y = 50, line 8 at y = 10.
    assert_eq!((r.grid_points, r.skipped, r.plan.targets.len()), (441, 25, 416));
    assert_eq!(r.skipped_segments.len(), 5);
    for (k, s) in r.skipped_segments.iter().enumerate() {
        assert_eq!((s.line, s.points), (8 + k, 5));
        let (first, last) = if s.line.is_multiple_of(2) { (-10.0, 10.0) } else { (10.0, -10.0) };
        assert!((s.from[0] - first).abs() < 1e-9 && (s.to[0] - last).abs() < 1e-9, "{s:?}");
        assert!((s.from[1] - (10.0 - 5.0 * k as f64)).abs() < 1e-9, "{s:?}");
    }
    for t in &r.plan.targets {
        let (p, _) = parts(t);
        assert!(!(p.x.abs() < 12.5 && p.y.abs() < 12.5), "a target over the hole at {p}");
        assert!((p.z - 3.0).abs() < 1e-9);
    }
}

#[test]
fn bad_settings_name_the_setting() {
    let plane = Surface::plane(Vector3::z(), 0.0, Vector3::zeros(), [10.0, 10.0]).unwrap();
    let err = |s: RasterSpec| raster(&plane, &s).unwrap_err().to_string();
    assert!(err(spec(0.0, 0.0, Direction::Default)).contains("spacing"));
    assert!(err(spec(1.0, -1.0, Direction::Default)).contains("standoff"));
    assert!(err(RasterSpec { margin_mm: 6.0, ..spec(1.0, 0.0, Direction::Default) }).contains("margins"));
    assert!(err(spec(1.0, 0.0, Direction::Vector(Vector3::z()))).contains("direction"));
    assert!(err(spec(1.0, 0.0, Direction::Around)).contains("cylinder"));
    assert!(err(spec(1e-6, 0.0, Direction::Default)).contains("grid points"));
    assert!(Surface::plane(Vector3::zeros(), 1.0, Vector3::zeros(), [1.0, 1.0]).unwrap_err().to_string().contains("plane"));
    assert!(Surface::plane(Vector3::z(), 1.0, Vector3::zeros(), [0.0, 1.0]).unwrap_err().to_string().contains("size"));
    assert!(Surface::cylinder(Vector3::zeros(), Vector3::z(), -1.0, 1.0).unwrap_err().to_string().contains("radius"));
    assert!(Surface::cylinder(Vector3::zeros(), Vector3::z(), 1.0, f64::NAN).unwrap_err().to_string().contains("length"));
    let cyl = Surface::cylinder(Vector3::zeros(), Vector3::z(), 10.0, 10.0).unwrap();
    assert!(raster(&cyl, &spec(1.0, 0.0, Direction::Vector(Vector3::x()))).unwrap_err().to_string().contains("axial or around"));
    let empty = swath_mesh::TriMesh { vertices: vec![], triangles: vec![], vertex_normals: None };
    assert!(Surface::mesh(&empty, -Vector3::z(), None, None, &Direction::Default).unwrap_err().to_string().contains("mesh"));
    // A mesh the grid misses entirely: an error, not an empty plan.
    let far =
        Surface::mesh(&sheet_with_hole(), -Vector3::z(), Some(Vector3::new(1000.0, 0.0, 0.0)), Some([10.0, 10.0]), &Direction::Default)
            .unwrap();
    assert!(raster(&far, &spec(5.0, 0.0, Direction::Default)).unwrap_err().to_string().contains("none of the 9 grid points"));
}
