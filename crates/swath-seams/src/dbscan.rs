//! DBSCAN over the edge candidates on a [`CellGrid`] of eps-wide cells (a bounded search: every
//! neighbour within eps lies in the query's cell or one of its 26 neighbours).

use swath_filter::CellGrid;

/// Clusters of `points` (finite, mm): core points have at least `min_neighbours` points (itself
/// included) within `eps_mm`; clusters are the core points connected through eps and the
/// border points they reach. Returns the clusters as index lists into `points`, largest first;
/// noise is left out.
pub fn dbscan(points: &[[f32; 3]], eps_mm: f32, min_neighbours: usize) -> Vec<Vec<usize>> {
    if points.is_empty() {
        return Vec::new();
    }
    let grid = CellGrid::new(points, eps_mm);
    let r2 = eps_mm * eps_mm;
    let neighbours = |i: usize, out: &mut Vec<usize>| {
        out.clear();
        grid.within(&points[i], r2, |_, j| out.push(j));
    };
    const UNSEEN: usize = usize::MAX;
    const NOISE: usize = usize::MAX - 1;
    let mut label = vec![UNSEEN; points.len()];
    let mut clusters: Vec<Vec<usize>> = Vec::new();
    let (mut around, mut queue) = (Vec::new(), Vec::new());
    for seed in 0..points.len() {
        if label[seed] != UNSEEN {
            continue;
        }
        neighbours(seed, &mut around);
        if around.len() < min_neighbours {
            label[seed] = NOISE;
            continue;
        }
        let id = clusters.len();
        let mut members = vec![seed];
        label[seed] = id;
        queue.clear();
        queue.extend(around.iter().copied().filter(|&j| j != seed));
        while let Some(j) = queue.pop() {
            if label[j] == NOISE {
                label[j] = id;
                members.push(j);
                continue;
            }
            if label[j] != UNSEEN {
                continue;
            }
            label[j] = id;
            members.push(j);
            neighbours(j, &mut around);
            if around.len() >= min_neighbours {
                queue.extend(around.iter().copied().filter(|&m| label[m] == UNSEEN || label[m] == NOISE));
            }
        }
        clusters.push(members);
    }
    clusters.sort_by_key(|c| std::cmp::Reverse(c.len()));
    clusters
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_lines_and_an_outlier_give_two_clusters() {
        let mut points: Vec<[f32; 3]> = (0..50).map(|i| [i as f32 * 0.5, 0.0, 0.0]).collect();
        points.extend((0..30).map(|i| [i as f32 * 0.5, 10.0, 0.0]));
        points.push([100.0, 100.0, 100.0]);
        let clusters = dbscan(&points, 1.05, 3);
        assert_eq!(clusters.len(), 2);
        assert_eq!(clusters[0].len(), 50);
        assert_eq!(clusters[1].len(), 30);
        assert!(dbscan(&[], 1.0, 3).is_empty());
    }
}
