//! The motion families of a trajectory script, each expanded to way-points: [`line`] (one
//! straight sweep), [`arc`] (a circular sweep through three points, as straight chords) and
//! [`spherical`] (straight sweeps viewing a centre from a grid of directions).
//!
//! The scanner's view direction is the TCP's z axis; every family keeps it perpendicular to
//! the motion, so the profiles of a sweep form a grid on the surface.

pub mod arc;
pub mod line;
pub mod spherical;

use swath_geom::{Iso3, Vector3};

/// How far the view direction may be from perpendicular to the motion, and how far a pose the
/// script gives may be from the orientation the family carries, degrees.
pub const ANGLE_TOLERANCE_DEG: f64 = 0.1;

/// A target of a family: `base_from_tcp` (mm) and the profiles taken on the move into it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Waypoint {
    /// `base_from_tcp`, mm.
    pub base_from_tcp: Iso3,
    /// Profiles taken on the move into this way-point (0 on the approach to a sweep's start).
    pub profiles: u64,
    /// For a way-point reached along a circle (an arc's chord end): the circle's point halfway
    /// along the move (mm), the auxiliary point of a circular move; `None` for a straight move.
    pub aux_mm: Option<[f64; 3]>,
}

/// Why a family could not be expanded: which of the command's words is at fault (0 = the
/// first positional word) and what is wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct FamilyError {
    /// Index of the offending positional word; `None`: the command as a whole.
    pub word: Option<usize>,
    /// What is wrong.
    pub message: String,
}

impl FamilyError {
    /// An error about positional word `word`.
    pub fn at(word: usize, message: impl Into<String>) -> Self {
        Self { word: Some(word), message: message.into() }
    }
}

/// The view direction (TCP z axis) of `base_from_tcp`, in base.
pub fn view_in_base(base_from_tcp: &Iso3) -> Vector3 {
    base_from_tcp.rotation * Vector3::z()
}

/// The angle between the view direction and `motion_in_base`, less 90°, in degrees (0 when
/// the view is perpendicular to the motion).
pub fn view_off_perpendicular_deg(base_from_tcp: &Iso3, motion_in_base: &Vector3) -> f64 {
    let view = view_in_base(base_from_tcp);
    (view.angle(motion_in_base).to_degrees() - 90.0).abs()
}
