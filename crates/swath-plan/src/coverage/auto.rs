//! `swath plan auto`: sweeps chosen greedily from a candidate family until the covered share
//! reaches a target, or the reason it cannot.
//!
//! The candidates are the `spherical` family's sweeps (docs/trajectory.md): for every (φ, θ)
//! of the grid, one straight sweep of `sweep_mm` viewing `centre` from `radius_mm` (default
//! the sensor's reference distance), profiles every `profile_step_mm`. Every candidate is
//! judged once against the surface samples; then, round by round, the candidate that adds the
//! most covered area (samples not yet covered that reach the density with it) is taken, until
//! the share is reached, no candidate adds anything, or `max_sweeps` are taken.

use swath_cell::CellConfig;
use swath_geom::{Iso3, Point3};
use swath_mesh::TriMesh;

use super::{assess, part_raycaster, surface_samples, view_move, Coverage, CoverageMap, CoverageOptions, MoveView, ScanMove, Viewer};
use crate::error::{Error, Result};
use crate::families::spherical::{spherical_waypoints, SphericalFamily};
use crate::plan::{Plan, Target, Tool};
use crate::script::clauses::ProfileCount;

/// The candidate family and the goal.
#[derive(Debug, Clone, PartialEq)]
pub struct AutoOptions {
    /// The point every sweep views, mm.
    pub centre: Point3,
    /// Distance from the centre to the middle of every sweep, mm.
    pub radius_mm: f64,
    /// φ values, degrees.
    pub phi_deg: Vec<f64>,
    /// θ values, degrees.
    pub theta_deg: Vec<f64>,
    /// Length of every sweep, mm.
    pub sweep_mm: f64,
    /// One profile every this many mm along a sweep.
    pub profile_step_mm: f64,
    /// The covered share to reach, 0…1.
    pub target_share: f64,
    /// Most sweeps to take.
    pub max_sweeps: usize,
    /// TCP speed of the plan, mm/s.
    pub speed_mm_s: f64,
    /// The tool the plan's poses place (its TCP moves along the sweeps).
    pub tool: Tool,
}

/// One sweep taken.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Choice {
    /// Its φ, degrees.
    pub phi_deg: f64,
    /// Its θ, degrees.
    pub theta_deg: f64,
    /// Covered area it added when taken, mm².
    pub added_area_mm2: f64,
    /// The covered share after it.
    pub share_after: f64,
}

/// What the greedy selection found.
#[derive(Debug, Clone)]
pub struct AutoResult {
    /// The chosen sweeps as a plan (start with 0 profiles, end with the profiles, per sweep).
    pub plan: Plan,
    /// The sweeps in the order taken.
    pub chosen: Vec<Choice>,
    /// True when the target share was reached.
    pub reached: bool,
    /// The share all candidates together cover (the best this family can do).
    pub all_candidates_share: f64,
    /// Number of candidates.
    pub candidates: usize,
    /// The coverage of the chosen plan.
    pub coverage: Coverage,
}

/// A candidate: its angles, its two targets and its scanning move.
struct Candidate {
    phi_deg: f64,
    theta_deg: f64,
    targets: [Target; 2],
    scan: ScanMove,
}

