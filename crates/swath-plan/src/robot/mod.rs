//! Robot arms: forward and inverse kinematics of the robots in [`table`] (OPW arms through
//! rs-opw-kinematics, the UR5e by its own closed form) and the reachability check of a plan
//! ([`reach`]). Lengths mm, angles rad; `robot_from_flange` is the flange (ROS-Industrial's
//! `tool0`: z out of the flange) in the robot's base frame. Collisions: [`crate::collision`].

pub mod opw;
pub mod reach;
pub mod table;
pub mod ur;

use rs_opw_kinematics::kinematics_impl::OPWKinematics;
use swath_geom::Iso3;

pub use table::{robot_spec, Geometry, RobotSpec, ROBOTS};

/// A robot ready for kinematics: its table entry and solver.
#[derive(Debug, Clone)]
pub struct Arm {
    /// The table entry: geometry, limits, sources.
    pub spec: RobotSpec,
    solver: Solver,
}

#[derive(Debug, Clone)]
enum Solver {
    Opw(Box<OPWKinematics>),
    Ur(table::UrDhMm),
}

impl Arm {
    /// The arm of a table entry.
    pub fn new(spec: RobotSpec) -> Self {
        let solver = match &spec.geometry {
            Geometry::Opw(p) => Solver::Opw(Box::new(opw::solver(p))),
            Geometry::Ur(p) => Solver::Ur(*p),
        };
        Self { spec, solver }
    }

    /// The arm named `name` in the table (`kr30-3`, `irb2400-10`, `ur5e`).
    ///
    /// # Errors
    /// A message listing the known names.
    pub fn named(name: &str) -> Result<Self, String> {
        robot_spec(name).map(Self::new)
    }

    /// `robot_from_flange` (mm) for joint angles `q` (rad, the manufacturer's convention);
    /// `None` when a joint angle is not finite.
    pub fn forward(&self, q: &[f64; 6]) -> Option<Iso3> {
        match &self.solver {
            Solver::Opw(s) => opw::forward(s, q),
            Solver::Ur(p) => ur::forward(p, q),
        }
    }

    /// Every joint solution (rad, as the solver gives them; limits not applied, whole turns
    /// not tried) that puts the flange at `robot_from_flange` (mm); empty when the pose is out
    /// of reach.
    pub fn inverse(&self, robot_from_flange: &Iso3) -> Vec<[f64; 6]> {
        match &self.solver {
            Solver::Opw(s) => opw::inverse(s, robot_from_flange),
            Solver::Ur(p) => ur::inverse(p, robot_from_flange),
        }
    }

    /// Joint limits `[min, max]`, rad.
    pub fn limits_rad(&self) -> [[f64; 2]; 6] {
        self.spec.limits_deg.map(|[lo, hi]| [lo.to_radians(), hi.to_radians()])
    }
}
