//! TSDF fusion of the six steel-node sweeps against the twin's truth (true poses, no
//! calibration error), with the default parameters, raw and voxelled at 0.5 mm: mesh-to-truth
//! RMS over the vertices near a measured point and away from the true scene's creases, holes
//! (measured points without a surface near them), welded vertices, edge-manifold, consistent
//! orientation toward the sensors; and the clear errors for bad input.
//!
//! The sweeps are reduced so the test takes seconds: 800 samples per profile (0.26 mm apart)
//! and a profile every 0.4 mm, instead of 3200 and 0.1 mm.

use std::collections::HashMap;
use std::sync::OnceLock;

use swath_cloud::{map_profiles, MapOptions, PointCloud};
use swath_geom::Point3;
use swath_mesh::{crease_edges, distances_to_mesh, distances_to_surface, stats, topology, Creases, Raycaster, TriMesh};
use swath_reconstruct::{fuse_tsdf, Error, TsdfMesh, TsdfOptions};
use swath_twin::motion::steel_node_sweeps;
use swath_twin::profiler::ProfilerModel;
use swath_twin::scene::{builtin_scene, Scene};
use swath_twin::sweep::{simulate_sweep, SweepConfig};

struct Fixture {
    truth: Raycaster,
    creases: Creases,
    sweeps: Vec<PointCloud>,
}

fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let scene: Scene = builtin_scene("steel-node").expect("scene");
        let truth = scene.raycaster().expect("raycaster");
        let mut segments = Vec::new();
        for part in &scene.parts {
            segments.extend(crease_edges(&scene.part_mesh(&part.name).expect("part"), 20.0));
        }
        let creases = Creases::from_segments(segments).expect("creases");
        let profiler = ProfilerModel { samples: 800, ..ProfilerModel::lj_x8400() };
        let sweeps = steel_node_sweeps(Point3::from(scene.center()))
            .expect("sweeps")
            .iter()
            .enumerate()
            .map(|(i, path)| {
                let config = SweepConfig { profile_spacing_mm: 0.4, seed: i as u64, ..SweepConfig::default() };
                let rec = simulate_sweep(&truth, &scene, &profiler.clone().with_seed(i as u64), path, &config).expect("sweep");
                let poses: Vec<_> = rec.true_base_from_sensor.iter().map(|p| Some(*p)).collect();
                let options = MapOptions { with_sensor_position: true, scan_id: Some(i as u16) };
                map_profiles(&rec.profiles, &poses, &options).expect("mapped").cloud
            })
            .collect();
        Fixture { truth, creases, sweeps }
    })
}

/// The finite points of `clouds` and their sensor positions.
fn measured(clouds: &[PointCloud]) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
    let mut points = Vec::new();
    let mut sensors = Vec::new();
    for c in clouds {
        let s = c.sensor_position.as_ref().expect("sensor positions");
        for (i, (p, q)) in c.positions.iter().zip(s).enumerate() {
            if c.is_valid(i) {
                points.push(*p);
                sensors.push(*q);
            }
        }
    }
    (points, sensors)
}

