//! `spherical CENTRE radius R phi A..B count N theta C..D count M sweep L profiles P`:
//! straight sweeps viewing CENTRE from a grid of directions on a sphere — the steel-node
//! family (φ ∈ {−40°, 0°, 40°}, θ ∈ {−20°, 20°}, 150 mm sweeps at 380 mm).
//!
//! For every (φ, θ), φ-major, the direction from the centre to the scanner is
//! d = Ry(φ)·Rx(θ)·(0, 0, 1) = (sin φ cos θ, −sin θ, cos φ cos θ) in the base frame. The
//! scanner's orientation is Ry(φ)·Rx(θ)·Rx(π) for the whole sweep: its z axis (the view) is −d,
//! pointing at the centre, its laser line (x) is Ry(φ)·(1, 0, 0), and it moves along its own
//! y axis, perpendicular to both. Each sweep is L long and centred on CENTRE + R·d, so at its
//! middle the centre is on the view axis exactly R away. The layout is the twin's
//! (`swath_twin::motion::spherical_sweeps`), so a scripted steel-node family is the demo's.

use swath_geom::{Iso3, Point3, UnitQuat, Vector3};

use super::Waypoint;
use crate::script::clauses::ProfileCount;

/// The sphere's sweeps: their centre, stand-off, directions and length.
#[derive(Debug, Clone, PartialEq)]
pub struct SphericalFamily {
    /// The point every sweep views, mm.
    pub centre: Point3,
    /// Distance from the centre to the middle of each sweep, mm.
    pub radius_mm: f64,
    /// φ values (rotation about base y), radians.
    pub phi_rad: Vec<f64>,
    /// θ values (rotation about base x), radians.
    pub theta_rad: Vec<f64>,
    /// Length of each sweep, mm.
    pub sweep_mm: f64,
}

/// Two way-points per sweep, φ-major: its start (0 profiles) and its end (the profiles).
pub fn spherical_waypoints(family: &SphericalFamily, profiles: ProfileCount) -> Vec<Waypoint> {
    let mut out = Vec::with_capacity(2 * family.phi_rad.len() * family.theta_rad.len());
    for &phi in &family.phi_rad {
        for &theta in &family.theta_rad {
            let [start, end] = sweep(family, phi, theta);
            out.push(Waypoint { base_from_tcp: start, profiles: 0, aux_mm: None });
            out.push(Waypoint { base_from_tcp: end, profiles: profiles.over(family.sweep_mm), aux_mm: None });
        }
    }
    out
}

/// Start and end `base_from_tcp` of the sweep at (φ, θ).
fn sweep(family: &SphericalFamily, phi: f64, theta: f64) -> [Iso3; 2] {
    let direction = UnitQuat::from_axis_angle(&Vector3::y_axis(), phi) * UnitQuat::from_axis_angle(&Vector3::x_axis(), theta);
    let rotation = direction * UnitQuat::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    let middle = family.centre.coords + direction * Vector3::z() * family.radius_mm;
    let half = rotation * Vector3::y() * (family.sweep_mm / 2.0);
    [Iso3::from_parts((middle - half).into(), rotation), Iso3::from_parts((middle + half).into(), rotation)]
}
