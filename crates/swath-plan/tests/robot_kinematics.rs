//! Forward kinematics of the robot table against an independent implementation
//! (tests/fk_reference.py: screw axes for the OPW arms, UR's DH table for the UR5e; numpy, run
//! with $SWATH_PYTHON) and against the manufacturers' published figures; inverse kinematics
//! round trips over random reachable poses; the reachability check's reasons and continuity.

use std::io::Write;
use std::process::{Command, Stdio};

use nalgebra::{Matrix4, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_geom::Iso3;
use swath_plan::robot::reach::{check_plan, ReachOptions, Unreachable};
use swath_plan::robot::{Arm, ROBOTS};
use swath_plan::ResolvedTarget;

fn python_fk(robot: &str, joints: &[[f64; 6]]) -> Vec<Matrix4<f64>> {
    let python = std::env::var("SWATH_PYTHON").expect("SWATH_PYTHON must name a python with numpy (./scripts/test sets it)");
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fk_reference.py");
    let mut child = Command::new(python).arg(script).stdin(Stdio::piped()).stdout(Stdio::piped()).spawn().expect("python runs");
    let request = serde_json::json!({ "robot": robot, "joints": joints });
    child.stdin.take().expect("stdin").write_all(request.to_string().as_bytes()).expect("write");
    let out = child.wait_with_output().expect("python ends");
    assert!(out.status.success(), "fk_reference.py failed");
    let rows: Vec<[[f64; 4]; 4]> = serde_json::from_slice(&out.stdout).expect("json");
    rows.iter().map(|r| Matrix4::from_fn(|i, j| r[i][j])).collect()
}

fn random_joints(arm: &Arm, rng: &mut ChaCha8Rng) -> [f64; 6] {
    arm.limits_rad().map(|[lo, hi]| rng.random_range(lo..hi))
}

fn deg(q: [f64; 6]) -> [f64; 6] {
    q.map(f64::to_radians)
}

#[test]
fn forward_kinematics_agrees_with_the_independent_script_to_1e6_mm() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for spec in ROBOTS {
        let arm = Arm::new(spec);
        let mut joints: Vec<[f64; 6]> = (0..300).map(|_| random_joints(&arm, &mut rng)).collect();
        joints.push([0.0; 6]);
        let reference = python_fk(spec.name, &joints);
        let mut worst_mm: f64 = 0.0;
        let mut worst_rot: f64 = 0.0;
        for (q, want) in joints.iter().zip(&reference) {
            let got = arm.forward(q).expect("finite").to_homogeneous();
            worst_mm = worst_mm.max((got.fixed_view::<3, 1>(0, 3) - want.fixed_view::<3, 1>(0, 3)).norm());
            worst_rot = worst_rot.max((got.fixed_view::<3, 3>(0, 0) - want.fixed_view::<3, 3>(0, 0)).abs().max());
        }
        println!("{}: worst position {worst_mm:e} mm, worst rotation entry {worst_rot:e}", spec.name);
        assert!(worst_mm < 1e-6, "{}: {worst_mm} mm", spec.name);
        assert!(worst_rot < 1e-9, "{}: {worst_rot}", spec.name);
    }
}

fn position(arm: &Arm, q_deg: [f64; 6]) -> Vector3<f64> {
    arm.forward(&deg(q_deg)).expect("finite").translation.vector
}

fn assert_printed(got: Vector3<f64>, want: [f64; 3], step: f64) {
    for (g, w) in got.iter().zip(want) {
        assert!(((g / step).round() * step - w).abs() < 1e-9, "{got:?} vs printed {want:?}");
    }
}

