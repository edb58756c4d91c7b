//! The trajectory families checked against independent maths: a line's ends and its view, an
//! arc's way-points on the circle the test computes itself, the steel-node spherical family's
//! stand-off, sweep length and views — and the same family as the twin lays it out.

mod common;

use common::{abc_deg, split, zyx_deg};
use nalgebra::{Matrix3, Vector3};
use swath_plan::plan_from_script;

const HEAD: &str = "convention kuka\nspeed 80 # mm/s\ntool scanner 0,0,0,0,0,0\n";

#[test]
fn a_line_goes_from_from_to_to_at_one_orientation_with_the_view_perpendicular() {
    // View down (B = 180 turns z to −z), motion along base y.
    let plan = plan_from_script(&format!("{HEAD}line 500,-75,400,0,180,0 500,75,400,0,180,0 profiles 300\n")).expect("plan");
    assert_eq!(plan.targets.len(), 2);
    let (r0, p0) = split(&plan.targets[0].pose);
    let (r1, p1) = split(&plan.targets[1].pose);
    assert!((p0 - Vector3::new(500.0, -75.0, 400.0)).norm() < 1e-9); // mm
    assert!((p1 - Vector3::new(500.0, 75.0, 400.0)).norm() < 1e-9); // mm
    let expected = zyx_deg(0.0, 180.0, 0.0);
    assert!((r0 - expected).norm() < 1e-12 && (r1 - expected).norm() < 1e-12);
    assert!(r0.column(2).dot(&(p1 - p0)).abs() < 1e-9, "view ⟂ motion");
    assert_eq!((plan.targets[0].profiles, plan.targets[1].profiles), (0, 300));
    assert_eq!(plan.targets[1].speed_mm_s, Some(80.0));
    assert_eq!(plan.targets[1].tool.as_ref().map(|t| t.name.as_str()), Some("scanner"));
}

#[test]
fn a_profile_step_gives_the_length_over_the_step() {
    let plan = plan_from_script(&format!("{HEAD}line 500,-75,400,0,180,0 500,75,400 profiles step 0.5\n")).expect("plan");
    assert_eq!(plan.targets[1].profiles, 300); // 150 mm / 0.5 mm
}

/// The circumcentre of three points by solving the linear system of equal distances within
/// their plane (not the code's closed form).
fn circumcentre(a: &Vector3<f64>, b: &Vector3<f64>, c: &Vector3<f64>) -> Vector3<f64> {
    let n = (b - a).cross(&(c - a));
    let m = Matrix3::from_rows(&[(2.0 * (b - a)).transpose(), (2.0 * (c - a)).transpose(), n.transpose()]);
    let rhs = Vector3::new(b.norm_squared() - a.norm_squared(), c.norm_squared() - a.norm_squared(), n.dot(a));
    m.lu().solve(&rhs).expect("not collinear")
}

#[test]
fn arc_waypoints_lie_on_the_circle_and_look_perpendicular_to_it() {
    // A 120° arc of radius 250 mm in a plane tilted 30° about base x, centre (600, 50, 200);
    // the scanner looks at the centre with its laser line along the circle's axis.
    let centre = Vector3::new(600.0, 50.0, 200.0);
    let axis = Vector3::new(0.0, -(30f64.to_radians().sin()), 30f64.to_radians().cos());
    let e1 = Vector3::new(1.0, 0.0, 0.0);
    let e2 = axis.cross(&e1);
    let at = |deg: f64| centre + (e1 * deg.to_radians().cos() + e2 * deg.to_radians().sin()) * 250.0;
    let (a, b, c) = (at(0.0), at(50.0), at(120.0));
    let z = (centre - a).normalize();
    let x = axis;
    let r1 = Matrix3::from_columns(&[x, z.cross(&x), z]);
    let [aa, bb, cc] = abc_deg(&r1);
    let script = format!(
        "{HEAD}arc {:.12},{:.12},{:.12},{aa:.12},{bb:.12},{cc:.12} {:.12},{:.12},{:.12} {:.12},{:.12},{:.12} profiles 1000\n",
        a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z
    );
    let plan = plan_from_script(&script).expect("plan");
    let centre_test = circumcentre(&a, &b, &c);
    assert!((centre_test - centre).norm() < 1e-9, "the test's own centre");
    let k = plan.targets.len() - 1;
    // Sagitta r(1 − cos(θ/2k)) ≤ 0.05 mm needs k ≥ 120° / (2 acos(1 − 0.05/250)) = 52.4 → 53.
    assert_eq!(k, 53, "chords");
    let mut total = 0;
    for (i, t) in plan.targets.iter().enumerate() {
        let (r, p) = split(&t.pose);
        assert!(((p - centre_test).norm() - 250.0).abs() < 1e-9, "target {i} at {} mm", (p - centre_test).norm()); // mm
        assert!((p - centre_test).dot(&axis).abs() < 1e-9, "in the plane");
        let tangent = axis.cross(&(p - centre_test)).normalize();
        assert!(r.column(2).dot(&tangent).abs() < 1e-12, "view ⟂ the arc at target {i}");
        assert!((r.column(2).into_owned() - (centre_test - p).normalize()).norm() < 1e-9, "still looking at the centre");
        assert!((r.column(0).into_owned() - axis).norm() < 1e-9, "laser line along the axis");
        total += t.profiles;
    }
    assert_eq!(total, 1000);
    assert!((split(&plan.targets[k].pose).1 - c).norm() < 1e-9, "ends at P3");
    // Every chord's middle within 0.05 mm of the circle, and on the straight move along a chord
    // the view is within half the chord's turn of perpendicular to it: 120° / 53 / 2 = 1.13°.
    for w in plan.targets.windows(2) {
        let ((r0, p0), (r1, p1)) = (split(&w[0].pose), split(&w[1].pose));
        let mid = (p0 + p1) / 2.0;
        let sag = 250.0 - (mid - centre_test).norm();
        assert!((0.0..=0.05).contains(&sag), "sagitta {sag} mm");
        let turn = common::angle_between_deg(&r0, &r1);
        assert!((turn - 120.0 / 53.0).abs() < 1e-9, "{turn}°");
        for r in [r0, r1] {
            let off = (r.column(2).angle(&(p1 - p0)).to_degrees() - 90.0).abs();
            assert!((off - turn / 2.0).abs() < 1e-6, "view {off}° off perpendicular to the chord");
        }
    }
}

