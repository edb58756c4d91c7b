//! Longitudinal stiffeners (flat bars along block x on the floor and under the ceiling) found
//! in the data, with the user's spacing and height as hints, not as fixed positions.
//!
//! Per side, the points in the band `0 < u ≤ 1.5·height + band` above the floor (`u = z`) or
//! below the ceiling (`u = H − z`) are binned across the block (10 mm in y) and along it
//! (100 mm in x). A stiffener runs the length of the block: its y bins are occupied along at
//! least half the x bins. The hint places a comb of positions `o + k·spacing`; the offset `o`
//! is the one whose teeth meet the most such long, occupied bins. Near each tooth (± spacing/4)
//! the densest long bin is the stiffener; its y is the count-weighted mean of the bins
//! ± 30 mm about it, its height the 98 % quantile of `u` within ± 20 mm, and it is kept when
//! that height is within 50 % of the hint. Its points — `|y − y_s| ≤ band + 15 mm`,
//! `u ≤ height + band` — are excluded from the obstacles.

use swath_geom::Vector3;

/// Floor or ceiling.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// Standing on the floor.
    Floor,
    /// Hanging from the ceiling.
    Ceiling,
}

/// One stiffener found (block frame, mm).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Stiffener {
    /// Floor or ceiling.
    pub side: Side,
    /// Position across the block, mm.
    pub y_mm: f64,
    /// Measured height from its plate, mm.
    pub height_mm: f64,
    /// Points excluded as this stiffener's.
    pub points: usize,
}

const Y_BIN: f64 = 10.0;
const X_BIN: f64 = 100.0;

/// Where and what to look for (block frame, mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffenerSearch {
    /// Ceiling height, mm (∞ when none).
    pub ceiling_z: f64,
    /// The floor's extent along x, mm.
    pub x_range: (f64, f64),
    /// Hint: spacing, mm.
    pub spacing: f64,
    /// Hint: height, mm.
    pub height: f64,
    /// The plane inlier threshold, mm.
    pub band: f64,
}

/// The stiffeners of one `side` among the points `block` (block frame) still `free`; marks
/// their points as not free.
pub fn find_stiffeners(block: &[Vector3], free: &mut [bool], side: Side, search: &StiffenerSearch) -> Vec<Stiffener> {
    let StiffenerSearch { ceiling_z, x_range, spacing, height, band } = *search;
    let u = |p: &Vector3| if side == Side::Floor { p.z } else { ceiling_z - p.z };
    let in_band: Vec<usize> = (0..block.len()).filter(|&i| free[i] && u(&block[i]) > 0.0 && u(&block[i]) <= 1.5 * height + band).collect();
    if in_band.is_empty() {
        return Vec::new();
    }
    let y_lo = in_band.iter().map(|&i| block[i].y).fold(f64::INFINITY, f64::min);
    let y_hi = in_band.iter().map(|&i| block[i].y).fold(f64::NEG_INFINITY, f64::max);
    let ny = ((y_hi - y_lo) / Y_BIN) as usize + 1;
    let nx = (((x_range.1 - x_range.0) / X_BIN) as usize).max(1);
    let mut count = vec![0usize; ny];
    let mut occupied = vec![vec![false; nx]; ny];
    for &i in &in_band {
        let j = ((block[i].y - y_lo) / Y_BIN) as usize;
        count[j] += 1;
        let k = ((block[i].x - x_range.0) / X_BIN).floor();
        if k >= 0.0 && (k as usize) < nx {
            occupied[j][k as usize] = true;
        }
    }
    let long: Vec<bool> = occupied.iter().map(|o| 2 * o.iter().filter(|&&b| b).count() >= nx).collect();
    let bin_y = |j: usize| y_lo + (j as f64 + 0.5) * Y_BIN;
    let bin_of = |y: f64| ((y - y_lo) / Y_BIN).floor();
    let teeth = |o: f64| {
        let first = ((y_lo - o) / spacing).ceil() as i64;
        let last = ((y_hi - o) / spacing).floor() as i64;
        (first..=last).map(move |k| o + k as f64 * spacing)
    };
    let hits = |y: f64| {
        let j = bin_of(y);
        (-2..=2).any(|d| {
            let b = j + d as f64;
            b >= 0.0 && (b as usize) < ny && long[b as usize]
        })
    };
    let offsets = (0..(spacing / 5.0).ceil() as usize).map(|k| k as f64 * 5.0);
    let Some(offset) = offsets.max_by_key(|&o| teeth(o).filter(|&y| hits(y)).count()) else { return Vec::new() };
    let mut found = Vec::new();
    for tooth in teeth(offset) {
        let window =
            (bin_of(tooth - spacing / 4.0).max(0.0) as usize)..=(bin_of(tooth + spacing / 4.0).min(ny as f64 - 1.0).max(0.0) as usize);
        let Some(peak) = window.filter(|&j| long[j]).max_by_key(|&j| count[j]) else { continue };
        let near = peak.saturating_sub(3)..=(peak + 3).min(ny - 1);
        let weight: usize = near.clone().map(|j| count[j]).sum();
        let y_s = near.map(|j| bin_y(j) * count[j] as f64).sum::<f64>() / weight.max(1) as f64;
        let mut heights: Vec<f64> = in_band.iter().filter(|&&i| (block[i].y - y_s).abs() <= 20.0).map(|&i| u(&block[i])).collect();
        if heights.is_empty() {
            continue;
        }
        heights.sort_by(f64::total_cmp);
        let h = heights[((heights.len() - 1) as f64 * 0.98) as usize];
        if (h - height).abs() > 0.5 * height {
            continue;
        }
        let mut points = 0;
        for (i, p) in block.iter().enumerate() {
            if free[i] && (p.y - y_s).abs() <= band + 15.0 && u(p) <= h + band && u(p) > -band {
                free[i] = false;
                points += 1;
            }
        }
        found.push(Stiffener { side, y_mm: y_s, height_mm: h, points });
    }
    found
}