#[test]
fn forward_kinematics_meets_the_datasheets() {
    // KR 30-3 HOME (A2 −90°, A3 +90°): the flange 350 + 820 + 170 forward and 815 + 850 + 145
    // up, by the dimension drawing; the reach to the wrist point is printed as 2033 mm.
    let kr = Arm::named("kr30-3").expect("table");
    assert_printed(position(&kr, [0.0, -90.0, 90.0, 0.0, 0.0, 0.0]), [1340.0, 0.0, 1810.0], 1.0);
    let a3 = (145.0f64 / 820.0).atan().to_degrees();
    let flange = kr.forward(&deg([0.0, 0.0, a3, 0.0, 0.0, 0.0])).expect("finite");
    let wrist = flange.translation.vector - (flange.rotation * Vector3::z()) * 170.0;
    assert_eq!(wrist.x.round(), 2033.0);
    assert!((wrist.z - 815.0).abs() < 1e-9);
    // IRB 2400/10 at its calibration position: tool0 at x 940, z 1455 mm.
    let abb = Arm::named("irb2400-10").expect("table");
    assert_printed(position(&abb, [0.0; 6]), [940.0, 0.0, 1455.0], 1.0);
    // UR5e at all joints 0: (a2 + a3, −(d4 + d6), d1 − d5) of UR's table, printed to 0.1 mm.
    let ur = Arm::named("ur5e").expect("table");
    assert_printed(position(&ur, [0.0; 6]), [-817.2, -232.9, 62.8], 0.1);
}

fn angle_between(a: &Iso3, b: &Iso3) -> f64 {
    (a.rotation.inverse() * b.rotation).angle()
}

#[test]
fn inverse_kinematics_round_trips_over_random_reachable_poses() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for spec in ROBOTS {
        let arm = Arm::new(spec);
        let (mut poses, mut solutions, mut worst_mm, mut worst_rad) = (0, 0, 0.0f64, 0.0f64);
        while poses < 500 {
            let q = random_joints(&arm, &mut rng);
            if q[4].sin().abs() < 0.05 {
                continue; // at the wrist singularity j4 and j6 are not unique
            }
            poses += 1;
            let t = arm.forward(&q).expect("finite");
            let all = arm.inverse(&t);
            assert!(!all.is_empty(), "{}: no solution for {q:?}", spec.name);
            let mut found_own = false;
            for s in &all {
                let back = arm.forward(s).expect("finite");
                worst_mm = worst_mm.max((back.translation.vector - t.translation.vector).norm());
                worst_rad = worst_rad.max(angle_between(&back, &t));
                let same = s
                    .iter()
                    .zip(&q)
                    .all(|(a, b)| ((a - b + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI).abs() < 1e-6);
                found_own |= same;
            }
            assert!(found_own, "{}: the generating joints {q:?} are not among {all:?}", spec.name);
            solutions += all.len();
        }
        println!("{}: {poses} poses, {solutions} solutions, worst {worst_mm:e} mm, {worst_rad:e} rad", spec.name);
        assert!(worst_mm < 1e-6 && worst_rad < 1e-6, "{}: {worst_mm} mm {worst_rad} rad", spec.name);
    }
}

fn target(base_from_tcp: Iso3) -> ResolvedTarget {
    ResolvedTarget { base_from_tcp, profiles: 0, speed_mm_s: None, tool: None, circ_aux_mm: None }
}

#[test]
fn the_check_names_every_unreachable_target_and_its_reason() {
    // Near full stretch (A3 = 13°, 3° past the stretched 9.97°) the two elbow solutions nearly
    // coincide and the shoulder-back ones are out of reach (the wrist is 1.9 m out, the arm
    // reaches 1683 mm from the shoulder, which is then 350 mm behind the base axis): every
    // solution keeps j5 near the generating one, up to the sign of a wrist flip.
    let kr = Arm::named("kr30-3").expect("table");
    let pose = |q| kr.forward(&deg(q)).expect("finite");
    let home = pose([0.0, -90.0, 90.0, 0.0, 45.0, 0.0]);
    let far = Iso3::translation(3000.0, 0.0, 1000.0) * home.rotation;
    let singular = pose([0.0, -45.0, 13.0, 0.0, 1.0, 0.0]);
    let limit = pose([0.0, -45.0, 13.0, 0.0, 130.0, 0.0]);
    let targets = [target(home), target(far), target(singular), target(limit)];
    let report = check_plan(&kr, &targets, &ReachOptions::default());
    println!("{}", serde_json::to_string_pretty(&report).expect("json"));
    assert!(!report.all_reachable);
    let reasons: Vec<(usize, &Unreachable)> = report.unreachable.iter().map(|u| (u.index, &u.detail)).collect();
    assert_eq!(reasons.len(), 3, "{reasons:?}");
    assert_eq!(reasons[0], (1, &Unreachable::OutOfReach));
    assert_eq!(reasons[1].0, 2);
    assert!(matches!(reasons[1].1, Unreachable::WristSingularity { .. }), "{reasons:?}");
    assert_eq!(reasons[2].0, 3);
    assert!(matches!(reasons[2].1, Unreachable::JointLimit { joint: 5, .. }), "{reasons:?}");
    let q0 = report.targets[0].joints_deg.expect("reachable");
    for (got, want) in q0.iter().zip([0.0, -90.0, 90.0, 0.0, 45.0, 0.0]) {
        assert!((got - want).abs() < 1e-6, "{q0:?}");
    }
}

