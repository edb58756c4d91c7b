//! Scan coverage: which parts of a part's surface a plan's profiles measure within the
//! sensor's limits at a point density of at least D per mm² (docs/trajectory.md, "Scan
//! coverage").
//!
//! * [`samples`] — evenly spaced surface samples, each with its area (judging is per sample,
//!   never per triangle).
//! * [`moves`] — the plan's scanning moves and the sensor pose along each, as the twin drives them.
//! * [`view`] — one move against one sample: the laser plane's crossing, the stand-off window,
//!   the fan, the incidence limit, the camera, occlusion by the part (ray casting), the density.
//! * [`gaps`] — connected uncovered regions; [`report`] — what `swath plan cover` prints;
//!   [`auto`] — sweeps chosen greedily from a candidate family until a share is reached.
//!
//! ```
//! use swath_plan::coverage::{cover, CoverageOptions};
//! use swath_plan::plan_from_script;
//! // A 100 × 100 mm sheet at z = 0, swept from 380 mm above.
//! let sheet = swath_mesh::TriMesh {
//!     vertices: vec![[-50.0, -50.0, 0.0], [50.0, -50.0, 0.0], [50.0, 50.0, 0.0], [-50.0, 50.0, 0.0]],
//!     triangles: vec![[0, 1, 2], [0, 2, 3]],
//!     vertex_normals: None,
//! };
//! let plan = plan_from_script(
//!     "convention kuka\nspeed 100\ntool sensor 0,0,100,0,0,0\nline 0,-60,380,0,0,180 0,60,380 profiles step 0.5\n",
//! ).unwrap();
//! // The built-in cell: the sensor 100 mm out along the flange (a TCP there is the sensor).
//! let cell = swath_cell::CellConfig::default();
//! let options = CoverageOptions { spacing_mm: 2.0, ..CoverageOptions::for_sensor(&cell.sensor) };
//! let c = cover(&sheet, &plan, &cell, &options).unwrap();
//! assert_eq!(c.report.covered_area_share, 1.0);
//! assert!((c.report.area_mm2 - 10_000.0).abs() < 1e-6);
//! ```

pub mod auto;
pub mod gaps;
pub mod moves;
pub mod report;
pub mod samples;
pub mod view;

use rayon::prelude::*;
use swath_cell::{CellConfig, SensorModel};
use swath_mesh::{Raycaster, TriMesh};

use crate::error::{Error, Result};
use crate::plan::Plan;
pub use moves::{scan_moves, ScanMove};
pub use report::{CoverageReport, MoveReport, Shortfall};
pub use samples::{pieces_mesh, surface_samples, SurfaceSamples};
pub use view::{Stage, Verdict, Viewer};

/// How to judge coverage.
#[derive(Debug, Clone, PartialEq)]
pub struct CoverageOptions {
    /// Spacing of the surface samples, mm (default 1).
    pub spacing_mm: f64,
    /// The density a sample needs, points/mm² (default: the sensor's `min_density_per_mm2`).
    pub min_density_per_mm2: f64,
    /// How many of the largest gaps to list (default 10).
    pub max_gaps: usize,
}

impl CoverageOptions {
    /// 1 mm samples, the sensor's density, 10 gaps.
    pub fn for_sensor(sensor: &SensorModel) -> Self {
        Self { spacing_mm: 1.0, min_density_per_mm2: sensor.min_density_per_mm2, max_gaps: 10 }
    }

    /// Checks the density (the spacing is checked by the sampling).
    ///
    /// # Errors
    /// [`Error::Input`] naming `min-density` when it is not finite and ≥ 0.
    pub fn validate(&self) -> Result<()> {
        let d = self.min_density_per_mm2;
        if !(d.is_finite() && d >= 0.0) {
            return Err(option_error("min-density", format!("{d} points/mm² must be finite and ≥ 0")));
        }
        Ok(())
    }
}

/// What one move gives every sample: its stage per sample and the density of those it saw.
#[derive(Debug, Clone, PartialEq)]
pub struct MoveView {
    /// Stage of every sample.
    pub stages: Vec<Stage>,
    /// (sample, density points/mm²) of the samples seen.
    pub seen: Vec<(u32, f64)>,
}

/// Judges every sample against move `m` (in parallel over samples).
pub fn view_move(viewer: &Viewer<'_>, samples: &SurfaceSamples, m: &ScanMove) -> MoveView {
    let verdicts: Vec<Verdict> = samples.points.par_iter().zip(samples.normals.par_iter()).map(|(p, n)| viewer.judge(m, p, n)).collect();
    let seen = verdicts.iter().enumerate().filter(|(_, v)| v.stage == Stage::Seen).map(|(i, v)| (i as u32, v.density)).collect();
    MoveView { stages: verdicts.iter().map(|v| v.stage).collect(), seen }
}

/// The summed density and the furthest stage of every sample over some moves.
#[derive(Debug, Clone, PartialEq)]
pub struct CoverageMap {
    /// Density over all moves, points/mm².
    pub density: Vec<f64>,
    /// Furthest stage with any move.
    pub stage: Vec<Stage>,
}

