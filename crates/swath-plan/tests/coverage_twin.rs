//! Scan coverage against the twin: the coverage `swath plan cover` predicts for the steel-node
//! plan agrees within 2 % of the area with what simulating that plan on the twin captures.
//!
//! Ground truth comes from the simulation: every sweep of the plan is driven through
//! `swath_twin::simulate_sweep` (the twin's profiler ray casts the scene, with its own
//! stand-off, incidence and receiver-occlusion rules), the captured points are placed by the
//! true sensor poses, and a surface sample counts as captured when the points within 1.5 mm of
//! it along its tangent plane (and within 0.3 mm of that plane) give at least D points/mm²
//! (count / π·1.5²) — the density rule of the prediction, judged on the same samples.
//!
//! Run: `cargo test -p swath-plan --test coverage_twin -- --nocapture` (prints the figures).

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use swath_cell::{CellConfig, SensorModel};
use swath_geom::Point3;
use swath_plan::coverage::{cover, CoverageOptions, SurfaceSamples};
use swath_plan::{plan_from_script, Plan};
use swath_twin::{builtin_scene, simulate_sweep, LinearPath, ProfilerModel, Raycaster, Scene, SweepConfig};

/// The steel-node family of docs/examples/steel-node.traj (φ ∈ {−40°, 0°, 40°} × θ ∈ {−20°,
/// 20°} at 380 mm), its sweeps 450 mm long so the whole 400 mm beam passes under the line, one
/// profile every 0.5 mm.
const STEEL_NODE_PLAN: &str = "convention kuka\nspeed 100\ntool profiler 0,0,100,0,0,0 mass 1.2\n\
    spherical 800,0,190 radius 380 phi -40..40 count 3 theta -20..20 step 40 sweep 450 profiles 901\n";

/// Points per profile of the tests' profiler (the LJ-X8400's 3200 would take 4× as long).
const SAMPLES: usize = 800;
/// The density rule, points/mm²: the plan's profiles give 7.6 at normal incidence and 380 mm.
const MIN_DENSITY: f64 = 2.0;
/// Radius of the disc the captured density is counted in, mm.
const DISC_MM: f64 = 1.5;
/// Half the thickness of that disc along the sample's normal, mm.
const SLAB_MM: f64 = 0.3;

fn cell() -> CellConfig {
    let sensor = SensorModel { samples: SAMPLES, min_density_per_mm2: MIN_DENSITY, ..SensorModel::default() };
    CellConfig { sensor, ..CellConfig::default() }
}

fn profiler() -> ProfilerModel {
    ProfilerModel { samples: SAMPLES, ..ProfilerModel::lj_x8400() }
}

#[test]
fn the_cell_sensor_defaults_are_the_twin_profiler() {
    let (s, p) = (SensorModel::default(), ProfilerModel::lj_x8400());
    assert_eq!(s.samples, p.samples);
    assert_eq!((s.line_width_mm, s.reference_mm, s.range_half_mm), (p.line_width_mm, p.reference_mm, p.range_half_mm));
    assert_eq!(s.max_incidence_rad, p.max_incidence_rad);
    assert_eq!(s.camera_in_sensor, p.camera_in_sensor);
}

/// The captured points of every scanning move of `plan`, simulated on the twin (base frame).
fn simulate(scene: &Scene, raycaster: &Raycaster, plan: &Plan, cell: &CellConfig) -> Vec<[f32; 3]> {
    let targets = plan.resolve().expect("the plan resolves");
    let mut points = Vec::new();
    for pair in targets.windows(2) {
        let (from, to) = (&pair[0], &pair[1]);
        if to.profiles < 2 {
            continue;
        }
        let tool = to.tool.as_ref().expect("the plan names its tool").flange_from_tcp;
        let path = LinearPath::new(from.base_from_tcp, to.base_from_tcp).expect("a sweep");
        let length = (to.base_from_tcp.translation.vector - from.base_from_tcp.translation.vector).norm();
        let config = SweepConfig {
            speed_mm_s: to.speed_mm_s.expect("a speed"),
            profile_spacing_mm: length / (to.profiles - 1) as f64,
            flange_from_sensor: cell.flange_from_sensor,
            flange_from_tcp: tool,
            ..SweepConfig::default()
        };
        let rec = simulate_sweep(raycaster, scene, &profiler(), &path, &config).expect("the sweep simulates");
        assert_eq!(rec.profiles.len() as u64, to.profiles, "the twin exposes the plan's profiles");
        for (profile, pose) in rec.profiles.iter().zip(&rec.true_base_from_sensor) {
            for i in (0..profile.len()).filter(|&i| profile.is_valid(i)) {
                let p = pose * Point3::new(f64::from(profile.x_mm[i]), 0.0, f64::from(profile.z_mm[i]));
                points.push([p.x as f32, p.y as f32, p.z as f32]);
            }
        }
    }
    points
}

