//! The collision check against ground truth by construction: a sensor box held a known height
//! above (or into) a flat part, a move whose middle passes through a pillar, clearances and
//! margins against closed-form distances, and bad bodies refused.

use nalgebra::{Translation3, UnitQuaternion, Vector3};
use swath_geom::Iso3;
use swath_mesh::TriMesh;
use swath_plan::collision::{check_collisions, Attach, Body, CollisionOptions, Obstacle};
use swath_plan::robot::reach::{CollisionAt, Unreachable};
use swath_plan::{ResolvedTarget, ResolvedTool};

/// A 400 × 400 mm square in the plane z = 0 centred at (800, 0): two triangles.
fn floor() -> TriMesh {
    TriMesh {
        vertices: vec![[600.0, -200.0, 0.0], [1000.0, -200.0, 0.0], [1000.0, 200.0, 0.0], [600.0, 200.0, 0.0]],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        vertex_normals: None,
    }
}

/// The TCP looking straight down (tool z = −base z) at (x, y, z).
fn down_at(x: f64, y: f64, z: f64) -> Iso3 {
    Iso3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI))
}

fn target(pose: Iso3, tool: Option<Iso3>) -> ResolvedTarget {
    ResolvedTarget {
        base_from_tcp: pose,
        profiles: 0,
        speed_mm_s: None,
        tool: tool.map(|t| ResolvedTool { name: "t".into(), flange_from_tcp: t, mass_kg: None }),
        circ_aux_mm: None,
    }
}

/// The sensor housing: 70 × 150 × 100 mm, its window face 100 mm out along flange z.
fn sensor() -> Body {
    Body::cuboid("sensor", Attach::Flange, Iso3::translation(0.0, 0.0, 50.0), [70.0, 150.0, 100.0]).expect("body")
}

#[test]
fn a_sensor_box_dipping_into_the_part_is_reported_with_its_depth_and_one_above_with_its_clearance() {
    let part = Obstacle::mesh("part", &floor()).expect("part");
    // Flange at z = h looking down: the window face (flange z = 100) is at base z = h − 100.
    let targets = [target(down_at(800.0, 0.0, 104.0), None), target(down_at(800.0, 0.0, 98.5), None)];
    let options = CollisionOptions { step_mm: 0.5, ..CollisionOptions::default() };
    let report = check_collisions(&[sensor()], &[part], &targets[..1], &options);
    assert!(report.collisions.is_empty(), "{:?}", report.collisions);
    let clearance = report.target_clearance_mm[0].expect("within 25 mm");
    println!("clearance 4 mm above: {clearance}");
    assert!((clearance - 4.0).abs() < 1e-9, "{clearance}");
    let report = check_collisions(&[sensor()], &[Obstacle::mesh("part", &floor()).expect("part")], &targets, &options);
    let at_1: Vec<_> = report.collisions.iter().filter(|c| c.index == 1).collect();
    assert!(!at_1.is_empty(), "{:?}", report.collisions);
    let own = at_1.iter().find(|c| matches!(&c.detail, Unreachable::Collision(at) if at.between.is_none())).expect("the target itself");
    let Unreachable::Collision(at) = &own.detail else { unreachable!() };
    let CollisionAt { body, obstacle, distance_mm, point, .. } = at.as_ref();
    println!("{}", own.reason);
    assert_eq!((body.as_str(), obstacle.as_str()), ("sensor", "part"));
    assert!((distance_mm + 1.5).abs() < 1e-9, "1.5 mm deep: {distance_mm}");
    assert!(point[2].abs() < 1e-9 && (point[0] - 800.0).abs() < 1e-6, "{point:?}");
    assert!(
        own.reason.starts_with("collision: sensor with part at (800.0, 0.0, 0.0)") && own.reason.ends_with("1.50 mm deep"),
        "{}",
        own.reason
    );
    // The move 0 → 1 crosses z = 0 at 4/5.5 of the way: reported on the move, the worst pose
    // the last sample before the target (1.5 mm · (1 − 1/11) deep at 0.5 mm steps: 11 steps).
    let on_move = at_1.iter().find(|c| matches!(&c.detail, Unreachable::Collision(at) if at.between == Some([0, 1]))).expect("the move");
    let Unreachable::Collision(at) = &on_move.detail else { unreachable!() };
    let CollisionAt { distance_mm, fraction, .. } = at.as_ref();
    assert!((distance_mm + (5.5 * 10.0 / 11.0 - 4.0)).abs() < 1e-9, "{distance_mm}");
    assert!((fraction.expect("fraction") - 10.0 / 11.0).abs() < 1e-12);
}

