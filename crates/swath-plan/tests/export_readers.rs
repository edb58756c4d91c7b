//! Robot programs read back by small readers written here (regular expressions and this
//! file's own Euler, quaternion and rotation-vector maths — none of the writers' code), every
//! pose checked against the plan to 0.01 mm and 0.001°, every speed and tool against the
//! target's. The plan's orientations include the awkward ones: identity, looking down, B = 90°
//! (gimbal lock), exactly 180° about a diagonal (UR's θ = π), 1e-7 rad short of 180°.

mod common;

use common::{angle_between_deg, quat_wxyz, rotation_vector, split, zyx_deg};
use nalgebra::{Matrix3, Translation3, Unit, Vector3};
use regex::Regex;
use swath_geom::{Iso3, UnitQuat};
use swath_plan::export::{export, Robot};
use swath_plan::{Error, Plan, Target, Tool};

const MM: f64 = 0.01; // mm
const DEG: f64 = 0.001; // degrees
const NUM: &str = r"(-?[0-9.]+(?:[eE][-+]?[0-9]+)?)";

fn rotations() -> Vec<UnitQuat> {
    let axis = |x: f64, y: f64, z: f64| Unit::new_normalize(Vector3::new(x, y, z));
    let mut out = vec![
        UnitQuat::identity(),
        UnitQuat::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI),
        UnitQuat::from_euler_angles(0.3, std::f64::consts::FRAC_PI_2, -1.1),
        UnitQuat::from_axis_angle(&axis(1.0, 1.0, 0.0), std::f64::consts::PI),
        UnitQuat::from_axis_angle(&axis(0.3, -0.5, 0.8), std::f64::consts::PI - 1e-7),
        UnitQuat::from_axis_angle(&axis(-0.2, 0.9, 0.1), -2.5),
    ];
    let mut seed: u64 = 7;
    let mut next = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..10 {
        out.push(UnitQuat::from_axis_angle(&axis(next() - 0.5, next() - 0.5, next() - 0.5), 6.0 * next() - 3.0));
    }
    out
}

fn plan() -> Plan {
    let scanner = Tool::new("scanner", &Iso3::from_parts(Translation3::new(0.0, 0.0, 100.0), UnitQuat::identity()), Some(1.2));
    let torch =
        Tool::new("torch", &Iso3::from_parts(Translation3::new(12.5, -3.0, 250.0), UnitQuat::from_euler_angles(0.0, 0.4, 0.2)), Some(2.0));
    let targets = rotations()
        .iter()
        .enumerate()
        .map(|(i, q)| {
            let k = i as f64;
            let base_from_tcp = Iso3::from_parts(Translation3::new(400.0 + 10.0 * k, -150.0 + 7.3 * k, 300.0 - 4.1 * k), *q);
            let tool = if i < 8 { scanner.clone() } else { torch.clone() };
            Target::new(&base_from_tcp, (i as u64) * 10, Some(if i % 3 == 0 { 80.0 } else { 125.5 }), Some(tool))
        })
        .collect();
    Plan { targets }
}

fn check_pose(what: &str, r: &Matrix3<f64>, p: &Vector3<f64>, pose: &[[f64; 4]; 4]) {
    let (r_plan, p_plan) = split(pose);
    let dp = (p - p_plan).norm();
    let da = angle_between_deg(r, &r_plan);
    assert!(dp <= MM && da <= DEG, "{what}: {dp:.6} mm, {da:.6}° from the plan");
}

fn nums(caps: &regex::Captures, from: usize, n: usize) -> Vec<f64> {
    (from..from + n).map(|k| caps[k].parse::<f64>().expect("number")).collect()
}

fn file<'a>(files: &'a [swath_plan::export::ProgramFile], name: &str) -> &'a str {
    &files.iter().find(|f| f.name == name).unwrap_or_else(|| panic!("{name} written")).text
}

