//! Polishing paths against independent maths: a synthetic disc and rectangle whose true rims
//! are known. Every tool centre must be R − offset from the true rim (the distance to a circle
//! |c − o| − r; to an axis-aligned rectangle hypot(max(|dx| − a, 0), max(|dy| − b, 0))), at the
//! rim height, tool axis down, the contacts clockwise about the centre.

use std::f64::consts::{PI, TAU};

use swath_plan::path_target::{PathTarget, Role};
use swath_plan::polish::input::{read_part, PartRim};
use swath_plan::polish::{polish_plan, PolishOptions};
use swath_plan::Tool;

const R: f64 = 30.0;
const OFFSET: f64 = 0.5;
const D: f64 = R - OFFSET;

fn options() -> PolishOptions {
    PolishOptions {
        tool_radius_mm: R,
        contact_offset_mm: OFFSET,
        normal_window_mm: 0.0,
        chord_tolerance_mm: 0.01,
        approach_mm: 20.0,
        speed_mm_s: 20.0,
        approach_speed_mm_s: 100.0,
        tool: Tool::new("polisher", &nalgebra::Isometry3::identity(), Some(2.0)),
    }
}

fn xyz(t: &PathTarget) -> [f64; 3] {
    [t.target.pose[0][3], t.target.pose[1][3], t.target.pose[2][3]]
}

fn polish_targets(targets: &[PathTarget]) -> Vec<&PathTarget> {
    targets.iter().filter(|t| t.role == Role::Polish).collect()
}

/// The signed turn about `o` from one contact to the next, summed: −2π for once clockwise.
fn total_turn(points: &[[f64; 3]], o: [f64; 2]) -> (f64, bool) {
    let angle = |p: &[f64; 3]| (p[1] - o[1]).atan2(p[0] - o[0]);
    let steps: Vec<f64> = points.windows(2).map(|w| (angle(&w[1]) - angle(&w[0]) + PI).rem_euclid(TAU) - PI).collect();
    (steps.iter().sum(), steps.iter().all(|s| *s <= 1e-12))
}

#[test]
fn disc_every_centre_r_minus_offset_from_the_circle_clockwise_at_rim_height() {
    let (o, r, h) = ([412.0, -37.5], 100.0, 14.25);
    // Clockwise from above: angles decreasing, every 2°.
    let border: Vec<[f64; 2]> =
        (0..180).map(|k| (-2.0 * f64::from(k)).to_radians()).map(|a| [o[0] + r * a.cos(), o[1] + r * a.sin()]).collect();
    let rim = PartRim { center: o, border, border_height_mm: h };
    let plan = polish_plan(1, &rim, &options()).expect("plan");
    let contacts = polish_targets(&plan.targets);
    assert_eq!(contacts.len(), 181, "every border point and back to the first");
    let worst = contacts.iter().map(|t| ((xyz(t)[0] - o[0]).hypot(xyz(t)[1] - o[1]) - r - D).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-9, "centre distance error {worst} mm");
    assert!(contacts.iter().all(|t| xyz(t)[2] == h), "at the rim height");
    let pts: Vec<[f64; 3]> = contacts.iter().map(|t| xyz(t)).collect();
    let (turn, monotone) = total_turn(&pts, o);
    assert!(monotone && (turn + TAU).abs() < 1e-9, "once round clockwise: {turn}");
    for t in &plan.targets {
        let p = &t.target.pose;
        assert_eq!([p[0][2], p[1][2], p[2][2]], [0.0, 0.0, -1.0], "tool axis vertical, pointing down");
    }
    let (first, last) = (&plan.targets[0], plan.targets.last().expect("retreat"));
    assert_eq!((first.role, last.role), (Role::Approach, Role::Retreat));
    let a = xyz(first);
    assert!(((a[0] - o[0]).hypot(a[1] - o[1]) - (r + D + 20.0)).abs() < 1e-9, "approach 20 mm further out");
    assert_eq!(plan.pushed, 0);
}

#[test]
fn jittered_disc_centres_between_the_circle_and_its_chords() {
    // Uneven spacing (2° ± up to 1.2°). The rim polygon lies inside the circle, within the
    // largest sagitta r(1 − cos(Δmax/2)) of it, and every centre is d from the polygon: so its
    // distance to the circle is in [d − sagitta, d].
    let (o, r) = ([0.0, 0.0], 100.0);
    let angles: Vec<f64> =
        (0..180).map(|k| -2.0 * f64::from(k) + if k % 2 == 0 { 0.6 } else { -0.6 } * f64::from(k % 3)).map(f64::to_radians).collect();
    let n = angles.len();
    let widest = (0..n).map(|k| (angles[k] - angles[(k + 1) % n]).rem_euclid(TAU)).fold(0.0, f64::max);
    let sagitta = r * (1.0 - (0.5 * widest).cos());
    let border: Vec<[f64; 2]> = angles.iter().map(|a| [r * a.cos(), r * a.sin()]).collect();
    let plan = polish_plan(1, &PartRim { center: o, border, border_height_mm: 5.0 }, &options()).expect("plan");
    let gaps: Vec<f64> = polish_targets(&plan.targets).iter().map(|t| xyz(t)[0].hypot(xyz(t)[1]) - r).collect();
    let (lo, hi) = gaps.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), g| (a.min(*g), b.max(*g)));
    assert!(lo >= D - sagitta - 1e-9 && hi <= D + 1e-9, "[{lo}, {hi}] against [{}, {D}]", D - sagitta);
    assert!(plan.worst_distance_error_mm < 1e-9);
}

