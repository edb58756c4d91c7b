//! Seams on the twin's steel node against its true junction curves (tests/support, derived
//! from the scene's dimensions): six sweeps of the demo's plan (800 samples per profile, every
//! 0.3 mm instead of 3200 every 0.1 mm), true poses, each voxelled at 0.5 mm.

mod support;

use std::time::Instant;

use support::{node_scan, score};
use swath_seams::{detect_seams, EdgeKind, SeamOptions};

#[test]
#[ignore = "≈ 15 s in release, minutes in debug: cargo test --release -p swath-seams --test twin_node -- --ignored --nocapture"]
fn node_seams_recall_and_false_length() {
    let cloud = node_scan(800, 0.3, 0.5);
    let started = Instant::now();
    let seams = detect_seams(&cloud, &SeamOptions::for_voxel(0.5)).expect("seams");
    println!("{} points, detect {:.2} s, {:?}", cloud.len(), started.elapsed().as_secs_f64(), seams.stats);
    for s in &seams.seams {
        println!("seam {:.1} mm, closed {}, {} bridged points", s.length_mm, s.closed, s.points.iter().filter(|p| p.extrapolated).count());
    }
    let sc = score(&cloud, &seams);
    println!("{sc:?}");
    // Measured: RO foot 97.4 % of 193 mm seen, SHS foot 100 % of 49 mm seen (90.8 % before open
    // ends were completed: its far corner, barely seen, is now reached by 5 flagged completed
    // points), 97.9 % over both, false 0 mm.
    let recall_of = |name: &str| sc.of(name).map(|r| (r.seen_mm, r.recall)).expect("junction");
    let (ro_seen, ro) = recall_of("ro outer");
    let (shs_seen, shs) = recall_of("shs outer");
    assert!(ro_seen > 150.0 && shs_seen > 30.0, "seen {ro_seen} {shs_seen}");
    assert!(ro >= 0.95, "RO recall {ro} (target ≥ 0.90)");
    assert!(shs >= 0.90, "SHS recall {shs} (target ≥ 0.90)");
    assert!(sc.overall_recall >= 0.90, "recall over both welds {} (target ≥ 0.90)", sc.overall_recall);
    assert!(sc.false_mm <= 5.0, "false seams {} mm (target ≤ 20)", sc.false_mm);
    assert!(seams.seams.iter().all(|s| s.kind == EdgeKind::Concave));
    // The SHS foot has a ≈ 7 mm stretch without edge candidates: bridged, flagged (measured 9
    // points at 1 mm, 8 with the 0.01 threshold), and 5 completed points: 13 flagged in all.
    let bridged = seams.seams.iter().flat_map(|s| &s.points).filter(|p| p.extrapolated).count();
    assert!((3..=15).contains(&bridged), "bridged {bridged}");
    // Every seam point's normals: one is the flange's (+z), the other nearly horizontal or leaning.
    for p in seams.seams.iter().flat_map(|s| &s.points) {
        assert!(p.normals[0][2] > 0.99, "flange normal {:?}", p.normals[0]);
        assert!(p.normals[1][2] < 0.75, "wall normal {:?}", p.normals[1]);
    }
}

#[test]
#[ignore = "exploration with convex edges: cargo test --release -p swath-seams --test twin_node -- --ignored explore --nocapture"]
fn explore() {
    let t = Instant::now();
    let cloud = node_scan(800, 0.3, 0.5);
    println!("scan {} points in {:.1} s", cloud.len(), t.elapsed().as_secs_f64());
    let options = SeamOptions { all_edges: true, ..SeamOptions::for_voxel(0.5) };
    let seams = detect_seams(&cloud, &options).expect("seams");
    println!("{:?}", seams.stats);
    for s in seams.seams.iter().chain(&seams.edges) {
        println!("{:?} {:.1} mm closed {} from {:?}", s.kind, s.length_mm, s.closed, s.points[0].position);
    }
    println!("{:?}", score(&cloud, &seams));
}

#[test]
#[ignore = "demo-size scan (3200 samples every 0.1 mm), a minute or more in release: cargo test --release -p swath-seams --test twin_node -- --ignored demo_size --nocapture"]
fn demo_size_cost_and_scores() {
    let cloud = node_scan(3200, 0.1, 0.5);
    let started = Instant::now();
    let seams = detect_seams(&cloud, &SeamOptions::for_voxel(0.5)).expect("seams");
    println!("{} points (merged voxelled sweeps), detect_seams {:.2} s, {:?}", cloud.len(), started.elapsed().as_secs_f64(), seams.stats);
    let sc = score(&cloud, &seams);
    println!("{sc:?}");
    assert!(sc.false_mm <= 20.0, "false seams {} mm", sc.false_mm);
}

