//! Seams on a constructed cloud — a 20 × 20 × 10 mm box standing on a 60 × 60 mm plate,
//! sampled every 0.25 mm, each point with the sensor position it was seen from — against the
//! box's foot (the true seam) and its top rim (a convex edge); and bad input.

use swath_cloud::PointCloud;
use swath_seams::{detect_seams, seams_cloud, seams_csv, EdgeKind, Error, SeamOptions, Seams};

/// The box on the plate: plate z = 0 over [−30, 30]², box [−10, 10]² × [0, 10].
fn box_on_plate() -> PointCloud {
    let (mut points, mut sensors) = (Vec::new(), Vec::new());
    let mut add = |p: [f32; 3], outward: [f32; 3]| {
        let up = [outward[0] + 0.0, outward[1], outward[2] + 1.0];
        let n = (up[0] * up[0] + up[1] * up[1] + up[2] * up[2]).sqrt();
        points.push(p);
        sensors.push([p[0] + 300.0 * up[0] / n, p[1] + 300.0 * up[1] / n, p[2] + 300.0 * up[2] / n]);
    };
    let s = 0.25f32;
    for i in 0..=240 {
        for j in 0..=240 {
            let (x, y) = (-30.0 + s * i as f32, -30.0 + s * j as f32);
            if x.abs() < 10.0 && y.abs() < 10.0 {
                add([x, y, 10.0], [0.0, 0.0, 1.0]);
            } else {
                add([x, y, 0.0], [0.0, 0.0, 1.0]);
            }
        }
    }
    for a in 0..80 {
        for h in 1..40 {
            let (t, z) = (-10.0 + s * a as f32, s * h as f32);
            add([10.0, t, z], [1.0, 0.0, 0.0]);
            add([-10.0, t, z], [-1.0, 0.0, 0.0]);
            add([t, 10.0, z], [0.0, 1.0, 0.0]);
            add([t, -10.0, z], [0.0, -1.0, 0.0]);
        }
    }
    let mut cloud = PointCloud::from_positions(points);
    cloud.sensor_position = Some(sensors);
    cloud
}

/// Distance from `p` to the square outline of half-size 10 at height `z`.
fn to_square(p: [f64; 3], z: f64) -> f64 {
    let (ax, ay) = (p[0].abs(), p[1].abs());
    let horizontal = if ax <= 10.0 && ay <= 10.0 {
        (10.0 - ax).min(10.0 - ay)
    } else {
        let (dx, dy) = ((ax - 10.0).max(0.0), (ay - 10.0).max(0.0));
        (dx * dx + dy * dy).sqrt()
    };
    (horizontal * horizontal + (p[2] - z).powi(2)).sqrt()
}

fn seam_points(seams: &[swath_seams::Seam]) -> Vec<[f64; 3]> {
    seams.iter().flat_map(|s| s.points.iter().map(|p| p.position)).collect()
}

/// Share of the true square (sampled every 0.5 mm) within 0.5 mm of a reported point.
fn recall(points: &[[f64; 3]], z: f64) -> f64 {
    let samples: Vec<[f64; 3]> = (0..160)
        .map(|k| {
            let (side, t) = (k / 40, -10.0 + 0.5 * (k % 40) as f64);
            match side {
                0 => [10.0, t, z],
                1 => [-t, 10.0, z],
                2 => [-10.0, -t, z],
                _ => [t, -10.0, z],
            }
        })
        .collect();
    let near = |s: &[f64; 3]| points.iter().any(|p| ((p[0] - s[0]).powi(2) + (p[1] - s[1]).powi(2) + (p[2] - s[2]).powi(2)).sqrt() <= 0.5);
    samples.iter().filter(|s| near(s)).count() as f64 / samples.len() as f64
}

fn detect(cloud: &PointCloud, all_edges: bool) -> Seams {
    detect_seams(cloud, &SeamOptions { all_edges, step_mm: 0.5, ..SeamOptions::for_voxel(0.5) }).expect("seams")
}

#[test]
fn the_box_foot_is_one_closed_seam_and_its_rim_an_edge() {
    let seams = detect(&box_on_plate(), true);
    println!("{:?}", seams.stats);
    for s in seams.seams.iter().chain(&seams.edges) {
        println!("{:?} {:.1} mm closed {}", s.kind, s.length_mm, s.closed);
    }
    let foot = seam_points(&seams.seams);
    let worst = foot.iter().map(|&p| to_square(p, 0.0)).fold(0.0, f64::max);
    let foot_recall = recall(&foot, 0.0);
    println!("foot recall {foot_recall:.3}, worst {worst:.3} mm");
    assert_eq!(seams.seams.len(), 1, "one seam");
    assert!(seams.seams[0].closed);
    // 80 mm around; the corners are rounded off by the smoothing.
    assert!((74.0..81.0).contains(&seams.seams[0].length_mm), "{}", seams.seams[0].length_mm);
    assert!(foot_recall >= 0.9, "recall {foot_recall}");
    assert!(worst < 1.5, "worst {worst}");
    for p in &seams.seams[0].points {
        assert!(p.normals[0][2] > 0.999 && p.normals[1][2].abs() < 0.05, "{:?}", p.normals);
        assert!(p.tangent[2].abs() < 0.05);
    }
    // The top rim is convex: an edge, not a seam.
    let rim = seam_points(&seams.edges);
    assert!(recall(&rim, 10.0) >= 0.8, "rim recall {}", recall(&rim, 10.0));
    assert!(seams.edges.iter().all(|e| e.kind == EdgeKind::Convex));
    // Without --all-edges the rim is not reported.
    assert!(detect(&box_on_plate(), false).edges.is_empty());
}