#[test]
fn the_steel_node_family_views_the_centre_from_380_mm_with_150_mm_sweeps() {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/examples/steel-node.traj")).expect("example script");
    let plan = plan_from_script(&text).expect("plan");
    assert_eq!(plan.targets.len(), 12, "6 sweeps × (start, end)");
    let centre = Vector3::new(800.0, 0.0, 190.0);
    let mut k = 0;
    for phi in [-40f64, 0.0, 40.0] {
        for theta in [-20f64, 20.0] {
            let (r, start) = split(&plan.targets[2 * k].pose);
            let (r_end, end) = split(&plan.targets[2 * k + 1].pose);
            assert!((r - r_end).norm() < 1e-12, "one orientation per sweep");
            assert!(((end - start).norm() - 150.0).abs() < 1e-9, "sweep length"); // mm
            let middle = (start + end) / 2.0;
            assert!(((middle - centre).norm() - 380.0).abs() < 1e-9, "stand-off at the middle"); // mm
            let (p, t) = (phi.to_radians(), theta.to_radians());
            let d = Vector3::new(p.sin() * t.cos(), -t.sin(), p.cos() * t.cos());
            assert!((middle - (centre + d * 380.0)).norm() < 1e-9, "φ = {phi}, θ = {theta}");
            assert!((r.column(2).into_owned() + d).norm() < 1e-12, "looks at the centre");
            assert!(r.column(2).dot(&(end - start)).abs() < 1e-9, "view ⟂ motion");
            assert!(r.column(0).dot(&(end - start)).abs() < 1e-9, "laser line ⟂ motion");
            assert!(((start - centre).norm() - (380f64.powi(2) + 75f64.powi(2)).sqrt()).abs() < 1e-9, "ends √(380² + 75²) away");
            assert_eq!(plan.targets[2 * k + 1].profiles, 1500);
            k += 1;
        }
    }
}

#[test]
fn the_scripted_steel_node_family_is_the_twins() {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/examples/steel-node.traj")).expect("example script");
    let plan = plan_from_script(&text).expect("plan");
    let twin = swath_twin::motion::steel_node_sweeps(swath_geom::Point3::new(800.0, 0.0, 190.0)).expect("twin sweeps");
    for (k, sweep) in twin.iter().enumerate() {
        for (target, pose) in [(&plan.targets[2 * k], &sweep.start), (&plan.targets[2 * k + 1], &sweep.end)] {
            let (r, p) = split(&target.pose);
            let m = pose.to_homogeneous();
            assert!((p - pose.translation.vector).norm() < 1e-9, "sweep {k}"); // mm
            assert!((r - m.fixed_view::<3, 3>(0, 0)).norm() < 1e-12, "sweep {k}");
        }
    }
}

#[test]
fn ur_scripts_speak_metres_and_rotation_vectors() {
    // Rotation vector (π, 0, 0): looking down; positions in metres.
    let script = "convention ur\nspeed 50\ntool s 0,0,0,0,0,0\nline 0.5,-0.1,0.4,3.141592653589793,0,0 0.5,0.1,0.4 profiles 10\n";
    let plan = plan_from_script(script).expect("plan");
    let (r, p) = split(&plan.targets[1].pose);
    assert!((p - Vector3::new(500.0, 100.0, 400.0)).norm() < 1e-9); // mm
    assert!((r.column(2).into_owned() - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-12);
}
