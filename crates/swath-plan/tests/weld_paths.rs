//! Weld paths against independent maths: seams built from the twin's true steel-node junctions
//! (the SHS foot: a square corner; the RO foot: a tube leaning 45°, so the corner opens from 45°
//! to 135° round it) and a synthetic 60° corner. The torch's angle to each surface is
//! asin(|z·n|), the travel angle asin(z·t), the corner's opening π − ∠(n₁, n₂) — none of it
//! from the code under test.

use nalgebra::{Matrix3, Vector3};
use swath_plan::path_target::Role;
use swath_plan::weld::input::{read_seams, SeamPoint, WeldSeam};
use swath_plan::weld::torch::TorchAngles;
use swath_plan::weld::{weld_plan, WeldOptions};
use swath_plan::Tool;
use swath_twin::scenes::steel_node::{weld_junctions, RO_FOOT_XY, RO_LEAN_RAD, RO_MM};

fn options(work_deg: f64, travel_deg: f64) -> WeldOptions {
    WeldOptions {
        angles: TorchAngles { work_rad: work_deg.to_radians(), travel_rad: travel_deg.to_radians() },
        approach_mm: 40.0,
        speed_mm_s: 8.0,
        approach_speed_mm_s: 100.0,
        tool: Tool::new("torch", &nalgebra::Isometry3::identity(), None),
    }
}

fn rotation(pose: &[[f64; 4]; 4]) -> Matrix3<f64> {
    Matrix3::from_fn(|r, c| pose[r][c])
}

fn position(pose: &[[f64; 4]; 4]) -> Vector3<f64> {
    Vector3::new(pose[0][3], pose[1][3], pose[2][3])
}

fn angle_to_plane_deg(axis: &Vector3<f64>, normal: &Vector3<f64>) -> f64 {
    axis.dot(normal).abs().asin().to_degrees()
}

/// The RO foot (ellipse x = r cos t, y = b sin t, b = r / cos λ) with the flange's normal and the
/// leaning tube wall's outward normal, (p − c) minus its part along the axis (0, sin λ, cos λ).
fn ro_seam() -> WeldSeam {
    let r = 0.5 * RO_MM[0];
    let b = r / RO_LEAN_RAD.cos();
    let axis = Vector3::new(0.0, RO_LEAN_RAD.sin(), RO_LEAN_RAD.cos());
    let z = weld_junctions().iter().find(|j| j.name == "ro outer").expect("ro outer").plane_z;
    let points = (0..72)
        .map(|k| {
            let t = (f64::from(k) * 5.0).to_radians();
            let radial = Vector3::new(r * t.cos(), b * t.sin(), 0.0);
            let wall = (radial - radial.dot(&axis) * axis).normalize();
            SeamPoint {
                position: Vector3::new(RO_FOOT_XY[0], RO_FOOT_XY[1], z) + radial,
                tangent: Vector3::new(-r * t.sin(), b * t.cos(), 0.0).normalize(),
                normals: [Vector3::z(), wall],
                extrapolated: k % 10 == 3,
            }
        })
        .collect();
    WeldSeam { kind: "concave".into(), points, closed: true }
}

/// The SHS foot from the twin's polygon: vertices, tangents along it, the wall's outward normal
/// (perpendicular to the tangent, horizontal, away from the polygon's inside: it runs
/// counter-clockwise).
fn shs_seam() -> WeldSeam {
    let j = weld_junctions().into_iter().find(|j| j.name == "shs outer").expect("shs outer");
    let n = j.polygon.len();
    let points = (0..n)
        .map(|k| {
            let [a, c] = [j.polygon[(k + n - 1) % n], j.polygon[(k + 1) % n]];
            let tangent = Vector3::new(c[0] - a[0], c[1] - a[1], 0.0).normalize();
            SeamPoint {
                position: Vector3::new(j.polygon[k][0], j.polygon[k][1], j.plane_z),
                tangent,
                normals: [Vector3::z(), Vector3::new(tangent.y, -tangent.x, 0.0)],
                extrapolated: false,
            }
        })
        .collect();
    WeldSeam { kind: "concave".into(), points, closed: true }
}

