//! Pieces whose tops are hidden joined to what hides them. A LiDAR just above a table top sees
//! only its near edge (the rest at grazing incidence) and the table's far legs only up to where
//! that edge's shadow cuts them: the legs come out as pieces of their own. A piece's top is
//! hidden by another piece when the line of sight from the sensor to a point one voxel above
//! the piece's top centre is first blocked by a voxel of the other piece at most `gap_mm`
//! above that top (the piece may reach up into the shadow that far, so it may touch the occluder);
//! the two are then one obstacle — the conservative answer for a planner. An occluder much
//! higher than the piece's top (a tall box in front of a low one) does not join them.

use std::collections::HashMap;

use swath_geom::Vector3;

use crate::boxes::Obstacle;

fn key(p: &Vector3, voxel_mm: f64) -> [i64; 3] {
    [(p.x / voxel_mm).floor() as i64, (p.y / voxel_mm).floor() as i64, (p.z / voxel_mm).floor() as i64]
}

fn root(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

/// Groups of indices into `pieces` (point indices into `block`, with their `boxes`) that are
/// one obstacle because one's top is hidden by the other, seen from `sensor` (block frame, mm).
pub fn shadow_groups(
    block: &[Vector3],
    pieces: &[&Vec<usize>],
    boxes: &[Obstacle],
    sensor: Vector3,
    voxel_mm: f64,
    gap_mm: f64,
) -> Vec<Vec<usize>> {
    let mut owner: HashMap<[i64; 3], usize> = HashMap::new();
    for (k, piece) in pieces.iter().enumerate() {
        for &i in piece.iter() {
            owner.entry(key(&block[i], voxel_mm)).or_insert(k);
        }
    }
    let mut parent: Vec<usize> = (0..pieces.len()).collect();
    for (p, b) in boxes.iter().enumerate() {
        let top = b.max[2];
        let probe = Vector3::new(0.5 * (b.min[0] + b.max[0]), 0.5 * (b.min[1] + b.max[1]), top + voxel_mm);
        let length = (probe - sensor).norm();
        let steps = (2.0 * length / voxel_mm).floor() as usize;
        // march from the sensor to a voxel short of the probe, half a voxel at a time
        for s in 0..steps.saturating_sub(2) {
            let at = sensor + (probe - sensor) * (s as f64 * 0.5 * voxel_mm / length);
            let Some(&q) = owner.get(&key(&at, voxel_mm)).filter(|&&q| q != p) else { continue };
            // the first voxel that blocks the line of sight decides
            if boxes[q].max[2] > top && at.z - top <= gap_mm {
                let (a, c) = (root(&mut parent, p), root(&mut parent, q));
                parent[a] = c;
            }
            break;
        }
    }
    let mut groups: HashMap<usize, Vec<usize>> = HashMap::new();
    for k in 0..pieces.len() {
        let r = root(&mut parent, k);
        groups.entry(r).or_default().push(k);
    }
    let mut out: Vec<Vec<usize>> = groups.into_values().collect();
    out.sort();
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::boxes::obstacle_box;

    /// Points filling the box `lo`..`hi` every 20 mm, appended to `block`; their indices.
    fn solid(block: &mut Vec<Vector3>, lo: [f64; 3], hi: [f64; 3]) -> Vec<usize> {
        let start = block.len();
        let n = |k: usize| ((hi[k] - lo[k]) / 20.0).ceil() as usize;
        for i in 0..=n(0) {
            for j in 0..=n(1) {
                for k in 0..=n(2) {
                    let at = |a: usize, m: usize| (lo[a] + m as f64 * 20.0).min(hi[a]);
                    block.push(Vector3::new(at(0, i), at(1, j), at(2, k)));
                }
            }
        }
        (start..block.len()).collect()
    }

    fn groups(block: &[Vector3], pieces: &[Vec<usize>]) -> Vec<Vec<usize>> {
        let refs: Vec<&Vec<usize>> = pieces.iter().collect();
        let boxes: Vec<Obstacle> = pieces.iter().map(|p| obstacle_box(block, p)).collect();
        shadow_groups(block, &refs, &boxes, Vector3::new(0.0, 0.0, 800.0), 50.0, 250.0)
    }

    #[test]
    fn a_far_leg_cut_by_the_table_edges_shadow_joins_the_table() {
        // Sensor 800 mm up; the table's near edge (z 750–780) 350 mm away; a far leg 800 mm
        // away seen up to 684 mm.
        let mut block = Vec::new();
        let edge = solid(&mut block, [-300.0, 350.0, 750.0], [300.0, 370.0, 780.0]);
        let leg = solid(&mut block, [-20.0, 800.0, 0.0], [20.0, 840.0, 684.0]);
        assert_eq!(groups(&block, &[edge, leg]), vec![vec![0, 1]]);
    }

    #[test]
    fn a_low_box_behind_a_tall_one_or_in_the_open_stays_apart() {
        let mut block = Vec::new();
        let tall = solid(&mut block, [-200.0, 400.0, 0.0], [200.0, 600.0, 750.0]);
        let low = solid(&mut block, [-100.0, 900.0, 0.0], [100.0, 1100.0, 300.0]);
        let open = solid(&mut block, [600.0, -200.0, 0.0], [800.0, 0.0, 300.0]);
        assert_eq!(groups(&block, &[tall, low, open]), vec![vec![0], vec![1], vec![2]]);
    }
}
