//! A voxel-hash grid for neighbour searches bounded by a distance (ICP's correspondence search,
//! the hybrid normal neighbourhood): cells at least as wide as the bound, points sorted by
//! cell, so every point within the bound lies in the query's cell or one of its 26 neighbours.
//! Cells that cannot hold a point within the bound (or nearer than the best so far) are
//! skipped before they are looked up.
//!
//! Why not kiddo: an unbounded `nearest_one` descends the whole tree (0.5–1 µs a query on
//! 100 k points here); the bounded grid search visits a few cells of a few points each, and
//! builds in one sort (BENCHMARKS.md, "Registration, pairwise").

use std::cell::Cell;

use rayon::prelude::*;

use crate::key_hash::KeyMap;

/// Points grouped by cells of side `cell` mm; queries answer with the caller's indices.
pub struct CellGrid {
    cell: f32,
    inverse: f32,
    /// Positions sorted by cell, mm.
    sorted: Vec<[f32; 3]>,
    /// `sorted[k]` is the caller's point `index[k]`.
    index: Vec<u32>,
    /// The inverse of `index`: caller's point `i` is `sorted[place[i]]`.
    place: Vec<u32>,
    /// Cell key → the range of `sorted` it holds.
    cells: KeyMap<u64, (u32, u32)>,
    /// The ranges of `sorted` of the occupied cells, in order.
    ranges: Vec<(u32, u32)>,
    /// Occupancy filter: bit [`Occupancy::slot`] of every occupied cell's key is set, so most
    /// empty cells (a third of a query's 27 on a surface, all of them off the overlap, where
    /// ICP's unmatched points search the whole bound) are skipped without a hash lookup.
    occupancy: Occupancy,
}

/// A one-hash Bloom filter of cell keys: about 32 bits per occupied cell, so an empty cell
/// passes as occupied about once in 32 (then the hash map answers).
struct Occupancy {
    bits: Vec<u64>,
    shift: u32,
}

impl Occupancy {
    fn new(keys: impl Iterator<Item = u64>, count: usize) -> Self {
        let log2 = (count.max(1) * 32).next_power_of_two().trailing_zeros().clamp(10, 28);
        let mut filter = Self { bits: vec![0; 1 << (log2 - 6)], shift: 64 - log2 };
        for key in keys {
            let slot = filter.slot(key);
            filter.bits[slot >> 6] |= 1 << (slot & 63);
        }
        filter
    }

    /// Fibonacci hashing: the top bits of the key times 2⁶⁴/φ.
    fn slot(&self, key: u64) -> usize {
        (key.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> self.shift) as usize
    }

    /// False when no occupied cell has this key.
    fn may_hold(&self, key: u64) -> bool {
        let slot = self.slot(key);
        self.bits[slot >> 6] & (1 << (slot & 63)) != 0
    }
}

/// One occupied cell of a [`CellGrid`] for batch queries ([`CellGrid::par_cells`]): its points,
/// and every point of it and its 26 neighbours — a superset of the points within the cell side
/// of any of its points — as caller's indices and positions (mm), plus a scratch list.
#[derive(Debug, Default)]
pub struct CellBatch {
    /// Positions of the cell's points.
    pub members: Vec<[f32; 3]>,
    /// Caller's indices of the cell's points.
    pub member_index: Vec<u32>,
    /// Positions of the points in the cell and its 26 neighbours.
    pub candidates: Vec<[f32; 3]>,
    /// Caller's indices of the candidates.
    pub candidate_index: Vec<u32>,
    /// Free scratch space for the visitor, kept between cells: (squared distance mm², slot).
    pub scratch: Vec<(f32, u32)>,
}

impl CellGrid {
    /// Groups `positions` (finite, mm) by cells of `cell` mm (finite, > 0); the caller's index
    /// of a point is its place in `positions` (fewer than 2³² points — the caller checks).
    pub fn new(positions: &[[f32; 3]], cell: f32) -> Self {
        let inverse = 1.0 / cell;
        let mut keyed: Vec<(u64, u32)> = positions.par_iter().enumerate().map(|(i, p)| (key(coords(p, inverse)), i as u32)).collect();
        keyed.par_sort_unstable();
        let sorted = keyed.iter().map(|&(_, i)| positions[i as usize]).collect();
        let index: Vec<u32> = keyed.iter().map(|&(_, i)| i).collect();
        let mut place = vec![0u32; index.len()];
        for (k, &i) in index.iter().enumerate() {
            place[i as usize] = k as u32;
        }
        let mut cells = KeyMap::with_capacity_and_hasher(keyed.len() / 4, Default::default());
        let mut ranges = Vec::with_capacity(keyed.len() / 4);
        let mut start = 0usize;
        for k in 1..=keyed.len() {
            if k == keyed.len() || keyed[k].0 != keyed[start].0 {
                cells.insert(keyed[start].0, (start as u32, k as u32));
                ranges.push((start as u32, k as u32));
                start = k;
            }
        }
        let occupancy = Occupancy::new(cells.keys().copied(), cells.len());
        Self { cell, inverse, sorted, index, place, cells, ranges, occupancy }
    }

