//! Seams on the twin's steel node against its true junction curves (tests/support, derived
//! from the scene's dimensions): six sweeps of the demo's plan (800 samples per profile, every
//! 0.3 mm instead of 3200 every 0.1 mm), true poses, each voxelled at 0.5 mm.

mod support;

use std::time::Instant;

use support::score::score;
use support::{node_scan, true_junctions};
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
    let sc = score(&cloud, &seams, &true_junctions());
    println!("{sc:?}");
    // Measured: RO foot 97.4 % of 193 mm seen, SHS foot 90.8 % of 49 mm seen (its far corner,
    // barely seen, is missed), 96.1 % over both, false 0 mm.
    let recall_of = |name: &str| sc.recall.iter().find(|r| r.0 == name).map(|r| (r.1, r.2)).expect("junction");
    let (ro_seen, ro) = recall_of("ro outer");
    let (shs_seen, shs) = recall_of("shs outer");
    assert!(ro_seen > 150.0 && shs_seen > 30.0, "seen {ro_seen} {shs_seen}");
    assert!(ro >= 0.95, "RO recall {ro} (target ≥ 0.90)");
    assert!(shs >= 0.90, "SHS recall {shs} (target ≥ 0.90)");
    let total = (ro * ro_seen + shs * shs_seen) / (ro_seen + shs_seen);
    assert!(total >= 0.90, "recall over both welds {total} (target ≥ 0.90)");
    assert!(sc.false_mm <= 5.0, "false seams {} mm (target ≤ 20)", sc.false_mm);
    assert!(seams.seams.iter().all(|s| s.kind == EdgeKind::Concave));
    // The SHS foot has a ≈ 7 mm stretch without edge candidates: bridged, flagged (measured 9
    // points at 1 mm, 8 with the 0.01 threshold).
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
    println!("{:?}", score(&cloud, &seams, &true_junctions()));
}

#[test]
#[ignore = "demo-size scan (3200 samples every 0.1 mm), a minute or more in release: cargo test --release -p swath-seams --test twin_node -- --ignored demo_size --nocapture"]
fn demo_size_cost_and_scores() {
    let cloud = node_scan(3200, 0.1, 0.5);
    let started = Instant::now();
    let seams = detect_seams(&cloud, &SeamOptions::for_voxel(0.5)).expect("seams");
    println!("{} points (merged voxelled sweeps), detect_seams {:.2} s, {:?}", cloud.len(), started.elapsed().as_secs_f64(), seams.stats);
    let sc = score(&cloud, &seams, &true_junctions());
    println!("{sc:?}");
    assert!(sc.false_mm <= 20.0, "false seams {} mm", sc.false_mm);
}