/// Checks every weld target of `seam`'s plan: TCP on the seam point, the torch's angles to the
/// two surfaces opening/2 ± work (the part of the axis across the seam), travel exact, x along
/// the travel, approach and retreat 40 mm back along the torch axis on the open side.
fn check(seam: &WeldSeam, work_deg: f64, travel_deg: f64) {
    let plan = weld_plan(&[(1, seam.clone())], &options(work_deg, travel_deg)).expect("plan");
    let weld: Vec<_> = plan.targets.iter().filter(|t| t.role == Role::Weld).collect();
    assert_eq!(weld.len(), seam.points.len() + usize::from(seam.closed), "every point and the closing one");
    let mut worst = [0.0_f64; 3];
    for t in &weld {
        let p = &seam.points[t.point.expect("point")];
        assert_eq!(t.extrapolated, Some(p.extrapolated));
        let r = rotation(&t.target.pose);
        let (x, z) = (r.column(0).into_owned(), r.column(2).into_owned());
        assert!((position(&t.target.pose) - p.position).norm() < 1e-9);
        let [n1, n2] = p.normals;
        let opening = 180.0 - n1.angle(&n2).to_degrees();
        let across = (z - z.dot(&p.tangent) * p.tangent).normalize();
        worst[0] = worst[0].max((angle_to_plane_deg(&across, &n1) - (0.5 * opening + work_deg)).abs());
        worst[1] = worst[1].max((angle_to_plane_deg(&across, &n2) - (0.5 * opening - work_deg)).abs());
        worst[2] = worst[2].max((z.dot(&p.tangent).asin().to_degrees() - travel_deg).abs());
        assert!(x.dot(&p.tangent) > 0.0 && x.dot(&z).abs() < 1e-12, "x along the travel, ⊥ z");
        assert!(z.dot(&n1) < 0.0 && z.dot(&n2) < 0.0, "the torch points into the corner");
    }
    assert!(worst.iter().all(|w| *w < 1e-9), "angle errors (deg) to surface 1, 2, travel: {worst:?}");
    let first = &plan.targets[0];
    let last = plan.targets.last().expect("retreat");
    assert_eq!((first.role, last.role), (Role::Approach, Role::Retreat));
    for (off, on) in [(first, &plan.targets[1]), (last, &plan.targets[plan.targets.len() - 2])] {
        let z = rotation(&on.target.pose).column(2).into_owned();
        let back = position(&off.target.pose) - position(&on.target.pose);
        assert!((back + 40.0 * z).norm() < 1e-9, "40 mm back along the torch axis");
        assert!(rotation(&off.target.pose) == rotation(&on.target.pose));
        let p = &seam.points[on.point.expect("point")];
        assert!(back.dot(&p.normals[0]) > 0.0 && back.dot(&p.normals[1]) > 0.0, "on the open side");
    }
    assert_eq!(first.target.speed_mm_s, Some(100.0));
    assert_eq!(weld[1].target.speed_mm_s, Some(8.0));
}

#[test]
fn shs_foot_square_corner_torch_at_45_plus_minus_work_angle() {
    let seam = shs_seam();
    for (work, travel) in [(0.0, 0.0), (10.0, 0.0), (-15.0, 7.0), (5.0, -12.0)] {
        check(&seam, work, travel);
    }
    // Zero angles on a square corner: 45° to the flange and to the wall, independently.
    let plan = weld_plan(&[(1, seam.clone())], &options(0.0, 0.0)).expect("plan");
    let z = rotation(&plan.targets[1].target.pose).column(2).into_owned();
    assert!((angle_to_plane_deg(&z, &Vector3::z()) - 45.0).abs() < 1e-9);
    assert!((angle_to_plane_deg(&z, &seam.points[0].normals[1]) - 45.0).abs() < 1e-9);
}

