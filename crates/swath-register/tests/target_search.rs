//! `PreparedTarget`'s bounded search (the voxel grid) against brute force and against its
//! unbounded k-d tree search, on a wavy sheet with NaN points mixed in.

use swath_cloud::PointCloud;
use swath_filter::Neighbourhood;
use swath_register::PreparedTarget;

fn sheet() -> PointCloud {
    let mut points: Vec<[f32; 3]> =
        (0..2500).map(|k| [(k % 50) as f32 * 0.4 - 7.0, (k / 50) as f32 * 0.4 + 3.0, ((k % 50) as f32 * 0.3).sin()]).collect();
    points[17] = [f32::NAN; 3];
    points[1234] = [0.0, f32::NAN, 0.0];
    PointCloud::from_positions(points)
}

#[test]
fn bounded_search_matches_brute_force_and_the_tree() {
    let target = PreparedTarget::new(&sheet(), false, Neighbourhood::Nearest { k: 10 }).expect("target");
    assert_eq!(target.len(), 2498, "the two NaN points are left out");
    let max = 0.7f32;
    for k in 0..3000 {
        let t = k as f32;
        let p = [(t * 0.37).sin() * 11.0 - 2.0, (t * 0.23).cos() * 11.0 + 12.0, (t * 0.11).sin() * 1.5];
        let brute = (0..target.len())
            .map(|i| {
                let q = target.position(i);
                (i, (0..3).map(|a| (q[a] - p[a]) * (q[a] - p[a])).sum::<f32>())
            })
            .filter(|&(_, d2)| d2 <= max * max)
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let got = target.nearest_within(&p, max);
        assert_eq!(got.map(|g| g.1), brute.map(|b| b.1), "at {p:?}");
        let tree = Some(target.nearest(&p)).filter(|&(_, d2)| d2 <= max * max);
        assert_eq!(got.map(|g| g.1), tree.map(|t| t.1), "tree at {p:?}");
        // A larger bound than the grid's cells falls back to the tree, still exact.
        let wide = target.nearest_within(&p, 2.0).map(|g| g.1);
        assert_eq!(wide, Some(target.nearest(&p)).filter(|&(_, d2)| d2 <= 4.0).map(|t| t.1));
    }
}

/// Estimated target normals are computed only where asked (a cell at a time), and ICP gives
/// bit for bit the pose it gives onto the same target with all normals estimated up front
/// (`estimate_normals` attached): the same points held, normals and correspondences. A
/// sparse outlier (no normal) is left out either way.
#[test]
fn lazy_target_normals_give_the_eager_registration() {
    use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
    use swath_filter::{estimate_normals, NormalOptions, Orientation};
    use swath_register::{icp_prepared, IcpOptions};
    let surface = |x0: f32, cols: usize| {
        let mut points: Vec<[f32; 3]> = (0..cols * 60)
            .map(|k| {
                let (x, y) = (x0 + (k % cols) as f32 * 0.5, (k / cols) as f32 * 0.5);
                [x, y, (x * 0.15).sin() * 2.0 + (y * 0.2).cos() * 1.5]
            })
            .collect();
        points.push([500.0, 500.0, 500.0]);
        PointCloud::from_positions(points)
    };
    let (target, source) = (surface(0.0, 60), surface(12.0, 60));
    let options = IcpOptions::default();
    let lazy = PreparedTarget::new(&target, true, options.normals).expect("lazy target");
    let mut with_normals = target.clone();
    let normal_options = NormalOptions { neighbourhood: options.normals, orientation: Orientation::SensorOr([0.0; 3]) };
    estimate_normals(&target, &normal_options).expect("normals").attach(&mut with_normals, false);
    let eager = PreparedTarget::new(&with_normals, true, options.normals).expect("eager target");
    assert_eq!(lazy.len(), eager.len());
    assert_eq!(lazy.len(), target.len() - 1, "the outlier has no normal");
    assert_eq!(lazy.centroid(), eager.centroid());
    let start =
        Isometry3::from_parts(Translation3::new(0.3, -0.2, 0.1), UnitQuaternion::from_scaled_axis(Vector3::new(0.002, -0.003, 0.004)));
    let a = icp_prepared(&source, &lazy, &start, &options).expect("lazy icp");
    let (done, all) = lazy.computed_normal_cells().expect("estimated lazily");
    assert!(done < all, "only the matched cells: {done} of {all}");
    let b = icp_prepared(&source, &eager, &start, &options).expect("eager icp");
    assert_eq!(a.target_from_source, b.target_from_source);
    assert_eq!((a.rms_mm, a.correspondences, a.iterations), (b.rms_mm, b.correspondences, b.iterations));
    for i in 0..lazy.len() {
        assert_eq!(lazy.normal(i).map(|n| n.map(f32::to_bits)), eager.normal(i).map(|n| n.map(f32::to_bits)), "{i}");
    }
}
