//! How a filter drops points: an organised cloud keeps its grid (dropped samples become NaN,
//! like the profiler's own invalid samples); an unorganised cloud loses them.

use swath_cloud::PointCloud;

/// The cloud with only the points whose `mask` entry is true. Organised (`grid` set): same
/// length and grid, dropped points get NaN positions, every other column unchanged.
/// Unorganised: the kept points, every column carried along. `mask.len()` must be `cloud.len()`
/// (callers in this crate guarantee it).
pub fn keep_mask(cloud: &PointCloud, mask: &[bool]) -> PointCloud {
    if cloud.grid.is_some() {
        let mut out = cloud.clone();
        for (p, &keep) in out.positions.iter_mut().zip(mask) {
            if !keep {
                *p = [f32::NAN; 3];
            }
        }
        out
    } else {
        let indices: Vec<usize> = mask.iter().enumerate().filter_map(|(i, &k)| k.then_some(i)).collect();
        cloud.select(&indices)
    }
}
