//! [`SparseVolume`]: the TSDF as a hash map of small dense blocks of samples.
//!
//! Sample `j` (integer lattice index) sits at `j × voxel` mm. Block `k` holds the samples
//! `8k ≤ j < 8k + 8` on each axis; only blocks some ray came near exist. Each sample keeps the
//! weighted sum of its signed distances and the sum of the weights; its value is their ratio.

use std::collections::HashMap;

/// Samples along each edge of a block.
pub const BLOCK: i32 = 8;
/// Samples in a block.
pub const BLOCK_SAMPLES: usize = (BLOCK * BLOCK * BLOCK) as usize;

/// One block of 8³ samples: weighted sums of signed distance (mm) and the weights.
#[derive(Debug, Clone)]
pub struct Block {
    /// Σ wᵢ·dᵢ per sample (mm), x fastest.
    pub weighted_sdf: Box<[f32; BLOCK_SAMPLES]>,
    /// Σ wᵢ per sample.
    pub weight: Box<[f32; BLOCK_SAMPLES]>,
}

impl Default for Block {
    fn default() -> Self {
        Self { weighted_sdf: Box::new([0.0; BLOCK_SAMPLES]), weight: Box::new([0.0; BLOCK_SAMPLES]) }
    }
}

/// Index of a sample inside its block (x fastest).
pub fn local_index(local: [i32; 3]) -> usize {
    (local[0] + BLOCK * (local[1] + BLOCK * local[2])) as usize
}

/// The block holding lattice sample `j`, and its index inside the block.
pub fn block_of(j: [i32; 3]) -> ([i32; 3], usize) {
    let key = j.map(|x| x.div_euclid(BLOCK));
    (key, local_index([0, 1, 2].map(|k| j[k].rem_euclid(BLOCK))))
}

/// The sparse TSDF volume: blocks by key (block lattice index) and the sample spacing.
#[derive(Debug, Clone)]
pub struct SparseVolume {
    /// Distance between samples, mm.
    pub voxel_mm: f32,
    /// Block storage.
    pub blocks: Vec<Block>,
    /// Block key (lattice index of the block) → index into `blocks`.
    pub index: HashMap<[i32; 3], u32>,
}

impl SparseVolume {
    /// An empty volume with samples every `voxel_mm`.
    pub fn new(voxel_mm: f32) -> Self {
        Self { voxel_mm, blocks: Vec::new(), index: HashMap::new() }
    }

    /// The block with `key`, created empty when missing; its index.
    pub fn block_index(&mut self, key: [i32; 3]) -> usize {
        let next = self.blocks.len() as u32;
        let i = *self.index.entry(key).or_insert(next);
        if i == next {
            self.blocks.push(Block::default());
        }
        i as usize
    }

    /// Signed distance (mm) and weight of lattice sample `j`; `None` where no ray came.
    pub fn sample(&self, j: [i32; 3]) -> Option<(f32, f32)> {
        let (key, local) = block_of(j);
        let block = &self.blocks[*self.index.get(&key)? as usize];
        let w = block.weight[local];
        (w > 0.0).then(|| (block.weighted_sdf[local] / w, w))
    }

    /// Samples with any weight.
    pub fn observed_samples(&self) -> usize {
        self.blocks.iter().map(|b| b.weight.iter().filter(|&&w| w > 0.0).count()).sum()
    }

    /// Bytes held by the blocks.
    pub fn bytes(&self) -> usize {
        self.blocks.len() * (2 * BLOCK_SAMPLES * std::mem::size_of::<f32>() + 2 * std::mem::size_of::<usize>())
    }
}
