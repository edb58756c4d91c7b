//! Fitted junctions → ordered, smoothed, resampled paths: the junctions are thinned to one per
//! `step_mm` cell, chained nearest-next (never turning back, never across more than
//! `max_bridge_mm`), closed when the ends meet, smoothed by a moving average of 5 and resampled
//! every `step_mm` along their length.

use std::collections::HashMap;

use nalgebra::Vector3;

use crate::junction::Junction;
use crate::options::SeamOptions;
use crate::seam::{EdgeKind, Seam, SeamPoint};

/// A step between ordered junctions longer than this many `step_mm` is a bridge: its resampled
/// points are flagged extrapolated.
const BRIDGE_STEPS: f64 = 3.0;

/// Paths through `junctions` (all of one kind), each at least `min_length_mm`.
pub fn paths(junctions: &[Junction], kind: EdgeKind, options: &SeamOptions) -> Vec<Seam> {
    if junctions.is_empty() {
        return Vec::new();
    }
    let nodes = thin(junctions, options.step_mm);
    chains(&nodes, options)
        .into_iter()
        .filter_map(|(order, closed)| {
            let ordered: Vec<Junction> = order.iter().map(|&i| nodes[i]).collect();
            let smoothed = smooth(&ordered, closed, BRIDGE_STEPS * options.step_mm);
            let seam = resample(&smoothed, closed, kind, options);
            (seam.length_mm >= options.min_length_mm).then_some(seam)
        })
        .collect()
}

/// One junction per `cell_mm` cube: mean point, mean normals and tangent (signs aligned).
fn thin(junctions: &[Junction], cell_mm: f64) -> Vec<Junction> {
    let mut cells: HashMap<[i64; 3], (Junction, usize)> = HashMap::new();
    let mut order = Vec::new();
    for j in junctions {
        let key = [0, 1, 2].map(|k| (j.point[k] / cell_mm).floor() as i64);
        match cells.get_mut(&key) {
            None => {
                order.push(key);
                cells.insert(key, (*j, 1));
            }
            Some((sum, n)) => {
                sum.point += j.point;
                sum.tangent += if j.tangent.dot(&sum.tangent) < 0.0 { -j.tangent } else { j.tangent };
                let swap = j.normals[0].dot(&sum.normals[0]) < j.normals[1].dot(&sum.normals[0]);
                let (a, b) = if swap { (j.normals[1], j.normals[0]) } else { (j.normals[0], j.normals[1]) };
                sum.normals[0] += a;
                sum.normals[1] += b;
                *n += 1;
            }
        }
    }
    order
        .iter()
        .filter_map(|key| cells.get(key))
        .map(|(sum, n)| Junction {
            point: sum.point / *n as f64,
            tangent: sum.tangent.normalize(),
            normals: sum.normals.map(|v| v.normalize()),
            concave: sum.concave,
        })
        .collect()
}

/// Orders `nodes` into chains (node indices, closed?): from the node farthest from any
/// unvisited one, nearest-next ahead within `max_bridge_mm`, then on from the other end;
/// nodes the chain passes close by are absorbed.
fn chains(nodes: &[Junction], options: &SeamOptions) -> Vec<(Vec<usize>, bool)> {
    let gap = options.max_bridge_mm;
    let mut visited = vec![false; nodes.len()];
    let mut out: Vec<Vec<usize>> = Vec::new();
    while let Some(any) = visited.iter().position(|v| !v) {
        let start =
            (0..nodes.len()).filter(|&i| !visited[i]).max_by(|&a, &b| dist(nodes, a, any).total_cmp(&dist(nodes, b, any))).unwrap_or(any);
        let mut chain = vec![start];
        visited[start] = true;
        extend(nodes, &mut chain, &mut visited, gap);
        chain.reverse();
        extend(nodes, &mut chain, &mut visited, gap);
        let absorb = 1.5 * options.step_mm;
        for (i, v) in visited.iter_mut().enumerate() {
            if !*v && chain.iter().any(|&c| dist(nodes, i, c) <= absorb) {
                *v = true;
            }
        }
        out.push(chain);
    }
    join_ends(nodes, &mut out, gap);
    out.into_iter()
        .map(|chain| {
            let length: f64 = chain.windows(2).map(|w| dist(nodes, w[0], w[1])).sum();
            let closed = chain.len() >= 4 && length > 3.0 * gap && dist(nodes, chain[0], chain[chain.len() - 1]) <= gap;
            (chain, closed)
        })
        .collect()
}

/// Joins chains whose ends lie within `gap` of each other, nearest ends first, until none do
/// (a greedy chain can stop short at a corner and leave the rest to another chain).
fn join_ends(nodes: &[Junction], chains: &mut Vec<Vec<usize>>, gap: f64) {
    loop {
        let mut best: Option<(f64, usize, usize, bool, bool)> = None;
        for a in 0..chains.len() {
            for b in a + 1..chains.len() {
                let (ca, cb) = (&chains[a], &chains[b]);
                for (flip_a, flip_b) in [(false, false), (false, true), (true, false), (true, true)] {
                    let end_a = if flip_a { ca[0] } else { ca[ca.len() - 1] };
                    let start_b = if flip_b { cb[cb.len() - 1] } else { cb[0] };
                    let d = dist(nodes, end_a, start_b);
                    if d <= gap && best.is_none_or(|x| d < x.0) {
                        best = Some((d, a, b, flip_a, flip_b));
                    }
                }
            }
        }
        let Some((_, a, b, flip_a, flip_b)) = best else { return };
        let mut tail = chains.swap_remove(b);
        if flip_b {
            tail.reverse();
        }
        let head = &mut chains[a];
        if flip_a {
            head.reverse();
        }
        head.extend(tail);
    }
}

