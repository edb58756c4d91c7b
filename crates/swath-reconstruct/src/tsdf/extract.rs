//! Surface extraction: marching tetrahedra over the sparse volume, with welded vertices.
//!
//! Each cell (the cube between eight samples that all carry at least the minimum weight) is cut
//! into the six tetrahedra of the Kuhn (Freudenthal) triangulation along its main diagonal; the
//! cut is the same in every cell, so neighbouring tetrahedra share their faces and the
//! piecewise-linear zero set has no ambiguous case (marching cubes' ambiguous faces are where
//! it cracks or pinches). Each tetrahedron gives 0, 1 or 2 triangles, so every mesh edge lies in
//! one tetrahedron face and is used at most twice: the mesh is edge-manifold by construction.
//! Triangles face the positive (sensor) side; the orientation is decided on the edge midpoints
//! (exact in lattice units, the same for any crossing along the edges), so it is consistent
//! even for slivers. A crossing vertex is keyed by its lattice edge (start sample, direction),
//! so the cells of different blocks share it. An edge whose ends differ by more than
//! [`MAX_SLOPE`] × its length is not a surface (a depth jump between truncated values): the
//! tetrahedra with such a crossing are left out.

use rayon::prelude::*;
use swath_mesh::TriMesh;

use super::volume::{SparseVolume, BLOCK};

/// Largest |Δ signed distance| / edge length accepted across a crossing (the along-ray distance
/// grows as 1 / cos of the incidence angle: 3 ≈ 70°).
pub const MAX_SLOPE: f32 = 3.0;

/// Crossings are kept this fraction of an edge away from its samples (≤ 0.5 µm at 0.5 mm).
const T_MARGIN: f32 = 1e-3;

/// Corner `c` of a cell (bit 0 = x, bit 1 = y, bit 2 = z), lattice offset.
fn corner(c: u8) -> [i32; 3] {
    [i32::from(c & 1), i32::from((c >> 1) & 1), i32::from((c >> 2) & 1)]
}

/// The six tetrahedra: corner chains 0 ⊂ a ⊂ a|b ⊂ 7 for the permutations of the axes.
const TETS: [[u8; 4]; 6] = [[0, 1, 3, 7], [0, 1, 5, 7], [0, 2, 3, 7], [0, 2, 6, 7], [0, 4, 5, 7], [0, 4, 6, 7]];

/// Packs a lattice edge (start sample, direction bits 1..7) into one key.
fn edge_key(start: [i32; 3], direction: u8) -> u64 {
    let b = |x: i32| (x + (1 << 19)) as u64 & 0xF_FFFF;
    (b(start[0]) << 43) | (b(start[1]) << 23) | (b(start[2]) << 3) | u64::from(direction)
}

/// Triangles of one block as vertex keys, and the crossing vertices it made.
#[derive(Default)]
struct Piece {
    triangles: Vec<[u64; 3]>,
    vertices: Vec<(u64, [f32; 3])>,
}

/// The welded, oriented zero set of `volume` (samples below `min_weight` count as unseen).
pub(crate) fn extract(volume: &SparseVolume, min_weight: f32) -> TriMesh {
    let voxel = volume.voxel_mm;
    let keys: Vec<[i32; 3]> = volume.index.keys().copied().collect();
    let pieces: Vec<Piece> = keys.par_iter().map(|key| block_piece(volume, *key, min_weight, voxel)).collect();
    let mut vertices: Vec<(u64, [f32; 3])> = pieces.iter().flat_map(|p| p.vertices.iter().copied()).collect();
    vertices.par_sort_unstable_by_key(|v| v.0);
    vertices.dedup_by_key(|v| v.0);
    let find = |k: u64| vertices.binary_search_by_key(&k, |v| v.0).map_or(0, |i| i as u32);
    let triangles: Vec<[u32; 3]> = pieces.par_iter().flat_map_iter(|p| p.triangles.iter().map(|t| t.map(find))).collect();
    TriMesh { vertices: vertices.into_iter().map(|v| v.1).collect(), triangles, vertex_normals: None }
}

