//! A thickness map over the twin's 10 mm NDE plate with its 2 mm slot (nde_plate.rs):
//! serpentine raster, the local thickness from the twin's mesh, a simulated A-scan per
//! reading gauged back, fused with the poses and meshed. 10 ± 0.08 mm away from the slot,
//! 8 mm over it, the slot's edges within 4 mm.

use swath_thickness::{colour, fuse, map_colours, map_stats, serpentine, simulate_ascan, thickness_mm, AScanSim, Gauge, Nominal, Record};
use swath_twin::scenes::nde_plate::{SLOT_MM, THICKNESS_MM};

/// Slot footprint (world): x ∈ [700, 900], y ∈ [−10, 10].
const SLOT_X: [f64; 2] = [800.0 - 0.5 * SLOT_MM[0], 800.0 + 0.5 * SLOT_MM[0]];
const SLOT_Y: [f64; 2] = [-0.5 * SLOT_MM[1], 0.5 * SLOT_MM[1]];

#[test]
fn the_slot_shows_in_the_map() {
    let scene = swath_twin::scenes::build("nde-plate").expect("the scene");
    let raycaster = scene.raycaster().expect("a raycaster");
    let poses = serpentine([660.0, 940.0], [-30.0, 30.0], THICKNESS_MM, 4.0, 2.0).expect("a raster");
    let gauge = Gauge::default();
    let mut readings = Vec::with_capacity(poses.len());
    for (k, pose) in poses.iter().enumerate() {
        let p = pose.translation.vector;
        // the twin's truth: the top face under the probe, then the back face below it
        let top = raycaster.cast([p.x, p.y, p.z + 20.0], [0.0, 0.0, -1.0], 100.0).expect("the top face");
        let z_top = p.z + 20.0 - top.distance_mm;
        let back = raycaster.cast([p.x, p.y, z_top - 1e-3], [0.0, 0.0, -1.0], 100.0).expect("the back face");
        let true_mm = back.distance_mm + 1e-3;
        let sim = AScanSim { thickness_mm: true_mm, shots: 4, seed: k as u64, ..AScanSim::default() };
        let (t, x) = simulate_ascan(&sim).expect("an A-scan");
        let record = Record::new(&t, vec![format!("r{k}")], vec![x]).expect("a record");
        let r = gauge.read(&record, 0).expect("a reading");
        readings.push(thickness_mm(r.delay_us, sim.velocity_m_s));
    }
    let map = fuse(&poses, &readings).expect("a map");
    assert_eq!(map.points.len(), poses.len());
    assert!(map.triangles.len() > map.points.len(), "{} triangles", map.triangles.len());
    let (mut worst_away, mut worst_over) = (0.0_f64, 0.0_f64);
    for p in &map.points {
        let [x, y, z] = p.surface;
        assert!((z - THICKNESS_MM).abs() < 1e-9 && (p.far_side[2] - (z - p.thickness_mm)).abs() < 1e-9);
        let inside = |m: f64| x > SLOT_X[0] + m && x < SLOT_X[1] - m && y > SLOT_Y[0] + m && y < SLOT_Y[1] - m;
        let outside = !(SLOT_X[0] - 1.0..=SLOT_X[1] + 1.0).contains(&x) || !(SLOT_Y[0] - 1.0..=SLOT_Y[1] + 1.0).contains(&y);
        if outside {
            worst_away = worst_away.max((p.thickness_mm - 10.0).abs());
        } else if inside(1.0) {
            worst_over = worst_over.max((p.thickness_mm - 8.0).abs());
        }
    }
    eprintln!("worst |d − 10| away {worst_away:.4} mm, |d − 8| over the slot {worst_over:.4} mm");
    assert!(worst_away <= 0.08 && worst_over <= 0.08, "{worst_away} {worst_over}");
    // pinned near the measured 0.014 / 0.012 mm
    assert!(worst_away < 0.03 && worst_over < 0.03, "pinned: {worst_away} {worst_over}");
    // slot edges: along each raster line through the slot, where the thickness crosses 9 mm;
    // across the lines, midway between the last thick and first thin line
    let mut worst_edge = 0.0_f64;
    let thin = |p: &swath_thickness::MapPoint| p.thickness_mm < 9.0;
    let mut thin_y: Vec<f64> = Vec::new();
    let along = 71; // (940 − 660) / 4 + 1 readings per line
    for line in map.points.chunks(along) {
        let y = line[0].surface[1];
        let mut xs: Vec<f64> =
            line.windows(2).filter(|w| thin(&w[0]) != thin(&w[1])).map(|w| 0.5 * (w[0].surface[0] + w[1].surface[0])).collect();
        xs.sort_by(f64::total_cmp);
        if line.iter().any(thin) {
            thin_y.push(y);
            assert_eq!(xs.len(), 2, "line y = {y}: two edges");
            worst_edge = worst_edge.max((xs[0] - SLOT_X[0]).abs()).max((xs[1] - SLOT_X[1]).abs());
        }
    }
    let (lo, hi) = thin_y.iter().fold((f64::MAX, f64::MIN), |(a, b), y| (a.min(*y), b.max(*y)));
    worst_edge = worst_edge.max((lo - 1.0 - SLOT_Y[0]).abs()).max((hi + 1.0 - SLOT_Y[1]).abs());
    eprintln!("worst slot-edge error {worst_edge:.3} mm");
    assert!(worst_edge <= 4.0, "{worst_edge}");
    assert!(worst_edge <= 2.0 + 1e-9, "pinned: half the 4 mm step at most");
    assert_eq!(colour(10.0, 10.0, 2.0), [0, 0, 255]);
    assert_eq!(colour(8.0, 10.0, 2.0), [255, 0, 0]);
    // Against the nominal 10 mm (the median of a mostly sound plate) ± 1 mm: the readings over
    // the slot are the abnormal (red) ones, the rest blue.
    let nominal = Nominal::median_of(&map, 1.0).expect("a nominal");
    assert!((nominal.thickness_mm - 10.0).abs() < 0.02, "median {}", nominal.thickness_mm);
    let stats = map_stats(&map, &nominal);
    let over_slot = map.points.iter().filter(|p| p.thickness_mm < 9.0).count();
    assert_eq!(stats.abnormal, over_slot);
    assert!(stats.min_mm < 8.05 && stats.max_mm > 9.95 && stats.readings == map.points.len());
    for (p, c) in map.points.iter().zip(map_colours(&map, &nominal)) {
        if p.thickness_mm < 9.0 {
            assert_eq!(c, [255, 0, 0]);
        } else {
            assert!(c[0] == 0 && c[1] <= 20 && c[2] == 255, "{} mm: {c:?}", p.thickness_mm);
        }
    }
}