#[test]
fn rectangle_every_centre_and_every_chord_r_minus_offset_from_the_true_rim() {
    let (o, a, b, h) = ([250.0, 80.0], 60.0, 35.0, 9.5); // half sizes
    let dist = |p: [f64; 3]| ((p[0] - o[0]).abs() - a).max(0.0).hypot(((p[1] - o[1]).abs() - b).max(0.0));
    // Clockwise from above, corners included, 5 mm steps: top edge left → right, right edge
    // down, bottom right → left, left up.
    let corners = [[-a, b], [a, b], [a, -b], [-a, -b]];
    let mut border = Vec::new();
    for k in 0..4 {
        let (p, q) = (corners[k], corners[(k + 1) % 4]);
        let n = ((q[0] - p[0]).abs() + (q[1] - p[1]).abs()) / 5.0;
        for s in 0..n as usize {
            let f = s as f64 / n;
            border.push([o[0] + p[0] + f * (q[0] - p[0]), o[1] + p[1] + f * (q[1] - p[1])]);
        }
    }
    let plan = polish_plan(1, &PartRim { center: o, border: border.clone(), border_height_mm: h }, &options()).expect("plan");
    let contacts = polish_targets(&plan.targets);
    assert!(plan.contacts > border.len() + 4 * 8, "each corner rolled: {} contacts", plan.contacts);
    let worst = contacts.iter().map(|t| (dist(xyz(t)) - D).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-9, "centre distance error {worst} mm");
    // Between centres the tool moves straight: at most the chord tolerance closer.
    let sag = 0.01;
    for w in contacts.windows(2) {
        let (p, q) = (xyz(w[0]), xyz(w[1]));
        let mid = dist([0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.0]);
        assert!(mid <= D + 1e-9 && mid >= D - sag - 1e-9, "chord middle at {mid} mm");
    }
    let pts: Vec<[f64; 3]> = contacts.iter().map(|t| xyz(t)).collect();
    let (turn, monotone) = total_turn(&pts, o);
    assert!(monotone && (turn + TAU).abs() < 1e-9, "once round clockwise: {turn}");
    assert!(contacts.iter().all(|t| xyz(t)[2] == h));
    assert_eq!(plan.pushed, 0);
}

#[test]
fn concave_notch_narrower_than_the_tool_is_bridged_and_reported() {
    // A 100 × 100 square (clockwise) with a 10 mm wide, 20 mm deep notch in its top edge.
    let border = vec![[0.0, 0.0], [0.0, 100.0], [45.0, 100.0], [45.0, 80.0], [55.0, 80.0], [55.0, 100.0], [100.0, 100.0], [100.0, 0.0]];
    let plan = polish_plan(1, &PartRim { center: [50.0, 50.0], border, border_height_mm: 3.0 }, &options()).expect("plan");
    assert!(plan.pushed >= 4 && plan.worst_push_mm > 19.0, "{} {}", plan.pushed, plan.worst_push_mm);
    // Never deeper than the offset: every centre d from the whole rim (the true square with its
    // notch, the distance by brute force over its edges).
    let edges = [
        [0.0, 0.0, 0.0, 100.0],
        [0.0, 100.0, 45.0, 100.0],
        [45.0, 100.0, 45.0, 80.0],
        [45.0, 80.0, 55.0, 80.0],
        [55.0, 80.0, 55.0, 100.0],
        [55.0, 100.0, 100.0, 100.0],
        [100.0, 100.0, 100.0, 0.0],
        [100.0, 0.0, 0.0, 0.0],
    ];
    for t in polish_targets(&plan.targets) {
        let c = xyz(t);
        let d = edges
            .iter()
            .map(|e: &[f64; 4]| {
                let (ex, ey) = (e[2] - e[0], e[3] - e[1]);
                let s = (((c[0] - e[0]) * ex + (c[1] - e[1]) * ey) / (ex * ex + ey * ey)).clamp(0.0, 1.0);
                (c[0] - e[0] - s * ex).hypot(c[1] - e[1] - s * ey)
            })
            .fold(f64::INFINITY, f64::min);
        assert!((d - D).abs() < 1e-9, "centre {c:?} at {d} mm");
    }
}

#[test]
fn bad_measurements_and_options_are_refused_naming_the_field() {
    let err = |text: &str, part| read_part(text, part).expect_err("refused").to_string();
    let one = r#"{"center": [0, 0], "border": [[0,0],[0,1],[1,1],[1,0]], "border_height_mm": 10}"#;
    assert_eq!(read_part(one, None).expect("one").0, 1);
    assert!(err(one, Some(2)).contains("part 2 asked, the file holds one part"));
    assert!(err(r#"{"center": [0, 0], "border": [[0,0],[0,1]], "border_height_mm": 1}"#, None).contains("border: 2 point(s)"));
    assert!(err(r#"{"center": [0, 0], "border": [[0,0],[0,1],[1,1]]}"#, None).contains("border_height_mm"));
    let parts =
        format!(r#"{{"parts": [{{"role": "board", "center": [9, 9], "border": [[0,0],[0,9],[9,9]], "border_height_mm": 1}}, {one}]}}"#);
    assert_eq!(read_part(&parts, None).expect("skips the board").0, 2);
    assert!(err(&parts, Some(3)).contains("part 3 asked, the file holds 2"));
    let ccw = PartRim { center: [0.5, 0.5], border: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], border_height_mm: 1.0 };
    let e = polish_plan(1, &ccw, &options()).expect_err("ccw").to_string();
    assert!(e.contains("border: is not clockwise"), "{e}");
    let (_, rim) = read_part(one, None).expect("one");
    let mut o = options();
    o.contact_offset_mm = R;
    assert!(polish_plan(1, &rim, &o).expect_err("offset").to_string().contains("contact offset"));
    o = options();
    o.tool_radius_mm = -1.0;
    assert!(polish_plan(1, &rim, &o).expect_err("radius").to_string().contains("tool radius"));
}
