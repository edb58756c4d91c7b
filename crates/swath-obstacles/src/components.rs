//! Voxel connected components: the points are binned into cubic voxels (edge `voxel_mm`,
//! block frame) and voxels sharing a face, edge or corner (26-neighbourhood) are joined.

use std::collections::HashMap;

use swath_geom::Vector3;

/// Groups of point indices (into `points`, only those `free`), one per connected component.
pub fn voxel_components(points: &[Vector3], free: &[bool], voxel_mm: f64) -> Vec<Vec<usize>> {
    let mut voxels: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for (i, p) in points.iter().enumerate().filter(|&(i, _)| free[i]) {
        let key = [(p.x / voxel_mm).floor() as i64, (p.y / voxel_mm).floor() as i64, (p.z / voxel_mm).floor() as i64];
        voxels.entry(key).or_default().push(i);
    }
    let mut label: HashMap<[i64; 3], usize> = HashMap::with_capacity(voxels.len());
    let mut keys: Vec<[i64; 3]> = voxels.keys().copied().collect();
    keys.sort_unstable();
    let mut groups = Vec::new();
    for start in keys {
        if label.contains_key(&start) {
            continue;
        }
        let id = groups.len();
        let mut members = Vec::new();
        let mut stack = vec![start];
        label.insert(start, id);
        while let Some(v) = stack.pop() {
            members.extend_from_slice(&voxels[&v]);
            for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        let n = [v[0] + dx, v[1] + dy, v[2] + dz];
                        if voxels.contains_key(&n) && !label.contains_key(&n) {
                            label.insert(n, id);
                            stack.push(n);
                        }
                    }
                }
            }
        }
        members.sort_unstable();
        groups.push(members);
    }
    groups
}