fn block_piece(volume: &SparseVolume, key: [i32; 3], min_weight: f32, voxel: f32) -> Piece {
    let mut piece = Piece::default();
    let origin = key.map(|x| x * BLOCK);
    let mut values = [0f32; 8];
    for z in 0..BLOCK {
        for y in 0..BLOCK {
            'cell: for x in 0..BLOCK {
                let base = [origin[0] + x, origin[1] + y, origin[2] + z];
                let (mut neg, mut pos) = (false, false);
                for c in 0..8u8 {
                    let o = corner(c);
                    match volume.sample([base[0] + o[0], base[1] + o[1], base[2] + o[2]]) {
                        Some((s, w)) if w >= min_weight => {
                            values[c as usize] = s;
                            neg |= s < 0.0;
                            pos |= s >= 0.0;
                        }
                        _ => continue 'cell,
                    }
                }
                if neg && pos {
                    for tet in &TETS {
                        tetrahedron(base, tet, &values, voxel, &mut piece);
                    }
                }
            }
        }
    }
    piece
}

/// The 0–2 triangles of one tetrahedron of the cell at `base`.
fn tetrahedron(base: [i32; 3], tet: &[u8; 4], values: &[f32; 8], voxel: f32, piece: &mut Piece) {
    let s = tet.map(|c| values[c as usize]);
    let inside: Vec<usize> = (0..4).filter(|&i| s[i] < 0.0).collect();
    let outside: Vec<usize> = (0..4).filter(|&i| s[i] >= 0.0).collect();
    let edges: Vec<[(usize, usize); 3]> = match (inside.len(), outside.len()) {
        (1, 3) => vec![[(inside[0], outside[0]), (inside[0], outside[1]), (inside[0], outside[2])]],
        (3, 1) => vec![[(outside[0], inside[0]), (outside[0], inside[1]), (outside[0], inside[2])]],
        (2, 2) => {
            let (i, j, k, l) = (inside[0], inside[1], outside[0], outside[1]);
            vec![[(i, k), (i, l), (j, l)], [(i, k), (j, l), (j, k)]]
        }
        _ => return,
    };
    // Reject crossings over a jump (not a surface).
    for tri in &edges {
        for &(a, b) in tri {
            let length = (tet[a] ^ tet[b]).count_ones() as f32;
            if (s[a] - s[b]).abs() > MAX_SLOPE * length.sqrt() * voxel {
                return;
            }
        }
    }
    let point = |c: u8| corner(c).map(|x| x as f64);
    let centroid = |set: &[usize]| {
        let mut m = [0f64; 3];
        for &i in set {
            let p = point(tet[i]);
            for k in 0..3 {
                m[k] += p[k] / set.len() as f64;
            }
        }
        m
    };
    let (cin, cout) = (centroid(&inside), centroid(&outside));
    let up = [0, 1, 2].map(|k| cout[k] - cin[k]);
    for tri in edges {
        let mid = tri.map(|(a, b)| {
            let (pa, pb) = (point(tet[a]), point(tet[b]));
            [0, 1, 2].map(|k| (pa[k] + pb[k]) / 2.0)
        });
        let u = [0, 1, 2].map(|k| mid[1][k] - mid[0][k]);
        let v = [0, 1, 2].map(|k| mid[2][k] - mid[0][k]);
        let n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
        let flip = n[0] * up[0] + n[1] * up[1] + n[2] * up[2] < 0.0;
        let mut keys = [0u64; 3];
        for (slot, &(a, b)) in tri.iter().enumerate() {
            // The lattice edge from the lower corner (a subset of the other's bits) upward.
            let (lo, hi) = if tet[a] & tet[b] == tet[a] { (a, b) } else { (b, a) };
            let start = corner(tet[lo]);
            let start = [base[0] + start[0], base[1] + start[1], base[2] + start[2]];
            let key = edge_key(start, tet[lo] ^ tet[hi]);
            // Kept off the samples, so crossings on different edges never round to one position.
            let t = (s[lo] / (s[lo] - s[hi])).clamp(T_MARGIN, 1.0 - T_MARGIN);
            let (pl, ph) = (corner(tet[lo]), corner(tet[hi]));
            let position = [0, 1, 2].map(|k| {
                let j = f64::from(base[k]) + f64::from(pl[k]) + f64::from(t) * f64::from(ph[k] - pl[k]);
                (j * f64::from(voxel)) as f32
            });
            piece.vertices.push((key, position));
            keys[slot] = key;
        }
        if flip {
            keys.swap(1, 2);
        }
        piece.triangles.push(keys);
    }
}
