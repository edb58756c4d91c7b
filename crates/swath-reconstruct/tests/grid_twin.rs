//! Grid meshing of a simulated steel-node sweep against the twin's truth: the mesh's vertices
//! lie on the true surface to the profiler's noise away from creases, no triangle bridges a
//! depth jump (every triangle's centroid stays on the true surface), the mesh is welded,
//! edge-manifold and consistently oriented toward the sensor; the sweep regridded from
//! row/col gives the same mesh; Taubin smoothing brings the vertices closer to the truth.

use std::collections::HashMap;
use std::sync::OnceLock;

mod common;

use swath_cloud::PointCloud;
use swath_mesh::{distances_to_surface, stats, topology, Raycaster, TriMesh};
use swath_reconstruct::{mesh_grid, taubin_smooth, GridMeshOptions, TaubinOptions};
use swath_twin::profiler::ProfilerModel;
use swath_twin::scene::Scene;
use swath_twin::sweep::SweepConfig;

struct Fixture {
    scene: Scene,
    truth: Raycaster,
    /// Organised cloud of the last 35 mm of sweep 0 (351 profiles × 3200; it sees a depth jump
    /// near its end), mapped with the true poses, with sensor positions.
    cloud: PointCloud,
}

fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let (scene, truth, cloud) = common::steel_node_sweep_end(&ProfilerModel::lj_x8400(), &SweepConfig::default());
        Fixture { scene, truth, cloud }
    })
}

/// One triangle's use of an edge: its two ends and the triangle's normal.
type EdgeUse = ([f32; 3], [f32; 3], [f32; 3]);

/// The true scene's creases (edges whose faces differ by > 20°, or open edges), found on
/// position-welded part meshes, as thin triangles a [`Raycaster`] can measure distances to.
fn creases(scene: &Scene) -> Raycaster {
    let mut thin = TriMesh::default();
    let key = |v: &[f32; 3]| v.map(|x| (x * 1e4).round() as i64);
    let mut edges: HashMap<([i64; 3], [i64; 3]), Vec<EdgeUse>> = HashMap::new();
    for part in &scene.parts {
        let mesh = scene.part_mesh(&part.name).expect("part mesh");
        for t in 0..mesh.triangles.len() {
            let n = mesh.face_normal(t);
            let v = mesh.triangles[t].map(|i| mesh.vertices[i as usize]);
            for (a, b) in [(v[0], v[1]), (v[1], v[2]), (v[2], v[0])] {
                let (ka, kb) = (key(&a), key(&b));
                let k = if ka < kb { (ka, kb) } else { (kb, ka) };
                edges.entry(k).or_default().push((a, b, n));
            }
        }
    }
    for uses in edges.values() {
        let crease = uses.len() != 2 || {
            let (n0, n1) = (uses[0].2, uses[1].2);
            n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2] < 20f32.to_radians().cos()
        };
        if crease {
            let (a, b, n) = uses[0];
            let base = thin.vertices.len() as u32;
            let tip = [a[0] + 1e-3 * n[0], a[1] + 1e-3 * n[1], a[2] + 1e-3 * n[2]];
            thin.vertices.extend([a, b, tip]);
            thin.triangles.push([base, base + 1, base + 2]);
        }
    }
    Raycaster::new(&thin).expect("crease mesh")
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

fn longest_edge(mesh: &TriMesh) -> f32 {
    let d = |a: [f32; 3], b: [f32; 3]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
    mesh.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| mesh.vertices[i as usize]);
            d(a, b).max(d(b, c)).max(d(c, a))
        })
        .fold(0.0, f32::max)
}

/// RMS distance (mm) to the true surface of the vertices more than 2 mm from a crease.
fn rms_away_from_creases(f: &Fixture, vertices: &[[f32; 3]]) -> (f64, usize) {
    let to_crease = distances_to_surface(&creases(&f.scene), vertices);
    let away: Vec<[f32; 3]> = vertices.iter().zip(&to_crease).filter(|(_, &d)| d > 2.0).map(|(v, _)| *v).collect();
    let s = stats(&distances_to_surface(&f.truth, &away));
    (s.rms_mm, s.count)
}