fn dist(nodes: &[Junction], a: usize, b: usize) -> f64 {
    (nodes[a].point - nodes[b].point).norm()
}

/// Appends to `chain` the nearest unvisited node within `gap` that does not lie behind its
/// last step, until there is none.
fn extend(nodes: &[Junction], chain: &mut Vec<usize>, visited: &mut [bool], gap: f64) {
    loop {
        let last = chain[chain.len() - 1];
        let here = nodes[last].point;
        let heading = match chain.len() {
            1 => None,
            n => Some((here - nodes[chain[n - 2]].point).normalize()),
        };
        let next = (0..nodes.len())
            .filter(|&i| !visited[i])
            .filter(|&i| {
                let d = nodes[i].point - here;
                let ahead = heading.is_none_or(|h| d.dot(&h) >= -0.2 * d.norm());
                d.norm() <= gap && ahead
            })
            .min_by(|&a, &b| dist(nodes, a, last).total_cmp(&dist(nodes, b, last)));
        match next {
            Some(i) => {
                visited[i] = true;
                chain.push(i);
            }
            None => return,
        }
    }
}

/// Moving average of 5 (cyclic when closed; the ends keep shorter windows), never across a
/// bridge (a step longer than `bridge_mm`), so a bridged stretch keeps its length.
fn smooth(nodes: &[Junction], closed: bool, bridge_mm: f64) -> Vec<Junction> {
    let n = nodes.len() as isize;
    let index = |j: isize| if closed { Some(j.rem_euclid(n)) } else { (0..n).contains(&j).then_some(j) };
    let long = |a: isize, b: isize| (nodes[a as usize].point - nodes[b as usize].point).norm() > bridge_mm;
    (0..n)
        .map(|i| {
            let mut sum = nodes[i as usize];
            let mut count = 1.0;
            for direction in [-1isize, 1] {
                let mut previous = i;
                for k in 1..=2 {
                    let Some(j) = index(i + direction * k) else { break };
                    if j == i || long(previous, j) {
                        break;
                    }
                    let other = nodes[j as usize];
                    sum.point += other.point;
                    sum.normals[0] += other.normals[0];
                    sum.normals[1] += other.normals[1];
                    count += 1.0;
                    previous = j;
                }
            }
            Junction { point: sum.point / count, normals: sum.normals.map(|v| v.normalize()), ..sum }
        })
        .collect()
}

/// Points every `step_mm` along the polyline (linear in position and normals); those in a
/// segment longer than [`BRIDGE_STEPS`] steps are flagged extrapolated (bridged).
fn resample(nodes: &[Junction], closed: bool, kind: EdgeKind, options: &SeamOptions) -> Seam {
    let step = options.step_mm;
    let mut ring: Vec<Junction> = nodes.to_vec();
    if closed {
        ring.push(nodes[0]);
    }
    let mut cumulative = vec![0.0];
    for w in ring.windows(2) {
        let last = cumulative[cumulative.len() - 1];
        cumulative.push(last + (w[1].point - w[0].point).norm());
    }
    let total = cumulative[cumulative.len() - 1];
    let count = if closed { (total / step).round().max(1.0) as usize } else { (total / step).round() as usize + 1 };
    let spacing = if closed || count < 2 { total / count as f64 } else { total / (count - 1) as f64 };
    let mut points = Vec::with_capacity(count);
    let mut segment = 0;
    for s in 0..count {
        let at = s as f64 * spacing;
        while segment + 2 < cumulative.len() && cumulative[segment + 1] < at {
            segment += 1;
        }
        let (a, b) = (ring[segment], ring[(segment + 1).min(ring.len() - 1)]);
        let length = cumulative[(segment + 1).min(cumulative.len() - 1)] - cumulative[segment];
        let f = if length > 0.0 { ((at - cumulative[segment]) / length).clamp(0.0, 1.0) } else { 0.0 };
        let position = a.point * (1.0 - f) + b.point * f;
        let normals = [0, 1].map(|k| (a.normals[k] * (1.0 - f) + b.normals[k] * f).normalize());
        let along = if length > 0.0 { (b.point - a.point) / length } else { a.tangent };
        let mut tangent = normals[0].cross(&normals[1]);
        tangent = if tangent.norm() > 1e-9 { tangent.normalize() } else { along };
        if tangent.dot(&along) < 0.0 {
            tangent = -tangent;
        }
        points.push(SeamPoint {
            position: array(position),
            tangent: array(tangent),
            normals: normals.map(array),
            extrapolated: length > BRIDGE_STEPS * step,
        });
    }
    let mut length_mm: f64 = points.windows(2).map(|w| distance(&w[0].position, &w[1].position)).sum();
    if closed && points.len() > 1 {
        length_mm += distance(&points[0].position, &points[points.len() - 1].position);
    }
    Seam { kind, points, closed, length_mm }
}

fn array(v: Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn distance(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}
