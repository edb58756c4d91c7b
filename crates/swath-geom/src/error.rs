//! Errors of the geometry crate.

/// Everything that can go wrong converting poses or querying the pose buffer.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A pose convention got the wrong number of values.
    #[error("{convention} pose takes {expected} values, got {got}")]
    WrongValueCount {
        /// Convention name, e.g. "kuka".
        convention: &'static str,
        /// Values it takes.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// A value was NaN or infinite.
    #[error("{convention} pose value {index} is not finite ({value})")]
    NotFinite {
        /// Convention name.
        convention: &'static str,
        /// Index of the offending value.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A 4×4 matrix is not a rigid transform.
    #[error("matrix is not a rigid transform: {reason}")]
    NotRigid {
        /// What check failed, with the measured value.
        reason: String,
    },
    /// A quaternion of (near) zero norm.
    #[error("quaternion has norm {norm}, expected 1")]
    BadQuaternion {
        /// Its norm.
        norm: f64,
    },
    /// Unknown convention name.
    #[error("unknown pose convention '{0}' (expected one of {list})", list = crate::pose::Convention::list())]
    UnknownConvention(String),
    /// The pose buffer holds no poses.
    #[error("pose buffer is empty: no pose for stamp {stamp_nanos} ns")]
    EmptyBuffer {
        /// The queried stamp.
        stamp_nanos: i64,
    },
    /// Query before the first or after the last pose by more than the allowed extrapolation.
    #[error(
        "stamp {stamp_nanos} ns is outside the pose buffer [{first_nanos}, {last_nanos}] ns by more than {max_extrapolation_nanos} ns"
    )]
    OutOfRange {
        /// The queried stamp.
        stamp_nanos: i64,
        /// First stamp held.
        first_nanos: i64,
        /// Last stamp held.
        last_nanos: i64,
        /// Allowed extrapolation.
        max_extrapolation_nanos: i64,
    },
    /// Query falls in a gap between two poses longer than allowed.
    #[error("stamp {stamp_nanos} ns falls in a {gap_nanos} ns gap between poses (limit {max_gap_nanos} ns)")]
    Gap {
        /// The queried stamp.
        stamp_nanos: i64,
        /// Length of the gap.
        gap_nanos: i64,
        /// Allowed gap.
        max_gap_nanos: i64,
    },
    /// Extrapolation was allowed and asked for, but the buffer holds a single pose, so there is
    /// no motion to extrapolate.
    #[error("stamp {stamp_nanos} ns needs extrapolation but the pose buffer holds only one pose (at {pose_stamp_nanos} ns)")]
    CannotExtrapolate {
        /// The queried stamp.
        stamp_nanos: i64,
        /// Stamp of the only pose held.
        pose_stamp_nanos: i64,
    },
}

/// Result with the geometry [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