    /// The cell side, mm.
    pub fn cell(&self) -> f32 {
        self.cell
    }

    /// The nearest point to `p` no farther than `sqrt(max2)` mm (≤ the cell side) as
    /// `(caller's index, squared distance mm²)`, or `None`.
    pub fn nearest_within(&self, p: &[f32; 3], max2: f32) -> Option<(usize, f32)> {
        self.nearest_within_from(p, max2, None)
    }

    /// [`CellGrid::nearest_within`] started from a guess: `hint` (a caller's index, such as the
    /// previous answer for a point that moved a little) is measured first, and when it lies
    /// within the bound only cells that can hold a point at least as near are visited. The
    /// answer is the same as without the hint (ties go to the same point).
    pub fn nearest_within_from(&self, p: &[f32; 3], max2: f32, hint: Option<usize>) -> Option<(usize, f32)> {
        let mut start = (usize::MAX, max2);
        if let Some(&k) = hint.and_then(|i| self.place.get(i)) {
            let q = self.sorted[k as usize];
            let d = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
            let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            if d2 <= max2 {
                start = (k as usize, d2);
            }
        }
        let best = Cell::new(start);
        let better = |k: usize, d2: f32| {
            let (at, least) = best.get();
            if d2 < least || (d2 == least && (at == usize::MAX || k < at)) {
                best.set((k, d2));
            }
        };
        self.scan(p, |bound| bound <= best.get().1, better);
        let (at, d2) = best.get();
        (at != usize::MAX).then(|| (self.index[at] as usize, d2))
    }

    /// Calls `visit(squared distance mm², caller's index)` for every point within `sqrt(r2)` mm
    /// (≤ the cell side) of `p`, in no particular order.
    pub fn within(&self, p: &[f32; 3], r2: f32, mut visit: impl FnMut(f32, usize)) {
        self.scan(
            p,
            |bound| bound <= r2,
            |k, d2| {
                if d2 <= r2 {
                    visit(d2, self.index[k] as usize);
                }
            },
        );
    }

    /// Batch queries, one occupied cell at a time in parallel: `visit` gets the cell's points and
    /// their candidates (see [`CellBatch`]) and returns its results; the results of every cell,
    /// in no particular order. 27 cell lookups per cell instead of per query, and the
    /// candidates' positions at hand in one contiguous list.
    pub fn par_cells<T: Send>(&self, visit: impl Fn(&mut CellBatch) -> Vec<T> + Sync + Send) -> Vec<T> {
        self.ranges
            .par_iter()
            .map_init(CellBatch::default, |batch, &(start, end)| {
                let (start, end) = (start as usize, end as usize);
                batch.members.clear();
                batch.members.extend_from_slice(&self.sorted[start..end]);
                batch.member_index.clear();
                batch.member_index.extend(self.index[start..end].iter().copied());
                batch.candidates.clear();
                batch.candidate_index.clear();
                let c = coords(&self.sorted[start], self.inverse);
                for dx in [-1, 0, 1] {
                    for dy in [-1, 0, 1] {
                        for dz in [-1, 0, 1] {
                            if let Some(&(s, e)) = self.lookup(key([c[0] + dx, c[1] + dy, c[2] + dz])) {
                                batch.candidates.extend_from_slice(&self.sorted[s as usize..e as usize]);
                                batch.candidate_index.extend(self.index[s as usize..e as usize].iter().copied());
                            }
                        }
                    }
                }
                visit(batch)
            })
            .flatten_iter()
            .collect()
    }

    /// The range of `sorted` of the cell `key`, when occupied.
    fn lookup(&self, key: u64) -> Option<&(u32, u32)> {
        if self.occupancy.may_hold(key) {
            self.cells.get(&key)
        } else {
            None
        }
    }