/// Which of `queries` lie within `radius` of one of `points` (a hash grid of `radius` cells).
fn near(points: &[[f32; 3]], queries: &[[f32; 3]], radius: f32) -> Vec<bool> {
    let cell = |p: &[f32; 3]| p.map(|x| (x / radius).floor() as i32);
    let mut grid: HashMap<[i32; 3], Vec<[f32; 3]>> = HashMap::new();
    for p in points {
        grid.entry(cell(p)).or_default().push(*p);
    }
    queries
        .iter()
        .map(|q| {
            let c = cell(q);
            (-1..=1).any(|dz| {
                (-1..=1).any(|dy| {
                    (-1..=1).any(|dx| {
                        grid.get(&[c[0] + dx, c[1] + dy, c[2] + dz])
                            .is_some_and(|ps| ps.iter().any(|p| (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f32>() <= radius * radius))
                    })
                })
            })
        })
        .collect()
}

/// The figures of one fused mesh.
#[derive(Debug)]
struct Quality {
    rms_mm: f64,
    scored_vertices: usize,
    hole_share: f64,
    scored_points: usize,
    wrong_way_share: f64,
}

fn quality(f: &Fixture, mesh: &TriMesh, clouds: &[PointCloud]) -> Quality {
    let (points, sensors) = measured(clouds);
    // RMS over vertices within 0.5 mm of a measured point and > 2 mm from a true crease.
    let is_near = near(&points, &mesh.vertices, 0.5);
    let to_crease = f.creases.distances(&mesh.vertices);
    let scored: Vec<[f32; 3]> =
        mesh.vertices.iter().zip(is_near.iter().zip(&to_crease)).filter(|(_, (&n, &c))| n && c > 2.0).map(|(v, _)| *v).collect();
    let s = stats(&distances_to_surface(&f.truth, &scored));
    // Holes: measured points > 2 mm from a crease without the mesh within 0.2 mm (every 5th point).
    let sample: Vec<usize> = (0..points.len()).step_by(5).collect();
    let sampled: Vec<[f32; 3]> = sample.iter().map(|&i| points[i]).collect();
    let point_crease = f.creases.distances(&sampled);
    let to_mesh = distances_to_mesh(mesh, &sampled).expect("distances");
    let away: Vec<usize> = (0..sampled.len()).filter(|&k| point_crease[k] > 2.0).collect();
    let holes = away.iter().filter(|&&k| to_mesh[k].is_nan() || to_mesh[k] > 0.2).count();
    // Orientation: the triangle nearest each sampled point faces its sensor.
    let rc = Raycaster::new(mesh).expect("bvh");
    let mut wrong = 0;
    for &k in &away {
        let p = sampled[k];
        let c = rc.closest_point(p.map(f64::from)).expect("closest");
        let n = mesh.face_normal(c.triangle as usize);
        let s = sensors[sample[k]];
        let to_sensor = [s[0] - p[0], s[1] - p[1], s[2] - p[2]];
        if n[0] * to_sensor[0] + n[1] * to_sensor[1] + n[2] * to_sensor[2] < 0.0 {
            wrong += 1;
        }
    }
    Quality {
        rms_mm: s.rms_mm,
        scored_vertices: s.count,
        hole_share: holes as f64 / away.len() as f64,
        scored_points: away.len(),
        wrong_way_share: wrong as f64 / away.len() as f64,
    }
}

/// Welded (no two vertices at one position, every vertex used), edge-manifold, oriented.
fn check_topology(m: &TsdfMesh) {
    let mesh = &m.mesh;
    let t = topology(mesh);
    println!("topology {t:?}");
    assert!(t.is_edge_manifold(), "{t:?}");
    assert!(t.is_consistently_oriented(), "{t:?}");
    assert_eq!(t.degenerate_triangles, 0);
    let mut keys: Vec<[u32; 3]> = mesh.vertices.iter().map(|v| v.map(f32::to_bits)).collect();
    keys.sort_unstable();
    keys.dedup();
    assert_eq!(keys.len(), mesh.vertices.len(), "vertices at one position are welded");
    let mut used = vec![false; mesh.vertices.len()];
    mesh.triangles.iter().flatten().for_each(|&i| used[i as usize] = true);
    assert!(used.iter().all(|&u| u));
    // Open only where no sweep saw: few boundary edges for the surface (an open box of the
    // beam's underside, the tube and post ends, occlusion shadows).
    assert!((t.boundary_edges as f64) < 0.02 * t.edges as f64, "{t:?}");
}

fn fused(clouds: &[PointCloud]) -> TsdfMesh {
    let refs: Vec<&PointCloud> = clouds.iter().collect();
    let started = std::time::Instant::now();
    let m = fuse_tsdf(&refs, &TsdfOptions::default(), &mut |_, _| {}).expect("fused");
    println!(
        "{} points → {} blocks ({} MB), {} vertices, {} triangles, {} fragments dropped in {:.2} s",
        m.points,
        m.blocks,
        m.volume_bytes / 1_000_000,
        m.mesh.vertices.len(),
        m.mesh.triangles.len(),
        m.dropped_fragments,
        started.elapsed().as_secs_f64()
    );
    m
}

#[test]
fn six_raw_sweeps_fuse_onto_the_true_surface() {
    let f = fixture();
    let m = fused(&f.sweeps);
    check_topology(&m);
    let q = quality(f, &m.mesh, &f.sweeps);
    println!("raw: {q:?}");
    assert!(q.scored_vertices > 500_000 && q.scored_points > 200_000, "{q:?}");
    // Measured 0.0159 mm (holes 0.052 %).
    assert!((0.013..0.019).contains(&q.rms_mm), "pinned near 0.0159 mm, {q:?}");
    assert!(q.rms_mm <= 0.03, "issue target: RMS ≤ 0.03 mm, {q:?}");
    assert!(q.hole_share <= 0.001, "issue target: ≤ 0.1 % of points without a surface, {q:?}");
    assert!(q.wrong_way_share < 1e-3, "{q:?}");
}

#[test]
fn six_voxelled_sweeps_fuse_onto_the_true_surface() {
    let f = fixture();
    let voxelled: Vec<PointCloud> = f.sweeps.iter().map(|c| swath_filter::voxel_downsample(c, 0.5).expect("voxel")).collect();
    let m = fused(&voxelled);
    check_topology(&m);
    // Scored against the voxel centroids (what the mesher was given).
    let q = quality(f, &m.mesh, &voxelled);
    println!("voxelled: {q:?}");
    assert!(q.scored_vertices > 300_000 && q.scored_points > 100_000, "{q:?}");
    // Measured 0.0206 mm (holes 0.072 %).
    assert!((0.017..0.024).contains(&q.rms_mm), "pinned near 0.0206 mm, {q:?}");
    assert!(q.rms_mm <= 0.03, "issue target: RMS ≤ 0.03 mm, {q:?}");
    assert!(q.hole_share <= 0.001, "issue target: ≤ 0.1 % of points without a surface, {q:?}");
    assert!(q.wrong_way_share < 1e-3, "{q:?}");
}

#[test]
fn bad_input_gets_a_clear_error() {
    let f = fixture();
    let none = &mut |_: usize, _: usize| {};
    let sweep = &f.sweeps[0];
    let err = |clouds: &[&PointCloud], o: &TsdfOptions| fuse_tsdf(clouds, o, &mut |_, _| {}).expect_err("refused");
    assert_eq!(err(&[], &TsdfOptions::default()), Error::EmptyCloud);
    assert_eq!(err(&[&PointCloud::default()], &TsdfOptions::default()), Error::EmptyCloud);
    let mut nan = PointCloud::from_positions(vec![[f32::NAN; 3]; 10]);
    nan.sensor_position = Some(vec![[0.0; 3]; 10]);
    assert_eq!(err(&[&nan], &TsdfOptions::default()), Error::NoValidPoints { points: 10 });
    for voxel in [0.0, -1.0, f32::NAN] {
        let e = err(&[sweep], &TsdfOptions { voxel_mm: voxel, ..TsdfOptions::default() });
        assert!(e.to_string().contains("voxel"), "{e}");
    }
    let e = err(&[sweep], &TsdfOptions { truncation_mm: Some(0.5), ..TsdfOptions::default() });
    assert!(e.to_string().contains("truncation (mm) = 0.5") && e.to_string().contains("> the voxel size 0.5 mm"), "{e}");
    let mut bare = sweep.clone();
    bare.sensor_position = None;
    let e = err(&[sweep, &bare], &TsdfOptions::default());
    assert_eq!(e, Error::NoSensorPositions { cloud: 1 });
    assert!(e.to_string().contains("cloud 1 has no sensor positions"), "{e}");
    // With a viewpoint the same cloud fuses (the profiler's middle position is a fair origin).
    let plate = PointCloud::from_positions((0..40_000).map(|i| [(i % 200) as f32 * 0.1, (i / 200) as f32 * 0.1, 0.0]).collect());
    let m = fuse_tsdf(&[&plate], &TsdfOptions { viewpoint: Some([10.0, 10.0, 300.0]), ..TsdfOptions::default() }, none).expect("plate");
    assert!(m.mesh.triangles.len() > 1000);
    // A flat plate seen from above: every triangle faces up, on z = 0.
    assert!((0..m.mesh.triangles.len()).all(|t| m.mesh.face_normal(t)[2] > 0.99));
    let inner = m.mesh.vertices.iter().filter(|v| v[0] > 2.0 && v[0] < 18.0 && v[1] > 2.0 && v[1] < 18.0);
    let worst = inner.map(|v| v[2].abs()).fold(0.0, f32::max);
    println!("plate: worst |z| inside {worst:e} mm");
    assert!(worst < 1e-3, "on the plate: {worst} mm");
    // Too far from the origin for the lattice keys.
    let far = PointCloud { sensor_position: Some(vec![[1e9, 0.0, 300.0]]), ..PointCloud::from_positions(vec![[1e9, 0.0, 0.0]]) };
    assert!(err(&[&far], &TsdfOptions::default()).to_string().contains("too far from the origin"));
}
