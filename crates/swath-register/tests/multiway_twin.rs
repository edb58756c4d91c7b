//! Multiway registration of the six steel-node sweeps of the twin (reduced: a profile every
//! 0.25 mm, 1600 samples a line — the demo takes 0.1 mm and 3200 — the same paths and overlaps),
//! mapped with the true poses and then each given a robot-like pose error of 0.2 mm / 0.2°: a
//! rotation about a point near the part centre plus a shift, applied to positions and sensor
//! positions. The truth is independent of the code under test: input i must map into input 0's
//! frame by `E_0 · E_i⁻¹`; errors are measured at the part's centroid (the volume centroid of
//! the true scene's closed meshes).

use std::sync::OnceLock;

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use swath_cloud::{map_profiles, MapOptions, PointCloud};
use swath_register::{multiway, Error, MultiwayOptions};
use swath_twin::motion::steel_node_sweeps;
use swath_twin::profiler::ProfilerModel;
use swath_twin::scene::builtin_scene;
use swath_twin::sweep::{simulate_sweep, SweepConfig};

/// The profiler's range noise σ, mm.
const SIGMA_MM: f64 = 0.02;

struct Fixture {
    /// The sweeps as mapped with the true poses (base frame, mm).
    exact: Vec<PointCloud>,
    /// Scan centre (the top flange's centre), base frame, mm: the injected rotations' pivot is
    /// near it.
    center: Point3<f64>,
    /// The part's centroid (volume centroid of the scene), base frame, mm.
    centroid: Point3<f64>,
}

/// Volume centroid of a closed, outward-oriented triangle mesh (signed tetrahedra from the
/// origin), mm.
fn volume_centroid(mesh: &swath_mesh::TriMesh) -> Point3<f64> {
    let (mut volume, mut moment) = (0.0, Vector3::zeros());
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| Vector3::from(mesh.vertices[i as usize].map(f64::from)));
        let v = a.dot(&b.cross(&c)) / 6.0;
        volume += v;
        moment += v * (a + b + c) / 4.0;
    }
    Point3::from(moment / volume)
}

fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let scene = builtin_scene("steel-node").expect("scene");
        let truth = scene.raycaster().expect("raycaster");
        let c = scene.center();
        let paths = steel_node_sweeps(swath_geom::Point3::from(c)).expect("sweeps");
        let profiler = ProfilerModel { samples: 1600, ..ProfilerModel::lj_x8400() };
        assert!((profiler.range_noise_mm - SIGMA_MM).abs() < 1e-12);
        let exact = paths
            .iter()
            .enumerate()
            .map(|(i, path)| {
                let config = SweepConfig { profile_spacing_mm: 0.25, seed: 11 + i as u64, ..SweepConfig::default() };
                let rec = simulate_sweep(&truth, &scene, &profiler, path, &config).expect("sweep");
                let poses: Vec<_> = rec.true_base_from_sensor.iter().map(|p| Some(*p)).collect();
                let options = MapOptions { with_sensor_position: true, scan_id: Some(i as u16) };
                map_profiles(&rec.profiles, &poses, &options).expect("mapped").cloud
            })
            .collect();
        Fixture { exact, center: Point3::new(c[0], c[1], c[2]), centroid: volume_centroid(&scene.mesh) }
    })
}

/// The injected error of sweep i: 0.2° about an axis through a point 5 mm from the part centre,
/// then 0.2 mm along a direction, both varying with i.
fn injected(i: usize, center: &Point3<f64>) -> Isometry3<f64> {
    let a = i as f64 * 1.1;
    let axis = nalgebra::Unit::new_normalize(Vector3::new(a.cos(), a.sin(), 0.5));
    let pivot = center + Vector3::new(5.0, -3.0, 2.0);
    let rotation = UnitQuaternion::from_axis_angle(&axis, 0.2_f64.to_radians());
    let about = Translation3::from(pivot.coords) * rotation * Translation3::from(-pivot.coords);
    let shift = Vector3::new((a + 0.7).sin(), (a + 0.7).cos(), 0.3).normalize() * 0.2;
    Translation3::from(shift) * about
}

