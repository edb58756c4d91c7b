//! The real SICK LMS400 conveyor recording end to end: `swath build --lms400` for the three
//! scanners, `swath measure part --all` on each (board + cylinder, box, hexagonal prism above
//! a plane the data fits), the encoder's mm per tick from the hexagon, and the agreement
//! between scanners once their unknown mounting is solved; broken inputs.
//!
//! The truth here is not known (README of the data): what is checked is what must hold
//! whatever it is — three objects on one board, the same heights and footprints from every
//! scanner, a hexagon that is regular — and the measured figures, pinned near their values.

mod common;

use std::path::PathBuf;

use common::{failure, run_json, s};
use swath_measure::register_footprints;

#[test]
fn the_hexagon_gives_the_encoder_scale() {
    let (d1, d3) = (data(1), data(3));
    let a = run_json(&["measure", "lms400-scale", s(&d3), "--encoder-from", s(&d1), "--threshold", THRESHOLD]);
    let (k, sigma) = (f(&a["mm_per_tick"]), f(&a["sigma_mm_per_tick"]));
    println!("mm per tick {k:.4} ± {sigma:.4}; hexagon {}", a["hexagon"]);
    // Pinned near the measured 0.518 ± 0.011 mm per tick (hexagon side 205.7 mm).
    assert!((k - 0.518).abs() < 0.006 && sigma > 0.003 && sigma < 0.02, "{k} ± {sigma}");
    assert!((f(&a["hexagon"]["side_mm"]) - 205.7).abs() < 2.0, "{a}");
    // Independently: the cylinder's footprint is a disc; the scale making its area moments
    // isotropic agrees with the hexagon's within 2 σ.
    let disc = f(&a["objects_isotropy_mm_per_tick"][0]);
    assert!((disc - k).abs() < 2.0 * sigma, "{disc} vs {k}");
}

#[test]
fn broken_inputs_are_clear_errors() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let out = dir.path().join("x.ply");
    let e = failure(&["build", "--lms400", s(&data(2)), "--out", s(&out)]);
    assert!(e.contains("no encoder") && e.contains("--encoder-from"), "{e}");
    let cut = dir.path().join("cut.bin");
    let bytes = std::fs::read(data(1)).expect("read");
    std::fs::write(&cut, &bytes[..1170 * 3 + 100]).expect("write");
    let e = failure(&["build", "--lms400", s(&cut), "--out", s(&out)]);
    assert!(e.contains("truncated") && e.contains("record 4"), "{e}");
    let e = failure(&["build", "--lms400", s(&data(1)), "--mm-per-tick", "0", "--out", s(&out)]);
    assert!(e.contains("mm-per-tick"), "{e}");
    let e = failure(&["build", "--lms400", s(&data(3)), "--encoder-from", s(&data(1)), "--match", "clock", "--out", s(&out)]);
    assert!(e.contains("scan-counter or syscount"), "{e}");
    let empty = dir.path().join("empty.bin");
    std::fs::write(&empty, b"").expect("write");
    assert!(failure(&["measure", "lms400-scale", s(&empty)]).contains("empty"));
}
use serde_json::Value;

/// The along-belt scale the tests build with: `swath measure lms400-scale` on scanner 3
/// (0.518 ± 0.011 mm per tick, pinned below).
const MM_PER_TICK: &str = "0.52";
/// The objects are 330–400 mm tall; below ~20 mm the sensor's mixed pixels at their walls
/// spread the footprint (docs/measure.md), so they are isolated at 40 mm.
const THRESHOLD: &str = "40";

fn data(k: usize) -> PathBuf {
    swath_testdata::real_data("sick-lms400-conveyor").join(format!("irreg01_data0{k}.bin"))
}