#[test]
#[ignore = "exploration of sweep subsets: cargo test --release -p swath-seams --test twin_node -- --ignored explore_subsets --nocapture"]
fn explore_subsets() {
    use swath_twin::scenes::steel_node::weld_junctions;
    use swath_twin::seam_truth::{distance_to_junctions, junction_coverage};
    let sweeps = support::node_sweeps(800, 0.3, 0.5, &[0, 1, 2, 3, 4, 5]);
    let junctions = weld_junctions();
    for subset in
        [vec![0usize], vec![1], vec![2], vec![3], vec![4], vec![5], vec![0, 1], vec![4, 5], vec![2, 3], vec![0, 2, 4], vec![1, 3, 5]]
    {
        let mut cloud = swath_cloud::PointCloud::default();
        for &k in &subset {
            cloud.append(&sweeps[k]);
        }
        let seams = detect_seams(&cloud, &SeamOptions::for_voxel(0.5)).expect("seams");
        let sc = score(&cloud, &seams);
        print!("{subset:?}: recall");
        for r in &sc.recall {
            print!(" {} {:.3} of {:.0}", r.name, r.recall, r.seen_mm);
        }
        println!(" false {:.1} extrapolated {}", sc.false_mm, seams.stats.extrapolated);
        for j in junctions.iter().filter(|j| j.weld) {
            let cov = junction_coverage(&cloud.positions, j);
            let one = |a: bool, b: bool| cov.iter().filter(|c| c.plane == a && c.wall == b).count() as f64 * 0.25;
            println!(
                "  {}: both {:.0} mm, wall only {:.0}, plane only {:.0}, none {:.0}",
                j.name,
                one(true, true),
                one(false, true),
                one(true, false),
                one(false, false)
            );
        }
        for s in &seams.seams {
            let ex: Vec<f64> = s.points.iter().filter(|p| p.extrapolated).map(|p| distance_to_junctions(p.position, &junctions)).collect();
            let max = ex.iter().copied().fold(0.0, f64::max);
            println!("  seam {:.1} mm closed {} extrapolated {} max dist {:.3}", s.length_mm, s.closed, ex.len(), max);
        }
    }
}

/// Sweep 3 alone (φ = 0°, θ = +20°) leaves the RO tube's wall unseen along ≈ 60 mm of its foot
/// where the flange is seen (swath-twin's `junction_coverage`; on the twin's sweeps it is always
/// the wall that goes unseen, never the flange). The seam is completed from the two fitted
/// surfaces past the end of what the cloud shows — measured: 5 points, 2 of them beside the
/// flange-only stretch, the worst 0.244 mm from the true junction — every completed point flagged.
/// Farther in no wall point lies within the patch radius, nothing to fit it from, and the seam
/// stops there rather than guess.
#[test]
#[ignore = "≈ 5 s in release, a minute in debug: cargo test --release -p swath-seams --test twin_node -- --ignored one_side_unseen --nocapture"]
fn one_side_unseen_is_completed_flagged_and_near_the_truth() {
    use swath_twin::scenes::steel_node::weld_junctions;
    use swath_twin::seam_truth::{distance_to_junctions, junction_coverage};
    let cloud = support::node_scan_of(800, 0.3, 0.5, &[3]);
    let junctions = weld_junctions();
    let ro = junctions.iter().find(|j| j.name == "ro outer").expect("ro outer");
    let coverage = junction_coverage(&cloud.positions, ro);
    let plane_only = coverage.iter().filter(|c| c.plane && !c.wall).count() as f64 * 0.25;
    let both = coverage.iter().filter(|c| c.plane && c.wall).count() as f64 * 0.25;
    println!("ro outer: both seen {both} mm, flange only {plane_only} mm");
    assert!(plane_only > 40.0 && both > 60.0, "the sweep leaves part of the wall unseen: {plane_only} / {both}");

    let seams = detect_seams(&cloud, &SeamOptions::for_voxel(0.5)).expect("seams");
    let points: Vec<_> = seams.seams.iter().flat_map(|s| &s.points).collect();
    let completed: Vec<f64> = points.iter().filter(|p| p.extrapolated).map(|p| distance_to_junctions(p.position, &junctions)).collect();
    let worst = completed.iter().copied().fold(0.0, f64::max);
    // Seam points beside a stretch where only the flange was seen (the nearest coverage sample
    // shows one surface only), and how many of them are not flagged.
    let one_sided = |p: [f64; 3]| {
        let d2 = |c: &&swath_twin::seam_truth::CoverageSample| (0..3).map(|k| (c.point[k] - p[k]).powi(2)).sum::<f64>();
        coverage.iter().min_by(|a, b| d2(a).total_cmp(&d2(b))).is_some_and(|c| !(c.plane && c.wall))
    };
    let beside: Vec<_> = points.iter().filter(|p| one_sided(p.position)).collect();
    let unflagged = beside.iter().filter(|p| !p.extrapolated).count();
    println!(
        "{:?}; completed {} points, worst {worst:.3} mm; {} beside the one-sided stretch, {unflagged} unflagged",
        seams.stats,
        completed.len(),
        beside.len()
    );
    let sc = support::score(&cloud, &seams);
    println!("{sc:?}");
    assert!(seams.stats.extrapolated >= 3, "completed {}", seams.stats.extrapolated);
    assert!(worst <= 0.35, "completed points within 0.35 mm of the true junction: {worst}");
    assert!(!beside.is_empty(), "the completion reaches the stretch where the wall was not seen");
    assert_eq!(unflagged, 0, "a seam point beside an unseen wall is flagged");
    assert!(sc.false_mm <= 5.0, "false {} mm", sc.false_mm);
    assert!(sc.of("ro outer").expect("ro").recall >= 0.95, "{sc:?}");
}
