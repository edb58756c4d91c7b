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
