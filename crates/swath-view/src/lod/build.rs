//! Building the octree of a cloud (module docs of [`crate::lod`]): a top-down split, the
//! children of each node built in parallel (rayon), then every node's chunk encoded.

use rayon::prelude::*;
use swath_cloud::PointCloud;

use crate::lod::{Attribute, Lod, LodMeta, Node, Stamp, Storage, Store, VERSION};
use crate::mesh_blob::{pad4, push_f32s};
use crate::scene::Bounds;

/// Grid cells per cube side in each node: a node keeps at most `GRID³` points.
pub const GRID: u32 = 128;
/// A node with at most this many points keeps them all and has no children.
pub const LEAF_MAX: usize = 20_000;
/// Deepest level; a node there keeps all its points (piles of duplicates end here).
pub const MAX_LEVEL: u32 = 18;

/// A built octree whose chunks are still separate.
#[derive(Debug)]
pub struct Built {
    /// The hierarchy (offsets already set as if the chunks were concatenated).
    pub meta: LodMeta,
    /// Each node's chunk, in node order.
    pub chunks: Vec<Vec<u8>>,
}

impl Built {
    /// The octree with its chunks concatenated in memory.
    pub fn into_memory(self) -> Lod {
        Lod { meta: self.meta, store: Store::Memory(self.chunks.concat()) }
    }
}

/// A cube: lower corner and side, mm.
#[derive(Debug, Clone, Copy)]
struct Cube {
    min: [f64; 3],
    side: f64,
}

impl Cube {
    fn child(&self, octant: usize) -> Cube {
        let half = self.side / 2.0;
        Cube { min: std::array::from_fn(|k| self.min[k] + if octant >> k & 1 == 1 { half } else { 0.0 }), side: half }
    }

    fn bounds(&self) -> Bounds {
        Bounds { min: self.min, max: self.min.map(|v| v + self.side) }
    }
}

/// A subtree before flattening: its points (cloud indices) and its children by octant.
struct Tree {
    points: Vec<u32>,
    children: Vec<(Cube, Tree)>,
}

/// Splits `indices` (all inside `cube`) into this node's subsample and its children.
fn subdivide(positions: &[[f32; 3]], indices: Vec<u32>, cube: Cube, level: u32) -> Tree {
    if indices.len() <= LEAF_MAX || level >= MAX_LEVEL {
        return Tree { points: indices, children: Vec::new() };
    }
    let g = GRID as usize;
    let mut taken = vec![0u64; g * g * g / 64];
    let mut points = Vec::new();
    let mut parts: [Vec<u32>; 8] = Default::default();
    let scale = GRID as f64 / cube.side;
    for &i in &indices {
        let p = positions[i as usize];
        let c: [usize; 3] = std::array::from_fn(|k| ((f64::from(p[k]) - cube.min[k]) * scale).clamp(0.0, (g - 1) as f64) as usize);
        let cell = (c[0] * g + c[1]) * g + c[2];
        let bit = 1u64 << (cell % 64);
        if taken[cell / 64] & bit == 0 {
            taken[cell / 64] |= bit;
            points.push(i);
        } else {
            let octant = (0..3).map(|k| usize::from(c[k] >= g / 2) << k).sum::<usize>();
            parts[octant].push(i);
        }
    }
    drop(indices);
    let children = parts
        .into_par_iter()
        .enumerate()
        .filter(|(_, part)| !part.is_empty())
        .map(|(octant, part)| {
            let child = cube.child(octant);
            (child, subdivide(positions, part, child, level + 1))
        })
        .collect();
    Tree { points, children }
}

/// The attributes of `cloud` that the chunks carry, with their ranges over `valid`.
fn attributes(cloud: &PointCloud, valid: &[u32]) -> (Vec<Attribute>, Option<Vec<[u8; 3]>>) {
    let range = |v: &[u16]| {
        let (lo, hi) = valid
            .par_iter()
            .map(|&i| v[i as usize])
            .fold(|| (u16::MAX, 0), |(lo, hi), x| (lo.min(x), hi.max(x)))
            .reduce(|| (u16::MAX, 0), |a, b| (a.0.min(b.0), a.1.max(b.1)));
        (f64::from(lo), f64::from(hi))
    };
    let mut out = Vec::new();
    for (name, column, unit) in
        [("intensity", &cloud.intensity, "sensor units"), ("width", &cloud.width, "sensor units"), ("scan_id", &cloud.scan_id, "scan")]
    {
        if let Some(v) = column {
            let (min, max) = range(v);
            out.push(Attribute { name: name.into(), storage: Storage::U16, min, max, unit: unit.into() });
        }
    }
    let rgb = swath_io::vertex_colours(cloud);
    if rgb.is_some() {
        out.push(Attribute { name: "rgb".into(), storage: Storage::Rgb8, min: 0.0, max: 255.0, unit: "colour".into() });
    }
    (out, rgb)
}

/// The chunk of the points `indices` (layout in [`crate::lod`]).
fn chunk(cloud: &PointCloud, rgb: Option<&[[u8; 3]]>, indices: &[u32]) -> Vec<u8> {
    let mut out = Vec::with_capacity(indices.len() * 20);
    let positions: Vec<[f32; 3]> = indices.iter().map(|&i| cloud.positions[i as usize]).collect();
    push_f32s(&mut out, &positions);
    for column in [&cloud.intensity, &cloud.width, &cloud.scan_id].into_iter().flatten() {
        for &i in indices {
            out.extend_from_slice(&column[i as usize].to_le_bytes());
        }
        pad4(&mut out);
    }
    if let Some(rgb) = rgb {
        out.extend(indices.iter().flat_map(|&i| rgb[i as usize]));
        pad4(&mut out);
    }
    out
}

