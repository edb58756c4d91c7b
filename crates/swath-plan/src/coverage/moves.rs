//! The scanning moves of a plan and the sensor pose along each, as the twin drives them.
//!
//! A move runs from one target to the next with the next target's profiles (N) and tool. The
//! robot moves that tool's TCP straight (position linear, orientation by slerp, both in
//! proportion to the distance travelled, as `swath_twin::LinearPath`); the sensor rides on it:
//! `base_from_sensor = base_from_tcp · tcp_from_flange · flange_from_sensor`. Profile k of N
//! is taken at the fraction k / (N − 1) of the move — both ends included, one every L / (N − 1)
//! mm, as the twin exposes a sweep of length L at `profile_spacing_mm = L / (N − 1)`. A move
//! with fewer than two profiles has no profile pitch and so no density: it is skipped.

use swath_geom::{Iso3, UnitQuat};

use crate::error::{Error, Result};
use crate::plan::ResolvedTarget;

/// One scanning move (base frame, mm).
#[derive(Debug, Clone, PartialEq)]
pub struct ScanMove {
    /// Index of the target the move goes into.
    pub target: usize,
    /// `base_from_tcp` at the start (the previous target's flange with this move's tool), mm.
    pub from_tcp: Iso3,
    /// `base_from_tcp` at the end, mm.
    pub to_tcp: Iso3,
    /// `tcp_from_sensor = flange_from_tcp⁻¹ · flange_from_sensor`, mm.
    pub tcp_from_sensor: Iso3,
    /// Profiles on the move, ≥ 2.
    pub profiles: u64,
}

impl ScanMove {
    /// `base_from_sensor` at the fraction `f` ∈ [0, 1] of the move.
    pub fn sensor_at(&self, f: f64) -> Iso3 {
        let a = self.from_tcp.translation.vector;
        let b = self.to_tcp.translation.vector;
        let delta = self.from_tcp.rotation.inverse() * self.to_tcp.rotation;
        let rotation = self.from_tcp.rotation * UnitQuat::from_scaled_axis(delta.scaled_axis() * f);
        Iso3::from_parts((a + (b - a) * f).into(), rotation) * self.tcp_from_sensor
    }

    /// `base_from_sensor` of profile `k` (fractional k between two profiles), 0 ≤ k ≤ N − 1.
    pub fn sensor_at_profile(&self, k: f64) -> Iso3 {
        self.sensor_at(k / (self.profiles - 1) as f64)
    }

    /// Length of the TCP's travel, mm.
    pub fn length_mm(&self) -> f64 {
        (self.to_tcp.translation.vector - self.from_tcp.translation.vector).norm()
    }
}

/// The scanning moves of `targets`: every move into a target with ≥ 2 profiles. A target
/// without a tool takes `flange_from_tcp` (the cell's); the sensor is at `flange_from_sensor`.
///
/// # Errors
/// [`Error::Input`] when the first target has profiles (there is no move into it) or no move
/// has two profiles or more.
pub fn scan_moves(targets: &[ResolvedTarget], flange_from_tcp: &Iso3, flange_from_sensor: &Iso3) -> Result<Vec<ScanMove>> {
    let tool_of = |t: &ResolvedTarget| t.tool.as_ref().map_or(*flange_from_tcp, |tool| tool.flange_from_tcp);
    if let Some(first) = targets.first().filter(|t| t.profiles > 0) {
        return Err(plan_error(
            "targets[0].profiles",
            format!("{} profiles on the move into the first target, which has no move into it", first.profiles),
        ));
    }
    let mut moves = Vec::new();
    for (i, pair) in targets.windows(2).enumerate() {
        let (from, to) = (&pair[0], &pair[1]);
        if to.profiles < 2 {
            continue;
        }
        let tool = tool_of(to);
        let from_flange = from.base_from_tcp * tool_of(from).inverse();
        moves.push(ScanMove {
            target: i + 1,
            from_tcp: from_flange * tool,
            to_tcp: to.base_from_tcp,
            tcp_from_sensor: tool.inverse() * flange_from_sensor,
            profiles: to.profiles,
        });
    }
    if moves.is_empty() {
        return Err(plan_error("targets", "no move takes two profiles or more: nothing is scanned"));
    }
    Ok(moves)
}

fn plan_error(field: &str, message: impl Into<String>) -> Error {
    Error::Input { input: "plan", field: field.to_string(), message: message.into() }
}