impl CoverageMap {
    /// A map of `n` samples no move has seen.
    pub fn new(n: usize) -> Self {
        Self { density: vec![0.0; n], stage: vec![Stage::NotCrossed; n] }
    }

    /// Adds one move's view.
    pub fn add(&mut self, view: &MoveView) {
        for (s, v) in self.stage.iter_mut().zip(&view.stages) {
            *s = (*s).max(*v);
        }
        for &(i, d) in &view.seen {
            self.density[i as usize] += d;
        }
    }

    /// Per sample: covered (seen at ≥ `min_density_per_mm2`; a sample must have been seen).
    pub fn covered(&self, min_density_per_mm2: f64) -> Vec<bool> {
        self.density.iter().zip(&self.stage).map(|(d, s)| *s == Stage::Seen && *d >= min_density_per_mm2).collect()
    }
}

/// Everything a coverage run computed.
#[derive(Debug, Clone)]
pub struct Coverage {
    /// The surface samples.
    pub samples: SurfaceSamples,
    /// Densities and stages.
    pub map: CoverageMap,
    /// Per sample: covered.
    pub covered: Vec<bool>,
    /// The report.
    pub report: CoverageReport,
}

/// The coverage of `plan` over `mesh` (both base frame, mm) by the cell's sensor (`cell.sensor`,
/// carried at `cell.flange_from_sensor`); targets without a tool take `cell.flange_from_tcp`.
///
/// # Errors
/// [`Error::Input`] for a mesh that cannot be sampled or ray cast (no triangles, non-finite
/// vertices), a plan without scanning moves, bad options; [`Error::PlanField`] for a plan that
/// does not resolve.
pub fn cover(mesh: &TriMesh, plan: &Plan, cell: &CellConfig, options: &CoverageOptions) -> Result<Coverage> {
    options.validate()?;
    let sensor = &cell.sensor;
    sensor.validate().map_err(|e| option_error("sensor", e.to_string()))?;
    let targets = plan.resolve()?;
    let moves = scan_moves(&targets, &cell.flange_from_tcp, &cell.flange_from_sensor)?;
    let samples = surface_samples(mesh, options.spacing_mm)?;
    let raycaster = part_raycaster(mesh)?;
    let viewer = Viewer { sensor, raycaster: &raycaster };
    let views: Vec<MoveView> = moves.iter().map(|m| view_move(&viewer, &samples, m)).collect();
    Ok(assess(samples, &moves, &views, options))
}

/// The ray caster of a part, or an input error.
pub fn part_raycaster(mesh: &TriMesh) -> Result<Raycaster> {
    Raycaster::new(mesh).map_err(|e| Error::Input { input: "coverage", field: "mesh".into(), message: e.to_string() })
}

/// Combines the views of `moves` into the coverage and its report.
pub fn assess(samples: SurfaceSamples, moves: &[ScanMove], views: &[MoveView], options: &CoverageOptions) -> Coverage {
    let mut map = CoverageMap::new(samples.len());
    for v in views {
        map.add(v);
    }
    let d = options.min_density_per_mm2;
    let covered = map.covered(d);
    let area = samples.area_mm2();
    let covered_area: f64 = samples.areas.iter().zip(&covered).filter(|(_, c)| **c).map(|(a, _)| a).sum();
    let mut uncovered = Shortfall::default();
    for i in (0..samples.len()).filter(|&i| !covered[i]) {
        uncovered.add(map.stage[i], samples.areas[i]);
    }
    let move_reports = moves
        .iter()
        .zip(views)
        .map(|(m, v)| {
            let seen_area_mm2 = v.seen.iter().map(|&(i, _)| samples.areas[i as usize]).sum();
            let sole_area_mm2 = v
                .seen
                .iter()
                .filter(|&&(i, rho)| covered[i as usize] && map.density[i as usize] - rho < d)
                .map(|&(i, _)| samples.areas[i as usize])
                .sum();
            MoveReport { target: m.target, profiles: m.profiles, length_mm: m.length_mm(), seen_area_mm2, sole_area_mm2 }
        })
        .collect();
    let (gap_list, gap_count) = gaps::gaps(&samples, &covered, options.max_gaps);
    let report = CoverageReport {
        covered_area_share: covered_area / area,
        area_mm2: area,
        covered_area_mm2: covered_area,
        samples: samples.len(),
        sample_spacing_mm: samples.spacing_mm,
        mean_sample_area_mm2: area / samples.len() as f64,
        min_density_per_mm2: d,
        profiles: moves.iter().map(|m| m.profiles).sum(),
        uncovered,
        gaps: gap_list,
        gap_count,
        moves: move_reports,
    };
    Coverage { samples, map, covered, report }
}

fn option_error(field: &str, message: impl Into<String>) -> Error {
    Error::Input { input: "options", field: field.to_string(), message: message.into() }
}
