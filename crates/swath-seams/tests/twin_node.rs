//! Seams on the twin's steel node against its true junction curves (tests/support).

mod support;

use std::time::Instant;

use support::score::score;
use support::{node_scan, true_junctions};
use swath_seams::{detect_seams, SeamOptions};

#[test]
#[ignore = "exploration; cargo test --release -p swath-seams --test twin_node -- --ignored explore --nocapture"]
fn explore() {
    let t = Instant::now();
    let cloud = node_scan(800, 0.3, 0.5);
    println!("scan {} points in {:.1} s", cloud.len(), t.elapsed().as_secs_f64());
    let t = Instant::now();
    let options = SeamOptions { all_edges: true, ..SeamOptions::for_voxel(0.5) };
    let seams = detect_seams(&cloud, &options).expect("seams");
    println!("detect {:.2} s {:?}", t.elapsed().as_secs_f64(), seams.stats);
    for s in &seams.seams {
        let p = s.points[0].position;
        println!("seam {:.1} mm closed {} from {:?} extrap {}", s.length_mm, s.closed, p, s.points.iter().filter(|p| p.extrapolated).count());
    }
    for s in &seams.edges {
        let p = s.points[0].position;
        println!("edge {:.1} mm closed {} from {:?}", s.length_mm, s.closed, p);
    }
    let sc = score(&cloud, &seams, &true_junctions());
    println!("{sc:?}");
}