/// Builds scanner `k`'s cloud into `dir` and measures it: the `--all --json` answer.
fn measure(dir: &std::path::Path, k: usize) -> Value {
    let out = dir.join(format!("scanner{k}.ply"));
    let (d1, dk) = (data(1), data(k));
    let mut args = vec!["build", "--lms400", s(&dk), "--mm-per-tick", MM_PER_TICK, "--out", s(&out)];
    if k != 1 {
        args.extend(["--encoder-from", s(&d1)]);
    }
    let built = run_json(&args);
    assert!(built["valid_points"].as_u64().unwrap_or(0) > 600_000, "{built}");
    run_json(&["measure", "part", s(&out), "--all", "--threshold", THRESHOLD])
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

fn xy(v: &Value) -> [f64; 2] {
    [f(&v[0]), f(&v[1])]
}

/// The 2D rigid motion, after reflecting x when `mirror`, taking `a0 → b0` and the direction
/// `a0→a1` onto `b0→b1`; and its rotation angle (rad, in (−π, π]).
fn align(a0: [f64; 2], a1: [f64; 2], b0: [f64; 2], b1: [f64; 2], mirror: bool) -> (impl Fn([f64; 2]) -> [f64; 2], f64) {
    let m = if mirror { -1.0 } else { 1.0 };
    let (a0, a1) = ([m * a0[0], a0[1]], [m * a1[0], a1[1]]);
    let turn = (b1[1] - b0[1]).atan2(b1[0] - b0[0]) - (a1[1] - a0[1]).atan2(a1[0] - a0[0]);
    let angle = (turn + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
    let (c, sn) = (angle.cos(), angle.sin());
    let motion = move |p: [f64; 2]| {
        let (x, y) = (m * p[0] - a0[0], p[1] - a0[1]);
        [b0[0] + c * x - sn * y, b0[1] + sn * x + c * y]
    };
    (motion, angle)
}

/// Median border distance per 10° bin about the object's centre, after `to_reference`.
fn profile(object: &Value, to_reference: &dyn Fn([f64; 2]) -> [f64; 2]) -> Vec<f64> {
    let centre = to_reference(xy(&object["center"]));
    let mut bins: Vec<Vec<f64>> = vec![Vec::new(); 36];
    for p in object["border"].as_array().into_iter().flatten() {
        let q = to_reference(xy(p));
        let (dx, dy) = (q[0] - centre[0], q[1] - centre[1]);
        let bin = ((dy.atan2(dx).to_degrees() + 180.0) / 10.0).floor() as usize % 36;
        bins[bin].push(dx.hypot(dy));
    }
    bins.into_iter()
        .map(|mut b| {
            b.sort_by(f64::total_cmp);
            if b.is_empty() {
                f64::NAN
            } else {
                b[b.len() / 2]
            }
        })
        .collect()
}

#[test]
fn three_scanners_see_the_board_and_three_objects_and_agree() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let answers: Vec<Value> = (1..=3).map(|k| measure(dir.path(), k)).collect();
    for (k, a) in answers.iter().enumerate() {
        let parts = a["parts"].as_array().expect("parts");
        assert_eq!(parts.len(), 4, "scanner {}: {a}", k + 1);
        assert_eq!(parts[0]["role"], "board");
        for p in &parts[1..] {
            assert_eq!(p["role"], "object");
            assert!(!p["border_distances_mm"].as_array().expect("distances").is_empty());
        }
        // Every scanner stands about 1.55 m from the board (the support plane's d).
        let d = f(&a["surface"]["d"]);
        println!("scanner {}: board plane d {d:.1} mm, normal {}", k + 1, a["surface"]["normal"]);
        assert!((1540.0..1560.0).contains(&d), "{d}");
    }
    // The interface's own command (default threshold 9 mm) on the tilted scanner 1's cloud
    // finds the same board and three objects (with wider footprints, docs/measure.md).
    let default = run_json(&["measure", "part", s(&dir.path().join("scanner1.ply")), "--all"]);
    let roles: Vec<&str> = default["parts"].as_array().expect("parts").iter().filter_map(|p| p["role"].as_str()).collect();
    assert_eq!(roles, ["board", "object", "object", "object"], "{default}");

    // Scanner 3 looks straight down and sees the belt under the board: the board is 204 mm
    // above it. The tilted scanners 1 and 2 (±45°) see no belt (it gives them no echo).
    let board_height = f(&answers[2]["board"]["height_mm"]);
    println!("board above the belt (scanner 3): {board_height:.2} mm");
    assert!((board_height - 204.0).abs() < 1.5, "{board_height}");
    assert!(answers[0]["board"]["height_mm"].is_null() && answers[1]["board"]["height_mm"].is_null());

    // Heights above the board, per object (cylinder, box, hexagon in belt order), per scanner.
    let height = |k: usize, o: usize| f(&answers[k]["objects"][o]["height_mm"]);
    for (o, name, pinned) in [(0, "cylinder", 402.5), (1, "box", 332.5), (2, "hexagonal prism", 400.5)] {
        let h: Vec<f64> = (0..3).map(|k| height(k, o)).collect();
        let spread = h.iter().copied().fold(f64::MIN, f64::max) - h.iter().copied().fold(f64::MAX, f64::min);
        println!("{name}: heights {h:.2?} mm, spread {spread:.2} mm");
        assert!(h.iter().all(|v| (v - pinned).abs() < 3.0), "{name}: {h:?}");
        if o != 1 {
            // The 2 mm target holds for the cylinder and the prism, which every scanner sees
            // whole; the box's top slopes and the tilted scanners see part of it (below).
            assert!(spread <= 2.0, "{name}: {spread}");
        } else {
            assert!((spread - 4.1).abs() < 1.0, "box: {spread}");
        }
    }

    // Mounting: align scanners 1 and 2 onto scanner 3 in the board plane by the cylinder's
    // and the prism's centres (a 2D rigid motion: 3 unknowns from 4 coordinates), after
    // reflecting x: scanner 3's fan sweeps the other way round across the belt (its cloud is
    // the mirror image of 1's and 2's). Evidence, independent of the centres' distance: every
    // cloud's y is the same encoder, so the belt is y in every frame and the rotation left
    // between frames must be ≈ 0 — with the reflection it is −0.09° / −0.04°, without it
    // 1.2° (and the hexagon's orientation mod 60° agrees within 0.6° only when reflected:
    // docs/measure.md).
    let centre = |k: usize, o: usize| xy(&answers[k]["objects"][o]["center"]);
    let reference = |p: [f64; 2]| p;
    for k in [0, 1] {
        let (_, direct_angle) = align(centre(k, 0), centre(k, 2), centre(2, 0), centre(2, 2), false);
        let (to3, angle) = align(centre(k, 0), centre(k, 2), centre(2, 0), centre(2, 2), true);
        println!("scanner {} onto 3: rotation {:+.3}° reflected, {:+.3}° not", k + 1, angle.to_degrees(), direct_angle.to_degrees());
        assert!(angle.to_degrees().abs() < 0.2 && (direct_angle.to_degrees().abs() - 1.22).abs() < 0.2, "{angle} {direct_angle}");
        let span = |j: usize| {
            let (a, b) = (centre(j, 0), centre(j, 2));
            (a[0] - b[0]).hypot(a[1] - b[1])
        };
        let span_error = span(k) - span(2);
        let box_centre = to3(centre(k, 1));
        let box_error = (box_centre[0] - centre(2, 1)[0]).hypot(box_centre[1] - centre(2, 1)[1]);
        println!("scanner {} vs 3: cylinder–prism distance {:+.2} mm; box centre {box_error:.1} mm apart", k + 1, span_error);
        // Pinned: +2.80 mm (scanner 1), +1.32 mm (scanner 2) — scanner 1 misses the 2 mm target.
        // The distance runs along the belt (1608 mm of it along y, 17 mm across), which no
        // mounting parameter changes: every scanner's y is the same encoder.
        let pinned_span = if k == 0 { 2.80 } else { 1.32 };
        assert!((span_error - pinned_span).abs() < 0.5, "{span_error}");
        // The box: scanners 1 and 2 see only its higher part, the same part (83.3 / 82.2 mm
        // from scanner 3's centre); pinned, not within 2 mm.
        let pinned_box = if k == 0 { 83.3 } else { 82.2 };
        assert!((box_error - pinned_box).abs() < 10.0, "{box_error}");
        for (o, name) in [(0, "cylinder"), (2, "hexagonal prism")] {
            let a = profile(&answers[k]["objects"][o], &to3);
            let b = profile(&answers[2]["objects"][o], &reference);
            let mut d: Vec<f64> = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).filter(|v| v.is_finite()).collect();
            d.sort_by(f64::total_cmp);
            let (median, p90) = (d[d.len() / 2], d[d.len() * 9 / 10]);
            println!(
                "  {name}: border distance per 10° bin vs scanner 3: median |Δ| {median:.2} mm, P90 {p90:.2} mm over {} bins",
                d.len()
            );
            // Pinned near the measured medians, cylinder 1.96 / 2.16 mm and prism 2.66 / 2.29 mm
            // (scanner 1 / 2; P90 6.1 / 7.4 and 5.0 / 5.6 mm): only scanner 1's cylinder is
            // within the 2 mm target per 10° of border (docs/measure.md).
            let pinned = match (k, o) {
                (0, 0) => 1.96,
                (1, 0) => 2.16,
                (0, _) => 2.66,
                _ => 2.29,
            };
            assert!((median - pinned).abs() < 0.4 && p90 <= 8.0, "{name}: {median} {p90}");
        }
        // The mounting from the borders themselves (swath-measure `mounting`): both
        // reflections tried, point-to-border Gauss–Newton, with and without the relative
        // yaw's shear. The reflection wins by its residual, and the yaw is not resolved: its
        // shear is small and lowers the residual by nothing.
        let borders = |j: usize| -> Vec<Vec<[f64; 2]>> {
            [0, 2].iter().map(|&o| answers[j]["objects"][o]["border"].as_array().expect("border").iter().map(xy).collect()).collect()
        };
        let (source, target) = (borders(k), borders(2));
        let rigid = register_footprints(&source, &target, false).expect("rigid registration");
        let yawed = register_footprints(&source, &target, true).expect("registration with yaw");
        println!(
            "  borders onto 3: reflected {}, rotation {:+.3}°, median {:.2} mm (other reflection {:.2} mm); with yaw: tan θ {:+.4}, median {:.2} mm",
            rigid.mirrored,
            rigid.angle_rad.to_degrees(),
            rigid.median_residual_mm,
            rigid.other_reflection_median_mm,
            yawed.shear,
            yawed.median_residual_mm
        );
        assert!(rigid.mirrored && yawed.mirrored && rigid.angle_rad.to_degrees().abs() < 0.2, "{rigid:?}");
        // Pinned near the measured 2.10 / 2.24 mm (unreflected 2.57 / 2.67 mm).
        let pinned_residual = if k == 0 { 2.10 } else { 2.24 };
        assert!((rigid.median_residual_mm - pinned_residual).abs() < 0.2, "{rigid:?}");
        assert!(rigid.other_reflection_median_mm > rigid.median_residual_mm + 0.3, "{rigid:?}");
        assert!(yawed.shear.abs() < 0.01 && yawed.median_residual_mm > rigid.median_residual_mm - 0.1, "{yawed:?}");
        // The footprints' size: the radius of a disc of the same area agrees within 2 mm.
        for o in [0, 2] {
            let r = |j: usize| (f(&answers[j]["objects"][o]["area_mm2"]) / std::f64::consts::PI).sqrt();
            println!("  object {o}: area-equivalent radius {:.2} vs {:.2} mm", r(k), r(2));
            assert!((r(k) - r(2)).abs() <= 2.0, "{} {}", r(k), r(2));
        }
    }
}