/// Chooses sweeps (see the module docs) over `mesh` for the cell's sensor.
///
/// # Errors
/// [`Error::Input`] for an empty family, a length, step, speed or share out of range, an
/// unusable mesh or tool.
pub fn auto_plan(mesh: &TriMesh, cell: &CellConfig, cover_options: &CoverageOptions, options: &AutoOptions) -> Result<AutoResult> {
    cover_options.validate()?;
    check(options)?;
    let candidates = candidates(cell, options)?;
    let samples = surface_samples(mesh, cover_options.spacing_mm)?;
    let raycaster = part_raycaster(mesh)?;
    let viewer = Viewer { sensor: &cell.sensor, raycaster: &raycaster };
    let views: Vec<MoveView> = candidates.iter().map(|c| view_move(&viewer, &samples, &c.scan)).collect();
    let d = cover_options.min_density_per_mm2;
    let area = samples.area_mm2();
    let mut all = CoverageMap::new(samples.len());
    views.iter().for_each(|v| all.add(v));
    let all_covered: f64 = all.covered(d).iter().zip(&samples.areas).filter(|(c, _)| **c).map(|(_, a)| a).sum();
    let (mut map, mut covered) = (CoverageMap::new(samples.len()), vec![false; samples.len()]);
    let (mut taken, mut chosen, mut covered_area) = (Vec::new(), Vec::new(), 0.0);
    while covered_area / area < options.target_share && taken.len() < options.max_sweeps {
        let gain = |v: &MoveView| -> f64 {
            v.seen
                .iter()
                .filter(|&&(i, rho)| !covered[i as usize] && map.density[i as usize] + rho >= d)
                .map(|&(i, _)| samples.areas[i as usize])
                .sum()
        };
        let best = (0..candidates.len()).filter(|c| !taken.contains(c)).map(|c| (c, gain(&views[c]))).max_by(|a, b| a.1.total_cmp(&b.1));
        let Some((c, added)) = best.filter(|(_, g)| *g > 0.0) else { break };
        map.add(&views[c]);
        covered = map.covered(d);
        covered_area += added;
        taken.push(c);
        chosen.push(Choice {
            phi_deg: candidates[c].phi_deg,
            theta_deg: candidates[c].theta_deg,
            added_area_mm2: added,
            share_after: covered_area / area,
        });
    }
    let targets: Vec<Target> = taken.iter().flat_map(|&c| candidates[c].targets.clone()).collect();
    let scans: Vec<ScanMove> = taken.iter().map(|&c| candidates[c].scan.clone()).collect();
    let taken_views: Vec<MoveView> = taken.iter().map(|&c| views[c].clone()).collect();
    let coverage = assess(samples, &scans, &taken_views, cover_options);
    let reached = coverage.report.covered_area_share >= options.target_share;
    Ok(AutoResult {
        plan: Plan { targets },
        chosen,
        reached,
        all_candidates_share: all_covered / area,
        candidates: candidates.len(),
        coverage,
    })
}

fn candidates(cell: &CellConfig, o: &AutoOptions) -> Result<Vec<Candidate>> {
    let flange_from_tcp = Plan { targets: vec![Target::new(&Iso3::identity(), 0, None, Some(o.tool.clone()))] }
        .resolve()?
        .remove(0)
        .tool
        .map_or(cell.flange_from_tcp, |t| t.flange_from_tcp);
    let tcp_from_sensor = flange_from_tcp.inverse() * cell.flange_from_sensor;
    let mut out = Vec::new();
    for &phi in &o.phi_deg {
        for &theta in &o.theta_deg {
            let family = SphericalFamily {
                centre: o.centre,
                radius_mm: o.radius_mm,
                phi_rad: vec![phi.to_radians()],
                theta_rad: vec![theta.to_radians()],
                sweep_mm: o.sweep_mm,
            };
            let [start, end] = <[_; 2]>::try_from(spherical_waypoints(&family, ProfileCount::Step(o.profile_step_mm)))
                .map_err(|_| option_error("phi", "a sweep did not expand to two targets"))?;
            let profiles = end.profiles.max(2);
            let target = |w: &crate::families::Waypoint, n: u64| Target::new(&w.base_from_tcp, n, Some(o.speed_mm_s), Some(o.tool.clone()));
            let scan = ScanMove { target: 0, from_tcp: start.base_from_tcp, to_tcp: end.base_from_tcp, tcp_from_sensor, profiles };
            out.push(Candidate { phi_deg: phi, theta_deg: theta, targets: [target(&start, 0), target(&end, profiles)], scan });
        }
    }
    Ok(out)
}

fn check(o: &AutoOptions) -> Result<()> {
    if o.phi_deg.is_empty() || o.theta_deg.is_empty() {
        return Err(option_error("phi", "the candidate family is empty (no φ or no θ)"));
    }
    if let Some(a) = o.phi_deg.iter().chain(&o.theta_deg).find(|a| !(a.is_finite() && a.abs() < 90.0)) {
        return Err(option_error("phi", format!("{a}° must be finite and within ±90°")));
    }
    for (name, v) in [("radius", o.radius_mm), ("sweep", o.sweep_mm), ("profile-step", o.profile_step_mm), ("speed", o.speed_mm_s)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(option_error(name, format!("{v} must be finite and > 0")));
        }
    }
    if !(o.target_share > 0.0 && o.target_share <= 1.0) {
        return Err(option_error("coverage", format!("{} must be within (0, 1]", o.target_share)));
    }
    if !o.centre.coords.iter().all(|c| c.is_finite()) {
        return Err(option_error("center", "must be finite"));
    }
    Ok(())
}

fn option_error(field: &str, message: impl Into<String>) -> Error {
    Error::Input { input: "options", field: field.to_string(), message: message.into() }
}
