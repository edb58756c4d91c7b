//! Heights of an organised scan, each replaced by the median of its grid neighbourhood: a
//! noisy real sensor (the LMS400's ≈ 7 mm range noise) made measurable without moving step
//! edges (the median keeps the majority side of an edge where a mean would blur it).

/// The median of `z` over the (2 `half` + 1)² grid neighbours of each point (row `rows[i]`,
/// column `cols[i]`, finite neighbours only); points with a NaN z stay NaN. `z`, `rows` and
/// `cols` are parallel.
pub fn median_heights(z: &[f32], rows: &[u32], cols: &[u32], half: usize) -> Vec<f32> {
    let (Some(&max_row), Some(&max_col)) = (rows.iter().max(), cols.iter().max()) else { return z.to_vec() };
    if half == 0 || z.len() != rows.len() || z.len() != cols.len() {
        return z.to_vec();
    }
    let (nr, nc) = (max_row as usize + 1, max_col as usize + 1);
    let mut at = vec![u32::MAX; nr * nc];
    for (i, (&r, &c)) in rows.iter().zip(cols).enumerate() {
        at[r as usize * nc + c as usize] = i as u32;
    }
    let mut window = Vec::with_capacity((2 * half + 1) * (2 * half + 1));
    (0..z.len())
        .map(|i| {
            if !z[i].is_finite() {
                return f32::NAN;
            }
            let (r, c) = (rows[i] as usize, cols[i] as usize);
            window.clear();
            for rr in r.saturating_sub(half)..(r + half + 1).min(nr) {
                for cc in c.saturating_sub(half)..(c + half + 1).min(nc) {
                    let j = at[rr * nc + cc];
                    if j != u32::MAX && z[j as usize].is_finite() {
                        window.push(z[j as usize]);
                    }
                }
            }
            if window.is_empty() {
                return z[i];
            }
            let mid = window.len() / 2;
            *window.select_nth_unstable_by(mid, f32::total_cmp).1
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_a_step_and_removes_a_spike() {
        // 1 row × 9 columns: a step at column 5, a spike at column 2.
        let z = [0.0, 0.0, 9.0, 0.0, 0.0, 5.0, 5.0, 5.0, 5.0];
        let cols: Vec<u32> = (0..9).collect();
        let m = median_heights(&z, &[0; 9], &cols, 1);
        assert_eq!(m, vec![0.0, 0.0, 0.0, 0.0, 0.0, 5.0, 5.0, 5.0, 5.0]);
    }
}
