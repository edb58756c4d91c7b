//! The coverage report: the share of the area covered, where the rest fell short, the gaps and
//! what each move saw — what `swath plan cover --json` prints.

use serde::Serialize;

use super::gaps::Gap;
use super::view::Stage;

/// The coverage of a plan over a part (areas mm², densities points/mm²).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CoverageReport {
    /// Covered area / total area, 0…1.
    pub covered_area_share: f64,
    /// Area of the part's surface, mm².
    pub area_mm2: f64,
    /// Area seen within the limits at ≥ `min_density_per_mm2`, mm².
    pub covered_area_mm2: f64,
    /// Number of surface samples.
    pub samples: usize,
    /// Sample spacing asked for, mm.
    pub sample_spacing_mm: f64,
    /// Mean area of one sample, mm².
    pub mean_sample_area_mm2: f64,
    /// The density a sample needs to be covered, points/mm².
    pub min_density_per_mm2: f64,
    /// Profiles over all scanning moves.
    pub profiles: u64,
    /// Where the uncovered area fell short.
    pub uncovered: Shortfall,
    /// The largest gaps, largest first.
    pub gaps: Vec<Gap>,
    /// Number of gaps in all (`gaps` lists the largest).
    pub gap_count: usize,
    /// What every scanning move saw.
    pub moves: Vec<MoveReport>,
}

/// The uncovered area by the furthest check it passed with any move, mm².
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Shortfall {
    /// No laser plane passed through it.
    pub not_crossed_mm2: f64,
    /// Crossed only outside the stand-off window or the fan.
    pub outside_window_mm2: f64,
    /// Crossed within the window, but too steep.
    pub incidence_mm2: f64,
    /// The part was in the laser's way.
    pub laser_occluded_mm2: f64,
    /// The camera could not see it.
    pub camera_mm2: f64,
    /// Seen, but at a lower density than required.
    pub low_density_mm2: f64,
}

impl Shortfall {
    /// Adds `area_mm2` of an uncovered sample that got as far as `stage`.
    pub fn add(&mut self, stage: Stage, area_mm2: f64) {
        let slot = match stage {
            Stage::NotCrossed => &mut self.not_crossed_mm2,
            Stage::Window => &mut self.outside_window_mm2,
            Stage::Incidence => &mut self.incidence_mm2,
            Stage::Laser => &mut self.laser_occluded_mm2,
            Stage::Camera => &mut self.camera_mm2,
            Stage::Seen => &mut self.low_density_mm2,
        };
        *slot += area_mm2;
    }
}

/// One scanning move's share of the work.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MoveReport {
    /// The target the move goes into (index in the plan).
    pub target: usize,
    /// Its profiles.
    pub profiles: u64,
    /// TCP travel, mm.
    pub length_mm: f64,
    /// Area it measured (any density), mm².
    pub seen_area_mm2: f64,
    /// Area covered that no other move would have covered, mm².
    pub sole_area_mm2: f64,
}