#[test]
fn ro_foot_leaning_tube_bisects_a_corner_from_45_to_135_degrees() {
    let seam = ro_seam();
    let opening = |k: usize| 180.0 - seam.points[k].normals[0].angle(&seam.points[k].normals[1]).to_degrees();
    assert!((opening(18) - 45.0).abs() < 1e-9 && (opening(54) - 135.0).abs() < 1e-9, "the lean, from the twin's constant");
    for (work, travel) in [(0.0, 0.0), (10.0, 10.0), (-20.0, -5.0)] {
        check(&seam, work, travel);
    }
    let plan = weld_plan(&[(1, seam.clone())], &options(0.0, 0.0)).expect("plan");
    assert_eq!(plan.seams[0].extrapolated, 7, "k % 10 == 3: 3, 13, …, 63 of 72 points");
    assert!((plan.seams[0].length_mm - ellipse_perimeter_chords(&seam)).abs() < 1e-9);
}

fn ellipse_perimeter_chords(seam: &WeldSeam) -> f64 {
    let n = seam.points.len();
    (0..n).map(|k| (seam.points[(k + 1) % n].position - seam.points[k].position).norm()).sum()
}

#[test]
fn synthetic_60_degree_corner_from_json() {
    // Flange z = 0 (normal +z), a wall along x rising at 60° from it over +y: normal (0, sin 60°, −cos 60°).
    let text = r#"{"seams": [{"kind": "concave", "points": [[0,0,0],[5,0,0],[10,0,0]], "closed": false,
        "tangents": [[1,0,0],[1,0,0],[1,0,0]],
        "normals": [[[0,0,1],[0,0.8660254037844386,-0.5]],[[0,0,1],[0,0.8660254037844386,-0.5]],[[0,0,1],[0,0.8660254037844386,-0.5]]],
        "extrapolated": [false, true, false]}]}"#;
    let seams = read_seams(text).expect("reads");
    let plan = weld_plan(&[(1, seams[0].clone())], &options(12.0, 0.0)).expect("plan");
    assert_eq!(plan.targets.len(), 5, "approach, 3 points, retreat (open seam)");
    let z = rotation(&plan.targets[2].target.pose).column(2).into_owned();
    assert!((angle_to_plane_deg(&z, &Vector3::z()) - 42.0).abs() < 1e-9, "30° + 12°");
    assert_eq!(plan.targets[2].extrapolated, Some(true));
    check(&seams[0], 12.0, -8.0);
}

#[test]
fn bad_seams_are_refused_naming_the_field() {
    let err = |text: &str| read_seams(text).expect_err("refused").to_string();
    assert!(err("{}").contains("missing field `seams`"), "{}", err("{}"));
    assert!(err(r#"{"seams": []}"#).contains("seams: the list is empty"));
    let short = r#"{"seams": [{"points": [[0,0,0],[1,0,0]], "tangents": [[1,0,0]], "normals": [[[0,0,1],[0,1,0]],[[0,0,1],[0,1,0]]], "extrapolated": [false,false]}]}"#;
    assert!(err(short).contains("seams[0].tangents: 1 entries for 2 points"), "{}", err(short));
    let zero = r#"{"seams": [{"points": [[0,0,0]], "tangents": [[1,0,0]], "normals": [[[0,0,0],[0,1,0]]], "extrapolated": [false]}]}"#;
    assert!(err(zero).contains("seams[0].normals[0][0]"), "{}", err(zero));
    let seam =
        read_seams(r#"{"seams": [{"points": [[0,0,0]], "tangents": [[1,0,0]], "normals": [[[0,0,1],[0,1,0]]], "extrapolated": [false]}]}"#)
            .expect("one point");
    let bad = weld_plan(&[(1, seam[0].clone())], &options(95.0, 0.0)).expect_err("work angle").to_string();
    assert!(bad.contains("work angle") && bad.contains("±89°"), "{bad}");
    let mut o = options(0.0, 0.0);
    o.speed_mm_s = 0.0;
    assert!(weld_plan(&[(1, seam[0].clone())], &o).expect_err("speed").to_string().contains("speed"));
}