fn moved(cloud: &PointCloud, by: &Isometry3<f64>) -> PointCloud {
    let mut out = cloud.clone();
    let apply = |p: &mut [f32; 3]| {
        let q = by * Point3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2]));
        *p = [q.x as f32, q.y as f32, q.z as f32];
    };
    out.positions.iter_mut().for_each(apply);
    if let Some(s) = out.sensor_position.as_mut() {
        s.iter_mut().for_each(apply);
    }
    out
}

fn perturbed() -> (Vec<PointCloud>, Vec<Isometry3<f64>>) {
    let f = fixture();
    let errors: Vec<_> = (0..f.exact.len()).map(|i| injected(i, &f.center)).collect();
    let clouds = f.exact.iter().zip(&errors).map(|(c, e)| moved(c, e)).collect();
    (clouds, errors)
}

/// The flange's top face, z = 190 mm in the base frame: a sweep whose every point lies on it
/// (the twin's scan 2, φ = 0°, θ = −20°: the post and the tube are out of its sight) carries no
/// information on its translation within the plane or its rotation about the plane's normal.
const FLANGE_TOP_Z_MM: f64 = 190.0;

/// True when every exact point of `cloud` lies within 0.5 mm (25 σ) of the flange's top face
/// (the post and the tube rise 40 mm and more above it).
fn sees_only_the_flange(cloud: &PointCloud) -> bool {
    cloud.positions.iter().filter(|p| p.iter().all(|v| v.is_finite())).all(|p| (f64::from(p[2]) - FLANGE_TOP_Z_MM).abs() < 0.5)
}

