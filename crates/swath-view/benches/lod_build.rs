//! Build time of the level-of-detail octree: `cargo bench -p swath-view --bench lod_build`.
//! Without arguments, a synthetic 18.75 M-point cloud (the demo's size: six 3.125 M-point
//! sweeps of a wavy 1.2 × 0.8 m surface with intensity, width and scan id); with
//! `SWATH_BENCH_CLOUD=FILE` that file (e.g. the demo's cloud.ply), read first. Prints the
//! points, nodes and seconds of the build (reading excluded) and of writing the cache.

use std::time::Instant;

use swath_cloud::PointCloud;
use swath_view::lod::{build, cache};

fn synthetic(n: usize) -> PointCloud {
    let per_sweep = n / 6;
    let cols = 2500;
    let positions = (0..n)
        .map(|i| {
            let (sweep, k) = (i / per_sweep, i % per_sweep);
            let x = (k % cols) as f32 * 0.48;
            let y = (k / cols) as f32 * 0.64 + sweep as f32 * 0.1;
            [x, y, 20.0 * (x / 150.0).sin() * (y / 120.0).cos()]
        })
        .collect();
    PointCloud {
        intensity: Some((0..n).map(|i| (i % 4096) as u16).collect()),
        width: Some((0..n).map(|i| (i % 300) as u16).collect()),
        scan_id: Some((0..n).map(|i| (i / per_sweep) as u16).collect()),
        ..PointCloud::from_positions(positions)
    }
}

fn main() {
    let (cloud, source) = match std::env::var_os("SWATH_BENCH_CLOUD") {
        Some(path) => {
            let path = std::path::PathBuf::from(path);
            let t = Instant::now();
            let cloud = swath_io::read_cloud_file(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            println!("read {} in {:.2} s", path.display(), t.elapsed().as_secs_f64());
            (cloud, path)
        }
        None => (synthetic(18_750_000), std::env::temp_dir().join(format!("swath-lod-bench-{}.xyz", std::process::id()))),
    };
    if !source.exists() {
        std::fs::write(&source, "0 0 0\n").expect("stamp file in the temp dir");
    }
    let stamp = cache::stamp(&source).expect("stamp");
    let t = Instant::now();
    let built = build::build(&cloud, stamp).expect("valid points");
    let build_s = t.elapsed().as_secs_f64();
    let (nodes, depth) = (built.meta.nodes.len(), built.meta.nodes.iter().map(|n| n.level).max().unwrap_or(0));
    drop(cloud);
    let bench_dir = std::env::temp_dir().join(format!("swath-lod-bench-{}", std::process::id()));
    let target = if std::env::var_os("SWATH_BENCH_CLOUD").is_some() { source.clone() } else { bench_dir.clone() };
    let t = Instant::now();
    let saved = cache::save(&target, built).map_err(|failed| failed.1).expect("cache written");
    let write_s = t.elapsed().as_secs_f64();
    println!(
        "lod build: {} points, {nodes} nodes, depth {depth}, root {} points: build {build_s:.2} s, cache write {write_s:.2} s ({} threads)",
        saved.meta.count,
        saved.meta.nodes[0].count,
        rayon::current_num_threads()
    );
    if std::env::var_os("SWATH_BENCH_CLOUD").is_none() {
        let _ = std::fs::remove_dir_all(cache::dir_of(&bench_dir));
        let _ = std::fs::remove_file(&source);
    }
}
