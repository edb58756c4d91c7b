//! The part mask (cells whose height is at or above the threshold) split into 4-connected
//! components.

use crate::heightmap::HeightMap;

/// Labels of the mask: `labels[cell]` is the component index + 1, or 0 outside the mask.
/// Returns the labels and each component's cells (row-major indices), largest first.
pub fn components(map: &HeightMap, threshold: f32) -> (Vec<u32>, Vec<Vec<usize>>) {
    let n = map.z.len();
    let mut labels = vec![0_u32; n];
    let mut parts: Vec<Vec<usize>> = Vec::new();
    let mut stack = Vec::new();
    for seed in 0..n {
        if labels[seed] != 0 || map.z[seed].is_nan() || map.z[seed] < threshold {
            continue;
        }
        let label = parts.len() as u32 + 1;
        let mut cells = Vec::new();
        labels[seed] = label;
        stack.push(seed);
        while let Some(i) = stack.pop() {
            cells.push(i);
            let (r, c) = (i / map.cols, i % map.cols);
            let mut visit = |j: usize| {
                if labels[j] == 0 && map.z[j] >= threshold {
                    labels[j] = label;
                    stack.push(j);
                }
            };
            if c > 0 {
                visit(i - 1);
            }
            if c + 1 < map.cols {
                visit(i + 1);
            }
            if r > 0 {
                visit(i - map.cols);
            }
            if r + 1 < map.rows {
                visit(i + map.cols);
            }
        }
        parts.push(cells);
    }
    let mut order: Vec<usize> = (0..parts.len()).collect();
    order.sort_by_key(|&k| std::cmp::Reverse(parts[k].len()));
    let mut relabel = vec![0_u32; parts.len() + 1];
    for (new, &old) in order.iter().enumerate() {
        relabel[old + 1] = new as u32 + 1;
    }
    for l in &mut labels {
        *l = relabel[*l as usize];
    }
    let sorted = order.into_iter().map(|k| std::mem::take(&mut parts[k])).collect();
    (labels, sorted)
}

/// Fills the holes of component `label`: cells not in it that the grid's outside cannot
/// reach (4-connected) without crossing it — empty cells of a sparse map, spots below the
/// threshold — join it, so its border is its outline.
pub fn fill_holes(map: &HeightMap, labels: &mut [u32], label: u32) {
    let (rows, cols) = (map.rows, map.cols);
    let mut outside = vec![false; labels.len()];
    let mut stack: Vec<usize> = Vec::new();
    let seed = |i: usize, outside: &mut Vec<bool>, stack: &mut Vec<usize>| {
        if labels[i] != label && !outside[i] {
            outside[i] = true;
            stack.push(i);
        }
    };
    for c in 0..cols {
        seed(c, &mut outside, &mut stack);
        seed((rows - 1) * cols + c, &mut outside, &mut stack);
    }
    for r in 0..rows {
        seed(r * cols, &mut outside, &mut stack);
        seed(r * cols + cols - 1, &mut outside, &mut stack);
    }
    while let Some(i) = stack.pop() {
        let (r, c) = (i / cols, i % cols);
        let neighbours =
            [(c > 0).then(|| i - 1), (c + 1 < cols).then(|| i + 1), (r > 0).then(|| i - cols), (r + 1 < rows).then(|| i + cols)];
        for j in neighbours.into_iter().flatten() {
            if labels[j] != label && !outside[j] {
                outside[j] = true;
                stack.push(j);
            }
        }
    }
    for (l, out) in labels.iter_mut().zip(&outside) {
        if !*out && *l == 0 {
            *l = label;
        }
    }
}
