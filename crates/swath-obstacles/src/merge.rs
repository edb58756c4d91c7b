//! Fragments of one obstacle joined again: an occluder's shadow cuts a long object (a pipe
//! behind a table leg) into pieces that line up. Two boxes are joined when, along one block
//! axis, the gap between them is at most `gap_mm` while on both other axes their intervals
//! overlap by at least 70 % of the longer one (the same cross-section); repeated until nothing joins.

use crate::boxes::Obstacle;

fn overlap(a: (f64, f64), b: (f64, f64)) -> f64 {
    let common = a.1.min(b.1) - a.0.max(b.0);
    let longer = (a.1 - a.0).max(b.1 - b.0).max(1e-9);
    common / longer
}

/// Whether boxes `a` and `b` are aligned fragments within `gap_mm`.
fn aligned(a: &Obstacle, b: &Obstacle, gap_mm: f64) -> bool {
    (0..3).any(|axis| {
        let gap = (b.min[axis] - a.max[axis]).max(a.min[axis] - b.max[axis]);
        gap <= gap_mm && (0..3).filter(|&o| o != axis).all(|o| overlap((a.min[o], a.max[o]), (b.min[o], b.max[o])) >= 0.7)
    })
}

/// Groups of indices into `boxes` that are one obstacle.
pub fn merge_groups(boxes: &[Obstacle], gap_mm: f64) -> Vec<Vec<usize>> {
    let mut groups: Vec<(Obstacle, Vec<usize>)> = boxes.iter().cloned().enumerate().map(|(k, b)| (b, vec![k])).collect();
    loop {
        let mut joined = false;
        'outer: for i in 0..groups.len() {
            for j in i + 1..groups.len() {
                if aligned(&groups[i].0, &groups[j].0, gap_mm) {
                    let (b, members) = groups.swap_remove(j);
                    let a = &mut groups[i];
                    for k in 0..3 {
                        a.0.min[k] = a.0.min[k].min(b.min[k]);
                        a.0.max[k] = a.0.max[k].max(b.max[k]);
                    }
                    a.1.extend(members);
                    joined = true;
                    break 'outer;
                }
            }
        }
        if !joined {
            return groups.into_iter().map(|(_, m)| m).collect();
        }
    }
}
