//! Boxes of a component (block frame, mm): the axis-aligned box, and the oriented box whose
//! axes are the principal directions of the points in the block's x–y plane (z kept vertical).

use serde::Serialize;
use swath_geom::Vector3;

/// A box turned about the block's z axis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrientedBox {
    /// Centre, block frame, mm.
    pub center: [f64; 3],
    /// Its axes as unit rows in the block frame (the third is block z).
    pub axes: [[f64; 3]; 3],
    /// Half extents along the axes, mm.
    pub half_extents: [f64; 3],
}

/// One obstacle (block frame, mm).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Obstacle {
    /// Lower corner of the axis-aligned box, mm.
    pub min: [f64; 3],
    /// Upper corner of the axis-aligned box, mm.
    pub max: [f64; 3],
    /// Points in the component.
    pub points: usize,
    /// The oriented box.
    pub oriented: OrientedBox,
}

/// The boxes of the points `members` of `block`.
pub fn obstacle_box(block: &[Vector3], members: &[usize]) -> Obstacle {
    let (mut min, mut max) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    let n = members.len().max(1) as f64;
    let (mut cx, mut cy) = (0.0, 0.0);
    for &i in members {
        for a in 0..3 {
            min[a] = min[a].min(block[i][a]);
            max[a] = max[a].max(block[i][a]);
        }
        cx += block[i].x / n;
        cy += block[i].y / n;
    }
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for &i in members {
        let (dx, dy) = (block[i].x - cx, block[i].y - cy);
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let (u, v) = ([angle.cos(), angle.sin()], [-angle.sin(), angle.cos()]);
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for &i in members {
        let (a, b) = (u[0] * block[i].x + u[1] * block[i].y, v[0] * block[i].x + v[1] * block[i].y);
        lo = [lo[0].min(a), lo[1].min(b)];
        hi = [hi[0].max(a), hi[1].max(b)];
    }
    let (ma, mb) = (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]));
    let oriented = OrientedBox {
        center: [ma * u[0] + mb * v[0], ma * u[1] + mb * v[1], 0.5 * (min[2] + max[2])],
        axes: [[u[0], u[1], 0.0], [v[0], v[1], 0.0], [0.0, 0.0, 1.0]],
        half_extents: [0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1]), 0.5 * (max[2] - min[2])],
    };
    Obstacle { min, max, points: members.len(), oriented }
}
