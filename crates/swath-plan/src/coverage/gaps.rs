//! The gaps of a coverage map: connected regions of uncovered samples (two samples are
//! neighbours when their centroids are within twice the spacing, across triangles and edges),
//! largest area first.

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use serde::Serialize;

use super::samples::SurfaceSamples;

/// One connected uncovered region (base frame, mm).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Gap {
    /// Its area, mm².
    pub area_mm2: f64,
    /// Area-weighted centroid of its samples, mm (may lie off the surface for a curved gap).
    pub centre: [f64; 3],
    /// Area-weighted mean of its samples' normals, unit (zero when they cancel).
    pub normal: [f64; 3],
    /// Smallest corner of its bounding box, mm.
    pub min: [f64; 3],
    /// Largest corner of its bounding box, mm.
    pub max: [f64; 3],
    /// Number of samples.
    pub samples: usize,
}

/// The connected regions of the samples where `covered` is false, largest first, at most
/// `limit` of them; the second value is how many regions there are in all.
pub fn gaps(samples: &SurfaceSamples, covered: &[bool], limit: usize) -> (Vec<Gap>, usize) {
    let open: Vec<usize> = (0..samples.len()).filter(|&i| !covered[i]).collect();
    if open.is_empty() {
        return (Vec::new(), 0);
    }
    let points: Vec<[f32; 3]> = open.iter().map(|&i| samples.points[i].map(|v| v as f32)).collect();
    let Ok(tree) = ImmutableKdTree::<f32, 3>::new_from_slice(&points) else {
        return (Vec::new(), 0);
    };
    let r = 2.0 * samples.spacing_mm as f32;
    let mut parent: Vec<usize> = (0..open.len()).collect();
    for (a, p) in points.iter().enumerate() {
        tree.query(p).within::<SquaredEuclidean<f32>>(r * r).unsorted().visit(|h| union(&mut parent, a, h.item as usize));
    }
    let mut regions: std::collections::HashMap<usize, Vec<usize>> = std::collections::HashMap::new();
    for (a, &sample) in open.iter().enumerate() {
        let root = find(&mut parent, a);
        regions.entry(root).or_default().push(sample);
    }
    let total = regions.len();
    let mut out: Vec<Gap> = regions.into_values().map(|members| gap(samples, &members)).collect();
    out.sort_by(|a, b| b.area_mm2.total_cmp(&a.area_mm2).then(a.centre[0].total_cmp(&b.centre[0])));
    out.truncate(limit);
    (out, total)
}

fn gap(samples: &SurfaceSamples, members: &[usize]) -> Gap {
    let (mut area, mut centre, mut normal) = (0.0, [0.0; 3], [0.0; 3]);
    let (mut min, mut max) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for &i in members {
        let (p, n, a) = (samples.points[i], samples.normals[i], samples.areas[i]);
        area += a;
        for k in 0..3 {
            centre[k] += a * p[k];
            normal[k] += a * n[k];
            min[k] = min[k].min(p[k]);
            max[k] = max[k].max(p[k]);
        }
    }
    let len = normal.iter().map(|v| v * v).sum::<f64>().sqrt();
    Gap {
        area_mm2: area,
        centre: centre.map(|c| c / area),
        normal: if len > 1e-9 { normal.map(|v| v / len) } else { [0.0; 3] },
        min,
        max,
        samples: members.len(),
    }
}

fn find(parent: &mut [usize], mut a: usize) -> usize {
    while parent[a] != a {
        parent[a] = parent[parent[a]];
        a = parent[a];
    }
    a
}

fn union(parent: &mut [usize], a: usize, b: usize) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        parent[ra.max(rb)] = ra.min(rb);
    }
}