#[test]
fn steel_node_sweep_meshes_on_the_true_surface_without_bridging() {
    let f = fixture();
    let started = std::time::Instant::now();
    let g = mesh_grid(&f.cloud, &GridMeshOptions::default()).expect("meshed");
    let seconds = started.elapsed().as_secs_f64();
    let m = &g.mesh;
    let spacing = g.spacing.expect("spacing");
    println!(
        "grid {:?}: {} vertices, {} triangles in {seconds:.3} s (debug); spacing along {:.4} across {:.4} mm; max edge {:.4} mm; \
         dropped long {} angle {} degenerate {}",
        g.grid,
        m.vertices.len(),
        m.triangles.len(),
        spacing.along_row_mm,
        spacing.across_rows_mm,
        g.max_edge_mm,
        g.dropped_long_edge,
        g.dropped_view_angle,
        g.dropped_degenerate
    );
    // Welded: one vertex per valid sample.
    assert_eq!(m.vertices.len(), f.cloud.valid_count());
    assert!(g.view_angle_checked);
    // Spacing: 0.1 mm between profiles; ≈ 0.085 mm along the line here (inclined surfaces).
    assert!((0.095..0.13).contains(&spacing.across_rows_mm), "{spacing:?}");
    assert!((0.02..0.1).contains(&spacing.along_row_mm), "{spacing:?}");
    assert!(longest_edge(m) <= g.max_edge_mm);
    let topo = topology(m);
    assert!(topo.is_edge_manifold() && topo.is_consistently_oriented(), "{topo:?}");
    assert_eq!(topo.degenerate_triangles, 0);
    // Oriented toward the sensor: every kept normal faces its sensor position.
    for (t, tri) in m.triangles.iter().enumerate().step_by(97) {
        let n = m.face_normal(t);
        let s = f.cloud.sensor_position.as_ref().expect("sensor")[g.vertex_source[tri[0] as usize] as usize];
        let v = m.vertices[tri[0] as usize];
        assert!(n[0] * (s[0] - v[0]) + n[1] * (s[1] - v[1]) + n[2] * (s[2] - v[2]) > 0.0);
    }
    // No bridging: every triangle's centroid lies on the true surface (noise σ 0.02 mm).
    let off = stats(&distances_to_surface(&f.truth, &centroids(m)));
    println!("centroid-to-truth: rms {:.4} p99 {:.4} max {:.4} mm over {}", off.rms_mm, off.p99_mm, off.max_mm, off.count);
    // Measured max 0.052 mm (the control without limits: 3.6 mm).
    assert!(off.max_mm < 0.1, "{off:?}");
    assert!(g.dropped_long_edge > 1000, "{}", g.dropped_long_edge); // 1502 measured
                                                                    // Vertices: the measured points themselves; the noise is σ 0.02 mm along the ray, less
                                                                    // across the inclined surface: measured 0.0150 mm (issue target for meshes: ≤ 0.03 mm).
    let (rms, n) = rms_away_from_creases(f, &m.vertices);
    println!("vertex-to-truth RMS away from creases: {rms:.4} mm over {n} vertices");
    assert!(n > m.vertices.len() / 2);
    assert!((0.013..0.017).contains(&rms), "{rms}");
}

#[test]
fn without_limits_the_depth_jumps_are_bridged() {
    // The control for the test above: the limits are what keeps the mesh off the jumps.
    let f = fixture();
    let loose = GridMeshOptions { max_edge_mm: Some(1000.0), max_view_angle_deg: None, ..GridMeshOptions::default() };
    let g = mesh_grid(&f.cloud, &loose).expect("meshed");
    let off = stats(&distances_to_surface(&f.truth, &centroids(&g.mesh)));
    println!(
        "no limits: {} triangles, centroid max {:.2} mm, longest edge {:.1} mm",
        g.mesh.triangles.len(),
        off.max_mm,
        longest_edge(&g.mesh)
    );
    // Measured: centroids up to 3.6 mm off the surface, edges up to 16.5 mm.
    assert!(off.max_mm > 1.0, "{off:?}");
    assert!(longest_edge(&g.mesh) > 10.0);
}

#[test]
fn sweep_without_its_grid_regrids_from_row_col() {
    let f = fixture();
    let organised = mesh_grid(&f.cloud, &GridMeshOptions::default()).expect("organised");
    let loose_cloud = f.cloud.compacted();
    assert!(loose_cloud.grid.is_none());
    let loose = mesh_grid(&loose_cloud, &GridMeshOptions::default()).expect("regridded");
    assert_eq!(loose.mesh.vertices, organised.mesh.vertices);
    assert_eq!(loose.mesh.triangles, organised.mesh.triangles);
    // Sources now index the compacted cloud.
    assert_eq!(loose.vertex_source[10], 10);
}

#[test]
fn taubin_brings_the_sweep_closer_to_the_truth() {
    let f = fixture();
    let g = mesh_grid(&f.cloud, &GridMeshOptions::default()).expect("meshed");
    let smoothed = taubin_smooth(&g.mesh, &TaubinOptions::default()).expect("smoothed");
    let (before, _) = rms_away_from_creases(f, &g.mesh.vertices);
    let (after, n) = rms_away_from_creases(f, &smoothed.vertices);
    println!("Taubin (λ 0.5, μ −0.53, 10): vertex RMS away from creases {before:.4} → {after:.4} mm over {n}");
    // Measured 0.0150 → 0.0057 mm.
    assert!(after < 0.45 * before, "{before} → {after}");
    assert!((0.004..0.0075).contains(&after), "{after}");
    let topo = topology(&smoothed);
    assert!(topo.is_edge_manifold() && topo.is_consistently_oriented());
}