#[test]
fn krl_frames_reproduce_the_plan() {
    let plan = plan();
    let files = export(&plan, Robot::Krl).expect("krl");
    let (src, dat) = (file(&files, "swath_plan.src"), file(&files, "swath_plan.dat"));
    let frame_re = Regex::new(&format!(r"DECL FRAME (\w+)=\{{X {NUM},Y {NUM},Z {NUM},A {NUM},B {NUM},C {NUM}\}}")).expect("re");
    let frames: std::collections::HashMap<String, (Matrix3<f64>, Vector3<f64>)> = frame_re
        .captures_iter(dat)
        .map(|c| {
            let v = nums(&c, 2, 6);
            (c[1].to_string(), (zyx_deg(v[3], v[4], v[5]), Vector3::new(v[0], v[1], v[2])))
        })
        .collect();
    let base = &frames["BASE_PLAN"];
    assert!(base.1.norm() == 0.0 && angle_between_deg(&base.0, &Matrix3::identity()) == 0.0);
    assert!(src.contains("$BASE = BASE_PLAN"));
    let (mut tool, mut vel, mut k) = (String::new(), f64::NAN, 0);
    for line in src.lines().map(str::trim) {
        if let Some(t) = line.strip_prefix("$TOOL = ") {
            tool = t.split_whitespace().next().expect("tool").to_string();
        } else if let Some(v) = line.strip_prefix("$VEL.CP = ") {
            vel = v.split_whitespace().next().expect("vel").parse().expect("m/s");
        } else if let Some(name) = line.strip_prefix("LIN ") {
            let name = name.split_whitespace().next().expect("frame");
            let target = &plan.targets[k];
            let (r, p) = &frames[name];
            check_pose(&format!("KRL {name}"), r, p, &target.pose);
            assert!((vel - target.speed_mm_s.expect("speed") / 1000.0).abs() < 1e-9, "{name}: $VEL.CP {vel} m/s");
            let (rt, pt) = &frames[&tool];
            check_pose(&format!("KRL {tool}"), rt, pt, &target.tool.as_ref().expect("tool").flange_from_tcp);
            k += 1;
        }
    }
    assert_eq!(k, plan.targets.len(), "one LIN per target");
}

#[test]
fn rapid_robtargets_reproduce_the_plan() {
    let plan = plan();
    let files = export(&plan, Robot::Rapid).expect("rapid");
    let text = file(&files, "swath_plan.mod");
    let q = format!(r"\[{NUM},{NUM},{NUM}\],\[{NUM},{NUM},{NUM},{NUM}\]");
    let tool_re = Regex::new(&format!(r"PERS tooldata (\w+):=\[TRUE,\[{q}\],\[{NUM},")).expect("re");
    let target_re = Regex::new(&format!(r"CONST robtarget (\w+):=\[{q},\[0,0,0,0\]")).expect("re");
    let speed_re = Regex::new(&format!(r"CONST speeddata (\w+):=\[{NUM},")).expect("re");
    let move_re = Regex::new(r"MoveL (\w+), (\w+), fine, (\w+) \\WObj:=wobj0;").expect("re");
    let pose = |c: &regex::Captures| {
        let v = nums(c, 2, 7);
        (quat_wxyz(v[3], v[4], v[5], v[6]), Vector3::new(v[0], v[1], v[2]))
    };
    let tools: std::collections::HashMap<String, (Matrix3<f64>, Vector3<f64>, f64)> = tool_re
        .captures_iter(text)
        .map(|c| {
            let (r, p) = pose(&c);
            (c[1].to_string(), (r, p, c[9].parse().expect("mass")))
        })
        .collect();
    let targets: std::collections::HashMap<String, (Matrix3<f64>, Vector3<f64>)> =
        target_re.captures_iter(text).map(|c| (c[1].to_string(), pose(&c))).collect();
    let speeds: std::collections::HashMap<String, f64> =
        speed_re.captures_iter(text).map(|c| (c[1].to_string(), c[2].parse().expect("v"))).collect();
    assert!(text.contains("ConfL \\Off;"));
    let moves: Vec<regex::Captures> = move_re.captures_iter(text).collect();
    assert_eq!(moves.len(), plan.targets.len(), "one MoveL per target");
    for (m, target) in moves.iter().zip(&plan.targets) {
        let (r, p) = &targets[&m[1]];
        check_pose(&format!("RAPID {}", &m[1]), r, p, &target.pose);
        assert_eq!(speeds[&m[2]], target.speed_mm_s.expect("speed"));
        let (rt, pt, mass) = &tools[&m[3]];
        let tool = target.tool.as_ref().expect("tool");
        check_pose(&format!("RAPID {}", &m[3]), rt, pt, &tool.flange_from_tcp);
        assert_eq!(Some(*mass), tool.mass_kg);
    }
}

