//! Errors of the calibration crate: bad inputs (with the offending index and values) and
//! problems that cannot be solved.

/// Everything that can go wrong in a calibration.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// Fewer poses than the method needs.
    #[error("{method} calibration needs at least {needed} poses, got {got}")]
    TooFewPoses {
        /// "sphere" or "plane".
        method: &'static str,
        /// Poses needed.
        needed: usize,
        /// Poses given.
        got: usize,
    },
    /// Profiles and poses do not pair up.
    #[error("{profiles} profiles but {poses} poses: each profile needs exactly one base_from_flange")]
    CountMismatch {
        /// Number of profiles.
        profiles: usize,
        /// Number of poses.
        poses: usize,
    },
    /// A profile has too few valid samples.
    #[error("profile {} has {valid} valid samples, at least {needed} needed (all-NaN profiles cannot be used)", .index + 1)]
    TooFewSamples {
        /// Index of the profile, from 0 (messages count from 1, as the files are numbered).
        index: usize,
        /// Valid samples found.
        valid: usize,
        /// Samples needed.
        needed: usize,
    },
    /// A pose holds NaN or infinite values.
    #[error("pose {} (base_from_flange) is not finite", .index + 1)]
    NonFinitePose {
        /// Index of the pose, from 0 (messages count from 1, as pose rows are).
        index: usize,
    },
    /// The nominal mount given as a start is not a finite rigid transform.
    #[error("the nominal flange_from_sensor is not a finite rigid transform")]
    BadNominalMount,
    /// A target radius that is not a positive finite length.
    #[error("sphere radius {radius_mm} mm is not a positive finite length")]
    BadRadius {
        /// The radius given.
        radius_mm: f64,
    },
    /// A profile's circle is larger than the sphere it should lie on.
    #[error("profile {}: circle radius {circle_radius_mm:.3} mm exceeds the sphere radius {sphere_radius_mm:.3} mm", .index + 1)]
    CircleLargerThanSphere {
        /// Index of the profile, from 0 (messages count from 1, as the files are numbered).
        index: usize,
        /// Fitted circle radius.
        circle_radius_mm: f64,
        /// Sphere radius.
        sphere_radius_mm: f64,
    },
    /// No circle could be fitted to a profile (e.g. all samples collinear).
    #[error("profile {}: no circle fits its {points} samples ({reason})", .index + 1)]
    NoCircle {
        /// Index of the profile, from 0 (messages count from 1, as the files are numbered).
        index: usize,
        /// Samples used.
        points: usize,
        /// Why.
        reason: String,
    },
    /// A linear system of the solver is singular.
    #[error("singular system in {stage}: {detail}")]
    Singular {
        /// Which stage.
        stage: &'static str,
        /// Measured detail (e.g. singular values).
        detail: String,
    },
    /// An option out of its valid range.
    #[error("option {name} = {value} is invalid: {expected}")]
    BadOption {
        /// Option name.
        name: &'static str,
        /// Value given.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
}

impl Error {
    /// The profile (from 0) the error is about, when it is about one.
    pub fn profile_index(&self) -> Option<usize> {
        match self {
            Self::TooFewSamples { index, .. } | Self::CircleLargerThanSphere { index, .. } | Self::NoCircle { index, .. } => Some(*index),
            _ => None,
        }
    }

    /// The pose (from 0) the error is about, when it is about one.
    pub fn pose_index(&self) -> Option<usize> {
        match self {
            Self::NonFinitePose { index } => Some(*index),
            _ => None,
        }
    }
}

/// Result with the calibration [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
