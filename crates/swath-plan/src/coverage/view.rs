//! Whether one move's laser sees one surface sample, and at what point density.
//!
//! **Crossing.** In the sensor frame the laser plane is y = 0. Along a move the sample's sensor
//! y changes; where it changes sign between profiles k and k + 1 (found by bisection over k:
//! a move is taken to cross a sample at most once) the plane passes through the sample, at the
//! pose interpolated to y = 0. A sample whose y keeps its sign over the move is not crossed.
//!
//! **Checks**, at that pose, in this order (the first that fails is the sample's stage): the
//! sensor Z within `reference ± range_half` and |x| ≤ z · line_width / (2 · reference) (inside
//! the fan) — *window*; the incidence (laser ray vs the normal, turned to face the sensor) at
//! most the limit — *incidence*; the surface faces the camera — *camera*; nothing between the
//! sample and the sensor origin — *laser*; nothing between the sample and the camera — *camera*
//! (the twin's receiver occlusion). Mesh hits within [`OCCLUSION_EPS_MM`] of either end do not
//! count, as in the twin.
//!
//! **Density** (points per mm² of surface). The profile's points lie on the surface curve
//! where the laser plane cuts it, one per ray, rays spaced Δt in x/z; consecutive profiles'
//! curves lie |δy| / √(1 − n_y²) apart on the surface (δy: the change of the sample's sensor
//! y from one profile to the next, n the unit normal in the sensor frame). With q the sample in
//! the sensor frame the point spacing along the curve is Δt · z² · √(1 − n_y²) / |n · q|, so
//! the points of one move cover the surface at
//!
//! ρ = |n · q| / (Δt · z² · |δy|)   points/mm²
//!
//! (at normal incidence on the axis, 1 / (line pitch · profile pitch)). Several moves add up.

use swath_cell::SensorModel;
use swath_geom::{Point3, Vector3};
use swath_mesh::Raycaster;

use super::moves::ScanMove;

/// Mesh hits within this distance of the sample, the sensor or the camera do not occlude, mm
/// (the twin's `occlusion_eps_mm`).
pub const OCCLUSION_EPS_MM: f64 = 1e-3;

/// How far a sample got with one move (or with all: the furthest), in the order of the checks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(u8)]
pub enum Stage {
    /// The laser plane never passes through it.
    NotCrossed = 0,
    /// Crossed outside the stand-off window or the fan.
    Window = 1,
    /// Crossed, but steeper than the incidence limit.
    Incidence = 2,
    /// The part is in the way of the laser.
    Laser = 3,
    /// The camera cannot see it (faces away or the part is in the way).
    Camera = 4,
    /// Measured.
    Seen = 5,
}

/// What a move gives a sample: its stage and, when seen, the density (points/mm²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Verdict {
    /// How far the sample got.
    pub stage: Stage,
    /// Point density from this move, points/mm² (0 unless seen).
    pub density: f64,
}

impl Verdict {
    const fn at(stage: Stage) -> Self {
        Self { stage, density: 0.0 }
    }
}

/// The sensor and the part, ready to judge samples.
pub struct Viewer<'a> {
    /// The sensor.
    pub sensor: &'a SensorModel,
    /// The part's ray caster (base frame).
    pub raycaster: &'a Raycaster,
}

impl Viewer<'_> {
    /// The verdict of `m` on the sample at `point` with unit normal `normal` (base frame).
    pub fn judge(&self, m: &ScanMove, point: &[f64; 3], normal: &[f64; 3]) -> Verdict {
        let p = Point3::from(*point);
        let Some((k, delta_y)) = crossing(m, &p) else {
            return Verdict::at(Stage::NotCrossed);
        };
        let pose = m.sensor_at_profile(k);
        let q = pose.inverse_transform_point(&p).coords;
        let mut n = pose.rotation.inverse_transform_vector(&Vector3::from(*normal));
        if n.dot(&q) > 0.0 {
            n = -n;
        }
        let s = self.sensor;
        let half_tan = 0.5 * s.line_width_mm / s.reference_mm;
        if q.z < s.min_range_mm() || q.z > s.max_range_mm() || q.x.abs() > half_tan * q.z {
            return Verdict::at(Stage::Window);
        }
        let n_dot_q = -n.dot(&q);
        if n_dot_q < s.max_incidence_rad.cos() * q.norm() {
            return Verdict::at(Stage::Incidence);
        }
        let camera = Vector3::from(s.camera_in_sensor);
        if n.dot(&(camera - q)) <= 0.0 {
            return Verdict::at(Stage::Camera);
        }
        if self.raycaster.segment_blocked(*point, pose.translation.vector.into(), OCCLUSION_EPS_MM) {
            return Verdict::at(Stage::Laser);
        }
        let camera_in_base = pose * Point3::from(camera);
        if self.raycaster.segment_blocked(*point, camera_in_base.coords.into(), OCCLUSION_EPS_MM) {
            return Verdict::at(Stage::Camera);
        }
        Verdict { stage: Stage::Seen, density: n_dot_q / (s.ray_step() * q.z * q.z * delta_y) }
    }
}

/// Where the laser plane of `m` passes through `p`: the fractional profile index and |δy| per
/// profile there, or `None` when the sign of the sample's sensor y never changes.
fn crossing(m: &ScanMove, p: &Point3) -> Option<(f64, f64)> {
    let y = |k: u64| m.sensor_at_profile(k as f64).inverse_transform_point(p).y;
    let (mut lo, mut hi) = (0u64, m.profiles - 1);
    let (mut y_lo, mut y_hi) = (y(lo), y(hi));
    let product = y_lo * y_hi;
    if product > 0.0 || product.is_nan() {
        return None;
    }
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        let y_mid = y(mid);
        if y_mid * y_lo > 0.0 {
            (lo, y_lo) = (mid, y_mid);
        } else {
            (hi, y_hi) = (mid, y_mid);
        }
    }
    let delta_y = (y_hi - y_lo).abs();
    if delta_y.is_nan() || delta_y <= 0.0 {
        return None;
    }
    Some((lo as f64 + y_lo / (y_lo - y_hi), delta_y))
}