/// Six perturbed sweeps against the target: within 0.02 mm / 0.005° of the truth (at the
/// part's centroid), scan-to-scan point-to-plane RMS ≤ 1.2 σ (0.024 mm).
///
/// Scan 2 sees nothing but the flange's top face (checked here from its exact points): no
/// registration can measure its in-plane translation or its rotation about the face's normal,
/// and the registration leaves those where the other scans' edges put them. For it the test
/// measures what the face does fix — the tilt of the face and the offset along its normal at the
/// centroid — and prints the rest (≈ 0.22 mm in-plane, its injected relative shift).
///
/// Measured (h-multiway, 2026-12-15): worst 0.0055 mm / 0.00054° (scan 4; scans 1, 3, 4, 5 in
/// full, scan 2 its tilt 0.00029° and normal offset 0.00018 mm), RMS 0.209 → 0.0198 mm, all 15
/// pairs kept: the target is met. Other noise seeds of the same sweeps (a scratch run, sweep
/// seeds 101… and 202…, positions at the scan centre): 0.0038 mm / 0.0033° and 0.0047 mm /
/// 0.0017°, all about the vertical —
/// the graph's Cramér–Rao σ of that rotation is ≈ 0.002° at this sampling, so the target holds
/// at ≈ 2.5 σ here (the demo's 0.1 mm × 3200 samples put ≈ 5× more samples in each voxel). It
/// was 0.0228 mm / 0.0220° / 0.0251 mm (h-weak, 800 samples every 0.5 mm) because of (1)
/// pairs matched across creases (a flange's edge face onto the top face, a normal-angle check
/// now refuses them, and points of non-planar neighbourhoods take no part), (2) the
/// tangent-plane bias on the tube (residuals along the mean of both normals, symmetric
/// point-to-plane, remove it), (3) plane-only pairs whose noisy normals claimed information on
/// the in-plane directions (a direction now counts only above 4× the normals' noise floor, and
/// the information matrix keeps only the directions solved), and (4) two points per voxel at
/// that sampling: Cramér–Rao σ of the weakest rotations ≈ 0.007° (now ≈ 0.002°).
/// 33–45 s for this file's three ignored tests in release on two cores at load 11.
#[test]
#[ignore = "simulates six sweeps and registers them (minutes in debug); run: cargo test --release -p swath-register --test multiway_twin -- --ignored"]
fn six_perturbed_sweeps_come_back_to_the_truth() {
    let f = fixture();
    let (clouds, errors) = perturbed();
    let result = multiway(&clouds, &MultiwayOptions::default()).expect("registers");
    let at = errors[0] * f.centroid;
    // The flange's top face in the reference frame (input 0's), and its normal.
    let face_normal = errors[0].rotation * Vector3::z();
    eprintln!("part centroid {:.1?} (scan centre {:.1?})", f.centroid.coords.as_slice(), f.center.coords.as_slice());
    let (mut worst_mm, mut worst_deg) = (0.0_f64, 0.0_f64);
    for (i, pose) in result.reference_from_scan.iter().enumerate() {
        let truth = errors[0] * errors[i].inverse();
        let difference = pose * truth.inverse();
        let offset = difference * at - at;
        let (mm, deg) = (offset.norm(), difference.rotation.angle().to_degrees());
        if sees_only_the_flange(&f.exact[i]) {
            let tilt = (difference.rotation * face_normal).angle(&face_normal).to_degrees();
            let normal_mm = face_normal.dot(&offset).abs();
            eprintln!("scan {i}: flange only: tilt {tilt:.5}°, offset along the normal {normal_mm:.5} mm (unmeasurable: {mm:.4} mm / {deg:.4}° in all)");
            worst_mm = worst_mm.max(normal_mm);
            worst_deg = worst_deg.max(tilt);
        } else {
            eprintln!("scan {i}: {mm:.5} mm / {deg:.5}° off the truth at the part's centroid");
            worst_mm = worst_mm.max(mm);
            worst_deg = worst_deg.max(deg);
        }
    }
    let flange_only: Vec<usize> = (0..f.exact.len()).filter(|&i| sees_only_the_flange(&f.exact[i])).collect();
    assert_eq!(flange_only, vec![2], "the twin's scan plan: only scan 2 sees nothing but the flange");
    let injected_mm = (1..errors.len()).map(|i| ((errors[0] * errors[i].inverse()) * at - at).norm()).fold(0.0, f64::max);
    eprintln!(
        "worst {worst_mm:.5} mm / {worst_deg:.5}° (injected up to {injected_mm:.3} mm); RMS {:.5} → {:.5} mm; edges {}",
        result.rms_before_mm,
        result.rms_after_mm,
        result.edges.len()
    );
    for e in &result.edges {
        // The pair's own error against the true relative pose E_j · E_i⁻¹, at the part's centroid.
        let pair_error = e.target_from_source.map(|t| {
            let truth = errors[e.target] * errors[e.source].inverse();
            let d = t * truth.inverse();
            let at = errors[e.target] * f.centroid;
            ((d * at - at).norm(), d.rotation.angle().to_degrees())
        });
        eprintln!(
            "  {} → {} {:?} overlap {:.3} rms {:.4} inliers {:.3} w {:.3} pruned {} pair error {:?} {:?}",
            e.source, e.target, e.kind, e.overlap_share, e.rms_mm, e.inlier_share, e.weight, e.pruned, pair_error, e.failure
        );
    }
    // The target, and the measured 0.0055 mm / 0.00054° / 0.0198 mm pinned (slack for
    // other seeds and thread orders).
    assert!(worst_mm <= 0.02, "target: position error at the part's centroid {worst_mm} mm");
    assert!(worst_deg <= 0.005, "target: rotation error {worst_deg}°");
    assert!(result.rms_after_mm <= 1.2 * SIGMA_MM, "target: RMS after {} mm (1.2 σ = {} mm)", result.rms_after_mm, 1.2 * SIGMA_MM);
    assert!(worst_mm <= 0.01, "pinned: {worst_mm} mm (measured 0.0055)");
    assert!(worst_deg <= 0.004, "pinned: {worst_deg}° (measured 0.00054; other seeds up to 0.0033)");
    assert!(result.rms_after_mm <= 0.021, "pinned: RMS after {} mm (measured 0.0198)", result.rms_after_mm);
    assert!(result.rms_before_mm > 5.0 * result.rms_after_mm, "{} → {}", result.rms_before_mm, result.rms_after_mm);
    assert!(result.edges.iter().all(|e| e.failure.is_none() && !e.pruned));
}