#[test]
fn a_move_through_a_pillar_is_caught_between_two_clear_targets() {
    // A pillar 20 × 20 × 300 mm at x = 800; the sensor passes 150 mm above the floor, its
    // housing from z = 50 to z = 150 (flange at 150 looking down, window at 50).
    let pillar = Obstacle::cuboid("pillar", Iso3::translation(800.0, 0.0, 150.0), [20.0, 20.0, 300.0]).expect("pillar");
    let targets = [target(down_at(650.0, 0.0, 150.0), None), target(down_at(950.0, 0.0, 150.0), None)];
    let report = check_collisions(&[sensor()], &[pillar], &targets, &CollisionOptions::default());
    assert_eq!(report.collisions.len(), 1, "{:?}", report.collisions);
    let c = &report.collisions[0];
    assert_eq!(c.index, 1);
    let Unreachable::Collision(at) = &c.detail else { panic!("{c:?}") };
    let CollisionAt { between, fraction, distance_mm, obstacle, .. } = at.as_ref();
    assert_eq!((*between, obstacle.as_str()), (Some([0, 1]), "pillar"));
    // Deepest where the 70 mm housing straddles the 20 mm pillar: the pillar centre under the
    // flange, depth = the smaller push sideways, 35 + 10 = 45 mm (x) vs 75 + 10 (y).
    println!("{}", c.reason);
    assert!((fraction.expect("f") - 0.5).abs() < 1e-9 && (distance_mm + 45.0).abs() < 1e-9, "{fraction:?} {distance_mm}");
    // Clear targets: 150 − 35 − 10 = 105 mm away, beyond the 25 mm looked at.
    assert_eq!(report.target_clearance_mm, vec![None, None]);
    assert_eq!(report.poses_checked, 2 + 149, "300 mm at 2 mm steps: 149 samples between");
}

#[test]
fn a_margin_turns_a_near_miss_into_a_collision_and_a_tilted_box_keeps_its_corner_distance() {
    let targets = [target(down_at(800.0, 0.0, 103.0), None)];
    let strict = CollisionOptions { margin_mm: 5.0, ..CollisionOptions::default() };
    let report = check_collisions(&[sensor()], &[Obstacle::mesh("part", &floor()).expect("m")], &targets, &strict);
    assert_eq!(report.collisions.len(), 1);
    assert!(report.collisions[0].reason.ends_with("3.00 mm clearance < 5 mm margin"), "{}", report.collisions[0].reason);
    // Tilt the tool 30° about its x (the laser line): the lowest point of a box turned about x
    // is centre_z − (h_y sin θ + h_z cos θ), its centre 50 mm along the tilted flange z.
    let theta = 30f64.to_radians();
    let tilt = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI + theta);
    let flange_z = 140.0;
    let pose = Iso3::from_parts(Translation3::new(800.0, 0.0, flange_z), tilt);
    let centre_z = flange_z - 50.0 * theta.cos();
    let lowest = centre_z - (75.0 * theta.sin() + 50.0 * theta.cos());
    let report =
        check_collisions(&[sensor()], &[Obstacle::mesh("part", &floor()).expect("m")], &[target(pose, None)], &CollisionOptions::default());
    let got = report.target_clearance_mm[0].expect("near");
    println!("tilted clearance {got} (closed form {lowest})");
    assert!((got - lowest).abs() < 1e-9, "{got} vs {lowest}");
}

