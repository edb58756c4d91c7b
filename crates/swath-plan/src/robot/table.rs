//! The robots Swath knows, with where their figures come from: geometry (mm), joint limits
//! (degrees, as the manufacturers print them) and the source of each.
//!
//! | name | model | geometry | source |
//! | --- | --- | --- | --- |
//! | `kr30-3` | KUKA KR 30-3 (default cell robot) | OPW a1 350, a2 −145, b 0, c1 815, c2 850, c3 820, c4 170 | KUKA "KR 30-3 / KR 60-3" specification, dimension drawing (reach 2033 mm to the wrist point) and axis data |
//! | `irb2400-10` | ABB IRB 2400/10 | OPW a1 100, a2 −135, b 0, c1 615, c2 705, c3 755, c4 85 | ABB IRB 2400 product specification (home position of tool0 x 940, z 1455); OPW figures as ROS-Industrial's abb_irb2400 support package uses them |
//! | `ur5e` | Universal Robots UR5e | DH d1 162.5, a2 −425, a3 −392.2, d4 133.3, d5 99.7, d6 99.6 | Universal Robots, "DH parameters for calculations of kinematics and dynamics" (published table) |

/// A robot's arm geometry: an OPW arm (spherical wrist) or a UR-type DH arm (offset wrist).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Geometry {
    /// Ortho-parallel base, spherical wrist (Brandstötter, Angerer, Hofbaur 2014), mm.
    Opw(OpwMm),
    /// The Universal Robots' standard DH chain, mm.
    Ur(UrDhMm),
}

/// OPW parameters in mm, with the joint offsets (rad) and signs that map the manufacturer's
/// joint angles onto the OPW zero (all links straight up): `θ_opw = q·sign − offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OpwMm {
    /// Shoulder offset along x, mm.
    pub a1: f64,
    /// Elbow offset (forearm above or below the elbow axis), mm.
    pub a2: f64,
    /// Lateral shoulder offset along y, mm.
    pub b: f64,
    /// Base to shoulder height, mm.
    pub c1: f64,
    /// Upper arm length, mm.
    pub c2: f64,
    /// Forearm length (elbow to wrist centre), mm.
    pub c3: f64,
    /// Wrist centre to flange, mm.
    pub c4: f64,
    /// Joint offsets, rad.
    pub offsets: [f64; 6],
    /// Joint signs (±1).
    pub signs: [i8; 6],
}

/// UR standard DH lengths, mm (α = π/2, 0, 0, π/2, −π/2, 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UrDhMm {
    /// Base to shoulder, mm.
    pub d1: f64,
    /// Upper arm (negative in UR's table), mm.
    pub a2: f64,
    /// Forearm (negative in UR's table), mm.
    pub a3: f64,
    /// Shoulder-to-wrist lateral offset, mm.
    pub d4: f64,
    /// Wrist 1 to wrist 2, mm.
    pub d5: f64,
    /// Wrist 2 to flange, mm.
    pub d6: f64,
}

/// One robot of the table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotSpec {
    /// The name `--robot` takes.
    pub name: &'static str,
    /// The manufacturer's model name.
    pub model: &'static str,
    /// Arm geometry, mm.
    pub geometry: Geometry,
    /// Joint limits `[min, max]`, degrees, in the manufacturer's joint convention.
    pub limits_deg: [[f64; 2]; 6],
    /// A preferred start configuration (degrees): the configuration chosen for the first target
    /// is the IK solution nearest to it.
    pub home_deg: [f64; 6],
    /// Where the figures come from.
    pub source: &'static str,
}

const HALF_PI: f64 = std::f64::consts::FRAC_PI_2;

/// The KUKA KR 30-3, the cell's default robot.
pub const KR30_3: RobotSpec = RobotSpec {
    name: "kr30-3",
    model: "KUKA KR 30-3",
    geometry: Geometry::Opw(OpwMm {
        a1: 350.0,
        a2: -145.0,
        b: 0.0,
        c1: 815.0,
        c2: 850.0,
        c3: 820.0,
        c4: 170.0,
        offsets: [0.0, -HALF_PI, 0.0, 0.0, 0.0, 0.0],
        signs: [-1, 1, 1, -1, 1, -1],
    }),
    limits_deg: [[-185.0, 185.0], [-135.0, 35.0], [-120.0, 158.0], [-350.0, 350.0], [-119.0, 119.0], [-350.0, 350.0]],
    home_deg: [0.0, -90.0, 90.0, 0.0, 45.0, 0.0],
    source: "KUKA KR 30-3 / KR 60-3 specification: dimension drawing (815, 350, 850, 145, 820, 170 mm; reach 2033 mm) and axis ranges",
};

/// The ABB IRB 2400/10.
pub const IRB2400_10: RobotSpec = RobotSpec {
    name: "irb2400-10",
    model: "ABB IRB 2400/10",
    geometry: Geometry::Opw(OpwMm {
        a1: 100.0,
        a2: -135.0,
        b: 0.0,
        c1: 615.0,
        c2: 705.0,
        c3: 755.0,
        c4: 85.0,
        offsets: [0.0, 0.0, -HALF_PI, 0.0, 0.0, 0.0],
        signs: [1, 1, 1, 1, 1, 1],
    }),
    limits_deg: [[-180.0, 180.0], [-100.0, 110.0], [-60.0, 65.0], [-200.0, 200.0], [-120.0, 120.0], [-400.0, 400.0]],
    home_deg: [0.0, 0.0, 0.0, 0.0, 45.0, 0.0],
    source: "ABB IRB 2400 product specification: dimensions (home tool0 at x 940, z 1455 mm) and axis working ranges",
};

/// The Universal Robots UR5e.
pub const UR5E: RobotSpec = RobotSpec {
    name: "ur5e",
    model: "Universal Robots UR5e",
    geometry: Geometry::Ur(UrDhMm { d1: 162.5, a2: -425.0, a3: -392.2, d4: 133.3, d5: 99.7, d6: 99.6 }),
    limits_deg: [[-360.0, 360.0]; 6],
    home_deg: [0.0, -90.0, 90.0, -90.0, -90.0, 0.0],
    source: "Universal Robots: DH parameters for calculations of kinematics and dynamics (UR5e row); joint ranges ±360° from the UR5e technical specification",
};

/// Every robot of the table.
pub const ROBOTS: [RobotSpec; 3] = [KR30_3, IRB2400_10, UR5E];

/// The robot named `name` (`kr30-3`, `irb2400-10`, `ur5e`).
///
/// # Errors
/// A message listing the known names when `name` is not one of them.
pub fn robot_spec(name: &str) -> Result<RobotSpec, String> {
    ROBOTS.iter().find(|r| r.name == name).copied().ok_or_else(|| {
        let names: Vec<&str> = ROBOTS.iter().map(|r| r.name).collect();
        format!("unknown robot {name:?}; known: {}", names.join(", "))
    })
}
