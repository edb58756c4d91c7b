//! The support plane, the board and objects above it, and the regular-polygon scale, on
//! synthetic clouds whose geometry is known (independent of the code under test).

#![allow(clippy::unwrap_used)] // a test reports failure by panicking

use nalgebra::{Rotation3, Vector3};
use swath_cloud::PointCloud;
use swath_measure::{fit_regular_polygon, measure_scene, SceneOptions};

/// A hexagon's border (circumradius `r`, first corner at `rot`), sampled every 1 mm, its y
/// divided by `stretch` (what an encoder scale `stretch` too small does).
fn hexagon(r: f64, rot: f64, stretch: f64) -> Vec<[f64; 2]> {
    let corner = |k: usize| {
        let a = rot + std::f64::consts::FRAC_PI_3 * k as f64;
        [r * a.cos(), r * a.sin()]
    };
    let mut out = Vec::new();
    for k in 0..6 {
        let (a, b) = (corner(k), corner(k + 1));
        for i in 0..r as usize {
            let t = i as f64 / r;
            out.push([10.0 + a[0] + t * (b[0] - a[0]), -5.0 + (a[1] + t * (b[1] - a[1])) / stretch]);
        }
    }
    out
}

#[test]
fn a_stretched_hexagon_gives_back_its_scale() {
    for (rot, stretch) in [(0.0, 1.9), (0.3, 0.6), (0.05, 1.0)] {
        let fit = fit_regular_polygon(&hexagon(100.0, rot, stretch), 6).unwrap();
        assert!((fit.y_scale - stretch).abs() < 1e-6 * stretch, "{rot} {stretch}: {fit:?}");
        assert!((fit.circumradius_mm - 100.0).abs() < 1e-6 && fit.rms_mm < 1e-6, "{fit:?}");
        assert!((fit.center[0] - 10.0).abs() < 1e-6 && (fit.center[1] + 5.0).abs() < 1e-6, "{fit:?}");
    }
}

#[test]
fn bad_polygon_input_is_an_error() {
    assert!(fit_regular_polygon(&hexagon(100.0, 0.0, 1.0), 2).is_err());
    assert!(fit_regular_polygon(&hexagon(100.0, 0.0, 1.0)[..20], 6).is_err());
    let mut nan = hexagon(100.0, 0.0, 1.0);
    nan[3][0] = f64::NAN;
    assert!(fit_regular_polygon(&nan, 6).is_err());
}

/// A 600 × 400 mm board with a 100 × 100 × 50 mm block at (100, 50) on it, 200 mm above a
/// belt plane, seen by a scanner 1500 mm away tilted 40° about y: points every 2 mm.
fn tilted_scene() -> PointCloud {
    let mut points = Vec::new();
    for i in -200..200 {
        for j in -150..150 {
            let (x, y) = (2.0 * f64::from(i) + 1.0, 2.0 * f64::from(j) + 1.0);
            let on_board = x.abs() < 300.0 && y.abs() < 200.0;
            let on_block = (x - 100.0).abs() < 50.0 && (y - 50.0).abs() < 50.0;
            let z = if on_block {
                50.0
            } else if on_board {
                0.0
            } else {
                -200.0
            };
            points.push(Vector3::new(x, y, z));
        }
    }
    // Sensor frame: the board frame turned 40° about y, 1500 mm away along the view.
    let rotation = Rotation3::from_axis_angle(&Vector3::y_axis(), 40f64.to_radians());
    let positions = points
        .iter()
        .map(|p| {
            let q = rotation * (p - Vector3::new(0.0, 0.0, 1500.0));
            [q.x as f32, q.y as f32, q.z as f32]
        })
        .collect();
    let mut cloud = PointCloud::from_positions(positions);
    cloud.sensor_position = Some(vec![[0.0; 3]; cloud.len()]);
    cloud
}

#[test]
fn a_tilted_scanner_measures_the_board_and_the_block_above_it() {
    let m = measure_scene(&tilted_scene(), &SceneOptions::default()).unwrap();
    assert!((m.surface.d - 1500.0).abs() < 0.01, "{:?}", m.surface);
    let below = m.surface.height_above_below_mm.unwrap();
    assert!((below - 200.0).abs() < 0.01, "{below}");
    assert_eq!(m.objects.len(), 1, "{:?}", m.objects);
    let block = &m.objects[0];
    assert!((block.top_height_mm - 50.0).abs() < 0.01, "{block:?}");
    // The block's footprint is 100 × 100 mm: area within the border's half-spacing.
    assert!((block.area_mm2 - 10_000.0).abs() < 0.03 * 10_000.0, "{}", block.area_mm2);
    // Its centre is 100 mm from the board's centre along x and 50 mm along y (frames may
    // differ by a rotation about the normal, not the distance).
    let (dx, dy) = (block.center[0] - m.board.center[0], block.center[1] - m.board.center[1]);
    assert!((dx.hypot(dy) - 100f64.hypot(50.0)).abs() < 1.5, "{dx} {dy}");
    assert!((m.board.area_mm2 - 240_000.0).abs() < 0.02 * 240_000.0, "{}", m.board.area_mm2);
}

#[test]
fn bad_scene_input_is_an_error() {
    let empty = PointCloud::from_positions(Vec::new());
    assert!(measure_scene(&empty, &SceneOptions::default()).unwrap_err().to_string().contains("finite points"));
    let nan = PointCloud::from_positions(vec![[f32::NAN; 3]; 1000]);
    assert!(measure_scene(&nan, &SceneOptions::default()).is_err());
    let options = SceneOptions { board_tolerance_mm: -1.0, ..SceneOptions::default() };
    assert!(measure_scene(&tilted_scene(), &options).unwrap_err().to_string().contains("tolerance"));
}