/// A sweep moved 30 mm cannot be registered: the result is an error naming the scan and its
/// pairs' figures, never a pose. (Slid 30 mm across the flange, its pairs still overlap on the
/// flange's top face, which measures nothing within it; the post and the tube, which fix the
/// slide in the scan's own data, matched nothing — that is what refuses it.)
#[test]
#[ignore = "simulates six sweeps and registers them (minutes in debug); run: cargo test --release -p swath-register --test multiway_twin -- --ignored"]
fn a_sweep_moved_30_mm_is_refused_with_the_figures() {
    let (mut clouds, _) = perturbed();
    clouds.truncate(4); // four sweeps are enough to show it, and faster
    clouds[3] = moved(&clouds[3], &Isometry3::translation(30.0, 0.0, 0.0));
    let result = multiway(&clouds, &MultiwayOptions::default());
    let error = result.expect_err("refused");
    let text = error.to_string();
    match &error {
        Error::Disconnected { unreached, .. } => assert!(unreached.contains(&3), "{text}"),
        other => panic!("{other}"),
    }
    assert!(text.contains("scan 2 → 3") && text.contains('%'), "{text}");
}

/// A scan that overlaps nothing (a sweep 500 mm away) is an error naming it.
#[test]
#[ignore = "simulates six sweeps and registers them (minutes in debug); run: cargo test --release -p swath-register --test multiway_twin -- --ignored"]
fn a_scan_overlapping_nothing_is_refused() {
    let (mut clouds, _) = perturbed();
    clouds.truncate(3);
    clouds.push(moved(&clouds[0], &Isometry3::translation(0.0, 500.0, 0.0)));
    let error = multiway(&clouds, &MultiwayOptions::default()).expect_err("refused");
    match &error {
        Error::Disconnected { unreached, .. } => assert_eq!(unreached, &vec![3], "{error}"),
        other => panic!("{other}"),
    }
    assert!(error.to_string().contains("too little overlap"), "{error}");
}

/// A small synthetic scan: a wavy 40 × 40 mm patch sampled every 0.2 mm, seen from 100 mm above.
fn patch() -> PointCloud {
    let mut positions = Vec::new();
    for i in 0..200 {
        for j in 0..200 {
            let (x, y) = (f64::from(i) * 0.2, f64::from(j) * 0.2);
            let z = 2.0 * (x / 7.0).sin() * (y / 9.0).cos();
            positions.push([x as f32, y as f32, z as f32]);
        }
    }
    let mut cloud = PointCloud::from_positions(positions);
    cloud.sensor_position = Some(vec![[20.0, 20.0, 100.0]; cloud.len()]);
    cloud
}

#[test]
fn bad_input_is_a_clear_error() {
    let two = vec![patch(), patch()];
    assert!(matches!(multiway(&two[..1], &MultiwayOptions::default()), Err(Error::BadParameter { .. })));
    let options = MultiwayOptions { voxel_mm: 0.0, ..Default::default() };
    assert!(matches!(multiway(&two, &options), Err(Error::BadParameter { .. })));
    for variation in [0.0, -1.0, f64::NAN] {
        let options = MultiwayOptions { max_surface_variation: variation, ..Default::default() };
        assert!(matches!(multiway(&two, &options), Err(Error::BadParameter { .. })), "{variation}");
    }
    let mut nan = two.clone();
    nan[1].positions.iter_mut().for_each(|p| *p = [f32::NAN; 3]);
    assert!(matches!(multiway(&nan, &MultiwayOptions::default()), Err(Error::EmptyCloud { .. })));
    let mut bare = two.clone();
    bare[0].sensor_position = None;
    assert!(matches!(multiway(&bare, &MultiwayOptions::default()), Err(Error::BadParameter { .. })));
}