#[test]
fn urscript_moves_reproduce_the_plan_in_metres_and_rotation_vectors() {
    let plan = plan();
    let files = export(&plan, Robot::Urscript).expect("urscript");
    let text = file(&files, "swath_plan.script");
    let p6 = format!(r"p\[{NUM}, {NUM}, {NUM}, {NUM}, {NUM}, {NUM}\]");
    let tcp_re = Regex::new(&format!(r"^\s*set_tcp\({p6}\)")).expect("re");
    let move_re = Regex::new(&format!(r"^\s*movel\({p6}, a={NUM}, v={NUM}\)")).expect("re");
    let pose = |c: &regex::Captures| {
        let v = nums(c, 1, 6);
        (rotation_vector(Vector3::new(v[3], v[4], v[5])), Vector3::new(v[0], v[1], v[2]) * 1000.0)
    };
    let mut tcp = None;
    let mut k = 0;
    for line in text.lines() {
        if let Some(c) = tcp_re.captures(line) {
            tcp = Some(pose(&c));
        } else if let Some(c) = move_re.captures(line) {
            let target = &plan.targets[k];
            let (r, p) = pose(&c);
            check_pose(&format!("URScript movel {k}"), &r, &p, &target.pose);
            let v: f64 = c[8].parse().expect("v");
            assert!((v - target.speed_mm_s.expect("speed") / 1000.0).abs() < 1e-9, "v = {v} m/s");
            let (rt, pt) = tcp.as_ref().expect("set_tcp before movel");
            check_pose("URScript set_tcp", rt, pt, &target.tool.as_ref().expect("tool").flange_from_tcp);
            k += 1;
        }
    }
    assert_eq!(k, plan.targets.len(), "one movel per target");
    // θ = π exactly stays exact: the rotation vector's length is π to rounding.
    let c = text.lines().filter_map(|l| move_re.captures(l)).nth(3).expect("4th movel");
    let v: Vector3<f64> = Vector3::new(c[4].parse().expect("rx"), c[5].parse().expect("ry"), c[6].parse().expect("rz"));
    assert!((v.norm() - std::f64::consts::PI).abs() < 1e-9, "|v| = {}", v.norm());
}

#[test]
fn fanuc_positions_reproduce_the_plan() {
    let plan = plan();
    let files = export(&plan, Robot::Fanuc).expect("fanuc");
    let text = file(&files, "swath_plan.ls");
    let pos_re = Regex::new(&format!(
        r"(?s)P\[(\d+)\]\{{\s*GP1:\s*UF : 0, UT : (\d+),\s*CONFIG : '[^']*',\s*X = {NUM}\s+mm,\s*Y = {NUM}\s+mm,\s*Z = {NUM}\s+mm,\s*W = {NUM} deg,\s*P = {NUM} deg,\s*R = {NUM} deg\s*\}};"
    ))
    .expect("re");
    let tool_re = Regex::new(&format!(r"! UTOOL (\d+): \w+ = X {NUM}, Y {NUM}, Z {NUM} mm, W {NUM}, P {NUM}, R {NUM} deg")).expect("re");
    let move_re = Regex::new(r"^\s*\d+:\s+L P\[(\d+)\] (\d+)mm/sec FINE").expect("re");
    let wpr = |c: &regex::Captures, from: usize| {
        let v = nums(c, from, 6);
        (zyx_deg(v[5], v[4], v[3]), Vector3::new(v[0], v[1], v[2]))
    };
    let positions: std::collections::HashMap<usize, (usize, Matrix3<f64>, Vector3<f64>)> = pos_re
        .captures_iter(text)
        .map(|c| {
            let (r, p) = wpr(&c, 3);
            (c[1].parse().expect("index"), (c[2].parse().expect("ut"), r, p))
        })
        .collect();
    let tools: std::collections::HashMap<usize, (Matrix3<f64>, Vector3<f64>)> =
        tool_re.captures_iter(text).map(|c| (c[1].parse().expect("tool"), wpr(&c, 2))).collect();
    let moves: Vec<(usize, f64)> =
        text.lines().filter_map(|l| move_re.captures(l)).map(|c| (c[1].parse().expect("p"), c[2].parse().expect("v"))).collect();
    assert_eq!(moves.len(), plan.targets.len(), "one L per target");
    for ((index, speed), target) in moves.iter().zip(&plan.targets) {
        let (ut, r, p) = &positions[index];
        check_pose(&format!("FANUC P[{index}]"), r, p, &target.pose);
        assert_eq!(*speed, target.speed_mm_s.expect("speed").round());
        let (rt, pt) = &tools[ut];
        check_pose(&format!("FANUC UTOOL {ut}"), rt, pt, &target.tool.as_ref().expect("tool").flange_from_tcp);
    }
}

