//! Grouping points by voxel key without sorting every point: the counting sort behind
//! [`crate::voxel_downsample`].
//!
//! The points are cut into a few contiguous chunks per worker. Each chunk numbers its own
//! distinct keys with a hash map (a one-key cache in front of it: consecutive scanner points
//! mostly share a voxel) and counts them; the distinct keys of all chunks are sorted once
//! (about one per voxel and chunk, not one per point), each chunk's keys get their global rank,
//! and every point's index is written straight to its place: grouped by key ascending, within a
//! key in ascending index order (a stable counting sort). On the demo's 18.7 M-point cloud
//! this replaces a parallel sort of 18.7 M `u64`s (1.7 s of the 1.8 s operation on 2 cores).

use std::sync::atomic::{AtomicU32, Ordering};

use rayon::prelude::*;

use crate::key_hash::KeyMap;

/// The key of a point that belongs to no voxel (a NaN position); real keys are below 2⁶³.
pub(crate) const NO_KEY: u64 = u64::MAX;

/// Point indices grouped by key.
pub(crate) struct Groups {
    /// Indices of the points with a key, grouped by key ascending; ascending within a group.
    pub order: Vec<u32>,
    /// Start of each group in `order`, followed by `order.len()`.
    pub starts: Vec<usize>,
}

/// Every point's key numbered twice: within its chunk (`local`), and globally by rank among
/// all distinct keys (`ChunkKeys::ranks`, so rank order is key order).
pub(crate) struct Numbering {
    /// Points per chunk (the last chunk may hold fewer).
    pub chunk_len: usize,
    /// Per point: the chunk-local number of its key, [`NONE`] for a point without a key.
    pub local: Vec<u32>,
    /// Per chunk, indexed by local number: how many of its points hold the key, and its rank.
    pub chunks: Vec<ChunkKeys>,
    /// Number of distinct keys (the ranks are `0..distinct`).
    pub distinct: usize,
}

/// One chunk's distinct keys by local number.
pub(crate) struct ChunkKeys {
    /// Points of the chunk with this key.
    pub counts: Vec<u32>,
    /// Global rank of the key.
    pub ranks: Vec<u32>,
}

/// The local number of a point without a key.
pub(crate) const NONE: u32 = u32::MAX;

/// One chunk's distinct keys (in order of first appearance) and how many points hold each.
struct Chunk {
    keys: Vec<u64>,
    counts: Vec<u32>,
}

/// Numbers the keys `key(i)` of points `0..n` ([`NO_KEY`] for none), chunk by chunk in
/// parallel. Expects fewer than 2³² points (the caller checks).
pub(crate) fn number_keys(n: usize, key: impl Fn(usize) -> u64 + Sync) -> Numbering {
    let chunk_len = n.div_ceil(rayon::current_num_threads() * 4).max(1 << 15);
    let mut local = vec![0u32; n];
    let chunks: Vec<Chunk> = local.par_chunks_mut(chunk_len).enumerate().map(|(c, ids)| number_chunk(c * chunk_len, ids, &key)).collect();
    let mut distinct: Vec<u64> = chunks.iter().flat_map(|c| c.keys.iter().copied()).collect();
    distinct.par_sort_unstable();
    distinct.dedup();
    let chunks = chunks
        .into_par_iter()
        .map(|c| ChunkKeys { ranks: c.keys.iter().map(|k| distinct.partition_point(|d| d < k) as u32).collect(), counts: c.counts })
        .collect();
    Numbering { chunk_len, local, chunks, distinct: distinct.len() }
}

/// Groups the point indices of `numbering` by key, ascending (a stable counting sort).
pub(crate) fn group_by_key(numbering: &Numbering) -> Groups {
    let Numbering { chunk_len, local, chunks, distinct } = numbering;
    // Group sizes, starts, and each chunk's first slot per local key (chunks in index order).
    let mut totals = vec![0usize; *distinct];
    for c in chunks {
        c.counts.iter().zip(&c.ranks).for_each(|(&count, &rank)| totals[rank as usize] += count as usize);
    }
    let mut starts = Vec::with_capacity(distinct + 1);
    let mut next = Vec::with_capacity(*distinct);
    let mut at = 0usize;
    for t in &totals {
        starts.push(at);
        next.push(at);
        at += t;
    }
    starts.push(at);
    let mut cursors: Vec<Vec<usize>> = Vec::with_capacity(chunks.len());
    for c in chunks {
        cursors.push(
            c.counts
                .iter()
                .zip(&c.ranks)
                .map(|(&count, &rank)| {
                    let slot = next[rank as usize];
                    next[rank as usize] += count as usize;
                    slot
                })
                .collect(),
        );
    }
    // Every slot is written exactly once, by the chunk that owns it: relaxed stores suffice.
    let order: Vec<AtomicU32> = (0..at).into_par_iter().map(|_| AtomicU32::new(0)).collect();
    local.par_chunks(*chunk_len).zip(cursors.par_iter_mut()).enumerate().for_each(|(c, (ids, cursor))| {
        for (j, &id) in ids.iter().enumerate() {
            if id != NONE {
                let slot = &mut cursor[id as usize];
                order[*slot].store((c * chunk_len + j) as u32, Ordering::Relaxed);
                *slot += 1;
            }
        }
    });
    Groups { order: order.into_par_iter().map(AtomicU32::into_inner).collect(), starts }
}

/// Numbers the distinct keys of the chunk of points `first..first + ids.len()`, writing each
/// point's number to `ids`.
fn number_chunk(first: usize, ids: &mut [u32], key: &impl Fn(usize) -> u64) -> Chunk {
    let mut map: KeyMap<u64, u32> = KeyMap::default();
    let mut chunk = Chunk { keys: Vec::new(), counts: Vec::new() };
    let mut last = (NO_KEY, NONE);
    for (j, id) in ids.iter_mut().enumerate() {
        let key = key(first + j);
        if key == NO_KEY {
            *id = NONE;
            continue;
        }
        if key != last.0 {
            let fresh = chunk.keys.len() as u32;
            let number = *map.entry(key).or_insert(fresh);
            if number == fresh {
                chunk.keys.push(key);
                chunk.counts.push(0);
            }
            last = (key, number);
        }
        chunk.counts[last.1 as usize] += 1;
        *id = last.1;
    }
    chunk
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_match_a_stable_sort_by_key() {
        // Many chunks' worth of keys, repeating in runs and across chunks, some without a key.
        let n = 200_000usize;
        let keys: Vec<u64> = (0..n as u64).map(|i| if i % 97 == 5 { NO_KEY } else { (i / 3 * 7_919) % 5_003 }).collect();
        let groups = group_by_key(&number_keys(n, |i| keys[i]));
        let mut expected: Vec<u32> = (0..n as u32).filter(|&i| keys[i as usize] != NO_KEY).collect();
        expected.sort_by_key(|&i| keys[i as usize]);
        assert_eq!(groups.order, expected);
        let distinct = {
            let mut d: Vec<u64> = keys.iter().copied().filter(|&k| k != NO_KEY).collect();
            d.sort_unstable();
            d.dedup();
            d
        };
        assert_eq!(groups.starts.len(), distinct.len() + 1);
        for (g, w) in groups.starts.windows(2).enumerate() {
            assert!(groups.order[w[0]..w[1]].iter().all(|&i| keys[i as usize] == distinct[g]));
        }
    }

    #[test]
    fn no_key_at_all_gives_no_group() {
        let groups = group_by_key(&number_keys(5, |_| NO_KEY));
        assert!(groups.order.is_empty());
        assert_eq!(groups.starts, vec![0]);
    }
}