#[test]
fn the_configuration_stays_continuous_along_a_smooth_path() {
    // A smooth joint path away from the singularity: the check must pick, at every target, the
    // joints that generated it (the nearest solution to the one before), with no flip.
    let kr = Arm::named("kr30-3").expect("table");
    let (from, to) = ([0.0, -90.0, 90.0, 0.0, 45.0, 0.0], [70.0, -60.0, 110.0, 150.0, 60.0, -200.0]);
    let path: Vec<[f64; 6]> = (0..=40).map(|i| std::array::from_fn(|j| from[j] + (to[j] - from[j]) * f64::from(i) / 40.0)).collect();
    let targets: Vec<ResolvedTarget> = path.iter().map(|q| target(kr.forward(&deg(*q)).expect("finite"))).collect();
    let report = check_plan(&kr, &targets, &ReachOptions::default());
    assert!(report.all_reachable && report.flips.is_empty(), "{:?}", report.flips);
    for (t, q) in report.targets.iter().zip(&path) {
        let got = t.joints_deg.expect("reachable");
        assert!(got.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-6), "target {}: {got:?} vs {q:?}", t.index);
    }
}

#[test]
fn a_wrist_flip_is_reported() {
    // j5 +30° then −30° at the same arm pose: the nearest solution crosses j5 = 0 (60° on j5;
    // the other wrist solution would turn j4 and j6 by 180°).
    let kr = Arm::named("kr30-3").expect("table");
    let a = kr.forward(&deg([0.0, -90.0, 90.0, 0.0, 30.0, 0.0])).expect("finite");
    let b = kr.forward(&deg([0.0, -90.0, 90.0, 0.0, -30.0, 0.0])).expect("finite");
    let report = check_plan(&kr, &[target(a), target(b)], &ReachOptions::default());
    assert!(report.all_reachable);
    assert_eq!(report.flips.len(), 1, "{:?}", report.flips);
    let f = &report.flips[0];
    assert_eq!((f.from, f.to, f.joint, f.wrist_flip), (0, 1, 5, true));
    assert!((f.jump_deg - 60.0).abs() < 1e-6, "{f:?}");
}

#[test]
fn the_tool_and_the_robot_base_enter_the_flange_pose() {
    // A tool 200 mm along the flange's z and a robot standing at x = 500 in the plan's frame:
    // the flange must come out where the independent arithmetic puts it.
    let kr = Arm::named("kr30-3").expect("table");
    let q = [10.0, -80.0, 95.0, 20.0, 40.0, 30.0];
    let robot_from_flange = kr.forward(&deg(q)).expect("finite");
    let flange_from_tcp = Iso3::translation(0.0, 0.0, 200.0);
    let base_from_robot = Iso3::translation(500.0, 0.0, 0.0);
    let base_from_tcp = base_from_robot * robot_from_flange * flange_from_tcp;
    let tool = swath_plan::ResolvedTool { name: "scanner".into(), flange_from_tcp, mass_kg: None };
    let t = ResolvedTarget { base_from_tcp, profiles: 0, speed_mm_s: None, tool: Some(tool), circ_aux_mm: None };
    let options = ReachOptions { base_from_robot, ..ReachOptions::default() };
    let report = check_plan(&kr, &[t], &options);
    let got = report.targets[0].joints_deg.expect("reachable");
    assert!(got.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6), "{got:?}");
}