#[test]
fn a_body_on_the_tcp_moves_with_the_tool_and_a_box_inside_an_obstacle_collides() {
    // A torch 300 mm long: TCP 300 mm out along flange z; its nozzle box 20 mm wide ends
    // 10 mm before the TCP.
    let nozzle = Body::cuboid("torch", Attach::Tcp, Iso3::translation(0.0, 0.0, -60.0), [20.0, 20.0, 100.0]).expect("nozzle");
    let tool = Some(Iso3::translation(0.0, 0.0, 300.0));
    let report = check_collisions(
        std::slice::from_ref(&nozzle),
        &[Obstacle::mesh("part", &floor()).expect("m")],
        &[target(down_at(800.0, 0.0, 2.0), tool)],
        &CollisionOptions::default(),
    );
    assert!((report.target_clearance_mm[0].expect("near") - 12.0).abs() < 1e-9);
    let block = Obstacle::cuboid("block", Iso3::translation(800.0, 0.0, 0.0), [500.0, 500.0, 500.0]).expect("block");
    let report = check_collisions(&[nozzle], &[block], &[target(down_at(800.0, 0.0, 0.0), tool)], &CollisionOptions::default());
    assert_eq!(report.collisions.len(), 1);
    let Unreachable::Collision(at) = &report.collisions[0].detail else { panic!() };
    let distance_mm = at.distance_mm;
    // Wholly inside (base z 10..110 in a block reaching z = 250): the push that parts them is
    // up through the top, 250 − 10 = 240 mm (sideways it would be 250 + 10).
    assert!((distance_mm + 240.0).abs() < 1e-9, "{distance_mm}");
}

#[test]
fn bad_bodies_are_refused_with_their_name() {
    let e = Body::cuboid("sensor", Attach::Flange, Iso3::identity(), [10.0, -1.0, 10.0]).expect_err("negative").to_string();
    assert!(e.contains("sensor.size_mm") && e.contains("-1"), "{e}");
    let e = Obstacle::cuboid("table", Iso3::identity(), [f64::NAN, 1.0, 1.0]).expect_err("nan").to_string();
    assert!(e.contains("table.size_mm") && e.contains("NaN"), "{e}");
    let bad_pose = Iso3::translation(f64::NAN, 0.0, 0.0);
    assert!(Body::cuboid("s", Attach::Tcp, bad_pose, [1.0; 3]).expect_err("pose").to_string().contains("s.frame"));
    assert!(Obstacle::mesh("part", &TriMesh::default()).expect_err("empty").to_string().contains("part.mesh"));
}

#[test]
fn a_circ_move_is_sampled_on_its_circle_and_clears_a_post_its_chord_would_hit() {
    // From (700, 0) over (800, 100) to (900, 0): the chord runs through a 10 × 10 mm post at
    // (800, 0); on the circle (r 100) the housing (±35 in x, ±75 in y) is over the post's x
    // only where |100 cos φ| < 40, i.e. where its centre is ≥ 91.6 mm out in y: clear of the
    // post (it needs < 80).
    let post = || Obstacle::cuboid("post", Iso3::translation(800.0, 0.0, 150.0), [10.0, 10.0, 300.0]).expect("post");
    let (a, mut b) = (target(down_at(700.0, 0.0, 150.0), None), target(down_at(900.0, 0.0, 150.0), None));
    let straight = check_collisions(&[sensor()], &[post()], &[a.clone(), b.clone()], &CollisionOptions::default());
    assert_eq!(straight.collisions.len(), 1, "the chord hits the post");
    b.circ_aux_mm = Some([800.0, 100.0, 150.0]);
    let arc = check_collisions(&[sensor()], &[post()], &[a, b], &CollisionOptions::default());
    assert!(arc.collisions.is_empty(), "{:?}", arc.collisions);
    // π · 100 = 314.2 mm of arc at 2 mm steps: 158 steps, 157 samples between the targets.
    assert_eq!(arc.poses_checked, 2 + 157);
}
