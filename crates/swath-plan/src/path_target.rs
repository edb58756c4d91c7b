//! A target of a tool path (weld, polish): a PLAN.json [`Target`] plus what it is for — its
//! role, the seam or border point it came from and, on a weld, whether that point was
//! extrapolated. PLAN.json readers ignore the extra fields, so `swath plan export` takes it.

use serde::Serialize;

use crate::plan::{Plan, Target};

/// What a tool-path target does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    /// Off the work, on the tool axis (weld) or outward (polish): the move before contact.
    Approach,
    /// On the seam, the torch at its working pose.
    Weld,
    /// The tool against the rim.
    Polish,
    /// Off the work after the last contact.
    Retreat,
}

/// One target of a tool path, as the plan's JSON writes it (the [`Target`] fields flattened).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PathTarget {
    /// The pose, speed and tool (`base_from_tcp`, mm; mm/s).
    #[serde(flatten)]
    pub target: Target,
    /// What the target does.
    pub role: Role,
    /// The seam (weld) or part (polish) it belongs to, from 1 as the input lists them.
    pub source: usize,
    /// The index of the seam point or border point it was made from (from 0).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub point: Option<usize>,
    /// Weld targets: the seam point was extrapolated (docs/seams.md), not seen.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub extrapolated: Option<bool>,
}

/// The PLAN.json of a list of tool-path targets (the extra fields dropped).
pub fn plan_of(targets: &[PathTarget]) -> Plan {
    Plan { targets: targets.iter().map(|t| t.target.clone()).collect() }
}
