//! The k-nearest search through a radius hint finds the same points as kiddo's k-nearest query.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_cloud::PointCloud;
use swath_filter::{Neighbourhood, PointTree};

#[test]
fn a_radius_hint_gives_the_k_nearest_whatever_the_radius() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let positions: Vec<[f32; 3]> = (0..5_000).map(|_| std::array::from_fn(|_| rng.random_range(0.0..10.0f32))).collect();
    let cloud = PointCloud::from_positions(positions);
    let tree = PointTree::new(&cloud, "test").expect("tree");
    let hint = tree.knn_radius_hint(&cloud.positions, 20);
    // 5 000 points in 1 000 mm³: the 20th neighbour lies near (20 / (5 · 4π/3))^(1/3) ≈ 0.99 mm.
    assert!(hint > 0.8 && hint < 1.8, "hint {hint}");
    let (mut fast, mut exact) = (Vec::new(), Vec::new());
    // Too small (every query falls back), the hint, and far too large.
    for radius in [0.05, hint, 20.0] {
        for p in cloud.positions.iter().step_by(37) {
            tree.nearest_with_radius_hint(p, 20, radius, &mut fast);
            tree.neighbours(p, Neighbourhood::Nearest { k: 20 }, &mut exact);
            let sorted = |v: &Vec<(f32, usize)>| {
                let mut idx: Vec<usize> = v.iter().map(|h| h.1).collect();
                idx.sort_unstable();
                idx
            };
            assert_eq!(sorted(&fast), sorted(&exact), "radius {radius} at {p:?}");
        }
    }
}