#[test]
fn the_colour_scale_runs_blue_cyan_green_yellow_red() {
    // s = |d − nominal| / tolerance: 0 blue, ¼ cyan, ½ green, ¾ yellow, ≥ 1 red, either way.
    assert_eq!(colour(10.0, 10.0, 1.0), [0, 0, 255]);
    assert_eq!(colour(9.75, 10.0, 1.0), [0, 255, 255]);
    assert_eq!(colour(10.5, 10.0, 1.0), [0, 255, 0]);
    assert_eq!(colour(9.25, 10.0, 1.0), [255, 255, 0]);
    assert_eq!(colour(9.0, 10.0, 1.0), [255, 0, 0]);
    assert_eq!(colour(2.0, 10.0, 1.0), [255, 0, 0], "far below: red");
    assert_eq!(colour(14.0, 10.0, 1.0), [255, 0, 0], "far above: red");
    assert_eq!(colour(f64::NAN, 10.0, 1.0), [255, 0, 0]);
    assert!(Nominal::new(10.0, 0.0).is_err() && Nominal::new(f64::NAN, 1.0).is_err() && Nominal::new(10.0, 1.0).is_ok());
}

#[test]
fn bad_rasters_and_maps_are_refused() {
    assert!(serpentine([1.0, 0.0], [0.0, 1.0], 0.0, 1.0, 1.0).is_err());
    assert!(serpentine([0.0, 1.0], [0.0, 1.0], 0.0, 0.0, 1.0).is_err());
    assert!(serpentine([0.0, 1.0], [0.0, 1.0], f64::NAN, 1.0, 1.0).is_err());
    let poses = serpentine([0.0, 2.0], [0.0, 2.0], 0.0, 1.0, 1.0).expect("a 3 × 3 raster");
    assert_eq!(poses.len(), 9);
    assert!(fuse(&poses, &[1.0; 8]).is_err(), "lengths differ");
    assert!(fuse(&poses[..2], &[1.0; 2]).is_err(), "too few");
    let mut d = vec![f64::NAN; 9];
    d[0] = 1.0;
    assert!(fuse(&poses, &d).is_err(), "NaN readings dropped, too few left");
}