/// Per sample: the captured density (points/mm²) in its disc.
fn captured_density(samples: &SurfaceSamples, points: &[[f32; 3]]) -> Vec<f64> {
    let tree = ImmutableKdTree::<f32, 3>::new_from_slice(points).expect("a tree over the captured points");
    let r2 = (DISC_MM * DISC_MM) as f32;
    let disc = std::f64::consts::PI * DISC_MM * DISC_MM;
    samples
        .points
        .iter()
        .zip(&samples.normals)
        .map(|(p, n)| {
            let q = p.map(|v| v as f32);
            let mut count = 0usize;
            tree.query(&q).within::<SquaredEuclidean<f32>>(r2).unsorted().visit(|h| {
                let c = points[h.item as usize];
                let off = (0..3).map(|k| (f64::from(c[k]) - p[k]) * n[k]).sum::<f64>();
                if off.abs() <= SLAB_MM {
                    count += 1;
                }
            });
            count as f64 / disc
        })
        .collect()
}

#[test]
fn steel_node_prediction_agrees_with_the_twin_within_two_percent_of_area() {
    let scene = builtin_scene("steel-node").expect("the steel node");
    let raycaster = Raycaster::new(&scene.mesh).expect("a ray caster");
    let plan = plan_from_script(STEEL_NODE_PLAN).expect("the plan");
    let cell = cell();
    let options = CoverageOptions { spacing_mm: 1.0, ..CoverageOptions::for_sensor(&cell.sensor) };
    let predicted = cover(&scene.mesh, &plan, &cell, &options).expect("coverage");
    let points = simulate(&scene, &raycaster, &plan, &cell);
    let density = captured_density(&predicted.samples, &points);
    let areas = &predicted.samples.areas;
    let area: f64 = areas.iter().sum();
    let captured: Vec<bool> = density.iter().map(|d| *d >= MIN_DENSITY).collect();
    let captured_share = areas.iter().zip(&captured).filter(|(_, c)| **c).map(|(a, _)| a).sum::<f64>() / area;
    let disagree = (0..areas.len()).filter(|&i| captured[i] != predicted.covered[i]).map(|i| areas[i]).sum::<f64>() / area;
    let r = &predicted.report;
    println!(
        "steel node, 6 sweeps × 901 profiles × {SAMPLES} points, D = {MIN_DENSITY}/mm²: area {:.0} mm², {} samples; \
         predicted {:.4}, captured {:.4} (difference {:+.4}); samples judged differently: {:.4} of the area; \
         {} captured points",
        r.area_mm2,
        r.samples,
        r.covered_area_share,
        captured_share,
        r.covered_area_share - captured_share,
        disagree,
        points.len()
    );
    println!("uncovered: {:?}", r.uncovered);
    assert!((r.covered_area_share - captured_share).abs() <= 0.02, "predicted {} vs captured {captured_share}", r.covered_area_share);
    // Pinned near the measured figures (predicted 0.2282, captured 0.2288, 0.0026 of the area
    // judged differently).
    assert!((r.covered_area_share - 0.2282).abs() < 0.003, "share {}", r.covered_area_share);
    assert!(disagree <= 0.005, "{disagree} of the area judged differently");
}