/// Flattens `tree` breadth first: (level, cube, points, children) per node, root first.
fn flatten(root: Tree, cube: Cube) -> Vec<(u32, Cube, Vec<u32>, Vec<u32>)> {
    let mut out = Vec::new();
    let mut queue = std::collections::VecDeque::from([(0u32, cube, root)]);
    while let Some((level, cube, tree)) = queue.pop_front() {
        let first_child = out.len() + queue.len() + 1;
        let children = (0..tree.children.len()).map(|c| (first_child + c) as u32).collect();
        out.push((level, cube, tree.points, children));
        queue.extend(tree.children.into_iter().map(|(c, t)| (level + 1, c, t)));
    }
    out
}

/// Builds the octree of `cloud`'s valid points; `None` when it has none.
pub fn build(cloud: &PointCloud, stamp: Stamp) -> Option<Built> {
    let valid: Vec<u32> = (0..cloud.len() as u32).into_par_iter().filter(|&i| cloud.is_valid(i as usize)).collect();
    let bounds = Bounds::of(valid.iter().map(|&i| cloud.positions[i as usize].map(f64::from)))?;
    let extent = (0..3).map(|k| bounds.max[k] - bounds.min[k]).fold(0.0, f64::max);
    let side = (extent * (1.0 + 1e-6)).max(1e-3);
    let cube = Cube { min: bounds.min, side };
    let (attributes, rgb) = attributes(cloud, &valid);
    let count = valid.len();
    let tree = subdivide(&cloud.positions, valid, cube, 0);
    let flat = flatten(tree, cube);
    let chunks: Vec<Vec<u8>> = flat.par_iter().map(|(_, _, points, _)| chunk(cloud, rgb.as_deref(), points)).collect();
    let mut offset = 0u64;
    let nodes = flat
        .into_iter()
        .zip(&chunks)
        .map(|((level, cube, points, children), bytes)| {
            let node = Node { level, cube: cube.bounds(), count: points.len() as u32, offset, bytes: bytes.len() as u64, children };
            offset += bytes.len() as u64;
            node
        })
        .collect();
    let meta = LodMeta { version: VERSION, stamp, count, bounds, grid: GRID, attributes, nodes };
    Some(Built { meta, chunks })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A plane z = 0.1·x over a 400 × 400 grid at 1 mm: 160 000 points.
    fn plane() -> PointCloud {
        let positions = (0..400 * 400).map(|i| [(i % 400) as f32, (i / 400) as f32, 0.1 * (i % 400) as f32]).collect();
        PointCloud { intensity: Some((0..160_000).map(|i| (i % 1000) as u16).collect()), ..PointCloud::from_positions(positions) }
    }

    fn positions_of(chunk: &[u8], count: usize) -> Vec<[f32; 3]> {
        let f = |k: usize| f32::from_le_bytes(chunk[4 * k..4 * k + 4].try_into().expect("4 bytes"));
        (0..count).map(|i| [f(3 * i), f(3 * i + 1), f(3 * i + 2)]).collect()
    }

    #[test]
    fn every_point_lands_in_exactly_one_node_inside_its_cube() {
        let cloud = plane();
        let lod = build(&cloud, Stamp { size: 0, mtime_ns: 0 }).expect("points").into_memory();
        assert!(lod.meta.nodes.len() > 1, "160 000 points need children");
        assert_eq!(lod.meta.nodes.iter().map(|n| n.count as usize).sum::<usize>(), 160_000);
        let mut seen = std::collections::HashSet::new();
        for (k, node) in lod.meta.nodes.iter().enumerate() {
            let chunk = lod.chunk(k).expect("memory").expect("node exists");
            assert_eq!(chunk.len(), node.count as usize * 12 + (node.count as usize * 2).div_ceil(4) * 4);
            for p in positions_of(&chunk, node.count as usize) {
                assert!(
                    (0..3).all(|a| f64::from(p[a]) >= node.cube.min[a] && f64::from(p[a]) <= node.cube.max[a]),
                    "{p:?} outside node {k}"
                );
                assert!(seen.insert(p.map(f32::to_bits)), "{p:?} twice");
            }
        }
        assert_eq!(lod.meta.bounds, Bounds { min: [0.0, 0.0, 0.0], max: [399.0, 399.0, 39.9f32 as f64] });
        assert_eq!((lod.meta.attributes[0].min, lod.meta.attributes[0].max), (0.0, 999.0));
    }

    #[test]
    fn the_root_is_a_grid_subsample() {
        // Root cube side 399 mm (+1e-6) over 128 cells ≈ 3.117 mm: the 1 mm plane keeps one point
        // per x–y column of cells, 128² of them; z = 0.1 x crosses a z cell boundary exactly where
        // an x cell boundary lies (every 10 x cells), so no column holds two.
        let lod = build(&plane(), Stamp { size: 0, mtime_ns: 0 }).expect("points");
        let root = &lod.meta.nodes[0];
        assert_eq!(root.count, 128 * 128);
        assert!(root.children.iter().all(|&c| lod.meta.nodes[c as usize].level == 1));
    }

    #[test]
    fn an_empty_cloud_has_no_octree() {
        assert!(build(&PointCloud::from_positions(vec![[f32::NAN; 3]]), Stamp { size: 0, mtime_ns: 0 }).is_none());
    }
}