#[test]
fn exports_carry_every_point() {
    let seams = detect(&box_on_plate(), false);
    let n: usize = seams.seams.iter().map(|s| s.points.len()).sum();
    assert_eq!(seams_csv(&seams).lines().count(), n + 1);
    let cloud = seams_cloud(&seams);
    assert_eq!(cloud.len(), n);
    assert!(cloud.scalars.iter().all(|s| s.values.len() == n));
}

#[test]
fn nan_points_are_ignored() {
    let mut cloud = box_on_plate();
    for i in (0..cloud.len()).step_by(7) {
        cloud.positions[i] = [f32::NAN; 3];
    }
    let seams = detect(&cloud, false);
    assert_eq!(seams.seams.len(), 1);
    assert!(recall(&seam_points(&seams.seams), 0.0) >= 0.9);
}

#[test]
fn bad_input_is_refused_with_a_message() {
    let options = SeamOptions::default();
    let empty = PointCloud::default();
    let e = detect_seams(&empty, &options).expect_err("empty");
    assert!(matches!(e, Error::TooFewPoints { finite: 0, .. }), "{e}");
    let tiny = PointCloud::from_positions(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
    assert!(detect_seams(&tiny, &options).expect_err("tiny").to_string().contains("at least 20"));
    let all_nan = PointCloud::from_positions(vec![[f32::NAN; 3]; 100]);
    assert!(matches!(detect_seams(&all_nan, &options), Err(Error::TooFewPoints { finite: 0, total: 100, .. })));
    let cloud = box_on_plate();
    for bad in [
        SeamOptions { voxel_mm: 0.0, ..SeamOptions::default() },
        SeamOptions { voxel_mm: f64::NAN, ..SeamOptions::default() },
        SeamOptions { k: 2, ..SeamOptions::default() },
        SeamOptions { variation_threshold: 0.5, ..SeamOptions::default() },
        SeamOptions { viewpoint: Some([0.0, f64::INFINITY, 0.0]), ..SeamOptions::default() },
        SeamOptions { eps_factor: -1.0, ..SeamOptions::default() },
        SeamOptions { step_mm: 50.0, ..SeamOptions::default() },
        SeamOptions { max_extrapolation_mm: f64::NAN, ..SeamOptions::default() },
    ] {
        let e = detect_seams(&cloud, &bad).expect_err("bad option");
        assert!(matches!(e, Error::InvalidOption { .. }), "{e}");
        assert!(e.to_string().starts_with("seams: "), "{e}");
    }
    // A plane alone has no seam.
    let plane = PointCloud::from_positions((0..10_000).map(|i| [(i % 100) as f32 * 0.3, (i / 100) as f32 * 0.3, 0.0]).collect());
    let seams = detect_seams(&plane, &options).expect("plane");
    assert!(seams.seams.is_empty() && seams.stats.candidates == 0);
}

/// The box on the plate with the plate unseen beside the middle of one side (as if in the box's
/// shadow): no plate point with 10 < x < 13.5 and |y| < 7 (a 14 mm stretch of the foot, longer than
/// a bridge).
fn box_with_a_shadow() -> PointCloud {
    let full = box_on_plate();
    let shadowed = |p: &[f32; 3]| p[2] == 0.0 && p[0] > 10.0 && p[0] < 13.5 && p[1].abs() < 7.0;
    let keep: Vec<usize> = (0..full.len()).filter(|&i| !shadowed(&full.positions[i])).collect();
    let sensors = full.sensor_position.as_ref().expect("sensors");
    let mut cloud = PointCloud::from_positions(keep.iter().map(|&i| full.positions[i]).collect());
    cloud.sensor_position = Some(keep.iter().map(|&i| sensors[i]).collect());
    cloud
}

#[test]
fn a_stretch_with_one_surface_unseen_is_completed_and_flagged() {
    let seams = detect(&box_with_a_shadow(), false);
    println!("{:?}", seams.stats);
    assert_eq!(seams.seams.len(), 1, "one seam");
    let seam = &seams.seams[0];
    assert!(seam.closed, "completed across the shadow, closed");
    let flagged: Vec<[f64; 3]> = seam.points.iter().filter(|p| p.extrapolated).map(|p| p.position).collect();
    let worst = flagged.iter().map(|&p| to_square(p, 0.0)).fold(0.0, f64::max);
    println!("{} flagged, worst {worst:.3} mm", flagged.len());
    // The shadowed 14 mm of the foot (x = 10, |y| < 7) is where the flagged points are, and every
    // point there is flagged: a completed point is never passed off as seen.
    assert!(flagged.len() >= 12, "flagged {}", flagged.len());
    assert!(worst < 0.3, "completed points within 0.3 mm of the true foot: {worst}");
    for p in &seam.points {
        let in_shadow = (p.position[0] - 10.0).abs() < 1.0 && p.position[1].abs() < 6.0;
        assert!(!in_shadow || p.extrapolated, "unflagged point in the shadow {:?}", p.position);
    }
    assert!(recall(&seam_points(&seams.seams), 0.0) >= 0.9);
    // Without completion the shadow leaves the seam open.
    let options = SeamOptions { step_mm: 0.5, max_extrapolation_mm: 0.0, ..SeamOptions::for_voxel(0.5) };
    let open = detect_seams(&box_with_a_shadow(), &options).expect("seams");
    assert!(open.seams.iter().all(|s| !s.closed) && open.stats.extrapolated == 0, "{:?}", open.stats);
}