    /// Visits `(sorted place, squared distance)` of the points in the 27 cells around `p` whose
    /// squared distance bound from `p` passes `open` (asked again before every cell).
    fn scan(&self, p: &[f32; 3], open: impl Fn(f32) -> bool, mut visit: impl FnMut(usize, f32)) {
        let c = coords(p, self.inverse);
        // Squared distance from p to the lower and upper faces of its cell, per axis.
        let gap = |a: usize| {
            let low = (p[a] - c[a] as f32 * self.cell).clamp(0.0, self.cell);
            let high = self.cell - low;
            (low * low, high * high)
        };
        let gaps = [gap(0), gap(1), gap(2)];
        let lower_bound = |d: i32, (low, high): (f32, f32)| match d {
            -1 => low,
            1 => high,
            _ => 0.0,
        };
        for dx in [0, -1, 1] {
            let bx = lower_bound(dx, gaps[0]);
            for dy in [0, -1, 1] {
                let by = bx + lower_bound(dy, gaps[1]);
                for dz in [0, -1, 1] {
                    if !open(by + lower_bound(dz, gaps[2])) {
                        continue;
                    }
                    let Some(&(start, end)) = self.lookup(key([c[0] + dx, c[1] + dy, c[2] + dz])) else { continue };
                    for k in start as usize..end as usize {
                        let q = self.sorted[k];
                        let d = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
                        visit(k, d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                    }
                }
            }
        }
    }
}

/// Integer cell coordinates of `p` (saturating far outside ±2²⁰ cells, where keys may alias:
/// aliased cells only cost a few distance checks, never a wrong answer, since every candidate's
/// distance is measured).
fn coords(p: &[f32; 3], inverse: f32) -> [i32; 3] {
    p.map(|v| floor(v * inverse))
}

/// `x.floor() as i32` without a call to libm's `floorf` (the baseline x86-64 target has no
/// rounding instruction): truncate, then step down where truncation rounded up. Saturates
/// as `as` does; NaN gives 0.
fn floor(x: f32) -> i32 {
    let t = x as i32;
    t.saturating_sub(i32::from((t as f32) > x))
}

/// 21 bits per axis.
fn key(c: [i32; 3]) -> u64 {
    let bits = |v: i32| (v as u64) & 0x1f_ffff;
    bits(c[0]) | bits(c[1]) << 21 | bits(c[2]) << 42
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_matches_std() {
        for x in [-2.5f32, -2.0, -1e-7, -0.0, 0.0, 1e-7, 0.999_999_9, 1.0, 3.5, -3.5, 1e9, -1e9, 3e9, -3e9, f32::NAN] {
            assert_eq!(floor(x), x.floor() as i32, "{x}");
        }
    }

    /// Brute force against the grid on a small random-ish cloud.
    #[test]
    fn matches_brute_force() {
        let mut state = 12345u64;
        let mut next = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((state >> 40) as f32 / (1u64 << 24) as f32) * 10.0 - 5.0
        };
        let points: Vec<[f32; 3]> = (0..2000).map(|_| [next(), next(), next()]).collect();
        let grid = CellGrid::new(&points, 1.0);
        for _ in 0..2000 {
            let p = [next(), next(), next()];
            let brute = points
                .iter()
                .enumerate()
                .map(|(i, q)| (i, (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) + (q[2] - p[2]).powi(2)))
                .filter(|&(_, d2)| d2 <= 1.0)
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let got = grid.nearest_within(&p, 1.0);
            assert_eq!(got.map(|g| g.1), brute.map(|b| b.1), "at {p:?}");
            // Any hint, near, far or outside the bound, gives the same answer.
            for hint in [got.map(|g| g.0), brute.map(|b| (b.0 + 1) % points.len()), Some(0), Some(points.len() + 5)] {
                assert_eq!(grid.nearest_within_from(&p, 1.0, hint), got, "at {p:?} from {hint:?}");
            }
            let mut inside = Vec::new();
            grid.within(&p, 0.81, |d2, i| inside.push((i, d2)));
            inside.sort_by_key(|h| h.0);
            let expected: Vec<(usize, f32)> = points
                .iter()
                .enumerate()
                .map(|(i, q)| (i, (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) + (q[2] - p[2]).powi(2)))
                .filter(|&(_, d2)| d2 <= 0.81)
                .collect();
            assert_eq!(inside, expected);
        }
    }
}