#[test]
fn csv_rows_reproduce_the_plan() {
    let plan = plan();
    let files = export(&plan, Robot::Csv).expect("csv");
    let text = file(&files, "swath_plan.csv");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("index,x_mm,y_mm,z_mm,qw,qx,qy,qz,profiles,speed_mm_s,tool"));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), plan.targets.len());
    for (row, target) in rows.iter().zip(&plan.targets) {
        let v: Vec<f64> = row[1..8].iter().map(|s| s.parse().expect("number")).collect();
        check_pose(&format!("CSV row {}", row[0]), &quat_wxyz(v[3], v[4], v[5], v[6]), &Vector3::new(v[0], v[1], v[2]), &target.pose);
        assert_eq!(row[8].parse::<u64>().expect("profiles"), target.profiles);
        assert_eq!(row[9].parse::<f64>().ok(), target.speed_mm_s);
        assert_eq!(row[10], target.tool.as_ref().expect("tool").name);
    }
}

#[test]
fn a_plan_without_speed_tool_or_mass_is_refused_for_robots() {
    let mut plan = plan();
    plan.targets[2].speed_mm_s = None;
    let err = export(&plan, Robot::Krl).expect_err("no speed");
    assert!(matches!(err, Error::Export { .. }) && err.to_string().contains("KRL program: target 2 has no speed_mm_s"), "{err}");
    assert!(export(&plan, Robot::Csv).is_ok(), "CSV takes a plan without speeds");
    let mut plan = self::plan();
    plan.targets[0].tool = None;
    let err = export(&plan, Robot::Urscript).expect_err("no tool");
    assert!(err.to_string().contains("URScript program: target 0 has no tool"), "{err}");
    let mut plan = self::plan();
    if let Some(t) = plan.targets[9].tool.as_mut() {
        t.mass_kg = None;
    }
    let err = export(&plan, Robot::Rapid).expect_err("no mass");
    assert!(err.to_string().contains("RAPID program: tool 'torch' has no mass"), "{err}");
    let mut plan = self::plan();
    plan.targets[4].pose[3][3] = 2.0;
    let err = export(&plan, Robot::Fanuc).expect_err("not rigid");
    assert!(err.to_string().starts_with("PLAN.json: targets[4].pose: "), "{err}");
}

#[test]
fn krl_in_a_base_declares_it_and_keeps_the_plans_frames() {
    let plan = plan();
    let robot_from_base = Iso3::from_parts(Translation3::new(600.0, -25.0, 100.0), UnitQuat::from_euler_angles(0.0, 0.0, 0.5));
    let files = swath_plan::export::export_krl_in_base(&plan, &robot_from_base).expect("krl");
    let plain = export(&plan, Robot::Krl).expect("krl");
    let frame_re = Regex::new(&format!(r"DECL FRAME BASE_PLAN=\{{X {NUM},Y {NUM},Z {NUM},A {NUM},B {NUM},C {NUM}\}}")).expect("re");
    let dat = file(&files, "swath_plan.dat");
    let c = frame_re.captures(dat).expect("BASE_PLAN");
    let v = nums(&c, 1, 6);
    let want = robot_from_base.to_homogeneous();
    assert!((Vector3::new(v[0], v[1], v[2]) - Vector3::new(600.0, -25.0, 100.0)).norm() < MM, "{v:?}");
    let r: Matrix3<f64> = want.fixed_view::<3, 3>(0, 0).into();
    assert!(angle_between_deg(&zyx_deg(v[3], v[4], v[5]), &r) < DEG, "{v:?}");
    // Everything but BASE_PLAN is as without a base: the targets stay in the plan's frame.
    let strip = |text: &str| text.lines().filter(|l| !l.contains("BASE_PLAN=")).collect::<Vec<_>>().join("\n");
    assert_eq!(strip(dat), strip(file(&plain, "swath_plan.dat")));
    assert_eq!(file(&files, "swath_plan.src"), file(&plain, "swath_plan.src"));
}

