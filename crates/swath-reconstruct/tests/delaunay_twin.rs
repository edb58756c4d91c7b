//! 2.5D Delaunay meshing of a simulated steel-node sweep against the twin's truth: seen from
//! its sensor direction the end of sweep 0 is a height field with depth jumps (the beam's
//! flange edges). With the default edge limit no triangle bridges a jump (every triangle's
//! centroid lies on the true surface to the noise), without it the jumps are bridged (the
//! control); the mesh is welded, edge-manifold and consistently oriented toward the sensor.
//!
//! Reduced so the test takes seconds: 800 samples per profile, a profile every 0.2 mm, 35 mm.

use std::sync::OnceLock;

mod common;

use swath_cloud::PointCloud;
use swath_mesh::{crease_edges, distances_to_surface, stats, topology, Creases, Raycaster, TriMesh};
use swath_reconstruct::{mesh_delaunay, DelaunayOptions};
use swath_twin::profiler::ProfilerModel;
use swath_twin::sweep::SweepConfig;

struct Fixture {
    truth: Raycaster,
    creases: Creases,
    /// The last 35 mm of sweep 0, true poses, with sensor positions.
    cloud: PointCloud,
}

fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let profiler = ProfilerModel { samples: 800, ..ProfilerModel::lj_x8400() };
        let config = SweepConfig { profile_spacing_mm: 0.2, ..SweepConfig::default() };
        let (scene, truth, cloud) = common::steel_node_sweep_end(&profiler, &config);
        let mut segments = Vec::new();
        for part in &scene.parts {
            segments.extend(crease_edges(&scene.part_mesh(&part.name).expect("part"), 20.0));
        }
        let creases = Creases::from_segments(segments).expect("creases");
        let cloud = cloud.compacted();
        Fixture { truth, creases, cloud }
    })
}

fn centroids(mesh: &TriMesh) -> Vec<[f32; 3]> {
    mesh.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| mesh.vertices[i as usize]);
            [0, 1, 2].map(|k| (a[k] + b[k] + c[k]) / 3.0)
        })
        .collect()
}

#[test]
fn steel_node_height_field_meshes_on_the_true_surface_without_bridging() {
    let f = fixture();
    let m = mesh_delaunay(&f.cloud, &DelaunayOptions::default()).expect("meshed");
    let mesh = &m.mesh;
    println!(
        "{} points → {} vertices, {} triangles; edge limit {:.3} mm, {} dropped long, {} degenerate, {} duplicates; up {:?}",
        f.cloud.len(),
        mesh.vertices.len(),
        mesh.triangles.len(),
        m.max_edge_mm,
        m.dropped_long_edge,
        m.dropped_degenerate,
        m.duplicates,
        m.up
    );
    assert!(mesh.vertices.len() > f.cloud.len() * 9 / 10, "most points are vertices");
    let topo = topology(mesh);
    assert!(topo.is_edge_manifold() && topo.is_consistently_oriented(), "{topo:?}");
    assert_eq!(topo.degenerate_triangles, 0);
    // Facing the sensor: the triangles' normals point toward their first vertex's sensor.
    let sensors = f.cloud.sensor_position.as_ref().expect("sensor");
    let facing = (0..mesh.triangles.len())
        .filter(|&t| {
            let (n, i) = (mesh.face_normal(t), mesh.triangles[t][0] as usize);
            let (v, s) = (mesh.vertices[i], sensors[m.vertex_source[i] as usize]);
            n[0] * (s[0] - v[0]) + n[1] * (s[1] - v[1]) + n[2] * (s[2] - v[2]) > 0.0
        })
        .count();
    println!("facing their sensor: {facing} of {}", mesh.triangles.len());
    assert!(facing as f64 > 0.999 * mesh.triangles.len() as f64);
    // No bridging: the triangles' centroids lie on the true surface (σ 0.02 mm along the ray).
    let c = centroids(mesh);
    let off = stats(&distances_to_surface(&f.truth, &c));
    let to_crease = f.creases.distances(&c);
    let away: Vec<f32> = distances_to_surface(&f.truth, &c).into_iter().zip(&to_crease).filter(|(_, &d)| d > 2.0).map(|(e, _)| e).collect();
    let away = stats(&away);
    println!(
        "centroid-to-truth: all rms {:.4} p99 {:.4} max {:.4} mm; > 2 mm from a crease rms {:.4} max {:.4} mm over {}",
        off.rms_mm, off.p99_mm, off.max_mm, away.rms_mm, away.max_mm, away.count
    );
    // Measured: max 0.103 mm over all, RMS 0.0086 mm away from creases (mesh target ≤ 0.03 mm);
    // 723 triangles dropped at the 1.01 mm limit; the control without it: 3.8 mm.
    assert!(off.max_mm < 0.15, "{off:?}");
    assert!((0.005..0.012).contains(&away.rms_mm) && away.rms_mm < 0.03, "{away:?}");
    assert!(m.dropped_long_edge > 500, "the jumps are there to be dropped: {}", m.dropped_long_edge);
}

#[test]
fn without_the_edge_limit_the_depth_jumps_are_bridged() {
    let f = fixture();
    let loose = mesh_delaunay(&f.cloud, &DelaunayOptions { max_edge_mm: Some(1e4), ..Default::default() }).expect("meshed");
    let off = stats(&distances_to_surface(&f.truth, &centroids(&loose.mesh)));
    println!("no limit: {} triangles, centroid max {:.2} mm", loose.mesh.triangles.len(), off.max_mm);
    assert!(off.max_mm > 1.0, "{off:?}");
}
