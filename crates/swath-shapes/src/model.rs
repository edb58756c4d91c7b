//! The three models and their parameters, with the conventions of the `swath shapes` output.
//!
//! * plane: `n·p + d = 0`, unit `n` pointing toward the sensor (else the viewpoint);
//! * cylinder: the axis through `axis_point` along the unit `axis_dir` (turned toward the
//!   viewpoint's half-space: `axis_dir·(viewpoint − axis_point) ≥ 0`), `radius`;
//! * sphere: `center`, `radius`.
//!
//! Lengths in mm, in the input cloud's frame.

use serde::Serialize;
use swath_geom::Vector3;

/// Which kind of shape to look for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// An infinite plane.
    Plane,
    /// An infinite circular cylinder.
    Cylinder,
    /// A sphere.
    Sphere,
}

impl Model {
    /// Points a minimal sample holds.
    pub fn sample_size(self) -> usize {
        match self {
            Model::Plane => 3,
            Model::Cylinder => 2,
            Model::Sphere => 4,
        }
    }

    /// Lowercase name as the CLI spells it.
    pub fn name(self) -> &'static str {
        match self {
            Model::Plane => "plane",
            Model::Cylinder => "cylinder",
            Model::Sphere => "sphere",
        }
    }
}

impl std::str::FromStr for Model {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "plane" => Ok(Model::Plane),
            "cylinder" => Ok(Model::Cylinder),
            "sphere" => Ok(Model::Sphere),
            other => Err(format!("unknown model {other:?}: use plane, cylinder or sphere")),
        }
    }
}

/// The fitted parameters of one shape (mm, unit vectors).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Params {
    /// `normal·p + d = 0`.
    Plane {
        /// Unit normal.
        normal: Vector3,
        /// Offset, mm.
        d: f64,
    },
    /// Axis through `axis_point` along `axis_dir`.
    Cylinder {
        /// A point of the axis, mm.
        axis_point: Vector3,
        /// Unit axis direction.
        axis_dir: Vector3,
        /// Radius, mm.
        radius: f64,
    },
    /// Centre and radius.
    Sphere {
        /// Centre, mm.
        center: Vector3,
        /// Radius, mm.
        radius: f64,
    },
}

impl Params {
    /// The model these parameters belong to.
    pub fn model(&self) -> Model {
        match self {
            Params::Plane { .. } => Model::Plane,
            Params::Cylinder { .. } => Model::Cylinder,
            Params::Sphere { .. } => Model::Sphere,
        }
    }

    /// Signed distance of `p` from the surface, mm (positive outside a cylinder or sphere, on
    /// the normal's side of a plane).
    pub fn distance(&self, p: &Vector3) -> f64 {
        match *self {
            Params::Plane { normal, d } => normal.dot(p) + d,
            Params::Cylinder { axis_point, axis_dir, radius } => {
                let v = p - axis_point;
                (v - axis_dir * axis_dir.dot(&v)).norm() - radius
            }
            Params::Sphere { center, radius } => (p - center).norm() - radius,
        }
    }

    /// The surface normal at (the foot point of) `p`, unit, outward for cylinder and sphere.
    pub fn normal_at(&self, p: &Vector3) -> Vector3 {
        match *self {
            Params::Plane { normal, .. } => normal,
            Params::Cylinder { axis_point, axis_dir, .. } => {
                let v = p - axis_point;
                (v - axis_dir * axis_dir.dot(&v)).try_normalize(1e-12).unwrap_or_else(Vector3::z)
            }
            Params::Sphere { center, .. } => (p - center).try_normalize(1e-12).unwrap_or_else(Vector3::z),
        }
    }

    /// Whether every number is finite.
    pub fn is_finite(&self) -> bool {
        let all = |v: &Vector3| v.iter().all(|x| x.is_finite());
        match self {
            Params::Plane { normal, d } => all(normal) && d.is_finite(),
            Params::Cylinder { axis_point, axis_dir, radius } => all(axis_point) && all(axis_dir) && radius.is_finite(),
            Params::Sphere { center, radius } => all(center) && radius.is_finite(),
        }
    }

    /// The same shape in the sign conventions of the module doc: plane normal toward `toward`,
    /// cylinder axis turned toward `toward`'s half-space and its point moved to the foot of
    /// `near` on the axis.
    pub fn oriented(self, toward: &Vector3, near: &Vector3) -> Params {
        match self {
            Params::Plane { normal, d } => {
                if normal.dot(toward) + d < 0.0 {
                    Params::Plane { normal: -normal, d: -d }
                } else {
                    Params::Plane { normal, d }
                }
            }
            Params::Cylinder { axis_point, axis_dir, radius } => {
                let foot = axis_point + axis_dir * axis_dir.dot(&(near - axis_point));
                let dir = if axis_dir.dot(&(toward - foot)) < 0.0 { -axis_dir } else { axis_dir };
                Params::Cylinder { axis_point: foot, axis_dir: dir, radius }
            }
            sphere => sphere,
        }
    }
}