/// An arc scripted through three points becomes CIRC moves in KRL: read back here, every end
/// frame is the plan's target (0.01 mm, 0.001°), every auxiliary point the plan's, on the circle
/// through the three scripted points (its centre and radius computed here) and equally far from
/// the move's two ends; the line before it stays LIN.
#[test]
fn krl_writes_an_arc_as_circ_moves_through_points_on_the_circle() {
    let script = "convention kuka\nspeed 50\ntool scanner 0,0,100,0,0,0\n\
                  line 700,-100,300,0,0,180 800,-100,300 profiles 10\n\
                  arc 800,-100,300,0,0,180 900,0,300 800,100,300 profiles 40 segments 4\n";
    let plan = swath_plan::plan_from_script(script).expect("plan");
    let files = export(&plan, Robot::Krl).expect("krl");
    let (src, dat) = (file(&files, "swath_plan.src"), file(&files, "swath_plan.dat"));
    let frame_re = Regex::new(&format!(r"DECL FRAME (\w+)=\{{X {NUM},Y {NUM},Z {NUM},A {NUM},B {NUM},C {NUM}\}}")).expect("re");
    let frames: std::collections::HashMap<String, (Matrix3<f64>, Vector3<f64>)> = frame_re
        .captures_iter(dat)
        .map(|c| {
            let v = nums(&c, 2, 6);
            (c[1].to_string(), (zyx_deg(v[3], v[4], v[5]), Vector3::new(v[0], v[1], v[2])))
        })
        .collect();
    // The circle through (800, −100), (900, 0), (800, 100) at z = 300: centre (800, 0), r 100.
    let (centre, radius) = (Vector3::new(800.0, 0.0, 300.0), 100.0);
    let (mut lins, mut circs) = (0, 0);
    let moves: Vec<&str> = src.lines().map(str::trim).filter(|l| l.starts_with("LIN ") || l.starts_with("CIRC ")).collect();
    assert_eq!(moves.len(), plan.targets.len());
    for (k, line) in moves.iter().enumerate() {
        let target = &plan.targets[k];
        let words: Vec<&str> = line.split([' ', ',']).filter(|w| !w.is_empty()).collect();
        if words[0] == "LIN" {
            lins += 1;
            let (r, p) = &frames[words[1]];
            check_pose(&format!("KRL {}", words[1]), r, p, &target.pose);
            assert!(target.aux_mm.is_none());
            continue;
        }
        circs += 1;
        let (aux, end) = (words[1], words[2]);
        let (r, p) = &frames[end];
        check_pose(&format!("KRL {end}"), r, p, &target.pose);
        let a = frames[aux].1;
        let want = target.aux_mm.expect("aux");
        assert!((0..3).all(|i| (a[i] - want[i]).abs() < MM), "{aux}: {a:?} vs {want:?}");
        assert!(((a - centre).norm() - radius).abs() < MM, "{aux} on the circle: {}", (a - centre).norm());
        let previous = &plan.targets[k - 1].pose;
        let start = Vector3::new(previous[0][3], previous[1][3], previous[2][3]);
        assert!(((a - start).norm() - (a - p).norm()).abs() < MM, "{aux} halfway along the move");
    }
    assert_eq!((lins, circs), (3, 4), "the line's two targets and the arc's P1 (where the line ends) LIN, its four chords CIRC");
}
