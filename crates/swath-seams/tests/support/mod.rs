//! Shared by the seam tests: a voxelled multi-sweep scan of the twin's steel node, and the
//! node's true junction curves derived from its dimensions (crates/swath-twin/src/scenes/
//! steel_node.rs), independently of the code under test.

#![allow(dead_code)]

pub mod score;

use swath_cloud::{map_profiles, MapOptions, PointCloud};
use swath_geom::Point3;
use swath_twin::motion::steel_node_sweeps;
use swath_twin::profiler::ProfilerModel;
use swath_twin::scene::builtin_scene;
use swath_twin::sweep::{simulate_sweep, SweepConfig};

/// The six sweeps of the steel-node plan with `samples` per profile and profiles `spacing_mm`
/// apart, true poses, sensor positions kept, each voxelled at `voxel_mm`, merged.
pub fn node_scan(samples: usize, spacing_mm: f64, voxel_mm: f64) -> PointCloud {
    let scene = builtin_scene("steel-node").expect("scene");
    let truth = scene.raycaster().expect("raycaster");
    let paths = steel_node_sweeps(Point3::from(scene.center())).expect("plan");
    let model = ProfilerModel { samples, ..ProfilerModel::lj_x8400() };
    let mut merged = PointCloud::default();
    for (k, path) in paths.iter().enumerate() {
        let config = SweepConfig { profile_spacing_mm: spacing_mm, seed: 11 + k as u64, ..SweepConfig::default() };
        let rec = simulate_sweep(&truth, &scene, &model, path, &config).expect("sweep");
        let poses: Vec<_> = rec.true_base_from_sensor.iter().map(|p| Some(*p)).collect();
        let options = MapOptions { with_sensor_position: true, scan_id: Some(k as u16) };
        let cloud = map_profiles(&rec.profiles, &poses, &options).expect("mapped").cloud;
        merged.append(&swath_filter::voxel_downsample(&cloud, voxel_mm).expect("voxel"));
    }
    merged
}

/// Flange top face, z (mm).
pub const FLANGE_Z: f64 = 190.0;

/// A closed true junction curve on the flange plane, as a polygon (x, y mm; z = 190).
pub struct Junction {
    /// Name, for messages.
    pub name: &'static str,
    /// Vertices, closed (the last joins the first).
    pub polygon: Vec<[f64; 2]>,
    /// The weld seam proper (outside of a part), where recall is measured.
    pub weld: bool,
}

/// A rounded rectangle's outline (half-sizes, corner radius, 4 chords per corner, as the twin's
/// `rounded_rect_tube` tessellates it) about `(cx, cy)`.
fn rounded_square(cx: f64, cy: f64, half: f64, radius: f64) -> Vec<[f64; 2]> {
    let c = half - radius;
    let mut out = Vec::new();
    for (q, (sx, sy)) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)].into_iter().enumerate() {
        for k in 0..=4 {
            let a = (90.0 * q as f64 + 22.5 * k as f64).to_radians();
            out.push([cx + sx * c + radius * a.cos(), cy + sy * c + radius * a.sin()]);
        }
    }
    out
}

/// The ellipse where a tube of `radius` leaning 45° toward +y, its axis through (cx, cy) on the
/// flange, meets the flange plane.
fn leaning_tube_foot(cx: f64, cy: f64, radius: f64) -> Vec<[f64; 2]> {
    let b = radius / std::f64::consts::FRAC_PI_4.cos();
    (0..720).map(|k| (k as f64 * 0.5).to_radians()).map(|t| [cx + radius * t.cos(), cy + b * t.sin()]).collect()
}

/// The node's concave junctions on the flange: the SHS 40×40×3 (outer corner 6, inner 3) at
/// (800, −100) and the RO 42.5×2.5 at (800, 60), outside (the welds) and inside each hollow.
pub fn true_junctions() -> Vec<Junction> {
    vec![
        Junction { name: "shs outer", polygon: rounded_square(800.0, -100.0, 20.0, 6.0), weld: true },
        Junction { name: "shs inner", polygon: rounded_square(800.0, -100.0, 17.0, 3.0), weld: false },
        Junction { name: "ro outer", polygon: leaning_tube_foot(800.0, 60.0, 21.25), weld: true },
        Junction { name: "ro inner", polygon: leaning_tube_foot(800.0, 60.0, 18.75), weld: false },
    ]
}

/// Distance (mm) from `p` to segment `a`–`b`.
pub fn to_segment(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let ap = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
    let l2 = ab.iter().map(|v| v * v).sum::<f64>();
    let t = if l2 > 0.0 { (ab.iter().zip(&ap).map(|(u, v)| u * v).sum::<f64>() / l2).clamp(0.0, 1.0) } else { 0.0 };
    (0..3).map(|k| (ap[k] - t * ab[k]).powi(2)).sum::<f64>().sqrt()
}

/// Distance (mm) from `p` to the closed junction polygon.
pub fn to_junction(p: [f64; 3], j: &Junction) -> f64 {
    let n = j.polygon.len();
    (0..n)
        .map(|i| {
            let (a, b) = (j.polygon[i], j.polygon[(i + 1) % n]);
            to_segment(p, [a[0], a[1], FLANGE_Z], [b[0], b[1], FLANGE_Z])
        })
        .fold(f64::INFINITY, f64::min)
}

/// Points of a closed polygon every `step` mm along it (at z = 190).
pub fn sample(j: &Junction, step: f64) -> Vec<[f64; 3]> {
    let n = j.polygon.len();
    let mut out = Vec::new();
    for i in 0..n {
        let (a, b) = (j.polygon[i], j.polygon[(i + 1) % n]);
        let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        let m = (len / step).ceil().max(1.0) as usize;
        for s in 0..m {
            let f = s as f64 / m as f64;
            out.push([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), FLANGE_Z]);
        }
    }
    out
}
